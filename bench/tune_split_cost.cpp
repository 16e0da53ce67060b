// Tuning harness for the split cost: meshes a fixed set of generated domains
// (fixed boundary nodes) for a grid of cost weights and angle ramps, with the
// default clean-up and smoothing, and prints per setting the worst and mean
// minimum scaled Jacobian, the mean of the mean scaled Jacobian and the mean
// irregular interior vertex share. docs/quality.md records a run.
//   build/bench/quadsplit_tune_split_cost [--quick]

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "quadsplit/quadsplit.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
using quadsplit::Domain;
using quadsplit::Loop;
using quadsplit::Point;

// Points of the closed polyline through `corners`, each side cut into pieces
// of about length h (counts per side rounded, total made even by the last side).
Loop polygon(const std::vector<Point>& corners, double h, bool clockwise = false) {
  Loop loop;
  int total = 0;
  std::vector<int> counts;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const Point &a = corners[i], &b = corners[(i + 1) % corners.size()];
    counts.push_back(std::max(1, static_cast<int>(std::lround(std::hypot(b.x - a.x, b.y - a.y) / h))));
    total += counts.back();
  }
  if (total % 2) ++counts.back();
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const Point &a = corners[i], &b = corners[(i + 1) % corners.size()];
    for (int k = 0; k < counts[i]; ++k) {
      const double t = static_cast<double>(k) / counts[i];
      loop.nodes.push_back({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
    }
  }
  if (clockwise) std::reverse(loop.nodes.begin(), loop.nodes.end());
  return loop;
}

// Ellipse with semi-axes rx, ry about c, n (even) nodes.
Loop ellipse(Point c, double rx, double ry, int n, bool clockwise = false) {
  Loop loop;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * kPi * i / n * (clockwise ? -1 : 1);
    loop.nodes.push_back({c.x + rx * std::cos(a), c.y + ry * std::sin(a)});
  }
  return loop;
}

struct NamedDomain {
  const char* name;
  Domain domain;
};

std::vector<NamedDomain> domains() {
  std::vector<NamedDomain> out;
  auto add = [&](const char* name, std::vector<Loop> loops) {
    Domain d;
    d.loops = std::move(loops);
    out.push_back({name, d});
  };
  add("disc", {ellipse({0, 0}, 1, 1, 72)});
  add("ellipse_two_holes", {ellipse({0, 0}, 2, 1, 120), ellipse({-0.9, 0}, 0.35, 0.35, 24, true),
                            ellipse({0.8, 0.1}, 0.25, 0.45, 26, true)});
  add("square_offset_hole", {polygon({{0, 0}, {2, 0}, {2, 2}, {0, 2}}, 0.08), ellipse({1.3, 0.8}, 0.4, 0.4, 36, true)});
  add("l_shape", {polygon({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}, 0.1)});
  add("trapezoid_graded", {[] {
        Loop l;  // bottom fine (h 0.05), top coarse (h 0.2)
        for (int i = 0; i < 40; ++i) l.nodes.push_back({i * 0.05, 0});
        for (int i = 0; i < 6; ++i) l.nodes.push_back({2 - 0.1 * i / 6, 1.2 * i / 6});
        for (int i = 0; i < 10; ++i) l.nodes.push_back({1.9 - 1.8 * i / 10, 1.2});
        for (int i = 0; i < 6; ++i) l.nodes.push_back({0.1 - 0.1 * i / 6, 1.2 - 1.2 * i / 6});
        return l;
      }()});
  add("hexagon_rect_hole", {polygon({{0, 0}, {3, -0.5}, {4, 1}, {3, 3}, {0.5, 3.2}, {-0.6, 1.5}}, 0.15),
                            polygon({{1.2, 1.0}, {2.4, 1.0}, {2.4, 1.8}, {1.2, 1.8}}, 0.1, true)});
  add("sharp_wedge", {polygon({{0, 0}, {3, 0}, {3, 0.8}}, 0.1)});  // a 15 degree corner
  add("annulus_sector", {[] {
        Loop l;
        const int n = 24;
        for (int i = 0; i <= n; ++i) l.nodes.push_back({2 * std::cos(kPi / 2 * i / n), 2 * std::sin(kPi / 2 * i / n)});
        for (int i = 1; i < 8; ++i) l.nodes.push_back({0, 2 - i / 8.0});
        for (int i = 0; i <= 12; ++i)
          l.nodes.push_back({std::cos(kPi / 2 * (12 - i) / 12) * 1, std::sin(kPi / 2 * (12 - i) / 12) * 1});
        for (int i = 1; i < 8; ++i) l.nodes.push_back({1 + i / 8.0, 0});
        l.nodes.erase(l.nodes.begin() + n + 8);  // (0, 1) twice: drop the duplicate
        if (l.nodes.size() % 2) l.nodes.pop_back();
        // The loop above runs outer arc ccw, down the y axis, inner arc cw, out the x axis.
        return l;
      }()});
  return out;
}

