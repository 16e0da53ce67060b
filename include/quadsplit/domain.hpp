#pragma once
/// \file domain.hpp
/// The input model: closed boundary loops and open leaders, plain data.

#include <map>
#include <string>
#include <vector>

namespace quadsplit {

/// A 2D point.
struct Point {
  double x = 0.0;
  double y = 0.0;
  friend bool operator==(const Point&, const Point&) = default;
};

/// A closed chain of boundary nodes. Edge k joins nodes[k] and nodes[(k+1) % n]
/// and carries edge_tags[k]. Orientation is free: the mesher normalises it
/// (outer boundaries counter-clockwise, holes clockwise) from the nesting.
/// A last node equal to the first (the loop closed explicitly) is dropped.
struct Loop {
  std::vector<Point> nodes;
  std::vector<int> edge_tags;  ///< one per edge; empty means all 0
};

/// An open chain of nodes inside the domain that mesh edges must follow.
/// An end may coincide (exactly) with a boundary node or another leader's node.
struct Leader {
  std::vector<Point> nodes;
  std::vector<int> edge_tags;  ///< one per edge; empty means all 0
};

/// A point where mesh edges should be about `size` long; the wanted length
/// grows linearly with the distance d from it: size + (growth - 1) * d.
/// Nodes that the mesher places inside the domain (on splitting lines and
/// hole bridges) follow the smallest wanted length of all sources and of the
/// boundary spacing at the line's ends.
struct SizeSource {
  Point at;
  double size = 0.0;
  double growth = 1.2;
};

/// A meshing domain. Nesting decides what each loop bounds: a loop inside an
/// odd number of other loops is a hole. Nodes are identified by exact
/// coordinates, so a leader touches a loop where it shares a node with it.
struct Domain {
  std::vector<Loop> loops;
  std::vector<Leader> leaders;
  /// Optional points inside holes; each must lie in a hole, else it is an error.
  std::vector<Point> hole_points;
  /// Optional local size controls for the interior (see SizeSource).
  std::vector<SizeSource> size_sources;
  /// Optional names for edge tags (tag -> name), passed to the outputs.
  std::map<int, std::string> tag_names;
};

/// Total number of boundary edges (all loops; a repeated closing node is no
/// edge), the quantity that must be even.
std::size_t boundary_edge_count(const Domain& domain);

}  // namespace quadsplit
