// Gmsh MSH 4.1 binary writer: the ASCII writer's entities, nodes and elements
// with the numbers in the machine's byte order ("4.1 1 8" and the integer 1
// after it let Gmsh detect the order). Section markers and $PhysicalNames stay text.
// Types as the format defines them: int is 4 bytes, size_t 8 (the "8" of the header).
#include <cstdint>
#include <string>
#include <vector>

#include "io/msh_common.hpp"
#include "io/output_buffer.hpp"
#include "quadsplit/io.hpp"

namespace quadsplit {
namespace {

using detail::Box;
using detail::Curve;
using detail::OutputBuffer;

void put_int(OutputBuffer& out, std::int64_t value) { out.raw(static_cast<std::int32_t>(value)); }
void put_size(OutputBuffer& out, std::uint64_t value) { out.raw(value); }

void put_box(OutputBuffer& out, const Box& box) {
  const bool empty = box.empty();
  for (double v : {empty ? 0.0 : box.min_x, empty ? 0.0 : box.min_y, 0.0, empty ? 0.0 : box.max_x,
                   empty ? 0.0 : box.max_y, 0.0}) {
    out.raw(v);
  }
}

void write_physical_names(OutputBuffer& out, const std::vector<Curve>& curves) {
  out << "$PhysicalNames\n" << curves.size() + 1 << '\n';
  for (const Curve& c : curves) out << "1 " << c.entity_tag << " \"" << c.name << "\"\n";
  out << "2 1 \"domain\"\n$EndPhysicalNames\n";
}

void write_entities(OutputBuffer& out, const QuadMesh& mesh, const std::vector<Curve>& curves,
                    std::size_t boundary_curve_count) {
  out << "$Entities\n";
  put_size(out, 0);
  put_size(out, curves.size());
  put_size(out, 1);
  put_size(out, 0);
  for (const Curve& c : curves) {
    put_int(out, c.entity_tag);
    put_box(out, c.box);
    put_size(out, 1);
    put_int(out, c.entity_tag);
    put_size(out, 0);  // no bounding points
  }
  Box all;
  for (const Point& p : mesh.nodes) all.add(p);
  put_int(out, 1);
  put_box(out, all);
  put_size(out, 1);
  put_int(out, 1);
  put_size(out, boundary_curve_count);
  for (std::size_t i = 0; i < boundary_curve_count; ++i) put_int(out, curves[i].entity_tag);
  out << "\n$EndEntities\n";
}

void write_nodes(OutputBuffer& out, const QuadMesh& mesh) {
  const std::uint64_t n = mesh.nodes.size();
  out << "$Nodes\n";
  put_size(out, n == 0 ? 0 : 1);
  put_size(out, n);
  put_size(out, n == 0 ? 0 : 1);
  put_size(out, n);
  if (n > 0) {
    put_int(out, 2);
    put_int(out, 1);
    put_int(out, 0);
    put_size(out, n);
    for (std::uint64_t i = 1; i <= n; ++i) put_size(out, i);
    for (const Point& p : mesh.nodes) {
      out.raw(p.x);
      out.raw(p.y);
      out.raw(0.0);
    }
  }
  out << "\n$EndNodes\n";
}

void write_elements(OutputBuffer& out, const QuadMesh& mesh, const std::vector<Curve>& curves) {
  const std::uint64_t quads = mesh.quads.size();
  const std::uint64_t total = quads + mesh.boundary_edges.size() + mesh.leader_edges.size();
  out << "$Elements\n";
  put_size(out, curves.size() + (quads > 0 ? 1 : 0));
  put_size(out, total);
  put_size(out, total > 0 ? 1 : 0);
  put_size(out, total);
  std::uint64_t tag = 1;
  if (quads > 0) {
    put_int(out, 2);
    put_int(out, 1);
    put_int(out, 3);
    put_size(out, quads);
    for (const auto& q : mesh.quads) {
      put_size(out, tag++);
      for (std::int32_t id : q) put_size(out, static_cast<std::uint64_t>(id) + 1);
    }
  }
  for (const Curve& c : curves) {
    put_int(out, 1);
    put_int(out, c.entity_tag);
    put_int(out, 1);
    put_size(out, c.edges.size());
    for (const TaggedEdge* e : c.edges) {
      put_size(out, tag++);
      put_size(out, static_cast<std::uint64_t>(e->a) + 1);
      put_size(out, static_cast<std::uint64_t>(e->b) + 1);
    }
  }
  out << "\n$EndElements\n";
}

}  // namespace

void write_msh41_binary(const QuadMesh& mesh, std::ostream& stream) {
  std::size_t boundary_curve_count = 0;
  const std::vector<Curve> curves = detail::all_curves(mesh, &boundary_curve_count);

  OutputBuffer out(stream);
  out << "$MeshFormat\n4.1 1 8\n";
  put_int(out, 1);
  out << "\n$EndMeshFormat\n";
  write_physical_names(out, curves);
  write_entities(out, mesh, curves, boundary_curve_count);
  write_nodes(out, mesh);
  write_elements(out, mesh, curves);
  out.finish();
}

}  // namespace quadsplit
