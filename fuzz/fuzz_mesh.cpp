// libFuzzer target: mesh() on small domains decoded from the bytes. Only a
// valid mesh or an InputError may come out (see fuzz_outcome.hpp).
//
// Bytes (missing ones read as 0):
//   0      flags: bits 0-1 loop count - 1, bits 2-3 leader count, bit 4 tiny
//          perturbations (each point moved by byte * 2^-40), bit 5 hole points
//   1      scale: coordinates times 2^(byte - 128) (a power of two is exact)
//   2      smoothing sweeps % 11
//   then per loop: a count byte (% 24 points), then 2 (or 3 with bit 4) bytes per point,
//   x and y as signed bytes on an integer grid; per leader the same with % 8 points;
//   with bit 5, one point (2 bytes) per hole loop.
#include <cmath>
#include <cstdint>

#include "fuzz_outcome.hpp"

namespace {

class Bytes {
 public:
  Bytes(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t next() { return at_ < size_ ? data_[at_++] : 0; }
  int signed_next() { return static_cast<int>(static_cast<std::int8_t>(next())); }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 4096) return 0;
  Bytes b(data, size);
  const std::uint8_t flags = b.next();
  const int scale = static_cast<int>(b.next()) - 128;
  const int sweeps = b.next() % 11;
  const bool perturb = (flags & 16) != 0;
  auto point = [&]() {
    double x = b.signed_next(), y = b.signed_next();
    if (perturb) {
      const int p = b.signed_next();
      x += std::ldexp(p & 15, -40);
      y += std::ldexp(p >> 4, -40);
    }
    return quadsplit::Point{std::ldexp(x, scale), std::ldexp(y, scale)};
  };
  quadsplit::Domain d;
  const int loops = 1 + (flags & 3);
  for (int l = 0; l < loops; ++l) {
    quadsplit::Loop loop;
    const int n = b.next() % 24;
    for (int k = 0; k < n; ++k) loop.nodes.push_back(point());
    loop.edge_tags.assign(loop.nodes.size(), l + 1);
    d.loops.push_back(loop);
  }
  const int leaders = (flags >> 2) & 3;
  for (int l = 0; l < leaders; ++l) {
    quadsplit::Leader leader;
    const int n = b.next() % 8;
    for (int k = 0; k < n; ++k) leader.nodes.push_back(point());
    d.leaders.push_back(leader);
  }
  if (flags & 32)
    for (int l = 1; l < loops; ++l) d.hole_points.push_back(point());
  quadsplit::fuzz::mesh_or_refuse(d, sweeps);
  return 0;
}
