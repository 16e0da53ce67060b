#include "support/domain_generator.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "geometry/predicates.hpp"

namespace quadsplit::testing {

double Random::uniform(double lo, double hi) {
  const double unit = static_cast<double>(engine_() >> 11) * 0x1p-53;  // [0, 1)
  return lo + (hi - lo) * unit;
}

int Random::integer(int lo, int hi) {
  const auto range = static_cast<std::uint64_t>(static_cast<std::int64_t>(hi) - lo) + 1;
  // Reject the lowest 2^64 mod range draws so that every residue is equally likely.
  const std::uint64_t rejected = (0 - range) % range;
  std::uint64_t draw = engine_();
  while (draw < rejected) draw = engine_();
  return static_cast<int>(lo + static_cast<std::int64_t>(draw % range));
}

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

using Polygon = std::vector<Point>;

double distance(const Point& a, const Point& b) { return std::hypot(b.x - a.x, b.y - a.y); }

double perimeter(const Polygon& polygon) {
  double length = 0.0;
  for (std::size_t k = 0; k < polygon.size(); ++k) length += distance(polygon[k], polygon[(k + 1) % polygon.size()]);
  return length;
}

double distance_to_segment(const Point& p, const Point& a, const Point& b) {
  const double dx = b.x - a.x;
  const double dy = b.y - a.y;
  const double t = std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return distance(p, Point{a.x + t * dx, a.y + t * dy});
}

double distance_to_polygon(const Point& p, const Polygon& polygon) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    d = std::min(d, distance_to_segment(p, polygon[k], polygon[(k + 1) % polygon.size()]));
  }
  return d;
}

/// Even-odd point-in-polygon test (floating point; only used to place holes,
/// which keep a margin from the boundary).
bool inside(const Point& p, const Polygon& polygon) {
  bool in = false;
  for (std::size_t k = 0, j = polygon.size() - 1; k < polygon.size(); j = k++) {
    const Point& a = polygon[k];
    const Point& b = polygon[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) in = !in;
  }
  return in;
}

Point on_circle(const Point& center, double radius, double angle) {
  return {center.x + radius * std::cos(angle), center.y + radius * std::sin(angle)};
}

/// `count` points at equal arc length along a closed polyline, from its first vertex.
Polygon resample_closed(const Polygon& polyline, int count) {
  const double step = perimeter(polyline) / count;
  Polygon samples;
  std::size_t segment = 0;
  double segment_start = 0.0;  // arc length at polyline[segment]
  for (int k = 0; k < count; ++k) {
    const double s = k * step;
    double length = distance(polyline[segment], polyline[(segment + 1) % polyline.size()]);
    while (s > segment_start + length && segment + 1 < polyline.size()) {
      segment_start += length;
      ++segment;
      length = distance(polyline[segment], polyline[(segment + 1) % polyline.size()]);
    }
    const Point& a = polyline[segment];
    const Point& b = polyline[(segment + 1) % polyline.size()];
    const double t = std::clamp((s - segment_start) / length, 0.0, 1.0);
    samples.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
  }
  return samples;
}

/// Subdivide each edge of a closed polygon into pieces of about `spacing`.
Polygon subdivide_closed(const Polygon& corners, double spacing) {
  Polygon points;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const Point& a = corners[k];
    const Point& b = corners[(k + 1) % corners.size()];
    const int pieces = std::max(1, static_cast<int>(std::lround(distance(a, b) / spacing)));
    for (int i = 0; i < pieces; ++i) {
      const double t = static_cast<double>(i) / pieces;
      points.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
    }
  }
  return points;
}

/// True if consecutive points turn strictly counter-clockwise about the
/// origin, i.e. the polygon is star-shaped around it and winds once.
bool star_shaped_about_origin(const Polygon& polygon) {
  const Point origin{0.0, 0.0};
  for (std::size_t k = 0; k < polygon.size(); ++k) {
    if (detail::orient2d(origin, polygon[k], polygon[(k + 1) % polygon.size()]) <= 0) return false;
  }
  return true;
}

