// Legacy VTK (.vtk) reader for quad meshes: DATASET UNSTRUCTURED_GRID, ASCII
// or BINARY (big-endian), with the classic CELLS layout (versions up to 4.2:
// a count before each cell's point ids) or the 5.x layout (CELLS n+1 m, then
// OFFSETS and CONNECTIVITY arrays), as quadsplit, VTK and meshio write them.
// Reads POINTS, CELLS and CELL_TYPES; stops at the attribute data
// (POINT_DATA / CELL_DATA). Dataset FIELD arrays and METADATA blocks are
// skipped. VTK_QUAD (9) cells are kept, vertices and lines ignored, other
// cells counted (the mesh is then invalid).
#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "io/mesh_read_common.hpp"

namespace quadsplit::detail::reading {
namespace {

std::string upper(std::string_view text) {
  std::string s(text);
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return s;
}

/// A legacy VTK data type: its size in bytes and how to read it.
struct ValueType {
  std::size_t bytes = 0;
  bool is_float = false;
  bool is_signed = false;
};

ValueType value_type(Scanner& s, std::string_view name) {
  const std::string t = upper(name);
  if (t == "DOUBLE") return {8, true, true};
  if (t == "FLOAT") return {4, true, true};
  if (t == "VTKTYPEINT64" || t == "LONG" || t == "VTKIDTYPE") return {8, false, true};  // long: 8 bytes as on LP64
  if (t == "VTKTYPEUINT64" || t == "UNSIGNED_LONG") return {8, false, false};
  if (t == "INT" || t == "VTKTYPEINT32") return {4, false, true};
  if (t == "UNSIGNED_INT" || t == "VTKTYPEUINT32") return {4, false, false};
  if (t == "SHORT") return {2, false, true};
  if (t == "UNSIGNED_SHORT") return {2, false, false};
  if (t == "CHAR") return {1, false, true};
  if (t == "UNSIGNED_CHAR") return {1, false, false};
  s.fail("unsupported data type '" + std::string(name) + "'");
}

class LegacyFile {
 public:
  LegacyFile(Scanner& s, bool binary) : s_(s), binary_(binary) {}

  /// The rest of a keyword line must be empty; binary data starts after it.
  void end_keyword_line(std::string_view keyword) {
    s_.skip_blanks();
    const std::size_t at = s_.position();
    const std::string_view rest = s_.line();
    if (!rest.empty()) {
      s_.seek(at);
      s_.fail("unexpected '" + std::string(rest) + "' after " + std::string(keyword));
    }
  }

  /// A count from the keyword line, checked against the bytes left so that a
  /// garbled count is an error, not a huge allocation.
  std::size_t count(const char* what, std::size_t bytes_per_value) {
    const std::int64_t n = s_.integer(what);
    if (n < 0) s_.fail(std::string(what) + " is negative");
    const std::size_t left = s_.bytes().size() - std::min(s_.position(), s_.bytes().size());
    const std::size_t least = binary_ ? bytes_per_value : 2;  // ASCII: a digit and a separator
    if (static_cast<std::uint64_t>(n) > left / least + 1) {
      s_.fail(std::string(what) + " " + std::to_string(n) + " is more than the rest of the file can hold");
    }
    return static_cast<std::size_t>(n);
  }

  /// `n` values of type `t` as doubles (exact for integers below 2^53); with
  /// `whole`, each must be a whole number of at most 2^53 (the error names its line).
  std::vector<double> values(const ValueType& t, std::size_t n, const char* what, bool whole = false) {
    std::vector<double> out;
    out.reserve(n);
    const auto check = [&](double x) {
      // |x| <= 2^53 first (NaN fails it), so the conversion is defined.
      if (whole && (!(std::abs(x) <= 9007199254740992.0) || x != static_cast<double>(static_cast<std::int64_t>(x)))) {
        s_.fail(std::string(what) + " must be a whole number");
      }
      return x;
    };
    if (!binary_) {
      for (std::size_t i = 0; i < n; ++i) out.push_back(check(s_.real(what)));
      return out;
    }
    const bool swap = std::endian::native == std::endian::little;  // legacy binary is big-endian
    for (std::size_t i = 0; i < n; ++i) {
      double v = 0.0;
      if (t.is_float) {
        v = t.bytes == 8 ? s_.binary<double>(swap, what) : static_cast<double>(s_.binary<float>(swap, what));
      } else if (t.is_signed) {
        switch (t.bytes) {
          case 8: v = static_cast<double>(s_.binary<std::int64_t>(swap, what)); break;
          case 4: v = s_.binary<std::int32_t>(swap, what); break;
          case 2: v = s_.binary<std::int16_t>(swap, what); break;
          default: v = s_.binary<std::int8_t>(swap, what); break;
        }
      } else {
        switch (t.bytes) {
          case 8: v = static_cast<double>(s_.binary<std::uint64_t>(swap, what)); break;
          case 4: v = s_.binary<std::uint32_t>(swap, what); break;
          case 2: v = s_.binary<std::uint16_t>(swap, what); break;
          default: v = s_.binary<std::uint8_t>(swap, what); break;
        }
      }
      out.push_back(check(v));
    }
    return out;
  }

