#pragma once
/// \file io.hpp
/// Reading domains and writing meshes.

#include <cstddef>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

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

/// Output formats. Msh41Binary is MSH 4.1 binary, Msh22 MSH 2.2 ASCII, Vtu
/// VTK XML with raw appended data, VtuInline VTK XML with inline base64 data,
/// VtkLegacy the legacy ASCII .vtk format, VtkLegacyBinary legacy binary .vtk,
/// Abaqus an .inp file.
enum class MeshFormat { Msh41, Vtu, Svg, Msh41Binary, Msh22, VtkLegacy, Abaqus, Png, VtuInline, VtkLegacyBinary };

/// Format from a file name's extension (.msh, .vtu, .svg, .vtk, .inp, .png);
/// throws InputError otherwise.
MeshFormat format_from_path(const std::string& path);

/// Format from its name: msh41, msh41b, msh22, vtu, vtu-inline, vtk,
/// vtk-binary, inp, svg, png (case-insensitive); throws InputError otherwise.
MeshFormat format_from_name(const std::string& name);

/// The name format_from_name accepts for `format`.
const char* format_name(MeshFormat format);

/// Abaqus element type written for every quad.
enum class AbaqusElement { CPS4, CPE4, CAX4, S4R };

/// Abaqus element type from its name (CPS4, CPE4, CAX4, S4R; case-insensitive);
/// throws InputError otherwise.
AbaqusElement abaqus_element_from_name(const std::string& name);

/// What the SVG and PNG pictures show besides the quads coloured by quality.
struct PictureOptions {
  /// Boundary and leader edges coloured per tag, with a legend of tag names.
  bool tags = false;
  /// Node numbers (1-based, as in .msh and .inp) beside the nodes; left out,
  /// with a note in the title, when the mesh has more than max_labelled_nodes.
  bool node_ids = false;
  static constexpr std::size_t max_labelled_nodes = 2000;
};

/// Options of the writers that have any.
struct WriteOptions {
  AbaqusElement abaqus_element = AbaqusElement::CPS4;
  PictureOptions picture;
  /// Threads formatting the large text formats (MSH 4.1 and 2.2); 0 = every
  /// core. The bytes written are the same for every count.
  int threads = 1;
};

/// Write a mesh. Writes to a temporary name beside `path` and renames it at
/// the end, so a failed write never leaves a partial file. Throws OutputError.
void write_mesh(const QuadMesh& mesh, const std::string& path, MeshFormat format);

/// write_mesh with writer options.
void write_mesh(const QuadMesh& mesh, const std::string& path, MeshFormat format, const WriteOptions& options);

/// Write any file the way write_mesh does: `write` fills a stream opened on a
/// temporary name beside `path`, which is renamed to `path` once everything is
/// written; on any failure the temporary is removed. Throws OutputError naming `path`.
void write_file_atomic(const std::string& path, const std::function<void(std::ostream&)>& write);

/// What read_mesh found besides the quads.
struct MeshReadInfo {
  std::string format;                  ///< "msh41", "msh41b", "msh22", "msh22b", "vtu", "vtk", "vtk-binary" or "inp"
  std::vector<long long> quad_ids;     ///< the file's id of each quad (element tag, cell index, element number)
  std::size_t other_cells = 0;         ///< 2D or 3D cells that are not 4-node quads (skipped)
  std::size_t unused_nodes = 0;        ///< nodes no quad uses (dropped)
  std::vector<std::string> warnings;
};

/// Read a quad mesh back: Gmsh .msh (4.1 ASCII or binary, 2.2 ASCII or
/// binary), VTK XML .vtu (uncompressed or zlib: ascii, inline binary or
/// appended data), legacy VTK .vtk (ASCII or binary, classic or 5.x cell layout) or
/// Abaqus .inp. Nodes no quad uses are dropped; boundary_edges are
/// the edges used by one quad, oriented with it, tagged from the file's line
/// elements (MSH physical curve, else entity) or Abaqus surfaces (1, 2, ...
/// in order, named after them), tag 0 otherwise; line elements between two
/// quads become leader_edges. Throws InputError naming the file.
QuadMesh read_mesh(const std::string& path, MeshReadInfo* info = nullptr);

/// Stream writers (no temporary file).
void write_msh41(const QuadMesh& mesh, std::ostream& out);
/// write_msh41 formatting in `threads` threads (0 = every core): the same bytes.
void write_msh41(const QuadMesh& mesh, std::ostream& out, int threads);
/// VTK XML .vtu, every array raw binary in <AppendedData encoding="raw">.
void write_vtu(const QuadMesh& mesh, std::ostream& out);
/// VTK XML .vtu, every array inline as base64 (a pure-text file).
void write_vtu_inline(const QuadMesh& mesh, std::ostream& out);
void write_svg(const QuadMesh& mesh, std::ostream& out);
/// SVG picture with boundary tags and/or node numbers.
void write_svg(const QuadMesh& mesh, std::ostream& out, const PictureOptions& picture);
/// Gmsh MSH 4.1 binary (little- or big-endian as the machine; Gmsh checks it).
void write_msh41_binary(const QuadMesh& mesh, std::ostream& out);
/// Gmsh MSH 2.2 ASCII: physical surface 1 "domain", a physical curve per tag.
void write_msh22(const QuadMesh& mesh, std::ostream& out);
/// write_msh22 formatting in `threads` threads (0 = every core): the same bytes.
void write_msh22(const QuadMesh& mesh, std::ostream& out, int threads);
/// Legacy VTK ASCII (version 4.2): quads with the .vtu's cell and point data.
void write_vtk_legacy(const QuadMesh& mesh, std::ostream& out);
/// Legacy VTK BINARY (version 4.2, big-endian as the format requires), the same content.
void write_vtk_legacy_binary(const QuadMesh& mesh, std::ostream& out);
/// Abaqus .inp: *NODE, *ELEMENT (ELSET=DOMAIN), per boundary tag an *NSET,
/// an *ELSET and an element-face *SURFACE; per leader tag an *NSET. 1-based ids.
void write_abaqus(const QuadMesh& mesh, std::ostream& out, AbaqusElement element = AbaqusElement::CPS4);
/// PNG picture (cairo), the SVG's drawing.
void write_png(const QuadMesh& mesh, std::ostream& out);
/// PNG picture with boundary tags and/or node numbers.
void write_png(const QuadMesh& mesh, std::ostream& out, const PictureOptions& picture);

}  // namespace quadsplit
