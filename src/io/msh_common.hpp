#pragma once
/// \file msh_common.hpp
/// What the Gmsh MSH writers share: bounding boxes, and the curves (one per
/// boundary tag and per leader tag) that carry the line elements.

#include <algorithm>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "quadsplit/mesh.hpp"

namespace quadsplit::detail {

/// Axis-aligned bounding box in the plane.
struct Box {
  double min_x = std::numeric_limits<double>::infinity();
  double min_y = std::numeric_limits<double>::infinity();
  double max_x = -std::numeric_limits<double>::infinity();
  double max_y = -std::numeric_limits<double>::infinity();

  void add(const Point& p) {
    min_x = std::min(min_x, p.x);
    min_y = std::min(min_y, p.y);
    max_x = std::max(max_x, p.x);
    max_y = std::max(max_y, p.y);
  }
  bool empty() const { return min_x > max_x; }
};

/// A curve entity: the mesh edges of one tag, boundary or leader.
struct Curve {
  int entity_tag = 0;  ///< also its physical tag (dimension 1)
  std::string name;
  std::vector<const TaggedEdge*> edges;
  Box box;
};

/// Gmsh reads a physical name up to the next double quote and on one line.
inline std::string physical_name(const std::map<int, std::string>& names, int tag, const char* prefix) {
  const auto it = names.find(tag);
  std::string name = it != names.end() ? it->second : prefix + std::to_string(tag);
  std::replace_if(name.begin(), name.end(), [](char c) { return c == '"' || c == '\n' || c == '\r'; }, '_');
  return name;
}

/// Group edges by tag into curves numbered from `next_tag` in increasing tag order.
inline std::vector<Curve> make_curves(const QuadMesh& mesh, const std::vector<TaggedEdge>& edges,
                               const char* prefix, int& next_tag) {
  std::map<int, Curve> by_tag;
  for (const TaggedEdge& e : edges) {
    Curve& c = by_tag[e.tag];
    c.edges.push_back(&e);
    c.box.add(mesh.nodes[e.a]);
    c.box.add(mesh.nodes[e.b]);
  }
  std::vector<Curve> curves;
  for (auto& [tag, curve] : by_tag) {
    curve.entity_tag = next_tag++;
    curve.name = physical_name(mesh.tag_names, tag, prefix);
    curves.push_back(std::move(curve));
  }
  return curves;
}

/// Boundary curves first (their count in *boundary_count), then leader curves;
/// entity (and physical) tags 1, 2, ... in that order.
inline std::vector<Curve> all_curves(const QuadMesh& mesh, std::size_t* boundary_count) {
  int next_tag = 1;
  std::vector<Curve> curves = make_curves(mesh, mesh.boundary_edges, "boundary_", next_tag);
  *boundary_count = curves.size();
  for (Curve& c : make_curves(mesh, mesh.leader_edges, "leader_", next_tag)) curves.push_back(std::move(c));
  return curves;
}

}  // namespace quadsplit::detail