  /// Integer values: every one must be a whole number.
  std::vector<double> integers(const ValueType& t, std::size_t n, const char* what) {
    return values(t, n, what, true);
  }

  /// Skips "FIELD name k" and its k arrays.
  void skip_field() {
    s_.word();  // the field's name
    const std::int64_t arrays = s_.integer("the number of FIELD arrays");
    if (arrays < 0) s_.fail("negative number of FIELD arrays");
    end_keyword_line("FIELD");
    for (std::int64_t a = 0; a < arrays; ++a) {
      const std::string_view name = s_.word();
      if (upper(name) == "NULL_ARRAY") {
        end_keyword_line("NULL_ARRAY");
        continue;
      }
      const std::int64_t components = s_.integer("the number of components");
      const std::int64_t tuples = s_.integer("the number of tuples");
      const ValueType t = value_type(s_, s_.word());
      end_keyword_line("a FIELD array");
      if (components < 0 || tuples < 0) s_.fail("negative FIELD array size");
      const auto n = static_cast<std::uint64_t>(components) * static_cast<std::uint64_t>(tuples);
      if (binary_) {
        if (n > (s_.bytes().size() - s_.position()) / t.bytes) s_.fail("file ends inside FIELD array");
        s_.seek(s_.position() + static_cast<std::size_t>(n) * t.bytes);
      } else {
        for (std::uint64_t i = 0; i < n; ++i) s_.real("a FIELD value");
      }
      skip_metadata();
    }
  }

  /// Skips a METADATA block (VTK 9 writes one after some arrays): up to an empty line.
  void skip_metadata() {
    const std::size_t at = s_.position();
    if (upper(s_.word()) != "METADATA") {
      s_.seek(at);
      return;
    }
    s_.line();
    while (!s_.at_end()) {
      s_.skip_blanks();
      if (s_.line().empty()) return;
    }
  }

