// Gmsh MSH 2.2 ASCII writer, for readers that predate MSH 4 (older FEniCS
// tools, deal.II's GridIn, many converters). Every element carries two tags:
// its physical group and its elementary entity, numbered as in the MSH 4.1
// writer: surface 1 "domain" for the quads, curve k per boundary or leader tag.
#include <cstdint>
#include <vector>

#include "io/msh_common.hpp"
#include "io/output_buffer.hpp"
#include "quadsplit/io.hpp"

namespace quadsplit {

void write_msh22(const QuadMesh& mesh, std::ostream& stream) { write_msh22(mesh, stream, 1); }

void write_msh22(const QuadMesh& mesh, std::ostream& stream, int threads) {
  std::size_t boundary_curve_count = 0;
  const std::vector<detail::Curve> curves = detail::all_curves(mesh, &boundary_curve_count);

  detail::OutputBuffer out(stream);
  out << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";
  out << "$PhysicalNames\n" << curves.size() + 1 << '\n';
  for (const detail::Curve& c : curves) out << "1 " << c.entity_tag << " \"" << c.name << "\"\n";
  out << "2 1 \"domain\"\n$EndPhysicalNames\n";

  out << "$Nodes\n" << mesh.nodes.size() << '\n';
  detail::write_items(out, mesh.nodes.size(), threads, [&mesh](auto& sink, std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) sink << i + 1 << ' ' << mesh.nodes[i].x << ' ' << mesh.nodes[i].y << " 0\n";
  });
  out << "$EndNodes\n";

  const std::size_t total = mesh.quads.size() + mesh.boundary_edges.size() + mesh.leader_edges.size();
  out << "$Elements\n" << total << '\n';
  std::size_t tag = 1;
  detail::write_items(out, mesh.quads.size(), threads, [&mesh](auto& sink, std::size_t b, std::size_t e) {
    for (std::size_t k = b; k < e; ++k) {
      sink << k + 1 << " 3 2 1 1";  // element tags 1 .. quads
      for (std::int32_t id : mesh.quads[k]) sink << ' ' << id + 1;
      sink << '\n';
    }
  });
  tag += mesh.quads.size();
  for (const detail::Curve& c : curves) {
    for (const TaggedEdge* e : c.edges) {
      out << tag++ << " 1 2 " << c.entity_tag << ' ' << c.entity_tag << ' ' << e->a + 1 << ' ' << e->b + 1 << '\n';
    }
  }
  out << "$EndElements\n";
  out.finish();
}

}  // namespace quadsplit
