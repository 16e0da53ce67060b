#include "split/six_node.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <utility>

#include "geometry/convex_quad.hpp"
#include "quadsplit/quality.hpp"

namespace quadsplit::detail {
namespace {

using Quads = FixedList<std::array<int, 4>, 8>;
using Extra = FixedList<Point, 6>;

constexpr double kNearlyPerfect = 0.999;

Point mix(std::initializer_list<std::pair<double, Point>> terms) {
  Point r{0, 0};
  for (const auto& [w, p] : terms) {
    r.x += w * p.x;
    r.y += w * p.y;
  }
  return r;
}

// Scores a candidate patch: empty if a quad is not strictly convex or is a
// sliver. The patch is built only for a valid candidate (this
// runs for every 6-node loop and every 6-node half a split search tries).
// A patch whose minimum is not above `beat` (the best one so far) is dropped
// unbuilt: keep_best would not take it.
template <std::size_t E, std::size_t Q>
std::optional<SixNodePatch> evaluate(const std::array<Point, 6>& p, const std::array<Point, E>& extra,
                                     const std::array<std::array<int, 4>, Q>& quads, double clearance,
                                     double beat) {
  auto at = [&](int i) -> const Point& { return i < 6 ? p[i] : extra[i - 6]; };
  // The patch is dropped if any quad fails any test, so the cheap tests go
  // first: convexity, then quality against `beat`, then the clearance.
  for (const auto& q : quads)
    if (!strictly_convex(at(q[0]), at(q[1]), at(q[2]), at(q[3]))) return std::nullopt;
  double worst = 2.0;
  for (const auto& q : quads) {
    worst = std::min(worst, scaled_jacobian({at(q[0]), at(q[1]), at(q[2]), at(q[3])}));
    if (!(worst > beat)) return std::nullopt;
  }
  for (const auto& q : quads)
    if (quad_clearance(at(q[0]), at(q[1]), at(q[2]), at(q[3])) <= clearance) return std::nullopt;
  SixNodePatch patch;
  for (const Point& e : extra) patch.new_points.push_back(e);
  for (const auto& q : quads) patch.quads.push_back(q);
  patch.min_quality = worst;
  return patch;
}

// The minimum a candidate must exceed to replace `best`.
double to_beat(const std::optional<SixNodePatch>& best) { return best ? best->min_quality : -INFINITY; }

// The same for a patch of any size (the composed 4-1-1 patch).
std::optional<SixNodePatch> evaluate(const std::array<Point, 6>& p, const Extra& extra, const Quads& quads,
                                     double clearance) {
  auto at = [&](int i) -> const Point& { return i < 6 ? p[i] : extra[i - 6]; };
  double worst = 2.0;
  for (const auto& q : quads) {
    if (!strictly_convex(at(q[0]), at(q[1]), at(q[2]), at(q[3])) ||
        quad_clearance(at(q[0]), at(q[1]), at(q[2]), at(q[3])) <= clearance)
      return std::nullopt;
    worst = std::min(worst, scaled_jacobian({at(q[0]), at(q[1]), at(q[2]), at(q[3])}));
  }
  return SixNodePatch{extra, quads, worst};
}

void keep_best(std::optional<SixNodePatch>& best, const std::optional<SixNodePatch>& cand) {
  if (cand && (!best || cand->min_quality > best->min_quality)) best = cand;
}

std::array<Point, 6> rotated(const std::array<Point, 6>& p, int r) {
  std::array<Point, 6> q;
  for (int i = 0; i < 6; ++i) q[i] = p[(i + r) % 6];
  return q;
}

// Maps the local indices of a patch built on rotation r back to p's order.
SixNodePatch unrotate(const SixNodePatch& rotated_patch, int r) {
  SixNodePatch patch = rotated_patch;
  for (auto& q : patch.quads)
    for (int& i : q)
      if (i < 6) i = (i + r) % 6;
  return patch;
}

std::optional<SixNodePatch> one_cut(const std::array<Point, 6>& p, double eps, double beat) {
  return evaluate(p, std::array<Point, 0>{}, std::array<std::array<int, 4>, 2>{{{0, 1, 2, 3}, {3, 4, 5, 0}}}, eps,
                  beat);
}

std::optional<SixNodePatch> centre_node(const std::array<Point, 6>& p, double eps, double beat) {
  std::optional<SixNodePatch> best;
  const Point spokes = mix({{1.0 / 3, p[0]}, {1.0 / 3, p[2]}, {1.0 / 3, p[4]}});
  Point mean{0, 0};
  for (const Point& q : p) mean = mix({{1.0, mean}, {1.0 / 6, q}});
  for (const Point& c : {spokes, mean, mix({{0.5, spokes}, {0.5, mean}})})
    keep_best(best, evaluate(p, std::array<Point, 1>{c},
                             std::array<std::array<int, 4>, 3>{{{0, 1, 2, 6}, {2, 3, 4, 6}, {4, 5, 0, 6}}}, eps,
                             best ? best->min_quality : beat));
  return best;
}

// Nodes 0-1-2-3 form the long side; interior nodes a (above 1) and b (above
// 2) at their harmonic positions (a = mean of 1, 5, b; b = mean of 2, 4, a).
std::optional<SixNodePatch> two_nodes(const std::array<Point, 6>& p, double eps, double beat) {
  const Point a = mix({{3.0 / 8, p[1]}, {3.0 / 8, p[5]}, {1.0 / 8, p[2]}, {1.0 / 8, p[4]}});
  const Point b = mix({{3.0 / 8, p[2]}, {3.0 / 8, p[4]}, {1.0 / 8, p[1]}, {1.0 / 8, p[5]}});
  return evaluate(p, std::array<Point, 2>{a, b},
                  std::array<std::array<int, 4>, 4>{{{0, 1, 6, 5}, {1, 2, 7, 6}, {2, 3, 4, 7}, {6, 7, 4, 5}}}, eps,
                  beat);
}

// A cut from node 5 to node 2 with two nodes on it, each half a 6-node loop
// solved by the patterns above (the 4-1-1 case).
std::optional<SixNodePatch> split_through(const std::array<Point, 6>& p, double eps);

// The ring: one new point inside each loop node (on its angle's bisector,
// kRingInset x the shortest loop edge from both edges), a quad on each loop
// edge, and the inner 6-node loop cut into two quads from inner point k to
// k + 3. This is the pattern that gives each convex corner two quads: a
// loop with one long side and a few nodes on the opposite side (the top bar
// of p2t_letter_j, 3200 x 900 with single-edge sides) has no simple pattern
// above 0.33 but a ring near 0.5 once smoothed. The bisector placement puts
// inner points of straight loop nodes on a straight inner side, so the inner
// points are first improved by a short pattern search on the patch's
// minimum scaled Jacobian (coordinate moves, step halved down to 1/64 of
// the start, at most kRingSearchRounds rounds); 6 new points and 8 quads
// fill SixNodePatch exactly.
constexpr double kRingInset = 0.3;
constexpr int kRingSearchRounds = 48;

std::array<std::array<int, 4>, 8> ring_quads(int k) {
  std::array<std::array<int, 4>, 8> q{};
  for (int i = 0; i < 6; ++i) q[i] = {i, (i + 1) % 6, 6 + (i + 1) % 6, 6 + i};
  auto in = [&](int j) { return 6 + (k + j) % 6; };
  q[6] = {in(0), in(1), in(2), in(3)};
  q[7] = {in(3), in(4), in(5), in(0)};
  return q;
}

double ring_min_quality(const std::array<Point, 6>& p, const std::array<Point, 6>& inner,
                        const std::array<std::array<int, 4>, 8>& quads) {
  auto at = [&](int i) -> const Point& { return i < 6 ? p[i] : inner[i - 6]; };
  double worst = 2.0;
  for (const auto& q : quads) worst = std::min(worst, scaled_jacobian({at(q[0]), at(q[1]), at(q[2]), at(q[3])}));
  return worst;
}

std::optional<SixNodePatch> ring(const std::array<Point, 6>& p, double eps, double beat) {
  double shortest = INFINITY;
  for (int i = 0; i < 6; ++i)
    shortest = std::min(shortest, std::hypot(p[(i + 1) % 6].x - p[i].x, p[(i + 1) % 6].y - p[i].y));
  if (!(shortest > 0.0)) return std::nullopt;
  const double d = kRingInset * shortest;
  std::array<Point, 6> start{};
  for (int i = 0; i < 6; ++i) {
    const Point& a = p[(i + 5) % 6];
    const Point& b = p[i];
    const Point& c = p[(i + 1) % 6];
    const double lu = std::hypot(c.x - b.x, c.y - b.y), lv = std::hypot(a.x - b.x, a.y - b.y);
    const double ux = (c.x - b.x) / lu, uy = (c.y - b.y) / lu, vx = (a.x - b.x) / lv, vy = (a.y - b.y) / lv;
    double theta = std::atan2(ux * vy - uy * vx, ux * vx + uy * vy);  // from the next edge to the previous, CCW
    if (theta < 0.0) theta += 2.0 * 3.14159265358979323846;
    const double phi = std::atan2(uy, ux) + 0.5 * theta;
    const double reach = d / std::max(std::sin(0.5 * theta), 0.5);
    start[i] = {b.x + reach * std::cos(phi), b.y + reach * std::sin(phi)};
  }
  std::optional<SixNodePatch> best;
  for (int k = 0; k < 3; ++k) {
    const auto quads = ring_quads(k);
    std::array<Point, 6> inner = start;
    double value = ring_min_quality(p, inner, quads);
    int rounds = 0;  // bounded: on a poor start the moves can go on improving by ever less
    for (double h = 0.25 * d; h > d / 256.0 && rounds < kRingSearchRounds; ++rounds) {
      bool moved = false;
      for (int i = 0; i < 6; ++i)
        for (const auto& [dx, dy] : {std::pair{1.0, 0.0}, {-1.0, 0.0}, {0.0, 1.0}, {0.0, -1.0}}) {
          std::array<Point, 6> trial = inner;
          trial[i].x += dx * h;
          trial[i].y += dy * h;
          const double v = ring_min_quality(p, trial, quads);
          if (v > value) {
            value = v;
            inner = trial;
            moved = true;
          }
        }
      if (!moved) h *= 0.5;
    }
    keep_best(best, evaluate(p, inner, quads, eps, best ? best->min_quality : beat));
  }
  return best;
}

// The best simple pattern; stops at the first better than `enough`.
std::optional<SixNodePatch> best_simple(const std::array<Point, 6>& p, double eps, double enough = 2.0) {
  // Each pattern keeps some of the loop's own corners as quad corners,
  // which must then turn left (strictly) in the loop: the patterns that
  // keep a straight or reflex corner fail whatever their new points, so
  // they are skipped without being built (the result is the same; this
  // runs for every 6-node loop and every 6-node half a search validates).
  std::array<bool, 6> convex{};
  for (int i = 0; i < 6; ++i) convex[i] = orient2d(p[(i + 5) % 6], p[i], p[(i + 1) % 6]) > 0;
  auto turns = [&](int r, std::initializer_list<int> corners) {
    for (int i : corners)
      if (!convex[(i + r) % 6]) return false;
    return true;
  };
  std::optional<SixNodePatch> best;
  auto done = [&] { return best && best->min_quality > enough; };
  for (int r = 0; r < 6; ++r) {
    const auto q = rotated(p, r);
    if (r < 3 && turns(r, {1, 2, 4, 5}))
      if (auto c = one_cut(q, eps, to_beat(best))) keep_best(best, unrotate(*c, r));
    if (done()) return best;
    if (r < 2 && turns(r, {1, 3, 5}))
      if (auto c = centre_node(q, eps, to_beat(best))) keep_best(best, unrotate(*c, r));
    if (done()) return best;
    if (turns(r, {0, 3}))
      if (auto c = two_nodes(q, eps, to_beat(best))) keep_best(best, unrotate(*c, r));
    if (done()) return best;
  }
  return best;
}

std::optional<SixNodePatch> split_through(const std::array<Point, 6>& p, double eps) {
  const Point r1 = mix({{2.0 / 3, p[5]}, {1.0 / 3, p[2]}});
  const Point r2 = mix({{1.0 / 3, p[5]}, {2.0 / 3, p[2]}});
  // Left half: 0, 1, 2, r2, r1, 5; right half: 2, 3, 4, 5, r1, r2.
  const std::array<int, 6> left{0, 1, 2, 7, 6, 5};
  const std::array<int, 6> right{2, 3, 4, 5, 6, 7};
  auto pt = [&](int i) { return i < 6 ? p[i] : (i == 6 ? r1 : r2); };
  std::array<Point, 6> lp, rp;
  for (int i = 0; i < 6; ++i) {
    lp[i] = pt(left[i]);
    rp[i] = pt(right[i]);
  }
  auto l = best_simple(lp, eps);
  auto r = best_simple(rp, eps);
  if (!l || !r) return std::nullopt;
  Extra extra;
  extra.push_back(r1);
  extra.push_back(r2);
  Quads quads;
  auto append = [&](const SixNodePatch& half, const std::array<int, 6>& map) {
    const int base = static_cast<int>(extra.size()) + 6;
    for (const Point& q : half.new_points) extra.push_back(q);
    for (auto q : half.quads) {
      for (int& i : q) i = i < 6 ? map[i] : base + (i - 6);
      quads.push_back(q);
    }
  };
  append(*l, left);
  append(*r, right);
  return evaluate(p, extra, quads, eps);
}

}  // namespace

namespace {

// The best patch (highest minimum), and the simple patch it beat where that
// is the choice resolve_six_node_loop(p, clearance, fixed) may keep instead.
struct SixNodeChoice {
  std::optional<SixNodePatch> best, lean;
};

SixNodeChoice resolve_choice(const std::array<Point, 6>& p, double clearance) {
  const double eps = clearance;
  SixNodeChoice choice;
  // A patch of scaled Jacobian above kNearlyPerfect is taken at once.
  std::optional<SixNodePatch>& best = choice.best;
  best = best_simple(p, eps, kNearlyPerfect);
  if (!best || !(best->min_quality > 0.3)) {
    std::optional<SixNodePatch> simple = best;
    for (int r = 0; r < 6; ++r)
      if (auto c = split_through(rotated(p, r), eps)) keep_best(best, unrotate(*c, r));
    if (simple && simple->min_quality < kSplitThroughHopeless && best->min_quality > simple->min_quality &&
        !(best->min_quality > kSplitThroughGood))
      choice.lean = std::move(simple);
  }
  return choice;
}

// Whether `lean` has a corner at a node that cannot move (a fixed loop node)
// with a sine below `target`: no smoothing will lift it to what the other
// patch gives.
bool stuck_corner(const std::array<Point, 6>& p, const SixNodePatch& lean, const std::array<bool, 6>& fixed,
                  double target) {
  auto at = [&](int i) -> const Point& { return i < 6 ? p[i] : lean.new_points[i - 6]; };
  for (const auto& q : lean.quads)
    for (int k = 0; k < 4; ++k) {
      const int i = q[k];
      if (i >= 6 || !fixed[i]) continue;
      const Point& a = at(q[(k + 3) % 4]);
      const Point& b = at(i);
      const Point& c = at(q[(k + 1) % 4]);
      const double ux = c.x - b.x, uy = c.y - b.y, vx = a.x - b.x, vy = a.y - b.y;
      const double sine = (ux * vy - uy * vx) / (std::hypot(ux, uy) * std::hypot(vx, vy));
      if (!(sine >= target)) return true;
    }
  return false;
}

const std::optional<SixNodePatch>& choose(const std::array<Point, 6>& p, const SixNodeChoice& choice,
                                          const std::array<bool, 6>& fixed) {
  if (choice.lean && !stuck_corner(p, *choice.lean, fixed, choice.best->min_quality)) return choice.lean;
  return choice.best;
}

}  // namespace

std::optional<SixNodePatch> resolve_six_node_loop(const std::array<Point, 6>& p, double clearance) {
  return resolve_choice(p, clearance).best;
}

std::optional<SixNodePatch> resolve_six_node_loop(const std::array<Point, 6>& p, double clearance,
                                                  const std::array<bool, 6>& fixed) {
  const SixNodeChoice choice = resolve_choice(p, clearance);
  return choose(p, choice, fixed);
}

namespace {
thread_local bool ring_leaves = false;
}  // namespace

bool six_node_ring_enabled() { return ring_leaves; }
RingSixNodeLeaves::RingSixNodeLeaves() : before_(ring_leaves) { ring_leaves = true; }
RingSixNodeLeaves::~RingSixNodeLeaves() { ring_leaves = before_; }

std::optional<SixNodePatch> six_node_ring_patch(const std::array<Point, 6>& p, double clearance,
                                                const SixNodePatch& simple) {
  if (!(simple.min_quality < kRingTryBelow)) return std::nullopt;
  return ring(p, clearance, simple.min_quality + kRingMargin);
}

bool six_node_loop_resolvable(const std::array<Point, 6>& p, double clearance, double min_quality) {
  // best_simple stops early only above min_quality; otherwise it is the full
  // simple search, and resolve_six_node_loop would go on to the split patterns.
  std::optional<SixNodePatch> best = best_simple(p, clearance, min_quality);
  if (best && best->min_quality > min_quality) return true;
  if (best && best->min_quality > 0.3) return false;
  for (int r = 0; r < 6; ++r) {
    if (auto c = split_through(rotated(p, r), clearance)) keep_best(best, unrotate(*c, r));
    if (best && best->min_quality > min_quality) return true;
  }
  return false;
}

}  // namespace quadsplit::detail

