#include "split/split_search.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "geometry/convex_quad.hpp"
#include "core/line_nodes.hpp"
#include "geometry/predicates.hpp"
#include "geometry/segment_grid.hpp"
#include "geometry/wedge.hpp"
#include "split/six_node.hpp"
#include "split/split_admissibility.hpp"
#include "split/split_cost.hpp"
#include "smooth/parallel_ranges.hpp"
#include "quadsplit/quality.hpp"

namespace quadsplit::detail {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2 * kPi;
// Smallest angle a cut may make with a boundary edge at its ends (radians),
// and the smallest distance, relative to its length, at which it may pass a
// node: below these the cut is numerically on the boundary (e.g. along a
// straight run of nodes whose rounded positions are not exactly collinear).
constexpr double kMinCutAngle = 1e-2;
constexpr double kMinClearance = 1e-9;
// A half thinner than this fraction of the cut's length squared is a sliver
// along the cut (e.g. between two nearly coincident lines).
constexpr double kMinHalfArea = 1e-3;
constexpr double kMinCutAngleRelaxed = 1e-3;
// A 4-node half becomes a quad and a 6-node half a fixed patch at once:
// worse than this scaled Jacobian (a corner of about 177 degrees) is taken
// only in the relaxed last pass.
constexpr double kMinHalfQuality = 0.05;
// Loops with more nodes than this try only every k-th node as an end
// (k = n / kFullSearch), so a split costs O(kFullSearch^2), not O(n^2).
constexpr int kFullSearch = 1200;
constexpr double kMinHalfAreaRelaxed = 1e-6;
// The fast search: loops with more nodes than kFastMin are first searched
// coarse-to-fine. Every kCoarse-th part of the loop is a coarse end (stride
// s = n / kCoarse), the best kSeeds coarse pairs are refined by a local
// descent with steps s/2, s/4, ..., 1, and the best of all pairs seen go to
// the exact validity tests. Only if none is valid does the exhaustive search
// run.
constexpr int kFastMin = 24;
constexpr int kCoarse = 16;
constexpr std::size_t kSeeds = 8;
constexpr int kClimbSteps = 6;



// atan2 to about 1e-5 rad, several times faster than std::atan2: the cost
// only ranks candidates (validity is decided exactly later), and the
// smallest angle it screens is 1e-3 rad.
double fast_atan2(double y, double x) {
  const double ax = std::fabs(x), ay = std::fabs(y);
  const double mx = std::max(ax, ay);
  if (mx == 0.0) return 0.0;
  const double z = std::min(ax, ay) / mx;
  const double z2 = z * z;
  double r = z * (0.9998660 + z2 * (-0.3302995 + z2 * (0.1801410 + z2 * (-0.0851330 + z2 * 0.0208351))));
  if (ay > ax) r = 1.5707963267948966 - r;
  if (x < 0) r = kPi - r;
  return y < 0 ? -r : r;
}

double wrap_positive(double t) {
  while (t < 0) t += kTwoPi;
  while (t >= kTwoPi) t -= kTwoPi;
  return t;
}

// std::atan2(y, x) remembered for the last vectors seen (per thread): a
// walk's edges are mostly its parent walk's, and a regular mesh repeats the
// same edge vectors, so most walks need few new arc tangents. Keyed by the
// exact arguments, so the value is always atan2's own.
class Atan2Cache {
 public:
  double operator()(double y, double x) {
    std::uint64_t by, bx;
    std::memcpy(&by, &y, sizeof by);
    std::memcpy(&bx, &x, sizeof bx);
    std::uint64_t h = (by * 0x9E3779B97F4A7C15ull) ^ (bx + (by >> 31));
    h *= 0xD6E8FEB86659FD93ull;
    Entry& e = entries_[(h >> 52) & (kEntries - 1)];
    if (e.used && e.y == by && e.x == bx) return e.value;
    e = Entry{by, bx, std::atan2(y, x), true};
    return e.value;
  }

