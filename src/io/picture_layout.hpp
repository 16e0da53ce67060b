#pragma once
// The page layout shared by the SVG and PNG pictures: the domain scaled to
// plot_size along its longer side, below a title line, y pointing down.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "quadsplit/domain.hpp"

namespace quadsplit::detail {

struct PictureLayout {
  static constexpr double plot_size = 800.0;  ///< picture units along the domain's longer side
  static constexpr double margin = 20.0;
  static constexpr double title_height = 40.0;

  double min_x = 0.0;
  double max_y = 0.0;
  double scale = 1.0;
  double width = 0.0;  ///< plot area
  double height = 0.0;

  explicit PictureLayout(const std::vector<Point>& nodes) {
    if (nodes.empty()) return;
    double max_x = nodes[0].x;
    double min_y = nodes[0].y;
    min_x = max_x;
    max_y = min_y;
    for (const Point& p : nodes) {
      min_x = std::min(min_x, p.x);
      max_x = std::max(max_x, p.x);
      min_y = std::min(min_y, p.y);
      max_y = std::max(max_y, p.y);
    }
    const double extent = std::max(max_x - min_x, max_y - min_y);
    if (extent > 0.0) scale = plot_size / extent;
    width = (max_x - min_x) * scale;
    height = (max_y - min_y) * scale;
  }
  double x(const Point& p) const { return margin + (p.x - min_x) * scale; }
  double y(const Point& p) const { return title_height + (max_y - p.y) * scale; }
};

/// Legend size and the density above which quad outlines are not drawn.
constexpr double kLegendWidth = 110.0;
constexpr double kLegendHeight = 200.0;
constexpr std::size_t kMaxStrokedQuads = 20000;

/// A colour, components 0..255.
struct Rgb {
  double r, g, b;
};

/// Colour map stops at scaled Jacobian 0, 0.5 and 1 (red, yellow, green).
constexpr std::array<Rgb, 3> kQualityStops{{{215, 48, 39}, {254, 224, 80}, {26, 152, 80}}};

/// Colour of a scaled Jacobian value, clamped to [0, 1] (NaN counts as 0).
inline Rgb quality_colour(double sj) {
  const double t = std::isnan(sj) ? 0.0 : std::clamp(sj, 0.0, 1.0);
  const std::size_t k = t < 0.5 ? 0 : 1;
  const double f = (t - 0.5 * static_cast<double>(k)) * 2.0;
  const Rgb& a = kQualityStops[k];
  const Rgb& b = kQualityStops[k + 1];
  return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b)};
}

}  // namespace quadsplit::detail
