#pragma once
/// \file io.hpp
/// Reading domains and writing meshes.

#include <functional>
#include <iosfwd>
#include <string>

#include "quadsplit/domain.hpp"
#include "quadsplit/mesh.hpp"

namespace quadsplit {

/// Options of read_poly.
struct PolyReadOptions {
  /// Target edge length: 0 keeps every segment as one boundary edge (fixed
  /// boundary); H > 0 subdivides every segment into pieces of length about H,
  /// with counts chosen so that every region's boundary edge count is even.
  double size = 0.0;
};

/// Read a Triangle .poly file (vertices with optional attributes/markers,
/// segments with optional markers, holes; 0- or 1-based; '#' comments).
/// Closed chains of segments become loops, open chains leaders; segment
/// markers become edge tags. Throws InputError naming file:line.
/// Warnings (e.g. vertices on no segment) are appended to *warnings if given.
Domain read_poly(const std::string& path, const PolyReadOptions& options = {},
                 std::vector<std::string>* warnings = nullptr);

/// Same from a stream; `name` is used in messages.
Domain read_poly(std::istream& in, const std::string& name, const PolyReadOptions& options = {},
                 std::vector<std::string>* warnings = nullptr);

/// Output formats.
enum class MeshFormat { Msh41, Vtu, Svg };

/// Format from a file name's extension (.msh, .vtu, .svg); throws InputError otherwise.
MeshFormat format_from_path(const std::string& path);

/// Write a mesh. Writes to a temporary name beside `path` and renames it at
/// the end, so a failed write never leaves a partial file. Throws OutputError.
void write_mesh(const QuadMesh& mesh, const std::string& path, MeshFormat format);

/// Write any file the way write_mesh does: `write` fills a stream opened on a
/// temporary name beside `path`, which is renamed to `path` once everything is
/// written; on any failure the temporary is removed. Throws OutputError naming `path`.
void write_file_atomic(const std::string& path, const std::function<void(std::ostream&)>& write);

/// Stream writers (no temporary file).
void write_msh41(const QuadMesh& mesh, std::ostream& out);
void write_vtu(const QuadMesh& mesh, std::ostream& out);
void write_svg(const QuadMesh& mesh, std::ostream& out);

}  // namespace quadsplit
