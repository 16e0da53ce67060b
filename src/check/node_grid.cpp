#include "check/node_grid.hpp"

#include <limits>

namespace quadsplit::detail::checking {
namespace {

bool finite(const Point& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

}  // namespace

NodeGrid::NodeGrid(const std::vector<Point>& nodes) {
  double x1 = -std::numeric_limits<double>::infinity();
  double y1 = x1;
  x0_ = std::numeric_limits<double>::infinity();
  y0_ = x0_;
  std::size_t count = 0;
  for (const Point& p : nodes) {
    if (!finite(p)) continue;
    x0_ = std::min(x0_, p.x);
    y0_ = std::min(y0_, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
    ++count;
  }
  if (count == 0) {
    x0_ = y0_ = 0.0;
    cell_start_.assign(2, 0);
    return;
  }
  // Cell size: about one node per cell, but never so small that a thin box
  // gets more than n cells along its long side; hence at most 3n + 1 cells.
  const double width = x1 - x0_;
  const double height = y1 - y0_;
  const auto n = static_cast<double>(count);
  cell_ = std::max(std::sqrt(width * height / n), std::max(width, height) / n);
  if (!(cell_ > 0.0)) cell_ = 1.0;  // all nodes at one point
  nx_ = static_cast<int>(width / cell_) + 1;
  ny_ = static_cast<int>(height / cell_) + 1;

  // Counting sort of the nodes by cell.
  std::vector<std::size_t> cell_of(nodes.size());
  cell_start_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_) + 1, 0);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (!finite(nodes[i])) continue;
    cell_of[i] = static_cast<std::size_t>(row(nodes[i].y)) * static_cast<std::size_t>(nx_) +
                 static_cast<std::size_t>(column(nodes[i].x));
    ++cell_start_[cell_of[i] + 1];
  }
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  cell_nodes_.resize(count);
  std::vector<std::int32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (!finite(nodes[i])) continue;
    cell_nodes_[static_cast<std::size_t>(fill[cell_of[i]]++)] = static_cast<std::int32_t>(i);
  }
}

}  // namespace quadsplit::detail::checking
