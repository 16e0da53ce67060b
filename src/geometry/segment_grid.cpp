#include "geometry/segment_grid.hpp"

#include <algorithm>
#include <cmath>

namespace quadsplit::detail {

SegmentGrid::SegmentGrid(Point lo, Point hi, std::size_t expected) : lo_(lo) {
  const double w = std::max(hi.x - lo.x, 0.0);
  const double h = std::max(hi.y - lo.y, 0.0);
  const double cells = std::clamp(static_cast<double>(expected), 1.0, 4.0e6);
  double cell = std::sqrt(std::max(w * h, 1e-300) / cells);
  cell = std::max({cell, w / 2048.0, h / 2048.0});
  if (!(cell > 0.0) || !std::isfinite(cell)) cell = std::max({w, h, 1.0});
  inv_cell_ = 1.0 / cell;
  nx_ = std::clamp(static_cast<int>(w * inv_cell_) + 1, 1, 2049);
  ny_ = std::clamp(static_cast<int>(h * inv_cell_) + 1, 1, 2049);
  cells_.resize(static_cast<std::size_t>(nx_) * ny_);
}

void SegmentGrid::cell_range(const Point& a, const Point& b, int& x0, int& y0, int& x1,
                             int& y1) const {
  auto cx = [&](double x) {
    return std::clamp(static_cast<int>(std::floor((x - lo_.x) * inv_cell_)), 0, nx_ - 1);
  };
  auto cy = [&](double y) {
    return std::clamp(static_cast<int>(std::floor((y - lo_.y) * inv_cell_)), 0, ny_ - 1);
  };
  x0 = cx(std::min(a.x, b.x));
  x1 = cx(std::max(a.x, b.x));
  y0 = cy(std::min(a.y, b.y));
  y1 = cy(std::max(a.y, b.y));
}

void SegmentGrid::insert(std::int32_t id, const Point& a, const Point& b) {
  int x0, y0, x1, y1;
  cell_range(a, b, x0, y0, x1, y1);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) cells_[static_cast<std::size_t>(y) * nx_ + x].push_back(id);
}

}  // namespace quadsplit::detail
