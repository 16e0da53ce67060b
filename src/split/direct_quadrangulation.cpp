#include "split/direct_quadrangulation.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/convex_quad.hpp"
#include "geometry/predicates.hpp"
#include "geometry/wedge.hpp"

namespace quadsplit::detail {
namespace {

constexpr int kMaxNodes = 64;

// Sine of the smallest corner angle of quad a, b, c, d in rounded arithmetic,
// or -1 if a corner turns the wrong way, rounded or exactly, or the rounded
// shoelace area is not positive.
double rounded_quality(const Point& a, const Point& b, const Point& c, const Point& d) {
  if (!strictly_convex(a, b, c, d)) return -1.0;
  const Point* p[4] = {&a, &b, &c, &d};
  double worst = 1.0, shoelace = 0.0;
  for (int k = 0; k < 4; ++k) {
    const Point& u = *p[(k + 3) % 4];
    const Point& v = *p[k];
    const Point& w = *p[(k + 1) % 4];
    const double ex = v.x - u.x, ey = v.y - u.y, fx = w.x - v.x, fy = w.y - v.y;
    const double turn = ex * fy - ey * fx;
    const double lengths = std::hypot(ex, ey) * std::hypot(fx, fy);
    if (!(turn > 0.0) || !(lengths > 0.0)) return -1.0;
    worst = std::min(worst, turn / lengths);
    shoelace += v.x * w.y - w.x * v.y;
  }
  return shoelace > 0.0 ? worst : -1.0;
}

}  // namespace

bool walk_diagonal_valid(const Walk& walk, const WorkMesh& work, int i, int j) {
  const int n = static_cast<int>(walk.size());
  auto at = [&](int k) -> const Point& { return work.pts[walk[((k % n) + n) % n]]; };
  if (walk[i] == walk[j]) return false;
  if (!in_wedge(at(i - 1), at(i), at(i + 1), at(j)) || !in_wedge(at(j - 1), at(j), at(j + 1), at(i))) return false;
  for (int e = 0; e < n; ++e) {
    const NodeId a = walk[e], b = walk[(e + 1) % n];
    if (a == walk[i] || a == walk[j] || b == walk[i] || b == walk[j]) continue;
    if (segments_intersect(at(i), at(j), work.pts[a], work.pts[b])) return false;
  }
  return true;
}

bool quadrangulate_directly(const Walk& walk, WorkMesh& work) {
  const int n = static_cast<int>(walk.size());
  if (n < 4 || n % 2 != 0 || n > kMaxNodes) return false;
  auto pt = [&](int k) -> const Point& { return work.pts[walk[k]]; };
  // side[i][j] (i < j): i-j is a loop edge or a valid diagonal.
  std::vector<char> side(static_cast<std::size_t>(n * n), 0);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      side[i * n + j] = (j == i + 1 || (i == 0 && j == n - 1)) ? 1 : ((j - i) % 2 == 1 && walk_diagonal_valid(walk, work, i, j));
  // best[i][j]: the best worst corner of a quadrangulation of the sub-polygon
  // i, i+1, ..., j closed by j-i (j - i odd); quad i, k, l, j is its top quad.
  std::vector<double> best(static_cast<std::size_t>(n * n), -1.0);
  std::vector<std::array<int, 2>> top(static_cast<std::size_t>(n * n), {-1, -1});
  auto value = [&](int i, int j) { return j == i + 1 ? 2.0 : best[i * n + j]; };
  for (int len = 3; len < n; len += 2)
    for (int i = 0; i + len < n; ++i) {
      const int j = i + len;
      if (!side[i * n + j]) continue;
      double& b = best[i * n + j];
      for (int k = i + 1; k < j; k += 2) {
        if (!side[i * n + k] || value(i, k) <= b) continue;
        for (int l = k + 1; l < j; l += 2) {
          if (!side[k * n + l] || !side[l * n + j]) continue;
          const double sub = std::min({value(i, k), value(k, l), value(l, j)});
          if (sub <= b) continue;
          const double q = std::min(sub, rounded_quality(pt(i), pt(k), pt(l), pt(j)));
          if (q > b) {
            b = q;
            top[i * n + j] = {k, l};
          }
        }
      }
    }
  if (!(best[n - 1] > 0.0)) return false;
  std::vector<std::array<int, 2>> todo{{0, n - 1}};
  while (!todo.empty()) {
    const auto [i, j] = todo.back();
    todo.pop_back();
    if (j == i + 1) continue;
    const auto [k, l] = top[i * n + j];
    work.quads.push_back({walk[i], walk[k], walk[l], walk[j]});
    todo.push_back({i, k});
    todo.push_back({k, l});
    todo.push_back({l, j});
  }
  return true;
}

}  // namespace quadsplit::detail