namespace quadsplit::detail {
namespace {

struct CachedPatch {
  bool used = false;
  std::array<Point, 6> p{};
  double clearance = 0.0;
  SixNodeChoice choice;
};

std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

bool same_key(const CachedPatch& c, const std::array<Point, 6>& p, double clearance) {
  if (bits(c.clearance) != bits(clearance)) return false;
  for (int i = 0; i < 6; ++i)
    if (bits(c.p[i].x) != bits(p[i].x) || bits(c.p[i].y) != bits(p[i].y)) return false;
  return true;
}


const SixNodeChoice& resolve_choice_cached(const std::array<Point, 6>& p, double clearance) {
  constexpr std::size_t kEntries = 64;  // direct-mapped
  static thread_local std::array<CachedPatch, kEntries> cache;
  std::uint64_t h = bits(clearance);
  for (const Point& q : p) h = (h ^ bits(q.x) ^ (bits(q.y) * 0x9E3779B97F4A7C15ull)) * 0xFF51AFD7ED558CCDull;
  CachedPatch& slot = cache[(h >> 40) % kEntries];
  if (!slot.used || !same_key(slot, p, clearance)) {
    slot.used = true;
    slot.p = p;
    slot.clearance = clearance;
    slot.choice = resolve_choice(p, clearance);
  }
  return slot.choice;
}

}  // namespace

const std::optional<SixNodePatch>& resolve_six_node_loop_cached(const std::array<Point, 6>& p, double clearance) {
  return resolve_choice_cached(p, clearance).best;
}

const std::optional<SixNodePatch>& resolve_six_node_loop_cached(const std::array<Point, 6>& p, double clearance,
                                                                const std::array<bool, 6>& fixed) {
  return choose(p, resolve_choice_cached(p, clearance), fixed);
}

}  // namespace quadsplit::detail
