// Gmsh MSH 4.1 ASCII writer: one surface entity holding every node and quad,
// one curve entity (and physical curve) per boundary tag and per leader tag.
#include <algorithm>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "io/output_buffer.hpp"
#include "quadsplit/io.hpp"

namespace quadsplit {
namespace {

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
std::string physical_name(const std::map<int, std::string>& names, int tag, const char* prefix) {
  const auto it = names.find(tag);
  std::string name = it != names.end() ? it->second : prefix + std::to_string(tag);
  std::replace_if(name.begin(), name.end(), [](char c) { return c == '"' || c == '\n' || c == '\r'; }, '_');
  return name;
}

/// Group edges by tag into curves numbered from `next_tag` in increasing tag order.
std::vector<Curve> make_curves(const QuadMesh& mesh, const std::vector<TaggedEdge>& edges,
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

void write_box(detail::OutputBuffer& out, const Box& box) {
  if (box.empty()) {
    out << "0 0 0 0 0 0";
    return;
  }
  out << box.min_x << ' ' << box.min_y << " 0 " << box.max_x << ' ' << box.max_y << " 0";
}

void write_physical_names(detail::OutputBuffer& out, const std::vector<Curve>& curves) {
  out << "$PhysicalNames\n" << curves.size() + 1 << '\n';
  for (const Curve& c : curves) out << "1 " << c.entity_tag << " \"" << c.name << "\"\n";
  out << "2 1 \"domain\"\n$EndPhysicalNames\n";
}

void write_entities(detail::OutputBuffer& out, const QuadMesh& mesh, const std::vector<Curve>& curves,
                    std::size_t boundary_curve_count) {
  out << "$Entities\n0 " << curves.size() << " 1 0\n";
  for (const Curve& c : curves) {
    out << c.entity_tag << ' ';
    write_box(out, c.box);
    out << " 1 " << c.entity_tag << " 0\n";
  }
  Box all;
  for (const Point& p : mesh.nodes) all.add(p);
  out << "1 ";
  write_box(out, all);
  out << " 1 1 " << boundary_curve_count;
  for (std::size_t i = 0; i < boundary_curve_count; ++i) out << ' ' << curves[i].entity_tag;
  out << "\n$EndEntities\n";
}

void write_nodes(detail::OutputBuffer& out, const QuadMesh& mesh) {
  const std::size_t n = mesh.nodes.size();
  out << "$Nodes\n";
  if (n == 0) {
    out << "0 0 0 0\n$EndNodes\n";
    return;
  }
  out << "1 " << n << " 1 " << n << "\n2 1 0 " << n << '\n';
  for (std::size_t i = 1; i <= n; ++i) out << i << '\n';
  for (const Point& p : mesh.nodes) out << p.x << ' ' << p.y << " 0\n";
  out << "$EndNodes\n";
}

void write_elements(detail::OutputBuffer& out, const QuadMesh& mesh, const std::vector<Curve>& curves) {
  const std::size_t quads = mesh.quads.size();
  const std::size_t total = quads + mesh.boundary_edges.size() + mesh.leader_edges.size();
  const std::size_t blocks = curves.size() + (quads > 0 ? 1 : 0);
  out << "$Elements\n" << blocks << ' ' << total << ' ' << (total > 0 ? 1 : 0) << ' ' << total << '\n';
  std::size_t tag = 1;
  if (quads > 0) {
    out << "2 1 3 " << quads << '\n';
    for (const auto& q : mesh.quads) {
      out << tag++;
      for (std::int32_t id : q) out << ' ' << id + 1;
      out << '\n';
    }
  }
  for (const Curve& c : curves) {
    out << "1 " << c.entity_tag << " 1 " << c.edges.size() << '\n';
    for (const TaggedEdge* e : c.edges) out << tag++ << ' ' << e->a + 1 << ' ' << e->b + 1 << '\n';
  }
  out << "$EndElements\n";
}

}  // namespace

void write_msh41(const QuadMesh& mesh, std::ostream& stream) {
  int next_curve_tag = 1;
  std::vector<Curve> curves = make_curves(mesh, mesh.boundary_edges, "boundary_", next_curve_tag);
  const std::size_t boundary_curve_count = curves.size();
  for (Curve& c : make_curves(mesh, mesh.leader_edges, "leader_", next_curve_tag)) curves.push_back(std::move(c));

  detail::OutputBuffer out(stream);
  out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  write_physical_names(out, curves);
  write_entities(out, mesh, curves, boundary_curve_count);
  write_nodes(out, mesh);
  write_elements(out, mesh, curves);
  out.finish();
}

}  // namespace quadsplit
