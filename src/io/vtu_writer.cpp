// VTK XML UnstructuredGrid (.vtu) writers: quads (VTK_QUAD) with per-cell
// quality and per-point boundary tags, UInt64 size headers, machine byte order.
//
// write_vtu (the default): every array is raw binary in <AppendedData
// encoding="raw">, after the XML. The arrays are laid out in the *reverse* of
// their order in the XML (the last DataArray, "types", at offset 0). meshio
// (5.x to 7.x) reads raw appended data by re-encoding it as base64 array by
// array in offset order and rewriting each DataArray's offset attribute in
// place, looking the next one up by its raw offset; with the XML order, a
// rewritten base64 offset can equal a later raw offset (it does for the
// two-quad mesh: 1367 of the 299^2 meshes of up to 299 nodes and quads) and
// meshio then reads the wrong array. In reverse order every array still to be
// looked up comes before the rewritten ones in the XML, so the first match is
// always the right one. VTK and our reader seek by offset and do not care.
//
// write_vtu_inline: the same arrays inline, base64 (a pure-text XML file).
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

/// The arrays of the file, in XML order.
enum class Array { BoundaryTag, ScaledJacobian, MinAngle, MaxAngle, AspectRatio, Points, Connectivity, Offsets, Types };
constexpr std::size_t array_count = 9;

struct ArraySpec {
  Array id;
  std::string_view type;
  std::string_view name;
  int components;
  std::uint64_t bytes;  ///< payload, without the size header
};

/// What the arrays are made of, computed once.
struct VtuData {
  const QuadMesh& mesh;
  std::vector<std::int32_t> boundary_tags;
  std::vector<std::array<double, 2>> angles;  ///< min and max angle per quad, from one computation

  explicit VtuData(const QuadMesh& m) : mesh(m), boundary_tags(m.nodes.size(), -1), angles(m.quads.size()) {
    // Boundary tag per node: the tag of the first boundary edge touching it, -1 if none.
    for (const TaggedEdge& e : mesh.boundary_edges) {
      for (std::int32_t node : {e.a, e.b}) {
        if (boundary_tags[node] == -1) boundary_tags[node] = static_cast<std::int32_t>(e.tag);
      }
    }
    for (std::size_t i = 0; i < mesh.quads.size(); ++i) angles[i] = angle_range_deg(quad_points(mesh, i));
  }

  std::array<ArraySpec, array_count> specs() const {
    const std::uint64_t n = mesh.nodes.size();
    const std::uint64_t q = mesh.quads.size();
    return {{{Array::BoundaryTag, "Int32", "boundary_tag", 1, 4 * n},
             {Array::ScaledJacobian, "Float64", "scaled_jacobian", 1, 8 * q},
             {Array::MinAngle, "Float64", "min_angle", 1, 8 * q},
             {Array::MaxAngle, "Float64", "max_angle", 1, 8 * q},
             {Array::AspectRatio, "Float64", "aspect_ratio", 1, 8 * q},
             {Array::Points, "Float64", "Points", 3, 24 * n},
             {Array::Connectivity, "Int64", "connectivity", 1, 32 * q},
             {Array::Offsets, "Int64", "offsets", 1, 8 * q},
             {Array::Types, "UInt8", "types", 1, q}}};
  }

