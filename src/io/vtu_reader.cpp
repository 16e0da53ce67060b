// VTK XML UnstructuredGrid (.vtu) reader for quad meshes, uncompressed or
// zlib-compressed (VTK's and meshio's default): DataArrays in ascii, inline
// binary (base64, UInt32 or UInt64 headers, header and data encoded together
// or apart) or appended (raw or base64).
// Reads Points, Cells (connectivity, offsets, types); VTK_QUAD (9) cells are
// kept, other 2D and 3D cells counted, vertices, lines and poly-lines skipped.
#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <zlib.h>

#include "io/mesh_read_common.hpp"

namespace quadsplit::detail::reading {
namespace {

/// Value of attribute `name` in the tag text `tag` ("<DataArray ... >"), if any.
std::optional<std::string_view> attribute(std::string_view tag, std::string_view name) {
  for (std::size_t at = tag.find(name); at != std::string_view::npos; at = tag.find(name, at + 1)) {
    if (at == 0 || !Scanner::is_space(tag[at - 1])) continue;
    std::size_t p = at + name.size();
    while (p < tag.size() && Scanner::is_space(tag[p])) ++p;
    if (p >= tag.size() || tag[p] != '=') continue;
    ++p;
    while (p < tag.size() && Scanner::is_space(tag[p])) ++p;
    if (p >= tag.size() || (tag[p] != '"' && tag[p] != '\'')) continue;
    const char quote = tag[p];
    const auto end = tag.find(quote, p + 1);
    if (end == std::string_view::npos) return std::nullopt;
    return tag.substr(p + 1, end - p - 1);
  }
  return std::nullopt;
}

/// Base64 decoding that skips white space and restarts after '=' padding, so
/// separately encoded blocks decode into one byte sequence.
std::vector<unsigned char> base64_decode(std::string_view text, const Scanner& s) {
  std::vector<unsigned char> out;
  out.reserve(text.size() / 4 * 3);
  unsigned bits = 0;
  int have = 0;
  for (const char c : text) {
    int v;
    if (c >= 'A' && c <= 'Z') v = c - 'A';
    else if (c >= 'a' && c <= 'z') v = c - 'a' + 26;
    else if (c >= '0' && c <= '9') v = c - '0' + 52;
    else if (c == '+') v = 62;
    else if (c == '/') v = 63;
    else if (c == '=') {
      // Flush the partial group: 2 chars -> 1 byte, 3 chars -> 2 bytes.
      if (have == 2) out.push_back(static_cast<unsigned char>(bits >> 4));
      if (have == 3) {
        out.push_back(static_cast<unsigned char>(bits >> 10));
        out.push_back(static_cast<unsigned char>((bits >> 2) & 0xff));
      }
      bits = 0;
      have = 0;
      continue;
    } else if (Scanner::is_space(c)) {
      continue;
    } else {
      s.fail("invalid base64 data");
    }
    bits = (bits << 6) | static_cast<unsigned>(v);
    if (++have == 4) {
      out.push_back(static_cast<unsigned char>(bits >> 16));
      out.push_back(static_cast<unsigned char>((bits >> 8) & 0xff));
      out.push_back(static_cast<unsigned char>(bits & 0xff));
      bits = 0;
      have = 0;
    }
  }
  if (have != 0) s.fail("truncated base64 data");
  return out;
}

struct VtuFile {
  explicit VtuFile(Scanner& scanner) : s(scanner) {}
  Scanner& s;
  bool swap = false;
  std::size_t header_bytes = 4;
  std::string_view appended;  ///< bytes after the '_' of <AppendedData>
  bool appended_base64 = false;
  bool zlib = false;  ///< compressor="vtkZLibDataCompressor"
};

/// Storage behind a DataArray's bytes: base64-decoded text, inflated blocks.
struct ArrayBytes {
  std::vector<unsigned char> decoded;
  std::vector<unsigned char> inflated;
};

std::string_view view_of(const std::vector<unsigned char>& bytes) {
  return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
}

/// Base64 characters of `bytes` bytes.
std::size_t base64_chars(std::uint64_t bytes) { return static_cast<std::size_t>((bytes + 2) / 3 * 4); }

/// One header item (UInt32 or UInt64, the file's byte order) at `at` of `data`.
std::uint64_t header_item(const VtuFile& f, std::string_view data, std::size_t at) {
  if (at > data.size()) f.s.fail("truncated DataArray header");
  Scanner h(data.substr(at), f.s.path());
  return f.header_bytes == 8 ? h.binary<std::uint64_t>(f.swap, "the DataArray header")
                             : h.binary<std::uint32_t>(f.swap, "the DataArray header");
}

/// Bytes of the header (and, compressed, the stored size of the data) from its first items.
std::pair<std::uint64_t, std::uint64_t> header_and_data_size(const VtuFile& f, std::string_view header) {
  const std::uint64_t first = header_item(f, header, 0);
  if (!f.zlib) return {f.header_bytes, first};
  // zlib: blocks, block size, last block size, then each block's compressed size.
  if (first > header.size()) f.s.fail("truncated DataArray header");
  const std::uint64_t header_size = (3 + first) * f.header_bytes;
  std::uint64_t stored = 0;
  for (std::uint64_t b = 0; b < first && (3 + b + 1) * f.header_bytes <= header.size(); ++b) {
    stored += header_item(f, header, static_cast<std::size_t>((3 + b) * f.header_bytes));
  }
  return {header_size, stored};
}

/// The values' bytes of a zlib-compressed array: header, then the blocks.
std::string_view inflate_blocks(const VtuFile& f, std::string_view data, std::vector<unsigned char>& out) {
  const Scanner& s = f.s;
  const std::uint64_t blocks = header_item(f, data, 0);
  if (blocks > data.size() / f.header_bytes) s.fail("truncated compressed DataArray header");
  const std::uint64_t block_size = header_item(f, data, f.header_bytes);
  const std::uint64_t last_size = header_item(f, data, 2 * f.header_bytes);
  const std::uint64_t last = blocks == 0 ? 0 : (last_size == 0 ? block_size : last_size);
  std::size_t at = static_cast<std::size_t>((3 + blocks) * f.header_bytes);
  if (at > data.size()) s.fail("truncated compressed DataArray header");
  // zlib expands at most about 1032 times; a larger claim is a garbled header.
  const std::uint64_t total = blocks == 0 ? 0 : (blocks - 1) * block_size + last;
  if (last > block_size || total > 1032 * static_cast<std::uint64_t>(data.size()) + 1024) {
    s.fail("compressed DataArray header claims " + std::to_string(total) + " bytes");
  }
  out.resize(static_cast<std::size_t>(total));
  std::size_t written = 0;
  for (std::uint64_t b = 0; b < blocks; ++b) {
    const std::uint64_t stored = header_item(f, data, static_cast<std::size_t>((3 + b) * f.header_bytes));
    if (stored > data.size() - at) s.fail("compressed DataArray data end early");
    const std::uint64_t want = b + 1 == blocks ? last : block_size;
    uLongf length = static_cast<uLongf>(want);
    const int status = ::uncompress(out.data() + written, &length, reinterpret_cast<const Bytef*>(data.data() + at),
                                    static_cast<uLong>(stored));
    if (status != Z_OK || length != want) s.fail("a compressed DataArray block does not inflate (zlib)");
    written += static_cast<std::size_t>(want);
    at += static_cast<std::size_t>(stored);
  }
  return view_of(out);
}

/// The values' bytes of a binary or appended DataArray (header removed, inflated if compressed).
std::string_view array_payload(const VtuFile& f, std::string_view tag, std::string_view body, const std::string& format,
                               ArrayBytes& bytes) {
  const Scanner& s = f.s;
  std::string_view data;  // header and data as stored
  if (format == "binary") {
    // Header and data encoded together or apart: the decoder joins them.
    bytes.decoded = base64_decode(body, s);
    data = view_of(bytes.decoded);
  } else if (format == "appended") {
    const auto offset_text = attribute(tag, "offset");
    if (!offset_text) s.fail("appended DataArray without offset");
    Scanner o(*offset_text, s.path());
    const std::int64_t offset = o.integer("offset");
    if (offset < 0 || static_cast<std::size_t>(offset) > f.appended.size()) s.fail("DataArray offset past the data");
    std::string_view rest = f.appended.substr(static_cast<std::size_t>(offset));
    if (f.appended_base64) {
      rest = rest.substr(0, rest.find('<'));
      // The header is encoded on its own: its first item tells its length, then the data's.
      const auto first = base64_decode(rest.substr(0, std::min(base64_chars(f.header_bytes), rest.size())), s);
      std::uint64_t header_size = f.header_bytes;
      if (f.zlib) header_size = (3 + header_item(f, view_of(first), 0)) * f.header_bytes;
      const std::size_t header_chars = base64_chars(header_size);
      if (header_chars > rest.size()) s.fail("truncated appended data");
      const auto header = base64_decode(rest.substr(0, header_chars), s);
      // Header and data encoded apart take at most these characters, together fewer; a
      // short array is caught below by its sizes.
      const std::uint64_t stored = header_and_data_size(f, view_of(header)).second;
      const std::size_t chars = header_chars + std::min(base64_chars(stored), rest.size() - header_chars);
      bytes.decoded = base64_decode(rest.substr(0, chars), s);
      data = view_of(bytes.decoded);
    } else {
      data = rest;  // raw: read in place
    }
  } else {
    s.fail("unsupported DataArray format '" + format + "'");
  }
  if (f.zlib) return inflate_blocks(f, data, bytes.inflated);
  const std::uint64_t length = header_item(f, data, 0);
  if (length > data.size() - f.header_bytes) s.fail("DataArray size does not fit its data");
  return data.substr(f.header_bytes, static_cast<std::size_t>(length));
}

/// Numbers of one DataArray as doubles (exact for integers below 2^53).
std::vector<double> array_values(VtuFile& f, std::string_view tag, std::string_view body, std::size_t expected) {
  const Scanner& s = f.s;
  const std::string type(attribute(tag, "type").value_or(""));
  const std::string format(attribute(tag, "format").value_or("ascii"));
  std::vector<double> values;
  values.reserve(expected);
  if (format == "ascii") {
    Scanner text(body, s.path());
    while (true) {
      text.skip_space();
      if (text.at_end()) break;
      values.push_back(text.real("a number"));
    }
    return values;
  }
  std::size_t item = 0;
  bool is_float = false;
  bool is_signed = false;
  if (type == "Float64") item = 8, is_float = true;
  else if (type == "Float32") item = 4, is_float = true;
  else if (type == "Int64") item = 8, is_signed = true;
  else if (type == "UInt64") item = 8;
  else if (type == "Int32") item = 4, is_signed = true;
  else if (type == "UInt32") item = 4;
  else if (type == "Int16") item = 2, is_signed = true;
  else if (type == "UInt16") item = 2;
  else if (type == "Int8") item = 1, is_signed = true;
  else if (type == "UInt8") item = 1;
  else s.fail("unsupported DataArray type '" + type + "'");

  ArrayBytes bytes;
  const std::string_view payload = array_payload(f, tag, body, format, bytes);
  if (payload.size() % item != 0) s.fail("DataArray size does not fit its data");
  Scanner d(payload, s.path());
  const std::size_t n = payload.size() / item;
  for (std::size_t i = 0; i < n; ++i) {
    double v = 0.0;
    if (is_float) {
      v = item == 8 ? d.binary<double>(f.swap, "data") : static_cast<double>(d.binary<float>(f.swap, "data"));
    } else if (is_signed) {
      switch (item) {
        case 8: v = static_cast<double>(d.binary<std::int64_t>(f.swap, "data")); break;
        case 4: v = d.binary<std::int32_t>(f.swap, "data"); break;
        case 2: v = d.binary<std::int16_t>(f.swap, "data"); break;
        default: v = d.binary<std::int8_t>(f.swap, "data"); break;
      }
    } else {
      switch (item) {
        case 8: v = static_cast<double>(d.binary<std::uint64_t>(f.swap, "data")); break;
        case 4: v = d.binary<std::uint32_t>(f.swap, "data"); break;
        case 2: v = d.binary<std::uint16_t>(f.swap, "data"); break;
        default: v = d.binary<std::uint8_t>(f.swap, "data"); break;
      }
    }
    values.push_back(v);
  }
  return values;
}

/// One <DataArray ...>body</DataArray> (or self-closed) found from `from`.
struct ArrayText {
  std::string_view tag;
  std::string_view body;
  std::size_t end = 0;
};
std::optional<ArrayText> next_array(std::string_view xml, std::size_t from, std::size_t until) {
  const auto start = xml.find("<DataArray", from);
  if (start == std::string_view::npos || start >= until) return std::nullopt;
  const auto close = xml.find('>', start);
  if (close == std::string_view::npos) return std::nullopt;
  ArrayText a;
  a.tag = xml.substr(start, close - start);
  if (a.tag.back() == '/') {
    a.end = close + 1;
    return a;
  }
  const auto finish = xml.find("</DataArray>", close);
  if (finish == std::string_view::npos) return std::nullopt;
  a.body = xml.substr(close + 1, finish - close - 1);
  a.body = a.body.substr(0, a.body.find('<'));  // child elements (VTK's <InformationKey>) follow the data
  a.end = finish + 12;
  return a;
}

/// [start, end) of the element <name ...> ... </name> within xml, from `from`.
std::optional<std::pair<std::size_t, std::size_t>> section(std::string_view xml, std::string_view name, std::size_t from,
                                                         std::size_t until) {
  std::string open(1, '<');
  open += name;
  std::string close_tag("</");
  close_tag += name;
  close_tag += '>';
  std::size_t at = xml.find(open, from);
  while (at != std::string_view::npos && at < until) {
    const char next = at + open.size() < xml.size() ? xml[at + open.size()] : '>';
    if (next == '>' || next == '/' || Scanner::is_space(next)) break;
    at = xml.find(open, at + 1);
  }
  if (at == std::string_view::npos || at >= until) return std::nullopt;
  const auto end = xml.find(close_tag, at);
  return std::make_pair(at, end == std::string_view::npos ? until : std::min(end, until));
}

}  // namespace

QuadMesh finish_vtu(const std::string& path, const std::string& bytes, MeshReadInfo* info) {
  Scanner s(bytes, path);
  std::string_view xml = bytes;
  const auto appended_at = xml.find("<AppendedData");
  VtuFile f(s);
  if (appended_at != std::string_view::npos) {
    const auto close = xml.find('>', appended_at);
    const auto underscore = xml.find('_', close);
    if (close == std::string_view::npos || underscore == std::string_view::npos) s.fail("bad <AppendedData>");
    const std::string_view tag = xml.substr(appended_at, close - appended_at);
    f.appended_base64 = attribute(tag, "encoding").value_or("raw") == "base64";
    f.appended = xml.substr(underscore + 1);
    xml = xml.substr(0, appended_at);  // never search tags inside raw bytes
  }
  const auto file_at = xml.find("<VTKFile");
  if (file_at == std::string_view::npos) s.fail("not a VTK XML file: no <VTKFile>");
  const std::string_view file_tag = xml.substr(file_at, xml.find('>', file_at) - file_at);
  if (attribute(file_tag, "type").value_or("") != "UnstructuredGrid") s.fail("not an UnstructuredGrid .vtu");
  if (const auto compressor = attribute(file_tag, "compressor")) {
    if (*compressor != "vtkZLibDataCompressor") {
      s.fail("compressor '" + std::string(*compressor) + "' is not supported (only vtkZLibDataCompressor)");
    }
    f.zlib = true;
  }
  const bool big = attribute(file_tag, "byte_order").value_or("LittleEndian") == "BigEndian";
  f.swap = big != (std::endian::native == std::endian::big);
  f.header_bytes = attribute(file_tag, "header_type").value_or("UInt32") == "UInt64" ? 8 : 4;

  const auto piece_at = xml.find("<Piece");
  if (piece_at == std::string_view::npos) s.fail("no <Piece>");
  if (xml.find("<Piece", piece_at + 1) != std::string_view::npos) s.fail("more than one <Piece> is not supported");
  const std::string_view piece_tag = xml.substr(piece_at, xml.find('>', piece_at) - piece_at);
  const auto count = [&](std::string_view name) {
    const auto text = attribute(piece_tag, name);
    if (!text) s.fail(std::string("<Piece> without ") += name);
    Scanner c(*text, path);
    const std::int64_t n = c.integer(name == "NumberOfPoints" ? "NumberOfPoints" : "NumberOfCells");
    if (n < 0) s.fail(std::string("negative ") += name);
    return static_cast<std::size_t>(n);
  };
  const std::size_t points = count("NumberOfPoints");
  const std::size_t cells = count("NumberOfCells");

  RawMesh raw;
  raw.format = "vtu";
  const auto points_range = section(xml, "Points", piece_at, xml.size());
  if (!points_range) s.fail("no <Points>");
  const auto point_array = next_array(xml, points_range->first, points_range->second);
  if (!point_array) s.fail("no DataArray in <Points>");
  const std::vector<double> xyz = array_values(f, point_array->tag, point_array->body, 3 * points);
  if (xyz.size() != 3 * points) s.fail("<Points> has " + std::to_string(xyz.size()) + " values, not 3 per point");
  raw.nodes.resize(points);
  raw.z.resize(points);
  for (std::size_t i = 0; i < points; ++i) {
    raw.nodes[i] = {xyz[3 * i], xyz[3 * i + 1]};
    raw.z[i] = xyz[3 * i + 2];
  }

  const auto cells_range = section(xml, "Cells", piece_at, xml.size());
  if (!cells_range) s.fail("no <Cells>");
  std::vector<double> connectivity;
  std::vector<double> offsets;
  std::vector<double> types;
  for (auto a = next_array(xml, cells_range->first, cells_range->second); a;
       a = next_array(xml, a->end, cells_range->second)) {
    const std::string_view name = attribute(a->tag, "Name").value_or("");
    if (name == "connectivity") connectivity = array_values(f, a->tag, a->body, 4 * cells);
    else if (name == "offsets") offsets = array_values(f, a->tag, a->body, cells);
    else if (name == "types") types = array_values(f, a->tag, a->body, cells);
  }
  if (offsets.size() != cells || types.size() != cells) s.fail("<Cells> needs offsets and types for every cell");
  std::size_t start = 0;
  for (std::size_t c = 0; c < cells; ++c) {
    // Written so that NaN fails too, before any conversion.
    if (!(offsets[c] >= static_cast<double>(start) && offsets[c] <= static_cast<double>(connectivity.size()))) {
      s.fail("bad cell offsets");
    }
    const auto end = static_cast<std::size_t>(offsets[c]);
    const int type = vtk_cell_type(types[c]);
    const bool low_dimension = type == 1 || type == 2 || type == 3 || type == 4 || type == 21 || type == 35;
    if (type == 9 && end - start == 4) {
      std::array<std::int64_t, 4> q{};
      for (std::size_t k = 0; k < 4; ++k) {
        const double id = connectivity[start + k];
        if (!(id >= 0 && id < static_cast<double>(points)) || id != static_cast<double>(static_cast<std::int64_t>(id))) {
          s.fail("cell " + std::to_string(c) + " refers to a missing point");
        }
        q[k] = static_cast<std::int64_t>(id);
      }
      raw.quads.push_back(q);
      raw.quad_ids.push_back(static_cast<long long>(c));
    } else if (!low_dimension) {
      ++raw.other_cells;
    }
    start = end;
  }
  return finish_mesh(std::move(raw), path, info);
}

}  // namespace quadsplit::detail::reading
