#pragma once
// Areas and nesting of a domain's loops, with compensated summation.

#include <vector>

#include "quadsplit/domain.hpp"

namespace quadsplit::detail::checking {

/// Neumaier's compensated sum: the rounding error of each addition is kept
/// and added back at the end, so long sums of mixed signs stay accurate.
class CompensatedSum {
 public:
  void add(double x);
  double value() const { return sum_ + compensation_; }

 private:
  double sum_ = 0.0;
  double compensation_ = 0.0;
};

/// Signed area of a closed polygon (shoelace, counter-clockwise positive),
/// taken about its first vertex to limit cancellation.
double signed_area(const std::vector<Point>& polygon);

/// Where a point lies relative to a closed polygon.
enum class Location { Inside, Outside, OnBoundary };

/// Exact point-in-polygon test (winding number with orient2d), for a simple polygon.
Location locate(const Point& p, const std::vector<Point>& polygon);

/// For each loop, the number of other loops that contain it (tested at the
/// first of its nodes that is on no other loop). Loops are assumed simple
/// and non-crossing. A bounding-box filter avoids most point-in-loop tests.
std::vector<int> nesting_depths(const Domain& domain);

/// Area of the domain: |area| of the loops at even nesting depth minus that of
/// the loops at odd depth (holes).
double domain_area(const Domain& domain);

}  // namespace quadsplit::detail::checking
