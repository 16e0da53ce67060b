// Legacy VTK writers ("DataFile Version 4.2", the classic CELLS layout every
// VTK, ParaView, VisIt and meshio version reads), ASCII or BINARY (big-endian,
// as the legacy format requires): quads (VTK_QUAD) with the .vtu's cell data
// (scaled Jacobian, minimum and maximum angle, aspect ratio; the first as
// SCALARS, the others as FIELD arrays) and point data (boundary tag of the
// first boundary edge at a node, -1 if none).
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <vector>

#include "io/output_buffer.hpp"
#include "quadsplit/io.hpp"
#include "quadsplit/quality.hpp"

namespace quadsplit {
namespace {

/// Writes values as text (each followed by its separator) or as big-endian binary.
class Values {
 public:
  Values(detail::OutputBuffer& out, bool binary) : out_(out), binary_(binary) {}

  template <typename T>
  void put(T value, char separator) {
    if (!binary_) {
      out_ << value << separator;
      return;
    }
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    if constexpr (std::endian::native == std::endian::little) {
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
    }
    out_.bytes(bytes, sizeof(T));
  }
  /// Binary data blocks end with a line end before the next keyword.
  void end_block() {
    if (binary_) out_ << '\n';
  }

 private:
  detail::OutputBuffer& out_;
  bool binary_;
};

void write_legacy(const QuadMesh& mesh, std::ostream& stream, bool binary) {
  const std::size_t n = mesh.nodes.size();
  const std::size_t q = mesh.quads.size();

  detail::OutputBuffer out(stream);
  Values v(out, binary);
  out << "# vtk DataFile Version 4.2\nquadsplit mesh: " << n << " nodes, " << q << " quads\n"
      << (binary ? "BINARY" : "ASCII") << "\nDATASET UNSTRUCTURED_GRID\nPOINTS " << n << " double\n";
  for (const Point& p : mesh.nodes) {
    v.put(p.x, ' ');
    v.put(p.y, ' ');
    v.put(0.0, '\n');
  }
  v.end_block();
  out << "CELLS " << q << ' ' << 5 * q << '\n';
  for (const auto& quad : mesh.quads) {
    v.put(std::int32_t{4}, ' ');
    for (std::size_t k = 0; k < 4; ++k) v.put(static_cast<std::int32_t>(quad[k]), k < 3 ? ' ' : '\n');
  }
  v.end_block();
  out << "CELL_TYPES " << q << '\n';
  for (std::size_t i = 0; i < q; ++i) v.put(std::int32_t{9}, '\n');
  v.end_block();
  if (q > 0) {
    out << "CELL_DATA " << q << "\nSCALARS scaled_jacobian double 1\nLOOKUP_TABLE default\n";
    for (std::size_t i = 0; i < q; ++i) v.put(static_cast<double>(scaled_jacobian(quad_points(mesh, i))), '\n');
    v.end_block();
    // The other measures as FIELD arrays: VTK's legacy reader skips every
    // SCALARS section after the first unless asked to read them all.
    std::vector<std::array<double, 2>> angles(q);
    for (std::size_t i = 0; i < q; ++i) angles[i] = angle_range_deg(quad_points(mesh, i));
    out << "FIELD FieldData 3\n";
    for (std::size_t k = 0; k < 2; ++k) {
      out << (k == 0 ? "min_angle" : "max_angle") << " 1 " << q << " double\n";
      for (const auto& a : angles) v.put(a[k], '\n');
      v.end_block();
    }
    out << "aspect_ratio 1 " << q << " double\n";
    for (std::size_t i = 0; i < q; ++i) v.put(static_cast<double>(aspect_ratio(quad_points(mesh, i))), '\n');
    v.end_block();
  }
  if (n > 0) {
    std::vector<std::int32_t> tags(n, -1);
    for (const TaggedEdge& e : mesh.boundary_edges) {
      for (std::int32_t node : {e.a, e.b}) {
        if (tags[node] == -1) tags[node] = static_cast<std::int32_t>(e.tag);
      }
    }
    out << "POINT_DATA " << n << "\nSCALARS boundary_tag int 1\nLOOKUP_TABLE default\n";
    for (std::int32_t tag : tags) v.put(tag, '\n');
    v.end_block();
  }
  out.finish();
}

}  // namespace

void write_vtk_legacy(const QuadMesh& mesh, std::ostream& stream) { write_legacy(mesh, stream, false); }

void write_vtk_legacy_binary(const QuadMesh& mesh, std::ostream& stream) { write_legacy(mesh, stream, true); }

}  // namespace quadsplit
