// Gmsh MSH 4.1 ASCII writer: one surface entity holding every node and quad,
// one curve entity (and physical curve) per boundary tag and per leader tag.
#include <algorithm>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "io/msh_common.hpp"
#include "io/output_buffer.hpp"
#include "quadsplit/io.hpp"

namespace quadsplit {
namespace {

using detail::Box;
using detail::Curve;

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

void write_nodes(detail::OutputBuffer& out, const QuadMesh& mesh, int threads) {
  const std::size_t n = mesh.nodes.size();
  out << "$Nodes\n";
  if (n == 0) {
    out << "0 0 0 0\n$EndNodes\n";
    return;
  }
  out << "1 " << n << " 1 " << n << "\n2 1 0 " << n << '\n';
  detail::write_items(out, n, threads, [](auto& sink, std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) sink << i + 1 << '\n';
  });
  detail::write_items(out, n, threads, [&mesh](auto& sink, std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) sink << mesh.nodes[i].x << ' ' << mesh.nodes[i].y << " 0\n";
  });
  out << "$EndNodes\n";
}

void write_elements(detail::OutputBuffer& out, const QuadMesh& mesh, const std::vector<Curve>& curves, int threads) {
  const std::size_t quads = mesh.quads.size();
  const std::size_t total = quads + mesh.boundary_edges.size() + mesh.leader_edges.size();
  const std::size_t blocks = curves.size() + (quads > 0 ? 1 : 0);
  out << "$Elements\n" << blocks << ' ' << total << ' ' << (total > 0 ? 1 : 0) << ' ' << total << '\n';
  std::size_t tag = 1;
  if (quads > 0) {
    out << "2 1 3 " << quads << '\n';
    detail::write_items(out, quads, threads, [&mesh](auto& sink, std::size_t b, std::size_t e) {
      for (std::size_t k = b; k < e; ++k) {
        sink << k + 1;  // element tags 1 .. quads
        for (std::int32_t id : mesh.quads[k]) sink << ' ' << id + 1;
        sink << '\n';
      }
    });
    tag += quads;
  }
  for (const Curve& c : curves) {
    out << "1 " << c.entity_tag << " 1 " << c.edges.size() << '\n';
    for (const TaggedEdge* e : c.edges) out << tag++ << ' ' << e->a + 1 << ' ' << e->b + 1 << '\n';
  }
  out << "$EndElements\n";
}

}  // namespace

void write_msh41(const QuadMesh& mesh, std::ostream& stream) { write_msh41(mesh, stream, 1); }

void write_msh41(const QuadMesh& mesh, std::ostream& stream, int threads) {
  std::size_t boundary_curve_count = 0;
  const std::vector<Curve> curves = detail::all_curves(mesh, &boundary_curve_count);

  detail::OutputBuffer out(stream);
  out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  write_physical_names(out, curves);
  write_entities(out, mesh, curves, boundary_curve_count);
  write_nodes(out, mesh, threads);
  write_elements(out, mesh, curves, threads);
  out.finish();
}

}  // namespace quadsplit
