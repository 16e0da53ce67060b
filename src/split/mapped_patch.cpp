#include "split/mapped_patch.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "geometry/convex_quad.hpp"
#include "geometry/predicates.hpp"
#include "smooth/parallel_ranges.hpp"

namespace quadsplit::detail {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
// A node turns by t = 180 - interior angle. With c = cross and d = dot of
// the edges into and out of it, and l2 = the product of their squared
// lengths: straight if d > 0 and c^2 <= sin^2(tolerance) l2; a corner if
// c > 0 and d^2 <= cos^2(...) l2 on the side the angle range asks for.
const double kStraightSin2 = std::sin(kStraightToleranceDeg * kDeg) * std::sin(kStraightToleranceDeg * kDeg);
// Turn of a corner: 180 - interior, in [45, 135] for interior [45, 135].
const double kCornerTurnMinCos = std::cos((180.0 - kCornerMaxDeg) * kDeg);  // turn >= 45: dot <= cos45 * len
const double kCornerTurnMaxCos = std::cos((180.0 - kCornerMinDeg) * kDeg);  // turn <= 135: dot >= cos135 * len

enum class Turn { straight, corner, other };

Turn classify(const Point& p, const Point& a, const Point& q) {
  const double ux = a.x - p.x, uy = a.y - p.y;
  const double vx = q.x - a.x, vy = q.y - a.y;
  const double c = ux * vy - uy * vx;
  const double d = ux * vx + uy * vy;
  const double l2 = (ux * ux + uy * uy) * (vx * vx + vy * vy);
  if (!(l2 > 0.0)) return Turn::other;
  if (d > 0.0 && c * c <= kStraightSin2 * l2) return Turn::straight;
  if (c <= 0.0) return Turn::other;
  // cos(turn) = d / sqrt(l2) must lie in [cos135, cos45].
  const double hi = kCornerTurnMinCos, lo = kCornerTurnMaxCos;  // hi > 0 > lo
  if (d >= 0.0 ? d * d <= hi * hi * l2 : d * d <= lo * lo * l2) return Turn::corner;
  return Turn::other;
}

bool all_distinct(const Walk& walk) {
  static thread_local std::vector<NodeId> ids;
  ids.assign(walk.begin(), walk.end());
  std::sort(ids.begin(), ids.end());
  return std::adjacent_find(ids.begin(), ids.end()) == ids.end();
}

// Makes room for `needed` items without reallocating at every patch.
template <class T>
void reserve_for(std::vector<T>& v, std::size_t needed) {
  if (v.capacity() >= needed) return;
  v.reserve(std::max(needed, 2 * v.capacity()));
  hint_huge_pages(v);
}

// Cumulative arc-length fractions (0 .. 1) along a side of `edges` edges
// whose nodes are side(0) .. side(edges).
template <class Side>
void side_fractions(int edges, Side side, const WorkMesh& work, std::vector<double>& out) {
  out.assign(static_cast<std::size_t>(edges) + 1, 0.0);
  for (int k = 1; k <= edges; ++k) {
    const Point& a = work.pts[side(k - 1)];
    const Point& b = work.pts[side(k)];
    out[k] = out[k - 1] + std::hypot(b.x - a.x, b.y - a.y);
  }
  const double total = out[edges];
  for (double& f : out) f /= total;
  out[edges] = 1.0;
}

double scaled_jacobian_of(const Point& a, const Point& b, const Point& c, const Point& d) {
  const Point* p[4] = {&a, &b, &c, &d};
  double m = INFINITY;
  for (int k = 0; k < 4; ++k) {
    const Point& o = *p[k];
    const Point& n = *p[(k + 1) % 4];
    const Point& r = *p[(k + 3) % 4];
    const double nx = n.x - o.x, ny = n.y - o.y, rx = r.x - o.x, ry = r.y - o.y;
    const double l2 = (nx * nx + ny * ny) * (rx * rx + ry * ry);
    if (!(l2 > 0.0)) return 0.0;
    m = std::min(m, (nx * ry - ny * rx) / std::sqrt(l2));
  }
  return m;
}

// True if a size source asks, somewhere in the box [lo, hi], for edges
// shorter than `h`: the grid would not follow it, the splitting would.
bool source_finer_inside(const WorkMesh& work, const Point& lo, const Point& hi, double h) {
  for (const SizeSource& s : work.size_sources) {
    const double dx = std::max({lo.x - s.at.x, 0.0, s.at.x - hi.x});
    const double dy = std::max({lo.y - s.at.y, 0.0, s.at.y - hi.y});
    if (s.size + (s.growth - 1.0) * std::hypot(dx, dy) < h) return true;
  }
  return false;
}

// The grid's points, wanted sizes and node ids, reused from patch to patch
// on each thread; a large patch's arrays (a 10^6-quad square: 28 MB) are
// given back when it is done, not kept to the process's peak memory.
struct GridScratch {
  std::vector<Point> grid;
  std::vector<double> size;
  std::vector<NodeId> id;
};
constexpr std::size_t kKeptGridPoints = std::size_t{1} << 16;

// Below this many grid rows x columns a thread costs more than it saves.
constexpr std::size_t kGridPointsPerThread = 100000;

struct ReleaseIfLarge {
  GridScratch& s;
  ~ReleaseIfLarge() {
    if (s.grid.capacity() > kKeptGridPoints) s = GridScratch{};
  }
};

}  // namespace

