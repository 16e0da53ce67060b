// Legacy VTK writer (ASCII, "DataFile Version 4.2", the classic CELLS layout
// every VTK, ParaView, VisIt and meshio version reads): quads (VTK_QUAD) with
// the .vtu's cell data (scaled Jacobian, minimum and maximum angle, aspect
// ratio; the first as SCALARS, the others as FIELD arrays) and point data (boundary tag of the first boundary edge at a node, -1 if none).
#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "io/output_buffer.hpp"
#include "quadsplit/io.hpp"
#include "quadsplit/quality.hpp"

namespace quadsplit {
namespace {

template <typename Measure>
void cell_scalars(detail::OutputBuffer& out, const QuadMesh& mesh, std::string_view name, Measure measure) {
  out << "SCALARS " << name << " double 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < mesh.quads.size(); ++i) out << static_cast<double>(measure(quad_points(mesh, i))) << '\n';
}

}  // namespace

void write_vtk_legacy(const QuadMesh& mesh, std::ostream& stream) {
  const std::size_t n = mesh.nodes.size();
  const std::size_t q = mesh.quads.size();

  detail::OutputBuffer out(stream);
  out << "# vtk DataFile Version 4.2\nquadsplit mesh: " << n << " nodes, " << q
      << " quads\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS " << n << " double\n";
  for (const Point& p : mesh.nodes) out << p.x << ' ' << p.y << " 0\n";
  out << "CELLS " << q << ' ' << 5 * q << '\n';
  for (const auto& quad : mesh.quads) out << "4 " << quad[0] << ' ' << quad[1] << ' ' << quad[2] << ' ' << quad[3] << '\n';
  out << "CELL_TYPES " << q << '\n';
  for (std::size_t i = 0; i < q; ++i) out << "9\n";
  if (q > 0) {
    out << "CELL_DATA " << q << '\n';
    cell_scalars(out, mesh, "scaled_jacobian", [](const auto& c) { return scaled_jacobian(c); });
    // The other measures as FIELD arrays: VTK's legacy reader skips every
    // SCALARS section after the first unless asked to read them all.
    std::vector<std::array<double, 2>> angles(q);
    for (std::size_t i = 0; i < q; ++i) angles[i] = angle_range_deg(quad_points(mesh, i));
    out << "FIELD FieldData 3\n";
    for (std::size_t k = 0; k < 2; ++k) {
      out << (k == 0 ? "min_angle" : "max_angle") << " 1 " << q << " double\n";
      for (const auto& a : angles) out << a[k] << '\n';
    }
    out << "aspect_ratio 1 " << q << " double\n";
    for (std::size_t i = 0; i < q; ++i) out << aspect_ratio(quad_points(mesh, i)) << '\n';
  }
  if (n > 0) {
    std::vector<std::int32_t> tags(n, -1);
    for (const TaggedEdge& e : mesh.boundary_edges) {
      for (std::int32_t node : {e.a, e.b}) {
        if (tags[node] == -1) tags[node] = static_cast<std::int32_t>(e.tag);
      }
    }
    out << "POINT_DATA " << n << "\nSCALARS boundary_tag int 1\nLOOKUP_TABLE default\n";
    for (std::int32_t tag : tags) out << tag << '\n';
  }
  out.finish();
}

}  // namespace quadsplit