// ---- star-shaped outlines -------------------------------------------------

/// A random radius function r(angle) = 1 + sum of a few cosine modes with
/// random amplitudes and phases; the modes are few enough for `vertices`
/// points to resolve them, and r stays in [0.45, 1.55].
class RadiusFunction {
 public:
  RadiusFunction(Random& random, int vertices) {
    const int highest = std::clamp(vertices / 16, 1, 8);
    const int modes = random.integer(1, std::min(highest, 4));
    double budget = 0.55;
    for (int k = 1; k <= modes; ++k) {
      const int frequency = random.integer(1, highest);
      // Higher modes get smaller amplitudes, so no wave is sharp at this sampling.
      const double amplitude = random.uniform(0.0, std::min(budget, 1.0 / frequency));
      budget -= amplitude;
      terms_.push_back({frequency, amplitude, random.uniform(0.0, kTwoPi)});
    }
  }
  double operator()(double angle) const {
    double r = 1.0;
    for (const Term& t : terms_) r += t.amplitude * std::cos(t.frequency * angle + t.phase);
    return r;
  }

 private:
  struct Term {
    int frequency;
    double amplitude;
    double phase;
  };
  std::vector<Term> terms_;
};

Polygon star_outline(Random& random) {
  const int vertices = random.integer(8, 200);
  for (;;) {
    const RadiusFunction radius(random, vertices);
    // A fine polyline of the curve, resampled at equal arc length.
    constexpr int kFine = 4096;
    Polygon curve;
    for (int j = 0; j < kFine; ++j) {
      const double angle = kTwoPi * j / kFine;
      curve.push_back(on_circle({0.0, 0.0}, radius(angle), angle));
    }
    Polygon outline = resample_closed(curve, vertices);
    if (star_shaped_about_origin(outline)) return outline;
  }
}

// ---- polyomino outlines ---------------------------------------------------

/// Cells of a square grid with an empty border, filled or not.
class CellGrid {
 public:
  explicit CellGrid(int size) : size_(size), filled_(static_cast<std::size_t>(size * size), false) {}
  int size() const { return size_; }
  bool filled(int i, int j) const {
    return i >= 0 && j >= 0 && i < size_ && j < size_ && filled_[index(i, j)];
  }
  void set(int i, int j, bool value) { filled_[index(i, j)] = value; }

 private:
  std::size_t index(int i, int j) const { return static_cast<std::size_t>(j * size_ + i); }
  int size_;
  std::vector<bool> filled_;
};

/// True if one of the four 2x2 blocks around cell (i, j) has only two
/// diagonally opposite cells filled: the boundary would touch itself there.
bool has_diagonal_contact(const CellGrid& cells, int i, int j) {
  for (int di = -1; di <= 0; ++di) {
    for (int dj = -1; dj <= 0; ++dj) {
      const bool a = cells.filled(i + di, j + dj);
      const bool b = cells.filled(i + di + 1, j + dj);
      const bool c = cells.filled(i + di, j + dj + 1);
      const bool d = cells.filled(i + di + 1, j + dj + 1);
      if (a == d && b == c && a != b) return true;
    }
  }
  return false;
}

/// True if the empty cells are 4-connected (no enclosed empty region).
bool complement_connected(const CellGrid& cells, int filled_count) {
  const int n = cells.size();
  std::vector<bool> seen(static_cast<std::size_t>(n * n), false);
  std::vector<std::pair<int, int>> stack{{0, 0}};  // a border cell, always empty
  seen[0] = true;
  int reached = 0;
  while (!stack.empty()) {
    const auto [i, j] = stack.back();
    stack.pop_back();
    ++reached;
    for (const auto& [di, dj] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
      const int u = i + di;
      const int v = j + dj;
      if (u < 0 || v < 0 || u >= n || v >= n || cells.filled(u, v)) continue;
      const auto k = static_cast<std::size_t>(v * n + u);
      if (!seen[k]) {
        seen[k] = true;
        stack.push_back({u, v});
      }
    }
  }
  return reached == n * n - filled_count;
}

