#pragma once
// Curve pieces of a CurveDomain as arc-length parametrised curves: polylines,
// circular arcs and splines through points, with a sample polyline for
// distance queries and bounding boxes.

#include <vector>

#include "quadsplit/domain.hpp"
#include "quadsplit/json_domain.hpp"

namespace quadsplit::detail::json {

class Curve {
 public:
  /// Straight segments through `points` (at least 2, consecutive ones distinct).
  static Curve polyline(std::vector<Point> points);
  /// Circular arc around `center` from angle `theta0` (radians) sweeping
  /// `sweep` (radians, counter-clockwise if positive). `start`/`end`, when
  /// given, replace the computed end points exactly.
  static Curve arc(Point center, double radius, double theta0, double sweep, const Point* start = nullptr,
                   const Point* end = nullptr);
  /// Spline through `points` (at least 2, consecutive ones distinct); it is
  /// periodic (smooth where it closes) when the first and last points are equal.
  static Curve spline(std::vector<Point> points, SplineMethod method);

  double length() const { return length_; }
  /// The point at arc length s in [0, length()]; at(0) and at(length()) are
  /// exactly start() and end().
  Point at(double s) const;
  const Point& start() const { return start_; }
  const Point& end() const { return end_; }
  /// Radius of a circular arc, 0 for other curves.
  double radius() const { return kind_ == Kind::Arc ? radius_ : 0.0; }
  /// True if the end points are the user's own numbers (not computed).
  bool exact_ends() const { return exact_ends_; }

  /// Arc-length positions (strictly inside) that must be nodes: polyline vertices.
  const std::vector<double>& corner_positions() const { return corner_s_; }
  const std::vector<Point>& corner_points() const { return corner_p_; }

  /// A polyline close to the curve (its vertices on it), with their arc lengths.
  const std::vector<Point>& samples() const { return sample_p_; }
  const std::vector<double>& sample_positions() const { return sample_s_; }

  /// Arc length of the point of the curve nearest to p; *distance receives
  /// the distance and *nearest (if given) the point (on a polyline: p itself
  /// if it lies exactly on it, else its projection).
  double closest(const Point& p, double* distance, Point* nearest = nullptr) const;

 private:
  enum class Kind { Polyline, Arc, Spline };
  void sample_for_queries();
  Point spline_at(int segment, double t) const;

  Kind kind_ = Kind::Polyline;
  double length_ = 0.0;
  Point start_, end_;
  bool exact_ends_ = true;
  // Polyline: points_ and cumulative lengths cum_.
  std::vector<Point> points_;
  std::vector<double> cum_;
  // Arc.
  Point center_;
  double radius_ = 0.0, theta0_ = 0.0, sweep_ = 0.0;
  // Spline: per segment cubic coefficients for x and y in t in [0, 1]
  // (x = a + b t + c t^2 + d t^3), and an arc-length table.
  std::vector<double> cx_, cy_;  // 4 per segment
  std::vector<double> table_s_;  // arc length at table_t_
  std::vector<double> table_t_;  // global parameter: segment + local t
  // Samples for queries.
  std::vector<Point> sample_p_;
  std::vector<double> sample_s_;
  std::vector<double> corner_s_;
  std::vector<Point> corner_p_;
};

}  // namespace quadsplit::detail::json