std::optional<RectangleSides> detect_rectangle(const Walk& walk, const WorkMesh& work) {
  const int n = static_cast<int>(walk.size());
  if (n < kMinMappedNodes) return std::nullopt;
  RectangleSides r;
  int corners = 0;
  for (int k = 0; k < n; ++k) {
    const Point& p = work.pts[walk[k == 0 ? n - 1 : k - 1]];
    const Point& a = work.pts[walk[k]];
    const Point& q = work.pts[walk[k + 1 == n ? 0 : k + 1]];
    const Turn t = classify(p, a, q);
    if (t == Turn::other) return std::nullopt;
    if (t == Turn::corner) {
      if (corners == 4) return std::nullopt;
      r.corner[corners++] = k;
    }
  }
  if (corners != 4) return std::nullopt;
  const int s0 = r.corner[1] - r.corner[0], s1 = r.corner[2] - r.corner[1];
  const int s2 = r.corner[3] - r.corner[2], s3 = n - r.corner[3] + r.corner[0];
  if (s0 != s2 || s1 != s3) return std::nullopt;
  if (!all_distinct(walk)) return std::nullopt;
  r.i = s0;
  r.j = s1;
  return r;
}

bool fill_mapped_patch(const Walk& walk, WorkMesh& work, int threads) {
  const std::optional<RectangleSides> sides = detect_rectangle(walk, work);
  if (!sides) return false;
  const int n = static_cast<int>(walk.size());
  const int I = sides->i, J = sides->j;
  const int c0 = sides->corner[0], c1 = sides->corner[1], c2 = sides->corner[2], c3 = sides->corner[3];
  auto at = [&](int k) { return walk[(k % n + n) % n]; };
  // Grid (i, j), 0 <= i <= I, 0 <= j <= J: bottom c0 -> c1 is j = 0, right
  // c1 -> c2 is i = I, top (walked c2 -> c3) is j = J, left (walked c3 ->
  // c0) is i = 0; counter-clockwise, so quad (i,j),(i+1,j),(i+1,j+1),(i,j+1) is too.
  auto bottom = [&](int i) { return at(c0 + i); };
  auto right = [&](int j) { return at(c1 + j); };
  auto top = [&](int i) { return at(c3 - i); };   // top(0) = c3, top(I) = c2
  auto left = [&](int j) { return at(c0 - j); };  // left(0) = c0, left(J) = c3

  double hmin = INFINITY;
  Point lo{INFINITY, INFINITY}, hi{-INFINITY, -INFINITY};
  for (NodeId v : walk) {
    hmin = std::min(hmin, work.spacing[v]);
    lo = {std::min(lo.x, work.pts[v].x), std::min(lo.y, work.pts[v].y)};
    hi = {std::max(hi.x, work.pts[v].x), std::max(hi.y, work.pts[v].y)};
  }
  if (!work.size_sources.empty() && source_finer_inside(work, lo, hi, hmin)) return false;

  // (References: the grid's threads must see this thread's arrays, not their own thread_local ones.)
  static thread_local std::vector<double> fb_local, ft_local, fl_local, fr_local;
  std::vector<double>&fb = fb_local, &ft = ft_local, &fl = fl_local, &fr = fr_local;
  side_fractions(I, bottom, work, fb);
  side_fractions(I, top, work, ft);
  side_fractions(J, left, work, fl);
  side_fractions(J, right, work, fr);

  const std::size_t W = static_cast<std::size_t>(I) + 1;
  static thread_local GridScratch scratch;
  const ReleaseIfLarge release{scratch};
  std::vector<Point>& grid = scratch.grid;
  std::vector<double>& size = scratch.size;
  grid.resize(W * (static_cast<std::size_t>(J) + 1));
  size.resize(grid.size());
  auto g = [&](int i, int j) -> Point& { return grid[static_cast<std::size_t>(j) * W + static_cast<std::size_t>(i)]; };
  auto h = [&](int i, int j) -> double& { return size[static_cast<std::size_t>(j) * W + static_cast<std::size_t>(i)]; };
  for (int i = 0; i <= I; ++i) {
    g(i, 0) = work.pts[bottom(i)];
    g(i, J) = work.pts[top(i)];
  }
  for (int j = 0; j <= J; ++j) {
    g(0, j) = work.pts[left(j)];
    g(I, j) = work.pts[right(j)];
  }
  const Point p00 = g(0, 0), p10 = g(I, 0), p11 = g(I, J), p01 = g(0, J);
  // Rows (and below, the quads and nodes of rows) are independent: ranges
  // of rows in parallel give the same grid for every thread count.
  const std::size_t rows = static_cast<std::size_t>(J);
  const std::size_t chunks = chunk_count(grid.size(), threads, kGridPointsPerThread);
  for_chunks(rows > 1 ? rows - 1 : 0, chunks, [&](std::size_t rb, std::size_t re, std::size_t) {
    for (int j = static_cast<int>(rb) + 1; j < static_cast<int>(re) + 1; ++j) {
      const Point L = g(0, j), R = g(I, j);
      const double hl = work.spacing[left(j)], hr = work.spacing[right(j)];
      for (int i = 1; i < I; ++i) {
        // The grid line from bottom i to top i meets the one from left j to
        // right j at (u, v): u = a + v (b - a), v = c + u (d - c).
        const double a = fb[i], b = ft[i], c = fl[j], d = fr[j];
        const double u = (a + c * (b - a)) / (1.0 - (b - a) * (d - c));
        const double v = c + u * (d - c);
        const Point B = g(i, 0), T = g(i, J);
        Point& p = g(i, j);
        p.x = (1 - v) * B.x + v * T.x + (1 - u) * L.x + u * R.x -
              ((1 - u) * (1 - v) * p00.x + u * (1 - v) * p10.x + u * v * p11.x + (1 - u) * v * p01.x);
        p.y = (1 - v) * B.y + v * T.y + (1 - u) * L.y + u * R.y -
              ((1 - u) * (1 - v) * p00.y + u * (1 - v) * p10.y + u * v * p11.y + (1 - u) * v * p01.y);
        // Wanted edge length: a convex blend of the four sides' (positive).
        h(i, j) = 0.5 * ((1 - v) * work.spacing[bottom(i)] + v * work.spacing[top(i)] + (1 - u) * hl + u * hr);
      }
    }
  });
  std::vector<std::uint8_t> row_ok(chunks, 1);
  for_chunks(rows, chunks, [&](std::size_t rb, std::size_t re, std::size_t chunk) {
    for (int j = static_cast<int>(rb); j < static_cast<int>(re); ++j)
      for (int i = 0; i < I; ++i) {
        const Point &a = g(i, j), &b = g(i + 1, j), &c = g(i + 1, j + 1), &d = g(i, j + 1);
        if (!std::isfinite(a.x) || !std::isfinite(a.y) || !strictly_convex(a, b, c, d) ||
            !(scaled_jacobian_of(a, b, c, d) >= kMinPatchScaledJacobian) || !(quad_clearance(a, b, c, d) > work.clearance)) {
          row_ok[chunk] = 0;
          return;
        }
      }
  });
  for (std::uint8_t ok : row_ok)
    if (!ok) return false;

  // Valid: commit. Interior nodes row by row, then the quads.
  std::vector<NodeId>& id = scratch.id;
  id.resize(grid.size());
  auto gid = [&](int i, int j) -> NodeId& { return id[static_cast<std::size_t>(j) * W + static_cast<std::size_t>(i)]; };
  for (int i = 0; i <= I; ++i) {
    gid(i, 0) = bottom(i);
    gid(i, J) = top(i);
  }
  for (int j = 0; j <= J; ++j) {
    gid(0, j) = left(j);
    gid(I, j) = right(j);
  }
  const std::size_t interior = static_cast<std::size_t>(I - 1) * static_cast<std::size_t>(J - 1);
  const std::size_t nodes = work.size() + interior;
  reserve_for(work.pts, nodes);
  reserve_for(work.spacing, nodes);
  reserve_for(work.fixed, nodes);
  reserve_for(work.ideal_valence, nodes);
  reserve_for(work.valence, nodes);
  reserve_for(work.quads, work.quads.size() + static_cast<std::size_t>(I) * static_cast<std::size_t>(J));
  // Interior node (i, j) gets id first + (j - 1)(I - 1) + i - 1: row by row, as one add_node after another would.
  const std::size_t first = work.size();
  const std::size_t first_quad = work.quads.size();
  work.pts.resize(nodes);
  work.spacing.resize(nodes);
  work.fixed.resize(nodes, std::uint8_t{0});
  work.ideal_valence.resize(nodes, static_cast<std::int8_t>(4));
  work.valence.resize(nodes, 4);
  work.quads.resize(first_quad + static_cast<std::size_t>(I) * static_cast<std::size_t>(J));
  const std::size_t inner = static_cast<std::size_t>(I - 1);
  for_chunks(rows > 1 ? rows - 1 : 0, chunks, [&](std::size_t rb, std::size_t re, std::size_t) {
    for (std::size_t r = rb; r < re; ++r)
      for (std::size_t c = 0; c < inner; ++c) {
        const int i = static_cast<int>(c) + 1, j = static_cast<int>(r) + 1;
        const std::size_t v = first + r * inner + c;
        work.pts[v] = g(i, j);
        work.spacing[v] = h(i, j);
        gid(i, j) = static_cast<NodeId>(v);
      }
  });
  for_chunks(rows, chunks, [&](std::size_t rb, std::size_t re, std::size_t) {
    for (std::size_t r = rb; r < re; ++r) {
      const int j = static_cast<int>(r);
      Quad* out = work.quads.data() + first_quad + r * static_cast<std::size_t>(I);
      for (int i = 0; i < I; ++i) out[i] = {gid(i, j), gid(i + 1, j), gid(i + 1, j + 1), gid(i, j + 1)};
    }
  });
  for (int k = 0; k < n; ++k)
    if (k != c0 && k != c1 && k != c2 && k != c3) ++work.valence[walk[k]];
  return true;
}

}  // namespace quadsplit::detail