/// Grow a polyomino cell by cell, keeping its boundary one simple loop.
CellGrid grow_polyomino(Random& random, int target_cells) {
  CellGrid cells(2 * target_cells + 3);
  std::vector<std::pair<int, int>> members{{target_cells + 1, target_cells + 1}};
  cells.set(members[0].first, members[0].second, true);
  for (int attempt = 0; attempt < 100 * target_cells && static_cast<int>(members.size()) < target_cells; ++attempt) {
    const auto [i, j] = members[static_cast<std::size_t>(random.integer(0, static_cast<int>(members.size()) - 1))];
    static constexpr int kSteps[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    const int* step = kSteps[random.integer(0, 3)];
    const int u = i + step[0];
    const int v = j + step[1];
    if (cells.filled(u, v)) continue;
    cells.set(u, v, true);
    if (has_diagonal_contact(cells, u, v) || !complement_connected(cells, static_cast<int>(members.size()) + 1)) {
      cells.set(u, v, false);
      continue;
    }
    members.push_back({u, v});
  }
  return cells;
}

/// The counter-clockwise boundary of the filled cells, with `steps` unit
/// edges per cell side (cell (i, j) covers [i, i+1] x [j, j+1] times steps).
Polygon polyomino_outline(const CellGrid& cells, int steps) {
  // Directed cell sides with the filled cell on their left, keyed by start.
  std::map<std::pair<int, int>, std::pair<int, int>> next;
  for (int j = 0; j < cells.size(); ++j) {
    for (int i = 0; i < cells.size(); ++i) {
      if (!cells.filled(i, j)) continue;
      if (!cells.filled(i, j - 1)) next[{i, j}] = {i + 1, j};
      if (!cells.filled(i + 1, j)) next[{i + 1, j}] = {i + 1, j + 1};
      if (!cells.filled(i, j + 1)) next[{i + 1, j + 1}] = {i, j + 1};
      if (!cells.filled(i - 1, j)) next[{i, j + 1}] = {i, j};
    }
  }
  Polygon outline;
  const std::pair<int, int> start = next.begin()->first;
  std::pair<int, int> corner = start;
  do {
    const std::pair<int, int> to = next.at(corner);
    for (int s = 0; s < steps; ++s) {
      outline.push_back({static_cast<double>(corner.first * steps + s * (to.first - corner.first)),
                         static_cast<double>(corner.second * steps + s * (to.second - corner.second))});
    }
    corner = to;
  } while (corner != start);
  return outline;
}

// ---- holes ----------------------------------------------------------------

struct HoleSizes {
  double min_radius;
  double max_radius;
};

struct Disc {
  Point center;
  double radius;
};

/// True if sorted angles leave no gap of pi or more (wrapping around), so
/// the polygon of the points at those angles on a circle contains its center.
bool surround_center(const std::vector<double>& sorted_angles) {
  double widest = sorted_angles.front() + kTwoPi - sorted_angles.back();
  for (std::size_t k = 1; k < sorted_angles.size(); ++k) {
    widest = std::max(widest, sorted_angles[k] - sorted_angles[k - 1]);
  }
  return widest < std::numbers::pi;
}

/// A random convex polygon inscribed in the disc and containing its center,
/// corners at least 0.7 `spacing` apart, subdivided at about `spacing`; none
/// if no such corners turn up.
std::optional<Polygon> convex_hole(Random& random, const Disc& disc, double spacing) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    std::vector<double> angles(static_cast<std::size_t>(random.integer(3, 6)));
    for (double& a : angles) a = random.uniform(0.0, kTwoPi);
    std::sort(angles.begin(), angles.end());
    if (!surround_center(angles)) continue;
    Polygon corners;
    for (double a : angles) corners.push_back(on_circle(disc.center, disc.radius, a));
    bool spaced = true;
    for (std::size_t k = 0; k < corners.size(); ++k) {
      spaced = spaced && distance(corners[k], corners[(k + 1) % corners.size()]) >= 0.7 * spacing;
    }
    if (spaced) return subdivide_closed(corners, spacing);
  }
  return std::nullopt;
}

