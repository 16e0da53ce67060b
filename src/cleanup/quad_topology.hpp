#pragma once
// Quads with their edge neighbours (twin half-edges) and an undo log: what
// the topological clean-up edits locally and rolls back when a move does
// not pay off.

#include <array>
#include <cstdint>
#include <vector>

#include "core/work_mesh.hpp"
#include "smooth/huge_page_array.hpp"

namespace quadsplit::detail {

/// Half-edge h = 4 q + k is side k of quad q, from quads[q][k] to
/// quads[q][(k+1) % 4]; twin[h] is the same edge in the other quad (-1 on
/// the mesh boundary). Every change goes through set_* so that it can be undone.
class QuadTopology {
 public:
  /// threads > 1 (0: every core) builds a large mesh's tables in that many
  /// ranges; the tables are the same for every thread count.
  explicit QuadTopology(WorkMesh& work, int threads = 1);

  WorkMesh& work;
  HugePageArray<std::int32_t> twin;   ///< 4 per quad
  std::vector<std::uint8_t> dead;      ///< quad removed
  std::vector<std::int32_t> corner;    ///< per node: a half-edge leaving it (-1: unused)
  std::vector<std::int32_t> valence;   ///< quads around each node
  std::vector<std::uint8_t> free;      ///< movable interior node whose topology may change
  /// Quads a node "wants": 4 for a free node; for any other node (fixed, or
  /// on the mesh boundary) the sum of its quad angles over 90 degrees, so a
  /// straight boundary node wants 2, a right-angle corner 1, a 270 degree corner 3.
  std::vector<float> wanted;

  /// Half-edges leaving interior node v, counter-clockwise; false if its star is not closed.
  bool star(NodeId v, std::vector<std::int32_t>& out) const;
  /// Half-edges leaving v in every quad at v, closed star or not (an open
  /// fan is listed counter-clockwise from its first quad).
  void fan(NodeId v, std::vector<std::int32_t>& out) const;
  NodeId from(std::int32_t h) const { return work.quads[h >> 2][h & 3]; }
  NodeId to(std::int32_t h) const { return work.quads[h >> 2][((h & 3) + 1) & 3]; }
  static std::int32_t next(std::int32_t h) { return (h & ~3) | ((h + 1) & 3); }
  static std::int32_t prev(std::int32_t h) { return (h & ~3) | ((h + 3) & 3); }

  void set_corner(std::int32_t q, int k, NodeId v);
  void set_twin(std::int32_t h, std::int32_t t);
  void set_dead(std::int32_t q);
  void set_point(NodeId v, const Point& p);
  void set_valence(NodeId v, std::int32_t val);
  void set_node_corner(NodeId v, std::int32_t h);
  /// For the interior half-edge h (in quad h >> 2, its twin's quad the other):
  /// the twins of the pair's other six sides, in hexagon order from the side
  /// after h (what write_hexagon takes as ext for the pair's hexagon).
  std::array<std::int32_t, 6> pair_outer_twins(std::int32_t h) const;
  /// Rewrites quads qa, qb as the hexagon H cut by its diagonal H[s]-H[s+3]:
  /// qa = H[s..s+3], qb = H[s+3..s+6], side 3 of each being the diagonal;
  /// ext[i] is the twin of the hexagon side H[i]->H[i+1] outside the pair.
  /// Logged like the setters; valences are the caller's.
  void write_hexagon(std::int32_t qa, std::int32_t qb, const std::array<NodeId, 6>& H,
                     const std::array<std::int32_t, 6>& ext, int s);

  std::size_t mark() const { return log_.size(); }
  void undo_to(std::size_t mark);
  void forget() { log_.clear(); }

 private:
  enum class What : std::uint8_t { corner, twin, dead, point, valence, node_corner };
  struct Entry {
    What what;
    std::int32_t index;
    int k;
    double x, y;  // old value (ints in x)
  };
  std::vector<Entry> log_;
};

}  // namespace quadsplit::detail
