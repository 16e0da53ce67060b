// VTK XML UnstructuredGrid (.vtu) writer: quads (VTK_QUAD) with per-cell quality
// and per-point boundary tags. Arrays are inline binary: base64 of a UInt64 byte
// count followed by the data. (Raw appended data was tried first: meshio 5.0
// mixes up arrays when a rewritten base64 offset equals a later raw offset.)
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

constexpr std::uint8_t vtk_quad = 9;

/// Streams bytes as base64 into an OutputBuffer, encoding 1024 groups at a time.
class Base64 {
 public:
  explicit Base64(detail::OutputBuffer& out) : out_(out) {}
  Base64(const Base64&) = delete;
  Base64& operator=(const Base64&) = delete;

  template <typename T>
  void raw(const T& value) {
    if (pending_ + sizeof value > chunk_.size()) encode_groups();
    std::memcpy(chunk_.data() + pending_, &value, sizeof value);
    pending_ += sizeof value;
  }
  /// Write everything pending, the last partial group with '=' padding.
  void finish() {
    encode_groups();
    if (pending_ == 0) return;
    const std::size_t chars = pending_ + 1;
    for (std::size_t i = pending_; i < 3; ++i) chunk_[i] = 0;
    char text[4];
    encode(chunk_.data(), text);
    out_.bytes(text, chars);
    for (std::size_t i = chars; i < 4; ++i) out_ << '=';
    pending_ = 0;
  }

 private:
  static void encode(const unsigned char* group, char* text) {
    static constexpr char alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const unsigned bits = (unsigned{group[0]} << 16) | (unsigned{group[1]} << 8) | group[2];
    text[0] = alphabet[bits >> 18];
    text[1] = alphabet[(bits >> 12) & 63u];
    text[2] = alphabet[(bits >> 6) & 63u];
    text[3] = alphabet[bits & 63u];
  }
  /// Encodes the whole groups pending; keeps the 0-2 bytes left over.
  void encode_groups() {
    const std::size_t groups = pending_ / 3;
    std::array<char, 4 * chunk_groups> text;
    for (std::size_t g = 0; g < groups; ++g) encode(chunk_.data() + 3 * g, text.data() + 4 * g);
    out_.bytes(text.data(), 4 * groups);
    const std::size_t rest = pending_ - 3 * groups;
    std::memmove(chunk_.data(), chunk_.data() + 3 * groups, rest);
    pending_ = rest;
  }

  static constexpr std::size_t chunk_groups = 1024;
  detail::OutputBuffer& out_;
  std::array<unsigned char, 3 * chunk_groups> chunk_{};
  std::size_t pending_ = 0;
};

/// Writes one DataArray element: `fill(base64)` must write exactly `values` items of `item_bytes`.
template <typename Fill>
void data_array(detail::OutputBuffer& out, std::string_view type, std::string_view name, int components,
                std::uint64_t values, std::uint64_t item_bytes, Fill fill) {
  out << "        <DataArray type=\"" << type << "\" Name=\"" << name << '"';
  if (components > 1) out << " NumberOfComponents=\"" << components << '"';
  out << " format=\"binary\">\n          ";
  Base64 base64(out);
  base64.raw(static_cast<std::uint64_t>(values * item_bytes));
  fill(base64);
  base64.finish();
  out << "\n        </DataArray>\n";
}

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

/// One per-quad Float64 array computed by `measure` from the quad's corners.
template <typename Measure>
void cell_measure(detail::OutputBuffer& out, const QuadMesh& mesh, std::string_view name, Measure measure) {
  data_array(out, "Float64", name, 1, mesh.quads.size(), 8, [&](Base64& b) {
    for (std::size_t i = 0; i < mesh.quads.size(); ++i) b.raw(static_cast<double>(measure(quad_points(mesh, i))));
  });
}

}  // namespace

void write_vtu(const QuadMesh& mesh, std::ostream& stream) {
  const std::uint64_t n = mesh.nodes.size();
  const std::uint64_t q = mesh.quads.size();

  detail::OutputBuffer out(stream);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\""
      << (std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian")
      << "\" header_type=\"UInt64\">\n  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"" << n
      << "\" NumberOfCells=\"" << q << "\">\n";

  out << "      <PointData Scalars=\"boundary_tag\">\n";
  data_array(out, "Int32", "boundary_tag", 1, n, 4, [&](Base64& b) {
    for (std::int32_t tag : node_boundary_tags(mesh)) b.raw(tag);
  });
  out << "      </PointData>\n      <CellData Scalars=\"scaled_jacobian\">\n";
  cell_measure(out, mesh, "scaled_jacobian", [](const auto& c) { return scaled_jacobian(c); });
  // Both angle arrays from one computation per quad.
  std::vector<std::array<double, 2>> angles(mesh.quads.size());
  for (std::size_t i = 0; i < mesh.quads.size(); ++i) angles[i] = angle_range_deg(quad_points(mesh, i));
  data_array(out, "Float64", "min_angle", 1, q, 8, [&](Base64& b) {
    for (const auto& a : angles) b.raw(a[0]);
  });
  data_array(out, "Float64", "max_angle", 1, q, 8, [&](Base64& b) {
    for (const auto& a : angles) b.raw(a[1]);
  });
  cell_measure(out, mesh, "aspect_ratio", [](const auto& c) { return aspect_ratio(c); });
  out << "      </CellData>\n      <Points>\n";
  data_array(out, "Float64", "Points", 3, 3 * n, 8, [&](Base64& b) {
    for (const Point& p : mesh.nodes) {
      b.raw(p.x);
      b.raw(p.y);
      b.raw(0.0);
    }
  });
  out << "      </Points>\n      <Cells>\n";
  data_array(out, "Int64", "connectivity", 1, 4 * q, 8, [&](Base64& b) {
    for (const auto& quad : mesh.quads) {
      for (std::int32_t id : quad) b.raw(static_cast<std::int64_t>(id));
    }
  });
  data_array(out, "Int64", "offsets", 1, q, 8, [&](Base64& b) {
    for (std::uint64_t i = 1; i <= q; ++i) b.raw(static_cast<std::int64_t>(4 * i));
  });
  data_array(out, "UInt8", "types", 1, q, 1, [&](Base64& b) {
    for (std::uint64_t i = 0; i < q; ++i) b.raw(vtk_quad);
  });
  out << "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  out.finish();
}

}  // namespace quadsplit