Polygon circle_hole(Random& random, const Disc& disc, double spacing) {
  const int count = std::max(6, static_cast<int>(std::lround(kTwoPi * disc.radius / spacing)));
  const double phase = random.uniform(0.0, kTwoPi);
  Polygon circle;
  for (int k = 0; k < count; ++k) circle.push_back(on_circle(disc.center, disc.radius, phase + kTwoPi * k / count));
  return circle;
}

/// Try to find a disc for one more hole: its center inside the outline, and
/// the disc a margin of `outline_spacing` (at least the hole's own spacing)
/// away from the outline and from the other discs.
bool place_disc(Random& random, const Polygon& outline, const std::vector<Disc>& discs, const HoleSizes& sizes,
                double outline_spacing, Disc& disc) {
  const auto [x_low, x_high] = std::minmax_element(outline.begin(), outline.end(),
                                                   [](const Point& a, const Point& b) { return a.x < b.x; });
  const auto [y_low, y_high] = std::minmax_element(outline.begin(), outline.end(),
                                                   [](const Point& a, const Point& b) { return a.y < b.y; });
  for (int attempt = 0; attempt < 200; ++attempt) {
    disc.radius = random.uniform(sizes.min_radius, sizes.max_radius);
    disc.center = {random.uniform(x_low->x, x_high->x), random.uniform(y_low->y, y_high->y)};
    const double margin = outline_spacing;
    if (!inside(disc.center, outline) || distance_to_polygon(disc.center, outline) < disc.radius + margin) continue;
    const bool apart = std::all_of(discs.begin(), discs.end(), [&](const Disc& other) {
      return distance(disc.center, other.center) >= disc.radius + other.radius + margin;
    });
    if (apart) return true;
  }
  return false;
}

Loop tagged_loop(Polygon nodes, int tag) {
  Loop loop;
  loop.edge_tags.assign(nodes.size(), tag);
  loop.nodes = std::move(nodes);
  return loop;
}

/// Domain of an outline (made loop 0) with 0..3 holes added.
Domain with_holes(Random& random, Polygon outline, const HoleSizes& sizes) {
  const double spacing = perimeter(outline) / static_cast<double>(outline.size());
  Domain domain;
  const int wanted = random.integer(0, 3);
  std::vector<Disc> discs;
  for (int h = 0; h < wanted; ++h) {
    Disc disc;
    if (!place_disc(random, outline, discs, sizes, spacing, disc)) break;
    discs.push_back(disc);
    const double hole_spacing = std::min(spacing, kTwoPi * disc.radius / 6.0);
    std::optional<Polygon> hole;
    if (random.integer(0, 1) == 1) hole = convex_hole(random, disc, hole_spacing);
    if (!hole) hole = circle_hole(random, disc, hole_spacing);
    std::reverse(hole->begin(), hole->end());  // holes clockwise
    domain.loops.push_back(tagged_loop(std::move(*hole), h + 2));
    domain.hole_points.push_back(disc.center);
  }
  domain.loops.insert(domain.loops.begin(), tagged_loop(std::move(outline), 1));
  return domain;
}