 private:
  static constexpr std::size_t kEntries = 4096;
  struct Entry {
    std::uint64_t y = 0, x = 0;
    double value = 0.0;
    bool used = false;
  };
  std::array<Entry, kEntries> entries_{};
};

// Per-occurrence geometry of a walk, for O(1) cost evaluation of any pair.
// One instance per thread is reused by every search (find_split is not
// re-entrant), so a search allocates nothing once the buffers have grown.
struct WalkGeometry {
  std::vector<Point> p;
  std::vector<double> dir_next;  // angle of the edge to the next node
  std::vector<double> theta;     // interior angle (0, 2pi]
  std::vector<double> prefix;    // prefix sums of shoelace terms (relative to p[0])
  std::vector<double> penalty;   // structure_penalty of the occurrence's node
  double min_penalty = 0.0;      // the smallest of them
  double area2 = 0.0;            // twice the area

  void assign(const Walk& walk, const WorkMesh& work) {
    const std::size_t n = walk.size();
    p.resize(n);
    for (std::size_t k = 0; k < n; ++k) p[k] = work.pts[walk[k]];
    dir_next.resize(n);
    theta.resize(n);
    penalty.resize(n);
    prefix.assign(n + 1, 0.0);
    const Point o = p[0];
    static thread_local Atan2Cache atan2_of;
    for (std::size_t k = 0; k < n; ++k) {
      const Point& a = p[k == 0 ? n - 1 : k - 1];
      const Point& b = p[k + 1 == n ? 0 : k + 1];
      dir_next[k] = atan2_of(b.y - p[k].y, b.x - p[k].x);
      double t = atan2_of(a.y - p[k].y, a.x - p[k].x) - dir_next[k];
      while (t <= 0) t += kTwoPi;
      while (t > kTwoPi) t -= kTwoPi;
      theta[k] = t;
      prefix[k + 1] = prefix[k] + ((p[k].x - o.x) * (b.y - o.y) - (p[k].y - o.y) * (b.x - o.x));
      penalty[k] = structure_penalty(work.valence[walk[k]], work.ideal_valence[walk[k]]);
    }
    area2 = prefix[n];
    min_penalty = n > 0 ? *std::min_element(penalty.begin(), penalty.end()) : 0.0;
  }

  // Twice the area of the half a..b closed by the chord b->a.
  double half_area2(int a, int b) const {
    const Point& o = p[0];
    return prefix[b] - prefix[a] + ((p[b].x - o.x) * (p[a].y - o.y) - (p[b].y - o.y) * (p[a].x - o.x));
  }
};

WalkGeometry& thread_geometry(const Walk& walk, const WorkMesh& work) {
  static thread_local WalkGeometry g;
  g.assign(walk, work);
  return g;
}

struct Scored {
  double cost;
  int a, b;
  bool operator<(const Scored& o) const { return cost < o.cost || (cost == o.cost && (a < o.a || (a == o.a && b < o.b))); }
};

// Costs of the pairs one fast search has scored: the descents from
// different seeds meet and step back over the same pairs. A finite cost is
// exact; infinity under bound B means invalid or worse than B, which also
// holds under any lower bound. Open addressing with a generation stamp, so
// a search clears nothing; a pair that finds no slot is simply rescored.
class CostMemo {
 public:
  // Starts a search of a loop of n nodes: a small loop sees few pairs, so
  // it uses a part of the table that stays in the first-level cache.
  void start(int n) {
    if (slots_.empty()) slots_.resize(kSlots);
    mask_ = kSlots - 1;
    while (mask_ > kMinSlots - 1 && mask_ + 1 > 16 * static_cast<std::size_t>(n)) mask_ >>= 1;
    if (++generation_ == 0) {  // wrapped: old stamps could look current
      for (Slot& s : slots_) s.generation = 0;
      generation_ = 1;
    }
  }

  template <class Score>
  double cost(int a, int b, double bound, Score score) {
    std::size_t h = (static_cast<std::size_t>(a) * 0x9E3779B1u + static_cast<std::size_t>(b) * 0x85EBCA77u) >> 7;
    Slot* free_slot = nullptr;
    for (int probe = 0; probe < kProbes; ++probe, ++h) {
      Slot& s = slots_[h & mask_];
      if (s.generation != generation_) {
        free_slot = &s;
        break;
      }
      if (s.a == a && s.b == b) {
        if (std::isfinite(s.value) || bound <= s.bound) return s.value;
        free_slot = &s;
        break;
      }
    }
    const double value = score();
    if (free_slot) *free_slot = Slot{generation_, a, b, value, bound};
    return value;
  }

