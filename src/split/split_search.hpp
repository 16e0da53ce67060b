#pragma once
// Choosing the splitting line of a loop.

#include <optional>

#include "core/work_mesh.hpp"
#include "quadsplit/mesh.hpp"

namespace quadsplit::detail {

/// A chosen split: occurrences a < b of the walk, joined by a straight line
/// with m interior nodes.
struct SplitChoice {
  int a = 0, b = 0;
  int m = 0;
  double cost = 0.0;
};

/// How find_split searches. Fast: loops of more than a few dozen nodes are
/// searched coarse-to-fine (about O(n) cost evaluations for n nodes) before
/// the exhaustive search, which runs only if that finds no valid line.
/// Exhaustive: every pair of nodes (the reference the fast search is
/// compared with in the tests; O(n^2)).
enum class SplitSearchMode { Fast, Exhaustive };

/// The cheapest valid splitting line of a walk (>= 6 nodes) by the weighted
/// cost, or nothing if no pair of nodes can be joined validly. Valid: the
/// line starts into the region at both ends, touches no other edge, and
/// both halves have an even node count >= 4, a 4-node half being a strictly
/// convex quad and a 6-node half resolvable by the case table. A large
/// walk's candidates are scored on up to `threads` threads (0 = every
/// core); the line chosen is the same for every count.
std::optional<SplitChoice> find_split(const Walk& walk, const WorkMesh& work, const CostWeights& weights,
                                      double diagonal, SplitSearchMode mode = SplitSearchMode::Fast,
                                      int threads = 1);

/// Number of interior nodes for a line between occurrences a and b of a walk
/// of n nodes: close to what the end spacings ask for, with the parity that
/// makes both halves even.
int nodes_on_split(const WorkMesh& work, NodeId na, NodeId nb, int a, int b, int n);

}  // namespace quadsplit::detail
