#pragma once
// Resolving a 6-node loop into quads (the paper's case table, generalised).

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "quadsplit/domain.hpp"

namespace quadsplit::detail {

/// A list of at most N values stored in place (a patch is built for every
/// 6-node loop and every 6-node half a split search tries: no allocation).
template <class T, std::size_t N>
class FixedList {
 public:
  void push_back(const T& v) { items_[size_++] = v; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const T& operator[](std::size_t i) const { return items_[i]; }
  T& operator[](std::size_t i) { return items_[i]; }
  const T* begin() const { return items_.data(); }
  const T* end() const { return items_.data() + size_; }
  T* begin() { return items_.data(); }
  T* end() { return items_.data() + size_; }

 private:
  std::array<T, N> items_{};
  std::size_t size_ = 0;
};

/// Quads over local indices: 0..5 are the loop's nodes in order, 6.. the new
/// interior points. The largest patch (4-1-1: a cut with two nodes, each
/// half with two more) has 6 new points and 8 quads.
struct SixNodePatch {
  FixedList<Point, 6> new_points;
  FixedList<std::array<int, 4>, 8> quads;
  double min_quality = -1.0;  ///< smallest scaled Jacobian of its quads
};

/// Below this minimum of the simple patterns, and where the 4-1-1 patch does
/// not reach kSplitThroughGood, the choice with node flags (below) may keep the
/// simple patch.
inline constexpr double kSplitThroughHopeless = 0.1;
inline constexpr double kSplitThroughGood = 0.5;

/// The best valid resolution of a counter-clockwise 6-node loop, trying every
/// rotation of each pattern: one cut into two quads (2-1-2-1, 2-1-1-1-1,
/// 1-1-1-1-1-1), a centre node joined to every other node (2-2-2, 2-2-1-1),
/// two interior nodes along a long side (3-1-1-1, 3-2-1), and a cut from a
/// node to its opposite with two nodes on it into two such loops (4-1-1).
/// Empty if no pattern gives strictly convex quads whose corners keep at
/// least `clearance` from their other edges.
std::optional<SixNodePatch> resolve_six_node_loop(const std::array<Point, 6>& p, double clearance);

/// The same knowing which loop nodes can never move (`fixed`: input nodes).
/// Where the simple patterns stay below kSplitThroughHopeless and the 4-1-1
/// patch (a cut with two nodes, six new points, eight quads) beats them but
/// stays below kSplitThroughGood, the simple patch is kept if its corners that
/// are poorer than the 4-1-1 patch's minimum all lie at movable nodes (the
/// loop's line nodes or its new points): the smoothing and clean-up straighten
/// those, while the 4-1-1 patch spreads the poor corner into several bad quads
/// around six new nodes in what is usually a creek one quad wide
/// (docs/quality.md, "Session 9 (qual9a)"). Otherwise as above.
std::optional<SixNodePatch> resolve_six_node_loop(const std::array<Point, 6>& p, double clearance,
                                                  const std::array<bool, 6>& fixed);

/// Whether resolve_six_node_loop(p, clearance) would give a patch of quality
/// above min_quality (which must be below 0.3); stops at the first such pattern.
bool six_node_loop_resolvable(const std::array<Point, 6>& p, double clearance, double min_quality);

/// The ring tried when the table's best is poor: one new point inside each
/// loop node, a quad on each loop edge and the inner 6-node loop cut into
/// two (6 new points, 8 quads; each convex corner gets two quads). Given the
/// table's patch `simple` for p, the ring if `simple` scores below
/// kRingTryBelow and the ring beats it by kRingMargin, else empty. Not part
/// of resolve_six_node_loop: the ring adds six interior nodes, most of them
/// irregular, so the recursion uses it only in a split variant whose whole
/// mesh must then win (six_node_ring_enabled).
inline constexpr double kRingTryBelow = 0.4;
inline constexpr double kRingMargin = 0.05;
std::optional<SixNodePatch> six_node_ring_patch(const std::array<Point, 6>& p, double clearance,
                                                const SixNodePatch& simple);

/// Whether the recursion's 6-node leaves on this thread try the ring. Off
/// unless a RingSixNodeLeaves is alive on the thread: the ring variant of
/// split_variants.cpp splits with options.threads = 1, i.e. on its own thread.
bool six_node_ring_enabled();
class RingSixNodeLeaves {
 public:
  RingSixNodeLeaves();
  ~RingSixNodeLeaves();
  RingSixNodeLeaves(const RingSixNodeLeaves&) = delete;
  RingSixNodeLeaves& operator=(const RingSixNodeLeaves&) = delete;

 private:
  bool before_;
};

}  // namespace quadsplit::detail

namespace quadsplit::detail {

/// resolve_six_node_loop with a small per-thread memory of its last
/// results: a split search that validates a line whose half is a 6-node loop
/// of existing nodes resolves that half, and when the half itself is meshed
/// its patch is found here instead of being searched again. Keyed by the
/// exact points and clearance, so the result is always what
/// resolve_six_node_loop(p, clearance) returns.
const std::optional<SixNodePatch>& resolve_six_node_loop_cached(const std::array<Point, 6>& p, double clearance);

/// resolve_six_node_loop(p, clearance, fixed) from the same memory.
const std::optional<SixNodePatch>& resolve_six_node_loop_cached(const std::array<Point, 6>& p, double clearance,
                                                                const std::array<bool, 6>& fixed);

}  // namespace quadsplit::detail