 private:
  static constexpr std::size_t kSlots = 4096;
  static constexpr std::size_t kMinSlots = 512;
  static constexpr int kProbes = 8;
  struct Slot {
    std::uint32_t generation = 0;
    int a = 0, b = 0;
    double value = 0.0, bound = 0.0;
  };
  std::vector<Slot> slots_;
  std::uint32_t generation_ = 0;
  std::size_t mask_ = kSlots - 1;
};

class SplitSearch {
 public:
  SplitSearch(const Walk& walk, const WorkMesh& work, const CostWeights& w, double diagonal, int threads)
      : threads_(threads),
        walk_(walk),
        work_(work),
        w_(w),
        diagonal_(diagonal),
        g_(thread_geometry(walk, work)),
        n_(static_cast<int>(walk.size())),
        ramp_start_(ramp_radians(w.ramp_start)),
        ramp_end_(ramp_radians(w.ramp_end)) {}

  std::optional<SplitChoice> run(SplitSearchMode mode) {
    if (mode == SplitSearchMode::Exhaustive) stride_cap_ = 1 << 30;
    // Each search first finds only the cheapest candidate, whose bound
    // prunes far more pairs than that of the 8th or 32nd cheapest. It is
    // the first the longer list would validate, so if it is valid it is the
    // line that list would choose; only if not is the list built.
    // Candidate lists in buffers reused by every search of this thread.
    static thread_local std::vector<Scored> best, cands;
    if (mode == SplitSearchMode::Fast && n_ > kFastMin) {
      fast_candidates(1, best);
      if (!best.empty())
        if (auto m = validate(best[0].a, best[0].b)) return SplitChoice{best[0].a, best[0].b, *m, best[0].cost};
      fast_candidates(32, cands);
      for (const Scored& c : cands) {
        if (!best.empty() && c.a == best[0].a && c.b == best[0].b) continue;  // validated above
        if (auto m = validate(c.a, c.b)) return SplitChoice{c.a, c.b, *m, c.cost};
      }
    }
    // Passes: the best 32, then all candidates; then cuts of a single
    // corner (a 3-node half needs three nodes on a short line: a dense,
    // badly shaped 4-1-1 patch); then halves of poor quality; last, thin
    // cuts (small angles, thin halves) rather than the fallback. Stages 0-3
    // run first with the grading rule (split_admissibility.hpp), then again
    // without it.
    Scored rejected{0.0, -1, -1};
    for (int pass = 0; pass < 10; ++pass) {
      // Without the grading the same lines fail again, unless it refused one.
      if (pass == 4 && !grading_refused_) pass = 8;
      const int stage = pass < 4 ? pass : pass - 4;
      allow_corner_cuts_ = stage >= 2;
      min_half_quality_ = stage >= 3 ? 0.0 : kMinHalfQuality;
      min_angle_ = stage >= 4 ? kMinCutAngleRelaxed : kMinCutAngle;
      min_half_area_ = stage >= 4 ? kMinHalfAreaRelaxed : kMinHalfArea;
      // split_admissibility.hpp: stage 5 repeats stage 4 without the rule (a
      // sliver beats the fallback's fans when nothing else is left).
      admissibility_ = pass < 4     ? kGradedAdmissibility
                       : stage < 4  ? Admissibility{}
                       : stage == 4 ? kLastResortAdmissibility
                                    : kNoAdmissibility;
      // Stage 1 repeats stage 0 without the limit, so the limit only trades
      // the bound's pruning against re-running: the line chosen is the same.
      const std::size_t keep = stage == 0 ? 8 : std::size_t{1} << 30;
      const int stride = n_ > stride_cap_ ? (n_ + stride_cap_ - 1) / stride_cap_ : 1;
      if (stage == 0 && n_ >= kParallelNodes) {
        // A large loop gets here when the fast search found nothing valid:
        // the cheapest alone is rarely valid then, and scoring the best 8 at
        // once costs about as much as scoring the best one.
        best_candidates(keep, stride, cands);
        if (cands.empty()) {
          ++pass;  // no candidate under these rules at all: skip stage 1
          continue;
        }
        if (auto c = first_valid(cands, Scored{0.0, -1, -1})) return c;
        rejected = *std::min_element(cands.begin(), cands.end());
      } else if (stage == 0) {
        best_candidates(1, stride, best);
        if (best.empty()) {
          ++pass;  // no candidate under these rules at all: skip stage 1
          continue;
        }
        if (auto m = validate(best[0].a, best[0].b)) return SplitChoice{best[0].a, best[0].b, *m, best[0].cost};
        rejected = best[0];
        best_candidates(keep, stride, cands);
        if (auto c = first_valid(cands, rejected)) return c;
      } else {
        const Scored skip = stage == 1 ? rejected : Scored{0.0, -1, -1};  // validated above, same rules
        // All candidates in order, found in rounds: the best k, whose bound
        // prunes most pairs after a few, are the first k of the whole list;
        // only if none of them is valid does the next round look further.
        std::size_t from = 0;
        for (std::size_t k = kFirstRound;; k *= kRoundGrowth) {
          const bool all = k > kLastRound;
          best_candidates(all ? keep : k, stride, cands);
          if (auto c = first_valid(cands, skip, from)) return c;
          if (all || cands.size() < k) break;
          from = k;
        }
      }
      if (stage == 0 && cands.size() < keep) ++pass;  // the first stage already saw them all
    }
    return std::nullopt;
  }

