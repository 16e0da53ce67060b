#pragma once
// The discretized chains of a curve domain, their planar graph, the exact
// validity checks on it and the choice of even edge counts per face.

#include <string>
#include <utility>
#include <vector>

#include "quadsplit/domain.hpp"

namespace quadsplit::detail::json {

/// A loop or leader as nodes and straight edges. Loop edge k joins nodes[k]
/// and nodes[(k + 1) % n] (loops oriented: domain on the left); leader edge k
/// joins nodes[k] and nodes[k + 1].
struct DiscreteChain {
  bool loop = true;
  int index = 0;        ///< in CurveDomain::loops or ::leaders
  std::string pointer;  ///< "/loops/1", "/leaders/0"
  std::vector<Point> nodes;
  std::vector<int> edge_piece;  ///< per edge: piece index in the chain
  std::vector<int> edge_unit;   ///< per edge: the unit (piece interval) it belongs to
};

/// All chains as one graph over distinct node coordinates.
struct DiscreteGraph {
  std::vector<Point> points;
  std::vector<std::pair<int, int>> edges;        ///< loop edges in loop direction
  std::vector<int> edge_chain;                   ///< per edge
  std::vector<int> edge_in_chain;                ///< per edge: its index in the chain
  std::vector<std::vector<int>> chain_vertices;  ///< per chain: its nodes as point indices
  std::vector<int> chain_first_edge;             ///< per chain
};

DiscreteGraph build_discrete_graph(const std::vector<DiscreteChain>& chains);

/// Exact checks: loops simple and apart, holes inside the outer boundary and
/// outside each other, leaders inside the domain, touching loops or each
/// other only at their ends, no crossing or overlapping edges. chains[0] is
/// the outer loop, then the holes, then the leaders. Throws InputError whose
/// where() is a JSON pointer.
void check_discrete_geometry(const std::vector<DiscreteChain>& chains, const DiscreteGraph& graph);

/// A piece interval whose edge count is a unit of the parity choice.
struct Unit {
  bool fixed = false;   ///< its piece has a fixed node count
  double wanted = 1.0;  ///< real-valued edge count its sizes ask for
  int count = 1;        ///< edges now
  int next = -1;        ///< fixed piece: its following unit (an edge may move between them)
  int min_count = 1;    ///< fewest edges it may have
};

/// Changes the counts of units so that every face of the domain (the walks
/// of loop and leader edges around it, leader edges on both sides, holes
/// inside it included) has an even edge count: a free unit may gain or lose
/// an edge, and an edge may move between neighbouring units of a fixed piece
/// (keeping its total), wherever that harms the spacing least. Throws
/// InputError naming the chains and counts when no such change can fix a face.
void make_faces_even(const std::vector<DiscreteChain>& chains, const DiscreteGraph& graph, std::vector<Unit>& units);

/// A measured value (a gap, a tolerance, a crossing point) to 6 digits.
std::string approx(double value);
std::string approx_point(const Point& p);

}  // namespace quadsplit::detail::json
