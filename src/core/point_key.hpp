#pragma once
// Exact identity of a point as a hash key: the bit patterns of its
// coordinates, with -0 and +0 made one (the mesher's notion of one node).

#include <cstdint>
#include <cstring>

#include "quadsplit/domain.hpp"

namespace quadsplit::detail {

struct PointKey {
  std::uint64_t x, y;
  friend bool operator==(const PointKey&, const PointKey&) = default;
};

struct PointKeyHash {
  std::size_t operator()(const PointKey& k) const noexcept {
    std::uint64_t h = k.x * 0x9E3779B97F4A7C15ull;
    h ^= k.y + 0x7F4A7C159E3779B9ull + (h << 6) + (h >> 2);
    return static_cast<std::size_t>(h ^ (h >> 31));
  }
};

inline PointKey key_of(const Point& p) {
  const double x = p.x == 0.0 ? 0.0 : p.x;
  const double y = p.y == 0.0 ? 0.0 : p.y;
  PointKey k{};
  std::memcpy(&k.x, &x, sizeof x);
  std::memcpy(&k.y, &y, sizeof y);
  return k;
}

}  // namespace quadsplit::detail