 private:
  // Cost of joining occurrences a < b, or infinity when the line cannot
  // leave both ends into the region (by the rounded angles; exact tests
  // come in validate) or when its cheap terms alone exceed `bound` (so a
  // pair of cost equal to the bound is always scored in full: the callers
  // break ties by the pair, whatever order they score pairs in).
  double cost(int a, int b, double bound) const {
    if (walk_[a] == walk_[b]) return INFINITY;
    if (!allow_corner_cuts_ && (b - a == 2 || n_ - (b - a) == 2)) return INFINITY;
    const double a1 = g_.half_area2(a, b);
    const double a2 = g_.area2 - a1;
    if (!(a1 > 0.0) || !(a2 > 0.0)) return INFINITY;
    const double area = w_.area * area_balance_term(a1, a2);
    const double structure = w_.structure * ((g_.penalty[a] + g_.penalty[b]) / 200.0);  // = structure_term
    // Rounded sums are monotone, so f below is at least area + structure.
    if (area + structure > bound) return INFINITY;
    const Point& pa = g_.p[a];
    const Point& pb = g_.p[b];
    const double dx = pb.x - pa.x, dy = pb.y - pa.y;
    const double len = std::sqrt(dx * dx + dy * dy);  // hypot's overflow guard is slow and not needed here
    if (std::min(a1, a2) < 2.0 * min_half_area_ * len * len) return INFINITY;  // a1, a2 are doubled areas
    const NodeId na = walk_[a], nb = walk_[b];
    double f = area + w_.length * length_term(len, diagonal_) + structure;
    if (f > bound) return INFINITY;  // the angle term only adds
    const double d = fast_atan2(dy, dx);
    // The cut must leave both ends into the region, clear of the edges
    // there (a near-zero angle means it runs along the boundary).
    const double alpha1 = wrap_positive(d - g_.dir_next[a]);
    if (!(alpha1 > min_angle_ && alpha1 < g_.theta[a] - min_angle_)) return INFINITY;
    const double alpha3 = wrap_positive(d + kPi - g_.dir_next[b]);
    if (!(alpha3 > min_angle_ && alpha3 < g_.theta[b] - min_angle_)) return INFINITY;
    f += w_.angle * angle_term_ramp(alpha1, g_.theta[a] - alpha1, alpha3, g_.theta[b] - alpha3, ramp_start_, ramp_end_);
    if (w_.node_error > 0.0) {
      const double want = wanted_edges(work_, na, nb) - 1.0;
      const int m = nodes_on_split(work_, na, nb, a, b, n_);
      f += w_.node_error * std::fabs(m - want) / std::max(1.0, want);
    }
    return f;
  }

