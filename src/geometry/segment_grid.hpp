#pragma once
// A uniform grid over segments for fast "what might this segment touch" queries.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "quadsplit/domain.hpp"

namespace quadsplit::detail {

/// Buckets segment ids by the grid cells their bounding boxes overlap.
/// Queries return every segment whose box overlaps the query box (a superset
/// of the segments that intersect; callers decide with exact predicates).
class SegmentGrid {
 public:
  /// Grid over the box [lo, hi] with about `expected` segments.
  SegmentGrid(Point lo, Point hi, std::size_t expected);

  /// Add segment `id` from a to b (ids are the caller's, any non-negative int).
  void insert(std::int32_t id, const Point& a, const Point& b);

  /// Calls f(id) once for every inserted segment whose box overlaps the
  /// cells that segment a-b passes through (conservatively widened).
  template <class F>
  void query(const Point& a, const Point& b, F&& f) {
    ++stamp_;
    if (stamp_ == 0) {  // wrapped: reset
      std::fill(seen_.begin(), seen_.end(), 0u);
      stamp_ = 1;
    }
    visit_cells(a, b, [&](std::size_t cell) {
      for (std::int32_t id : cells_[cell]) {
        if (static_cast<std::size_t>(id) >= seen_.size()) seen_.resize(static_cast<std::size_t>(id) + 1, 0);
        if (seen_[id] == stamp_) continue;
        seen_[id] = stamp_;
        f(id);
      }
    });
  }

  /// Calls f(id) once for every inserted segment in the cells meeting box [lo, hi].
  template <class F>
  void query_box(const Point& lo, const Point& hi, F&& f) {
    ++stamp_;
    if (stamp_ == 0) {
      std::fill(seen_.begin(), seen_.end(), 0u);
      stamp_ = 1;
    }
    int x0, y0, x1, y1;
    cell_range(lo, hi, x0, y0, x1, y1);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        for (std::int32_t id : cells_[static_cast<std::size_t>(y) * nx_ + x]) {
          if (static_cast<std::size_t>(id) >= seen_.size()) seen_.resize(static_cast<std::size_t>(id) + 1, 0);
          if (seen_[id] == stamp_) continue;
          seen_[id] = stamp_;
          f(id);
        }
  }

  /// Width of one cell.
  double cell_size() const { return 1.0 / inv_cell_; }

 private:
  void cell_range(const Point& a, const Point& b, int& x0, int& y0, int& x1, int& y1) const;
  template <class G>
  void visit_cells(const Point& a, const Point& b, G&& g) const {
    int x0, y0, x1, y1;
    cell_range(a, b, x0, y0, x1, y1);
    if ((x1 - x0 + 1) * (y1 - y0 + 1) <= 16) {
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) g(static_cast<std::size_t>(y) * nx_ + x);
      return;
    }
    // Long segment: sample every half cell; every point of the segment is
    // within a quarter cell of a sample, so the cells meeting the sample's
    // box of half-width 0.3 cell cover it. Cells may repeat (harmless).
    const double len_cells = std::hypot(b.x - a.x, b.y - a.y) * inv_cell_;
    const int steps = static_cast<int>(std::ceil(len_cells * 2.0)) + 1;
    const double r = 0.3 / inv_cell_;
    for (int i = 0; i <= steps; ++i) {
      const double t = static_cast<double>(i) / steps;
      const Point s{a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t};
      int sx0, sy0, sx1, sy1;
      cell_range(Point{s.x - r, s.y - r}, Point{s.x + r, s.y + r}, sx0, sy0, sx1, sy1);
      for (int y = sy0; y <= sy1; ++y)
        for (int x = sx0; x <= sx1; ++x) g(static_cast<std::size_t>(y) * nx_ + x);
    }
  }
  Point lo_;
  double inv_cell_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<std::int32_t>> cells_;
  std::vector<std::uint32_t> seen_;
  std::uint32_t stamp_ = 0;
};

}  // namespace quadsplit::detail