struct Score {
  double worst_min = 2, mean_min = 0, mean_mean = 0, mean_irregular = 0;
  int failures = 0;
};

Score evaluate(const std::vector<NamedDomain>& ds, const quadsplit::CostWeights& w, bool print) {
  Score s;
  int n = 0;
  for (const NamedDomain& d : ds) {
    quadsplit::MeshOptions o;
    o.weights = w;
    try {
      const quadsplit::QuadMesh m = quadsplit::mesh(d.domain, o);
      const quadsplit::QualitySummary q = quadsplit::summarize_quality(m);
      s.worst_min = std::min(s.worst_min, q.min_scaled_jacobian);
      s.mean_min += q.min_scaled_jacobian;
      s.mean_mean += q.mean_scaled_jacobian;
      s.mean_irregular += q.irregular_vertex_fraction;
      ++n;
      if (print)
        std::printf("  %-20s %6zu quads  min SJ %.3f  mean SJ %.3f  irregular %.1f %%\n", d.name, m.quads.size(),
                    q.min_scaled_jacobian, q.mean_scaled_jacobian, 100 * q.irregular_vertex_fraction);
    } catch (const std::exception& e) {
      ++s.failures;
      if (print) std::printf("  %-20s failed: %s\n", d.name, e.what());
    }
  }
  if (n) s.mean_min /= n, s.mean_mean /= n, s.mean_irregular /= n;
  if (s.failures) s.worst_min = -1;
  return s;
}

struct Row {
  quadsplit::CostWeights w;
  Score s;
};

bool better(const Row& a, const Row& b) {
  if (a.s.worst_min != b.s.worst_min) return a.s.worst_min > b.s.worst_min;
  if (a.s.mean_min != b.s.mean_min) return a.s.mean_min > b.s.mean_min;
  return a.s.mean_irregular < b.s.mean_irregular;
}

void print_row(const Row& r, const char* tag) {
  std::printf("%-8s angle %.2f structure %.2f length %.2f area %.2f ramp %3.0f-%3.0f | worst min SJ %.3f  mean min SJ "
              "%.3f  mean SJ %.3f  irregular %.1f %%%s\n",
              tag, r.w.angle, r.w.structure, r.w.length, r.w.area, r.w.ramp_start, r.w.ramp_end, r.s.worst_min,
              r.s.mean_min, r.s.mean_mean, 100 * r.s.mean_irregular, r.s.failures ? "  (failures)" : "");
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const std::vector<NamedDomain> ds = domains();
  const quadsplit::CostWeights defaults;
  std::printf("Domains with the default weights:\n");
  const Row base{defaults, evaluate(ds, defaults, true)};
  print_row(base, "default");

  std::vector<Row> rows;
  const std::vector<double> angle = quick ? std::vector<double>{0.52} : std::vector<double>{0.3, 0.52, 0.75};
  const std::vector<double> structure = quick ? std::vector<double>{0.17} : std::vector<double>{0.08, 0.17, 0.34};
  const std::vector<double> length = {0.08, 0.17, 0.34};
  const std::vector<double> area = {0.07, 0.14, 0.28};
  for (double a : angle)
    for (double st : structure)
      for (double l : length)
        for (double ar : area) {
          quadsplit::CostWeights w = defaults;
          w.angle = a, w.structure = st, w.length = l, w.area = ar;
          rows.push_back({w, evaluate(ds, w, false)});
        }
  std::sort(rows.begin(), rows.end(), better);
  std::printf("\nWeight grid (%zu settings, ramp %.0f-%.0f), best first:\n", rows.size(), defaults.ramp_start,
              defaults.ramp_end);
  for (std::size_t i = 0; i < std::min<std::size_t>(10, rows.size()); ++i) print_row(rows[i], "");
  std::printf("...\n");
  print_row(rows.back(), "worst");

  // Angle ramps for the three best weight settings and the defaults.
  std::vector<Row> ramps;
  const double ramp_pairs[][2] = {{60, 120}, {75, 105}, {90, 120}, {90, 135}, {90, 150}, {105, 150}};
  std::vector<quadsplit::CostWeights> bases = {defaults};
  for (std::size_t i = 0; i < std::min<std::size_t>(3, rows.size()); ++i) bases.push_back(rows[i].w);
  for (const quadsplit::CostWeights& b : bases)
    for (const auto& rp : ramp_pairs) {
      quadsplit::CostWeights w = b;
      w.ramp_start = rp[0], w.ramp_end = rp[1];
      ramps.push_back({w, evaluate(ds, w, false)});
    }
  std::sort(ramps.begin(), ramps.end(), better);
  std::printf("\nAngle ramps (%zu settings), best first:\n", ramps.size());
  for (std::size_t i = 0; i < std::min<std::size_t>(8, ramps.size()); ++i) print_row(ramps[i], "");
  std::printf("\nBest setting per domain:\n");
  evaluate(ds, ramps.front().w, true);
  return 0;
}