  // The first of `cands` in ascending order (Scored's total order) that
  // validates, other than `skip`. Usually one of the first few of a list
  // of up to n^2/2: the list is put in order a slice at a time (the
  // smallest 64 left, then 256, ...), which visits the same pairs in the
  // same order as a full sort.
  // `from` > 0: the first `from` in order were validated before and are
  // passed over.
  std::optional<SplitChoice> first_valid(std::vector<Scored>& cands, const Scored& skip, std::size_t from = 0) {
    if (from >= cands.size()) return std::nullopt;
    if (from > 0) std::nth_element(cands.begin(), cands.begin() + static_cast<std::ptrdiff_t>(from), cands.end());
    std::size_t done = from, slice = 64;
    while (done < cands.size()) {
      const auto first = cands.begin() + static_cast<std::ptrdiff_t>(done);
      const std::size_t end = cands.size() - done > slice ? done + slice : cands.size();
      const auto last = cands.begin() + static_cast<std::ptrdiff_t>(end);
      if (last != cands.end()) std::nth_element(first, last, cands.end());
      std::sort(first, last);
      for (auto it = first; it != last; ++it) {
        if (it->a == skip.a && it->b == skip.b) continue;
        if (auto m = validate(it->a, it->b)) return SplitChoice{it->a, it->b, *m, it->cost};
      }
      done = end;
      slice *= 4;
    }
    return std::nullopt;
  }

  // Rounds of the unlimited passes: the best kFirstRound candidates, then
  // kRoundGrowth times as many, ..., then all once beyond kLastRound.
  static constexpr std::size_t kFirstRound = 256, kRoundGrowth = 16, kLastRound = 65536;

  // Loops with at least this many nodes score their candidates on several
  // threads (a thread costs about as much as a few thousand pairs).
  static constexpr int kParallelNodes = 1024;

  // The best `keep` pairs (all of them if keep > 2^20) with ends on every
  // stride-th node (and every node close to the first end), into `all`
  // (with a limit, from the worst of them to the best). The first ends are
  // split into ranges scored on threads_ threads for a large loop: with a
  // limit each range keeps its own best `keep` (the best of their union
  // are the best overall), without one the ranges' pairs are appended in
  // order; the same list for every thread count.
  void best_candidates(std::size_t keep, int stride, std::vector<Scored>& all) const {
    const bool limited = keep <= (std::size_t{1} << 20);
    // Max-heap of the best `keep` (the std::priority_queue operations on a
    // buffer reused across searches).
    static thread_local std::vector<Scored> heap;
    heap.clear();
    all.clear();
    // With a limit, the pairs that halve the walk (the usual best lines) go
    // first, so the bound prunes the rest early. The best `keep` do not
    // depend on the order: pairs are totally ordered and cost() scores a
    // pair in full unless it is worse than the bound.
    const int half = limited && stride == 1 && n_ >= 8 ? n_ / 2 : 0;
    for (int a = 0; a + half < n_ && half > 0; ++a)
      if (!(a == 0 && a + half == n_ - 1)) score_into(a, a + half, keep, limited, heap, all);
    const std::size_t ends = static_cast<std::size_t>((n_ + stride - 1) / stride);
    const std::size_t chunks = n_ >= kParallelNodes ? chunk_count(ends, threads_, 64) : 1;
    if (chunks <= 1) {
      score_range(0, n_, stride, half, keep, limited, heap, all);
    } else {
      // The first range starts from the halving pairs' heap; the ends are
      // interleaved (range k takes every chunks-th end from k) so that the
      // ranges have about the same number of pairs.
      std::vector<std::vector<Scored>> heaps(chunks), lists(chunks);
      heaps[0] = heap;
      for_chunks(chunks, chunks, [&](std::size_t k, std::size_t, std::size_t) {
        score_range(static_cast<int>(k) * stride, n_, stride * static_cast<int>(chunks), half, keep, limited, heaps[k],
                    lists[k], stride);
      });
      if (limited) {
        heap.clear();
        for (const std::vector<Scored>& h : heaps)
          for (const Scored& c : h) push_best(c, keep, heap);  // each pair is in one range's heap
      } else {
        std::size_t total = all.size();
        for (const auto& l : lists) total += l.size();
        all.reserve(total);
        for (const auto& l : lists) all.insert(all.end(), l.begin(), l.end());
      }
    }
    all.reserve(all.size() + heap.size());
    while (!heap.empty()) {
      std::pop_heap(heap.begin(), heap.end());
      all.push_back(heap.back());
      heap.pop_back();
    }
  }