  /// Writes the size header and the values of one array into `sink` (anything with raw(value)).
  template <typename Sink>
  void fill(const ArraySpec& spec, Sink& sink) const {
    sink.raw(spec.bytes);
    const std::size_t q = mesh.quads.size();
    switch (spec.id) {
      case Array::BoundaryTag:
        for (std::int32_t tag : boundary_tags) sink.raw(tag);
        return;
      case Array::ScaledJacobian:
        for (std::size_t i = 0; i < q; ++i) sink.raw(static_cast<double>(scaled_jacobian(quad_points(mesh, i))));
        return;
      case Array::MinAngle:
        for (const auto& a : angles) sink.raw(a[0]);
        return;
      case Array::MaxAngle:
        for (const auto& a : angles) sink.raw(a[1]);
        return;
      case Array::AspectRatio:
        for (std::size_t i = 0; i < q; ++i) sink.raw(static_cast<double>(aspect_ratio(quad_points(mesh, i))));
        return;
      case Array::Points:
        for (const Point& p : mesh.nodes) {
          sink.raw(p.x);
          sink.raw(p.y);
          sink.raw(0.0);
        }
        return;
      case Array::Connectivity:
        for (const auto& quad : mesh.quads) {
          for (std::int32_t id : quad) sink.raw(static_cast<std::int64_t>(id));
        }
        return;
      case Array::Offsets:
        for (std::uint64_t i = 1; i <= q; ++i) sink.raw(static_cast<std::int64_t>(4 * i));
        return;
      case Array::Types:
        for (std::size_t i = 0; i < q; ++i) sink.raw(vtk_quad);
        return;
    }
  }
};

/// Writes the XML from <VTKFile> to </Piece>; `array(spec)` writes each DataArray element.
template <typename WriteArray>
void write_xml(detail::OutputBuffer& out, const VtuData& data, WriteArray array) {
  const auto specs = data.specs();
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\""
      << (std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian")
      << "\" header_type=\"UInt64\">\n  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"" << data.mesh.nodes.size()
      << "\" NumberOfCells=\"" << data.mesh.quads.size() << "\">\n";
  out << "      <PointData Scalars=\"boundary_tag\">\n";
  array(specs[0]);
  out << "      </PointData>\n      <CellData Scalars=\"scaled_jacobian\">\n";
  for (std::size_t i = 1; i <= 4; ++i) array(specs[i]);
  out << "      </CellData>\n      <Points>\n";
  array(specs[5]);
  out << "      </Points>\n      <Cells>\n";
  for (std::size_t i = 6; i < array_count; ++i) array(specs[i]);
  out << "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n";
}

void open_data_array(detail::OutputBuffer& out, const ArraySpec& spec) {
  out << "        <DataArray type=\"" << spec.type << "\" Name=\"" << spec.name << '"';
  if (spec.components > 1) out << " NumberOfComponents=\"" << spec.components << '"';
}

/// Raw bytes straight into the buffer.
struct RawSink {
  detail::OutputBuffer& out;
  template <typename T>
  void raw(const T& value) {
    out.raw(value);
  }
};

}  // namespace

void write_vtu(const QuadMesh& mesh, std::ostream& stream) {
  const VtuData data(mesh);
  const auto specs = data.specs();
  // Offsets in reverse XML order (see the file comment).
  std::array<std::uint64_t, array_count> offset{};
  std::uint64_t at = 0;
  for (std::size_t i = array_count; i-- > 0;) {
    offset[i] = at;
    at += sizeof(std::uint64_t) + specs[i].bytes;
  }
  detail::OutputBuffer out(stream);
  write_xml(out, data, [&](const ArraySpec& spec) {
    open_data_array(out, spec);
    out << " format=\"appended\" offset=\"" << offset[static_cast<std::size_t>(spec.id)] << "\"/>\n";
  });
  // meshio takes the data as the bytes between the '_' and the last line end
  // before </AppendedData>, so a line end must follow the data.
  out << "  <AppendedData encoding=\"raw\">\n   _";
  RawSink sink{out};
  for (std::size_t i = array_count; i-- > 0;) data.fill(specs[i], sink);
  out << "\n  </AppendedData>\n</VTKFile>\n";
  out.finish();
}

void write_vtu_inline(const QuadMesh& mesh, std::ostream& stream) {
  const VtuData data(mesh);
  detail::OutputBuffer out(stream);
  write_xml(out, data, [&](const ArraySpec& spec) {
    open_data_array(out, spec);
    out << " format=\"binary\">\n          ";
    Base64 base64(out);
    data.fill(spec, base64);
    base64.finish();
    out << "\n        </DataArray>\n";
  });
  out << "</VTKFile>\n";
  out.finish();
}

}  // namespace quadsplit
