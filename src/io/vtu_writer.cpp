// VTK XML UnstructuredGrid (.vtu) writer: quads (VTK_QUAD) with per-cell quality
// and per-point boundary tags, all arrays appended as raw binary (UInt64 headers).
#include <array>
#include <bit>
#include <cstdint>
#include <string_view>
#include <vector>

#include "io/output_buffer.hpp"
#include "quadsplit/io.hpp"
#include "quadsplit/quality.hpp"

namespace quadsplit {
namespace {

constexpr std::uint8_t vtk_quad = 9;

/// One appended array: its XML declaration and its payload size in bytes.
struct ArrayInfo {
  std::string_view type;
  std::string_view name;
  int components;
  std::uint64_t bytes;
};

/// Boundary tag per node: the tag of the first boundary edge touching it, -1 if none.
std::vector<std::int32_t> node_boundary_tags(const QuadMesh& mesh) {
  std::vector<std::int32_t> tags(mesh.nodes.size(), -1);
  for (const TaggedEdge& e : mesh.boundary_edges) {
    for (std::int32_t node : {e.a, e.b}) {
      if (tags[node] == -1) tags[node] = static_cast<std::int32_t>(e.tag);
    }
  }
  return tags;
}

/// Writes the DataArray declarations, tracking each array's appended offset.
class Declarations {
 public:
  explicit Declarations(detail::OutputBuffer& out) : out_(out) {}
  void declare(const ArrayInfo& a) {
    out_ << "        <DataArray type=\"" << a.type << "\" Name=\"" << a.name << '"';
    if (a.components > 1) out_ << " NumberOfComponents=\"" << a.components << '"';
    out_ << " format=\"appended\" offset=\"" << offset_ << "\"/>\n";
    offset_ += sizeof(std::uint64_t) + a.bytes;
  }

 private:
  detail::OutputBuffer& out_;
  std::uint64_t offset_ = 0;
};

/// Appends one per-quad Float64 array computed by `measure` from the quad's corners.
template <typename Measure>
void append_cell_measure(detail::OutputBuffer& out, const QuadMesh& mesh, Measure measure) {
  out.raw(static_cast<std::uint64_t>(mesh.quads.size() * sizeof(double)));
  for (std::size_t i = 0; i < mesh.quads.size(); ++i) out.raw(static_cast<double>(measure(quad_points(mesh, i))));
}

}  // namespace

void write_vtu(const QuadMesh& mesh, std::ostream& stream) {
  const std::uint64_t n = mesh.nodes.size();
  const std::uint64_t q = mesh.quads.size();
  const ArrayInfo boundary_tag{"Int32", "boundary_tag", 1, n * 4};
  const std::array<ArrayInfo, 4> cell_arrays{{{"Float64", "scaled_jacobian", 1, q * 8},
                                              {"Float64", "min_angle", 1, q * 8},
                                              {"Float64", "max_angle", 1, q * 8},
                                              {"Float64", "aspect_ratio", 1, q * 8}}};
  const ArrayInfo points{"Float64", "Points", 3, n * 24};
  const ArrayInfo connectivity{"Int64", "connectivity", 1, q * 32};
  const ArrayInfo offsets{"Int64", "offsets", 1, q * 8};
  const ArrayInfo types{"UInt8", "types", 1, q};

  detail::OutputBuffer out(stream);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\""
      << (std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian")
      << "\" header_type=\"UInt64\">\n  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"" << n
      << "\" NumberOfCells=\"" << q << "\">\n";
  Declarations decl(out);
  out << "      <PointData Scalars=\"boundary_tag\">\n";
  decl.declare(boundary_tag);
  out << "      </PointData>\n      <CellData Scalars=\"scaled_jacobian\">\n";
  for (const ArrayInfo& a : cell_arrays) decl.declare(a);
  out << "      </CellData>\n      <Points>\n";
  decl.declare(points);
  out << "      </Points>\n      <Cells>\n";
  decl.declare(connectivity);
  decl.declare(offsets);
  decl.declare(types);
  out << "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n  <AppendedData encoding=\"raw\">\n   _";

  out.raw(boundary_tag.bytes);
  for (std::int32_t tag : node_boundary_tags(mesh)) out.raw(tag);
  append_cell_measure(out, mesh, [](const auto& c) { return scaled_jacobian(c); });
  append_cell_measure(out, mesh, [](const auto& c) { return angle_range_deg(c)[0]; });
  append_cell_measure(out, mesh, [](const auto& c) { return angle_range_deg(c)[1]; });
  append_cell_measure(out, mesh, [](const auto& c) { return aspect_ratio(c); });
  out.raw(points.bytes);
  for (const Point& p : mesh.nodes) {
    out.raw(p.x);
    out.raw(p.y);
    out.raw(0.0);
  }
  out.raw(connectivity.bytes);
  for (const auto& quad : mesh.quads) {
    for (std::int32_t id : quad) out.raw(static_cast<std::int64_t>(id));
  }
  out.raw(offsets.bytes);
  for (std::int64_t end = 4; end <= static_cast<std::int64_t>(4 * q); end += 4) out.raw(end);
  out.raw(types.bytes);
  for (std::uint64_t i = 0; i < q; ++i) out.raw(vtk_quad);
  out << "\n  </AppendedData>\n</VTKFile>\n";
  out.finish();
}

}  // namespace quadsplit