  // Adds s to the max-heap of the best `keep`.
  static void push_best(const Scored& s, std::size_t keep, std::vector<Scored>& heap) {
    if (heap.size() < keep) {
      heap.push_back(s);
      std::push_heap(heap.begin(), heap.end());
    } else if (s < heap.front()) {
      std::pop_heap(heap.begin(), heap.end());
      heap.back() = s;
      std::push_heap(heap.begin(), heap.end());
    }
  }

  void score_into(int a, int b, std::size_t keep, bool limited, std::vector<Scored>& heap,
                  std::vector<Scored>& all) const {
    const bool bounded = limited && heap.size() == keep;
    const double c = cost(a, b, bounded ? heap.front().cost : INFINITY);
    if (!std::isfinite(c)) return;
    if (!limited)
      all.push_back(Scored{c, a, b});
    else
      push_best(Scored{c, a, b}, keep, heap);
  }

  // Scores the pairs of first ends a = a0, a0 + step, ... (second ends b on
  // every `stride`-th node from a, every node close to a), but not those
  // with b - a == half (scored first).
  void score_range(int a0, int a_end, int step, int half, std::size_t keep, bool limited, std::vector<Scored>& heap,
                   std::vector<Scored>& all, int stride = 0) const {
    if (stride == 0) stride = step;
    for (int a = a0; a < a_end; a += step) {
      // No pair from a can beat the bound if its structure term alone,
      // with the cheapest other end, does not (the same rounded terms as in
      // cost(), so nothing that cost() would keep is skipped).
      if (limited && heap.size() == keep &&
          w_.structure * ((g_.penalty[a] + g_.min_penalty) / 200.0) > heap.front().cost)
        continue;
      for (int b = a + 2; b < n_; b += (b - a < 2 * stride ? 1 : stride)) {
        if (a == 0 && b == n_ - 1) continue;
        if (b - a == half) continue;  // scored first
        if (!allow_corner_cuts_ && (b - a == 2 || n_ - (b - a) == 2)) continue;  // cost() would refuse it
        score_into(a, b, keep, limited, heap, all);
      }
    }
  }

  // Occurrences a, b (any integers, taken modulo n) as an ordered pair
  // a < b that the cost accepts as a candidate, or false.
  bool normalize(int& a, int& b) const {
    // The moves are shorter than the walk, so one wrap suffices (no division).
    auto wrap = [&](int& k) {
      if (k < 0) k += n_;
      else if (k >= n_) k -= n_;
      if (k < 0 || k >= n_) k = ((k % n_) + n_) % n_;
    };
    wrap(a);
    wrap(b);
    if (a > b) std::swap(a, b);
    return b - a >= 2 && !(a == 0 && b == n_ - 1);
  }

  // Coarse-to-fine candidates: the best kSeeds pairs on a coarse stride,
  // each improved by moving its ends by +-h (h halving down to 1) while the
  // cost drops; returns the best `keep` distinct pairs seen, by cost.
  void fast_candidates(std::size_t keep, std::vector<Scored>& top) const {
    const int s = (n_ + kCoarse - 1) / kCoarse;
    static thread_local std::vector<Scored> seeds;
    best_candidates(kSeeds, s, seeds);
    // The best `keep` distinct pairs seen, sorted (equal pairs have equal
    // scores, so a duplicate is found next to where it would go).
    top.clear();
    top.reserve(keep + 1);
    static thread_local CostMemo memo;
    memo.start(n_);
    auto see = [&](const Scored& t) {
      if (top.size() == keep && !(t < top.back())) return;
      const auto at = std::lower_bound(top.begin(), top.end(), t);
      if (at != top.end() && at->a == t.a && at->b == t.b) return;
      top.insert(at, t);
      if (top.size() > keep) top.pop_back();
    };
    for (const Scored& seed : seeds) {
      see(seed);
      Scored best = seed;
      for (int h = std::max(1, s / 2);; h = std::max(1, h / 2)) {
        for (int step = 0; step < kClimbSteps; ++step) {
          const Scored here = best;
          // Move one end, or both.
          static constexpr int kMoves[8][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}, {1, 1}, {-1, -1}, {1, -1}, {-1, 1}};
          for (const auto& mv : kMoves) {
            int a = here.a + mv[0] * h, b = here.b + mv[1] * h;
            if (!normalize(a, b)) continue;
            // A pair worse than both the current best and the last kept one
            // changes nothing, so its cost need not be finished.
            const double bound = top.size() == keep ? std::max(best.cost, top.back().cost) : INFINITY;
            const double c = memo.cost(a, b, bound, [&] { return cost(a, b, bound); });
            if (!std::isfinite(c)) continue;
            const Scored t{c, a, b};
            see(t);
            if (t < best) best = t;
          }
          if (!(best < here)) break;
        }
        if (h == 1) break;
      }
    }
  }