 private:
  Scanner& s_;
  bool binary_;
};

}  // namespace

QuadMesh finish_vtk(const std::string& path, const std::string& bytes, MeshReadInfo* info) {
  Scanner s(bytes, path);
  const std::string_view first = s.line();
  constexpr std::string_view signature = "# VTK DATAFILE VERSION";
  if (upper(first.substr(0, signature.size())) != signature) {
    s.seek(0);
    s.fail("not a legacy VTK file: the first line must be '# vtk DataFile Version x.y'");
  }
  int major = 0;
  {
    Scanner v(first.substr(signature.size()), path);
    v.skip_space();
    const std::string_view version = v.word();
    const auto r = std::from_chars(version.data(), version.data() + version.size(), major);
    if (r.ec != std::errc{}) {
      s.seek(0);
      s.fail("bad version '" + std::string(version) + "' in the first line");
    }
  }
  s.line();  // title
  const std::size_t format_at = s.position();
  const std::string format = upper(s.word());
  if (format != "ASCII" && format != "BINARY") {
    s.seek(format_at);
    s.fail("the third line must be ASCII or BINARY, got '" + format + "'");
  }
  const bool binary = format == "BINARY";
  LegacyFile f(s, binary);
  f.end_keyword_line(format);

  RawMesh raw;
  raw.format = binary ? "vtk-binary" : "vtk";
  bool dataset = false;
  bool have_points = false;
  bool have_cells = false;
  std::vector<double> offsets;       // cell c uses connectivity[offsets[c] .. offsets[c+1])
  std::vector<double> connectivity;  // point ids
  std::vector<double> types;
  while (true) {
    s.skip_space();
    if (s.at_end()) break;
    const std::size_t at = s.position();
    const std::string keyword = upper(s.word());
    if (keyword == "DATASET") {
      const std::string kind = upper(s.word());
      if (kind != "UNSTRUCTURED_GRID") {
        s.seek(at);
        s.fail("only DATASET UNSTRUCTURED_GRID can be read, not " + kind);
      }
      f.end_keyword_line("DATASET");
      dataset = true;
    } else if (!dataset) {
      s.seek(at);
      s.fail("expected DATASET UNSTRUCTURED_GRID, got '" + keyword + "'");
    } else if (keyword == "FIELD") {
      f.skip_field();
    } else if (keyword == "METADATA") {
      s.seek(at);
      f.skip_metadata();
    } else if (keyword == "POINTS") {
      const std::size_t n = f.count("the number of POINTS", 4);
      const ValueType t = value_type(s, s.word());
      f.end_keyword_line("POINTS");
      if (n > (std::size_t{1} << 40)) s.fail("too many POINTS");
      const std::vector<double> xyz = f.values(t, 3 * n, "a point coordinate");
      raw.nodes.resize(n);
      raw.z.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        raw.nodes[i] = {xyz[3 * i], xyz[3 * i + 1]};
        raw.z[i] = xyz[3 * i + 2];
      }
      have_points = true;
    } else if (keyword == "CELLS") {
      const std::size_t a = f.count("the CELLS count", 4);
      const std::size_t b = f.count("the CELLS size", 4);
      f.end_keyword_line("CELLS");
      if (major >= 5) {
        // CELLS cells+1 ids, then OFFSETS type / values, CONNECTIVITY type / values.
        for (const char* name : {"OFFSETS", "CONNECTIVITY"}) {
          s.skip_space();
          const std::size_t name_at = s.position();
          if (upper(s.word()) != name) {
            s.seek(name_at);
            s.fail(std::string("expected ") + name + " after CELLS (file version " + std::to_string(major) + ")");
          }
          const ValueType t = value_type(s, s.word());
          f.end_keyword_line(name);
          if (name[0] == 'O') offsets = f.integers(t, a, "an offset");
          else connectivity = f.integers(t, b, "a point id");
        }
        if (a == 0 || offsets.front() != 0 || offsets.back() != static_cast<double>(b)) {
          s.fail("OFFSETS must run from 0 to the CELLS size " + std::to_string(b));
        }
      } else {
        // CELLS cells size: per cell its point count, then the ids.
        const std::size_t ids_at = s.position();
        const std::vector<double> list = f.integers({4, false, true}, b, "a cell list entry");
        offsets.assign(1, 0.0);
        connectivity.reserve(b - std::min(b, a));
        std::size_t i = 0;
        for (std::size_t c = 0; c < a; ++c) {
          const double k = i < list.size() ? list[i] : -1.0;
          if (k < 0 || static_cast<double>(list.size() - i - 1) < k) {
            s.seek(ids_at);
            s.fail("CELLS list of " + std::to_string(b) + " entries is too short for " + std::to_string(a) + " cells");
          }
          connectivity.insert(connectivity.end(), list.begin() + static_cast<std::ptrdiff_t>(i + 1),
                              list.begin() + static_cast<std::ptrdiff_t>(i + 1 + static_cast<std::size_t>(k)));
          i += 1 + static_cast<std::size_t>(k);
          offsets.push_back(static_cast<double>(connectivity.size()));
        }
        if (i != list.size()) {
          s.seek(ids_at);
          s.fail("CELLS size " + std::to_string(b) + " does not match the " + std::to_string(a) + " cells listed");
        }
      }
      have_cells = true;
    } else if (keyword == "CELL_TYPES") {
      const std::size_t n = f.count("the number of CELL_TYPES", 4);
      f.end_keyword_line("CELL_TYPES");
      types = f.integers({4, false, true}, n, "a cell type");
    } else if (keyword == "CELL_DATA" || keyword == "POINT_DATA") {
      break;  // attribute data: nothing the check needs
    } else {
      s.seek(at);
      s.fail("unexpected '" + keyword + "' in an UNSTRUCTURED_GRID");
    }
  }
  if (!dataset) s.fail("no DATASET UNSTRUCTURED_GRID");
  if (!have_points) s.fail("no POINTS");
  if (!have_cells) s.fail("no CELLS");
  const std::size_t cells = offsets.size() - 1;
  if (types.size() != cells) {
    s.fail("CELL_TYPES has " + std::to_string(types.size()) + " entries for " + std::to_string(cells) + " cells");
  }
  const std::size_t points = raw.nodes.size();
  for (std::size_t c = 0; c < cells; ++c) {
    const double from = offsets[c];
    const double to = offsets[c + 1];
    if (from < 0 || to < from || to > static_cast<double>(connectivity.size())) s.fail("bad cell offsets");
    const auto start = static_cast<std::size_t>(from);
    const auto end = static_cast<std::size_t>(to);
    const int type = vtk_cell_type(types[c]);
    const bool low_dimension = type == 1 || type == 2 || type == 3 || type == 4 || type == 21 || type == 35;
    if (type == 9 && end - start == 4) {
      std::array<std::int64_t, 4> q{};
      for (std::size_t k = 0; k < 4; ++k) {
        const double id = connectivity[start + k];
        if (id < 0 || id >= static_cast<double>(points)) {
          s.fail("cell " + std::to_string(c) + " refers to point " + std::to_string(static_cast<long long>(id)) +
                 ", but there are " + std::to_string(points) + " points");
        }
        q[k] = static_cast<std::int64_t>(id);
      }
      raw.quads.push_back(q);
      raw.quad_ids.push_back(static_cast<long long>(c));
    } else if (!low_dimension) {
      ++raw.other_cells;
    }
  }
  return finish_mesh(std::move(raw), path, info);
}

}  // namespace quadsplit::detail::reading
