#pragma once
/// \file mesh_read_common.hpp
/// What the mesh readers share: the raw mesh they fill, a number scanner over
/// the file's bytes, and finish_mesh, which turns a raw mesh into a QuadMesh.

#include <array>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "quadsplit/errors.hpp"
#include "quadsplit/io.hpp"

namespace quadsplit::detail::reading {

/// A line element (or face) of the file with its tag; node indices into RawMesh::nodes.
struct RawEdge {
  std::int64_t a = 0;
  std::int64_t b = 0;
  int tag = 0;
};

/// A mesh as a reader found it; node indices into `nodes`.
struct RawMesh {
  std::vector<Point> nodes;
  std::vector<double> z;  ///< third coordinate per node (must be constant)
  std::vector<std::array<std::int64_t, 4>> quads;
  std::vector<long long> quad_ids;
  std::vector<RawEdge> edges;  ///< tagged line elements / surface faces
  std::map<int, std::string> tag_names;
  std::size_t other_cells = 0;
  std::vector<std::string> warnings;
  std::string format;
};

/// The QuadMesh of a raw mesh (unused nodes dropped, boundary and leader edges
/// derived as read_mesh documents); fills *info. Throws InputError naming `path`.
QuadMesh finish_mesh(RawMesh raw, const std::string& path, MeshReadInfo* info);

QuadMesh finish_msh(const std::string& path, const std::string& bytes, MeshReadInfo* info);
QuadMesh finish_vtu(const std::string& path, const std::string& bytes, MeshReadInfo* info);
QuadMesh finish_inp(const std::string& path, const std::string& bytes, MeshReadInfo* info);
QuadMesh finish_vtk(const std::string& path, const std::string& bytes, MeshReadInfo* info);

/// A VTK cell type read as a number: the type, or -1 when it is no whole number in 0..255.
inline int vtk_cell_type(double value) {
  return value >= 0 && value <= 255 && value == static_cast<double>(static_cast<int>(value)) ? static_cast<int>(value)
                                                                                            : -1;
}

/// Reads text numbers and raw binary values from a byte range, with the
/// position available for messages. Every failure throws InputError naming
/// the file and the line.
class Scanner {
 public:
  Scanner(std::string_view bytes, std::string path) : bytes_(bytes), path_(std::move(path)) {}

  bool at_end() const { return pos_ >= bytes_.size(); }
  std::size_t position() const { return pos_; }
  void seek(std::size_t pos) { pos_ = pos; }
  std::string_view bytes() const { return bytes_; }

  void skip_space() {
    while (pos_ < bytes_.size() && is_space(bytes_[pos_])) ++pos_;
  }
  /// Skips spaces and tabs only, not line ends.
  void skip_blanks() {
    while (pos_ < bytes_.size() && (bytes_[pos_] == ' ' || bytes_[pos_] == '\t' || bytes_[pos_] == '\r')) ++pos_;
  }
  /// The next whitespace-separated word (empty at the end).
  std::string_view word() {
    skip_space();
    const std::size_t start = pos_;
    while (pos_ < bytes_.size() && !is_space(bytes_[pos_])) ++pos_;
    return bytes_.substr(start, pos_ - start);
  }
  /// The rest of the current line, without its end; moves past the line end.
  std::string_view line() {
    const std::size_t start = pos_;
    while (pos_ < bytes_.size() && bytes_[pos_] != '\n') ++pos_;
    std::string_view text = bytes_.substr(start, pos_ - start);
    if (pos_ < bytes_.size()) ++pos_;
    if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
    return text;
  }
  template <typename T>
  T number(const char* what) {
    skip_space();
    T value{};
    const char* begin = bytes_.data() + pos_;
    const char* end = bytes_.data() + bytes_.size();
    if (begin < end && *begin == '+') ++begin;
    const auto r = std::from_chars(begin, end, value);
    if (r.ec != std::errc{} || begin == end) fail(std::string("expected ") + what);
    pos_ = static_cast<std::size_t>(r.ptr - bytes_.data());
    return value;
  }
  std::int64_t integer(const char* what) { return number<std::int64_t>(what); }
  double real(const char* what) { return number<double>(what); }

  /// A raw value in the machine's byte order, byte-swapped when `swap`.
  template <typename T>
  T binary(bool swap, const char* what) {
    if (bytes_.size() - pos_ < sizeof(T) || pos_ > bytes_.size()) fail(std::string("file ends inside ") + what);
    unsigned char raw[sizeof(T)];
    std::memcpy(raw, bytes_.data() + pos_, sizeof(T));
    if (swap) {
      for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(raw[i], raw[sizeof(T) - 1 - i]);
    }
    T value;
    std::memcpy(&value, raw, sizeof(T));
    pos_ += sizeof(T);
    return value;
  }

  /// 1-based line number of a byte position (counted on demand, for messages).
  std::size_t line_of(std::size_t pos) const {
    std::size_t line = 1;
    for (std::size_t i = 0; i < pos && i < bytes_.size(); ++i) line += bytes_[i] == '\n' ? 1 : 0;
    return line;
  }
  [[noreturn]] void fail(const std::string& message) const {
    throw InputError(message, path_ + ":" + std::to_string(line_of(pos_)));
  }
  const std::string& path() const { return path_; }

  static bool is_space(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t' || c == '\f' || c == '\v'; }

 private:
  std::string_view bytes_;
  std::string path_;
  std::size_t pos_ = 0;
};

}  // namespace quadsplit::detail::reading