  bool crosses_nothing(int a, int b) {
    const Point& pa = g_.p[a];
    const Point& pb = g_.p[b];
    const NodeId na = walk_[a], nb = walk_[b];
    const double clearance = std::max(kMinClearance * std::hypot(pb.x - pa.x, pb.y - pa.y), work_.clearance);
    bool ok = true;
    // An edge with both ends beyond the line's box widened by twice the
    // clearance (plus far more than the rounding of the distances) on one
    // side can neither cross it nor come within the clearance.
    const double margin =
        2.0 * clearance + 1e-9 * (std::max({std::fabs(pa.x), std::fabs(pa.y), std::fabs(pb.x), std::fabs(pb.y)}) +
                                  std::fabs(pb.x - pa.x) + std::fabs(pb.y - pa.y));
    const double box_x0 = std::min(pa.x, pb.x) - margin, box_x1 = std::max(pa.x, pb.x) + margin;
    const double box_y0 = std::min(pa.y, pb.y) - margin, box_y1 = std::max(pa.y, pb.y) + margin;
    auto test_edge = [&](int k) {
      const int l = k + 1 == n_ ? 0 : k + 1;
      if (k == a || l == a || k == b || l == b) return;
      const NodeId u = walk_[k], v = walk_[l];
      const bool su = u == na || u == nb, sv = v == na || v == nb;
      if (su && sv) {
        ok = false;
        return;
      }
      if (su || sv) {
        const NodeId shared = su ? u : v;
        const Point& s = work_.pts[shared];
        const Point& m = shared == na ? pb : pa;
        const Point& o = work_.pts[su ? v : u];
        const double dot = (m.x - s.x) * (o.x - s.x) + (m.y - s.y) * (o.y - s.y);
        if (orient2d(s, m, o) == 0 && dot > 0.0) ok = false;
        return;
      }
      const Point& pk = g_.p[k];
      const Point& pl = g_.p[l];
      if ((pk.x < box_x0 && pl.x < box_x0) || (pk.x > box_x1 && pl.x > box_x1) || (pk.y < box_y0 && pl.y < box_y0) ||
          (pk.y > box_y1 && pl.y > box_y1))
        return;
      if (segments_intersect(pa, pb, g_.p[k], g_.p[l]) || distance_to_segment(g_.p[k], pa, pb) < clearance ||
          distance_to_segment(g_.p[l], pa, pb) < clearance)
        ok = false;
    };
    if (n_ <= 64) {
      for (int k = 0; k < n_ && ok; ++k) test_edge(k);
      return ok;
    }
    if (!grid_) {
      Point lo = g_.p[0], hi = g_.p[0];
      for (const Point& q : g_.p) {
        lo = {std::min(lo.x, q.x), std::min(lo.y, q.y)};
        hi = {std::max(hi.x, q.x), std::max(hi.y, q.y)};
      }
      grid_.emplace(lo, hi, static_cast<std::size_t>(n_));
      for (int k = 0; k < n_; ++k) grid_->insert(k, g_.p[k], g_.p[k + 1 == n_ ? 0 : k + 1]);
    }
    grid_->query(pa, pb, [&](std::int32_t k) {
      if (ok) test_edge(k);
    });
    return ok;
  }