/// Make the total boundary edge count even by splitting the longest edge.
void make_edge_count_even(Domain& domain) {
  if (boundary_edge_count(domain) % 2 == 0) return;
  std::size_t best_loop = 0;
  std::size_t best_edge = 0;
  double best_length = -1.0;
  for (std::size_t l = 0; l < domain.loops.size(); ++l) {
    const Polygon& nodes = domain.loops[l].nodes;
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      const double length = distance(nodes[k], nodes[(k + 1) % nodes.size()]);
      if (length > best_length) {
        best_loop = l;
        best_edge = k;
        best_length = length;
      }
    }
  }
  Loop& loop = domain.loops[best_loop];
  const Point& a = loop.nodes[best_edge];
  const Point& b = loop.nodes[(best_edge + 1) % loop.nodes.size()];
  const Point middle{0.5 * (a.x + b.x), 0.5 * (a.y + b.y)};
  const auto at = static_cast<std::ptrdiff_t>(best_edge + 1);
  loop.nodes.insert(loop.nodes.begin() + at, middle);
  loop.edge_tags.insert(loop.edge_tags.begin() + at, loop.edge_tags[best_edge]);
}

// ---- .poly output ---------------------------------------------------------

std::string number(double v) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);  // shortest round trip
  return std::string(buffer, result.ptr);
}

int tag_of(const std::vector<int>& tags, std::size_t edge) { return tags.empty() ? 0 : tags[edge]; }

}  // namespace

Domain random_star_domain(std::uint64_t seed) {
  Random random(seed);
  // Hole radii against an outline of radius 0.45..1.55.
  Domain domain = with_holes(random, star_outline(random), HoleSizes{0.03, 0.2});
  make_edge_count_even(domain);
  return domain;
}

Domain random_polyomino_domain(std::uint64_t seed) {
  Random random(seed);
  const CellGrid cells = grow_polyomino(random, random.integer(4, 60));
  const int steps = random.integer(2, 4);
  Polygon outline = polyomino_outline(cells, steps);
  Domain domain = with_holes(random, std::move(outline), HoleSizes{1.0, 1.0 + 0.5 * steps});
  make_edge_count_even(domain);
  return domain;
}

Domain random_domain(std::uint64_t seed) {
  return seed % 2 == 0 ? random_star_domain(seed) : random_polyomino_domain(seed);
}

void write_poly(const Domain& domain, std::ostream& out) {
  // Number the distinct nodes (1-based) in order of first appearance.
  std::map<std::pair<double, double>, std::size_t> index;
  std::vector<Point> vertices;
  const auto vertex = [&](const Point& p) {
    const auto [it, added] = index.try_emplace({p.x, p.y}, vertices.size() + 1);
    if (added) vertices.push_back(p);
    return it->second;
  };
  std::vector<std::string> segments;
  const auto segment = [&](const Point& a, const Point& b, int tag) {
    const std::size_t ia = vertex(a);
    const std::size_t ib = vertex(b);
    segments.push_back(std::to_string(segments.size() + 1) + " " + std::to_string(ia) + " " + std::to_string(ib) +
                       " " + std::to_string(tag));
  };
  for (const Loop& loop : domain.loops) {
    for (std::size_t k = 0; k < loop.nodes.size(); ++k) {
      segment(loop.nodes[k], loop.nodes[(k + 1) % loop.nodes.size()], tag_of(loop.edge_tags, k));
    }
  }
  for (const Leader& leader : domain.leaders) {
    for (std::size_t k = 0; k + 1 < leader.nodes.size(); ++k) {
      segment(leader.nodes[k], leader.nodes[k + 1], tag_of(leader.edge_tags, k));
    }
  }
  out << "# written by quadsplit::testing::write_poly: " << domain.loops.size() << " loops, "
      << domain.leaders.size() << " leaders\n";
  out << vertices.size() << " 2 0 0\n";
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    out << i + 1 << ' ' << number(vertices[i].x) << ' ' << number(vertices[i].y) << '\n';
  }
  out << segments.size() << " 1\n";
  for (const std::string& line : segments) out << line << '\n';
  out << domain.hole_points.size() << '\n';
  for (std::size_t i = 0; i < domain.hole_points.size(); ++i) {
    out << i + 1 << ' ' << number(domain.hole_points[i].x) << ' ' << number(domain.hole_points[i].y) << '\n';
  }
}

void write_poly(const Domain& domain, const std::string& path) {
  std::ofstream out(path);
  write_poly(domain, out);
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace quadsplit::testing
