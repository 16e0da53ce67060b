#pragma once
// A uniform grid of mesh nodes, to find the nodes near a segment quickly.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "quadsplit/domain.hpp"

namespace quadsplit::detail::checking {

/// The finite nodes of a mesh bucketed in a uniform grid over their bounding
/// box, with about one node per cell (at most 3n + 1 cells).
class NodeGrid {
 public:
  explicit NodeGrid(const std::vector<Point>& nodes);

  /// Calls visit(node index) for every node in the cells that segment [a, b]
  /// passes through, plus a one-cell margin across it, so every node lying on
  /// the segment is visited (some nodes near it too). Walks the segment along
  /// its major axis, so the work is proportional to its length in cells; a
  /// segment whose bounding box is at most three cells across in one direction
  /// visits the cells of that box instead.
  template <class Visit>
  void for_each_near_segment(const Point& a, const Point& b, Visit&& visit) const;

 private:
  int column(double x) const { return clamp_cell((x - x0_) / cell_, nx_); }
  int row(double y) const { return clamp_cell((y - y0_) / cell_, ny_); }
  static int clamp_cell(double t, int n) {
    return static_cast<int>(std::clamp(std::floor(t), 0.0, static_cast<double>(n - 1)));
  }

  template <class Visit>
  void visit_cells(int c0, int c1, int r0, int r1, Visit& visit) const;

  double x0_ = 0.0;
  double y0_ = 0.0;
  double cell_ = 1.0;
  int nx_ = 1;
  int ny_ = 1;
  std::vector<std::int32_t> cell_start_;  ///< CSR offsets into cell_nodes_, nx*ny + 1
  std::vector<std::int32_t> cell_nodes_;
};

template <class Visit>
void NodeGrid::visit_cells(int c0, int c1, int r0, int r1, Visit& visit) const {
  c0 = std::max(c0, 0);
  r0 = std::max(r0, 0);
  c1 = std::min(c1, nx_ - 1);
  r1 = std::min(r1, ny_ - 1);
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      const std::size_t cell = static_cast<std::size_t>(r) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(c);
      for (std::int32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) visit(cell_nodes_[k]);
    }
  }
}

template <class Visit>
void NodeGrid::for_each_near_segment(const Point& a, const Point& b, Visit&& visit) const {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  // A node on the segment lies in its bounding box, hence (column() and row()
  // are monotone) in the box's cells. For a short or nearly axis-parallel
  // segment (most mesh edges span one or two cells) these cells are fewer
  // than the strip walk's, which visits at least three cells per step.
  const int bc0 = column(std::min(a.x, b.x)), bc1 = column(std::max(a.x, b.x));
  const int br0 = row(std::min(a.y, b.y)), br1 = row(std::max(a.y, b.y));
  if (std::min(bc1 - bc0, br1 - br0) < 3) {
    visit_cells(bc0, bc1, br0, br1, visit);
    return;
  }
  // Along the major axis the minor coordinate changes by at most one cell per
  // cell stepped, so rounding in the interpolation stays far below the margin.
  const bool along_x = std::fabs(dx) >= std::fabs(dy);
  const double u0 = along_x ? a.x : a.y;
  const double v0 = along_x ? a.y : a.x;
  const double slope = along_x ? dy / dx : dx / dy;
  const double umin = std::min(along_x ? a.x : a.y, along_x ? b.x : b.y);
  const double umax = std::max(along_x ? a.x : a.y, along_x ? b.x : b.y);
  const double origin_u = along_x ? x0_ : y0_;
  const int first = along_x ? column(umin) : row(umin);
  const int last = along_x ? column(umax) : row(umax);
  for (int i = first; i <= last; ++i) {
    const double lo = std::max(umin, origin_u + i * cell_);
    const double hi = std::min(umax, origin_u + (i + 1) * cell_);
    const double va = v0 + (lo - u0) * slope;
    const double vb = v0 + (hi - u0) * slope;
    const int j0 = (along_x ? row(std::min(va, vb)) : column(std::min(va, vb))) - 1;
    const int j1 = (along_x ? row(std::max(va, vb)) : column(std::max(va, vb))) + 1;
    if (along_x) {
      visit_cells(i, i, j0, j1, visit);
    } else {
      visit_cells(j0, j1, i, i, visit);
    }
  }
}

}  // namespace quadsplit::detail::checking
