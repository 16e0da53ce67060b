#include "check/domain_area.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/predicates.hpp"

namespace quadsplit::detail::checking {
namespace {

struct Box {
  double x0, y0, x1, y1;
  bool contains(const Point& p) const { return x0 <= p.x && p.x <= x1 && y0 <= p.y && p.y <= y1; }
};

Box bounding_box(const std::vector<Point>& points) {
  Box box{points.front().x, points.front().y, points.front().x, points.front().y};
  for (const Point& p : points) {
    box.x0 = std::min(box.x0, p.x);
    box.y0 = std::min(box.y0, p.y);
    box.x1 = std::max(box.x1, p.x);
    box.y1 = std::max(box.y1, p.y);
  }
  return box;
}

/// Whether loop `inner` lies inside loop `outer`, decided at the first node of
/// `inner` that is not on `outer` (false if there is none).
bool loop_inside(const std::vector<Point>& inner, const std::vector<Point>& outer, const Box& outer_box) {
  for (const Point& p : inner) {
    if (!outer_box.contains(p)) return false;
    const Location where = locate(p, outer);
    if (where != Location::OnBoundary) return where == Location::Inside;
  }
  return false;
}

}  // namespace

void CompensatedSum::add(double x) {
  const double t = sum_ + x;
  if (std::fabs(sum_) >= std::fabs(x)) {
    compensation_ += (sum_ - t) + x;
  } else {
    compensation_ += (x - t) + sum_;
  }
  sum_ = t;
}

double signed_area(const std::vector<Point>& polygon) {
  if (polygon.size() < 3) return 0.0;
  const Point& o = polygon.front();
  CompensatedSum twice;
  for (std::size_t k = 1; k + 1 < polygon.size(); ++k) twice.add(cross3(o, polygon[k], polygon[k + 1]));
  return 0.5 * twice.value();
}

Location locate(const Point& p, const std::vector<Point>& polygon) {
  int winding = 0;
  const std::size_t n = polygon.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Point& a = polygon[k];
    const Point& b = polygon[(k + 1) % n];
    const bool a_below = a.y <= p.y;
    const bool b_below = b.y <= p.y;
    const bool in_box = std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) &&
                        std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y);
    if (!in_box && a_below == b_below) continue;  // neither crosses the ray nor touches p
    const int o = orient2d(a, b, p);
    if (o == 0 && in_box) return Location::OnBoundary;
    // Sunday's winding rule: an upward edge with p on its left, or a
    // downward edge with p on its right, crosses the ray from p to +x.
    if (a_below && !b_below && o > 0) ++winding;
    if (!a_below && b_below && o < 0) --winding;
  }
  return winding != 0 ? Location::Inside : Location::Outside;
}

std::vector<int> nesting_depths(const Domain& domain) {
  const std::size_t n = domain.loops.size();
  std::vector<Box> boxes;
  boxes.reserve(n);
  for (const Loop& loop : domain.loops) {
    boxes.push_back(loop.nodes.empty() ? Box{0, 0, -1, -1} : bounding_box(loop.nodes));
  }
  std::vector<int> depth(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j || domain.loops[i].nodes.empty() || domain.loops[j].nodes.size() < 3) continue;
      if (loop_inside(domain.loops[i].nodes, domain.loops[j].nodes, boxes[j])) ++depth[i];
    }
  }
  return depth;
}

double domain_area(const Domain& domain) {
  const std::vector<int> depth = nesting_depths(domain);
  CompensatedSum area;
  for (std::size_t i = 0; i < domain.loops.size(); ++i) {
    const double a = std::fabs(signed_area(domain.loops[i].nodes));
    area.add(depth[i] % 2 == 0 ? a : -a);
  }
  return area.value();
}

}  // namespace quadsplit::detail::checking