  // The half from occurrence `from` to `to` (walk order), closed by m line
  // points running from `to` back to `from`, must be a strictly convex quad
  // if it has 4 nodes and resolvable by the case table if it has 6.
  bool half_ok(int from, int to, int m) const {
    const int k = (to - from + n_) % n_ + 1;
    const int size = k + m;
    if (size != 4 && size != 6) return true;
    std::array<Point, 6> pts;
    for (int i = 0; i < k; ++i) pts[i] = g_.p[(from + i) % n_];
    const Point& s = g_.p[to];
    const Point& e = g_.p[from];
    for (int t = 1; t <= m; ++t) {
      const double u = static_cast<double>(t) / (m + 1);  // uniform: close enough to judge
      pts[k + t - 1] = {s.x + (e.x - s.x) * u, s.y + (e.y - s.y) * u};
    }
    if (size == 4)
      return strictly_convex(pts[0], pts[1], pts[2], pts[3]) &&
             scaled_jacobian({pts[0], pts[1], pts[2], pts[3]}) > min_half_quality_ &&
             quad_clearance(pts[0], pts[1], pts[2], pts[3]) > work_.clearance;
    if (m == 0) {
      // The half is a loop of existing nodes, in the order it will have as
      // a walk: resolve it in full, so that meshing it later finds the patch
      // (resolvable means exactly that its best patch beats the minimum).
      const std::optional<SixNodePatch>& patch = resolve_six_node_loop_cached(pts, work_.clearance);
      return patch && patch->min_quality > min_half_quality_;
    }
    return six_node_loop_resolvable(pts, work_.clearance, min_half_quality_);
  }

  std::optional<int> validate(int a, int b) {
    const Point& pa = g_.p[a];
    const Point& pb = g_.p[b];
    if (!in_wedge(g_.p[(a + n_ - 1) % n_], pa, g_.p[a + 1], pb)) return std::nullopt;
    if (!in_wedge(g_.p[b - 1], pb, g_.p[(b + 1) % n_], pa)) return std::nullopt;
    if (!crosses_nothing(a, b)) return std::nullopt;
    const int m = nodes_on_split(work_, walk_[a], walk_[b], a, b, n_);
    if (!half_ok(a, b, m) || !half_ok(b, a, m)) return std::nullopt;
    if (!split_line_admissible(g_.p, g_.theta, a, b, m, admissibility_)) {
      if (admissibility_.grading > 0.0 && !grading_refused_)
        grading_refused_ = split_line_admissible(g_.p, g_.theta, a, b, m, Admissibility{});
      return std::nullopt;
    }
    return m;
  }

  int threads_ = 1;  // for the candidate scoring of large loops
  const Walk& walk_;
  const WorkMesh& work_;
  const CostWeights& w_;
  double diagonal_;
  const WalkGeometry& g_;
  int n_;
  double ramp_start_, ramp_end_;  // the angle term's ramp in radians
  std::optional<SegmentGrid> grid_;
  int stride_cap_ = kFullSearch;
  bool allow_corner_cuts_ = false;
  double min_angle_ = kMinCutAngle;
  double min_half_area_ = kMinHalfArea;
  double min_half_quality_ = kMinHalfQuality;
  Admissibility admissibility_ = kGradedAdmissibility;
  bool grading_refused_ = false;  // a line failed the grading alone
};

}  // namespace

int nodes_on_split(const WorkMesh& work, NodeId na, NodeId nb, int a, int b, int n) {
  const int k1 = b - a + 1;
  const int k2 = n - (b - a) + 1;
  const double want = line_node_limit(std::min(wanted_edges(work, na, nb) - 1.0, 1.0e6), k1, k2);
  const int parity = k1 % 2;
  // The integer of the right parity nearest to `want`, at least 0 (or 1).
  int m = static_cast<int>(std::floor(want));
  if (m < 0) m = 0;
  if (m % 2 != parity) ++m;  // want is in [m, m+1): m+1 is the nearest of the other parity
  if (m < parity) m = parity;
  // A 3-node half closed by one node would be a quad with a straight corner.
  if ((k1 == 3 || k2 == 3) && m < 3) m = 3;
  return m;
}

std::optional<SplitChoice> find_split(const Walk& walk, const WorkMesh& work, const CostWeights& weights,
                                      double diagonal, SplitSearchMode mode, int threads) {
  return SplitSearch(walk, work, weights, diagonal, threads).run(mode);
}

}  // namespace quadsplit::detail
