#pragma once
// Syntax of Triangle's .poly (and .node) files: the raw vertices, segments and
// hole points with the lines they came from. No geometry is checked here
// beyond finite coordinates and valid, non-degenerate segment indices.

#include <functional>
#include <string>
#include <vector>

#include "io/poly_text.hpp"
#include "quadsplit/domain.hpp"

namespace quadsplit::detail::poly {

struct RawVertex {
  Point p;
  int line = 0;  ///< line in RawPoly::vertex_file
};

struct RawSegment {
  int a = 0;  ///< vertex index (0-based, whatever the file's numbering)
  int b = 0;
  int marker = 0;
  int line = 0;
};

struct RawHole {
  Point p;
  int line = 0;
};

/// Everything the file says, in file order.
struct RawPoly {
  std::string file;         ///< the .poly name used in messages
  std::string vertex_file;  ///< where the vertices were read (the .poly or its .node)
  long long first_id = 0;   ///< 0 or 1: how the file numbers vertices
  std::vector<RawVertex> vertices;
  bool segment_markers = false;  ///< the segment header says markers follow
  int segment_header_line = 0;
  std::vector<RawSegment> segments;
  std::vector<RawHole> holes;

  /// "vertex 7 (line 12)" in the file's own numbering, naming the .node file if needed.
  std::string describe_vertex(int index) const;
  /// "segment 3 (line 20)" in the file's own numbering.
  std::string describe_segment(int index) const;
  /// Id of segment `index` as written in the file.
  long long segment_id(int index) const { return first_segment_id + index; }

  long long first_segment_id = 0;
};

/// Vertices read from a separate file (a .node beside the .poly).
struct NodeFile {
  std::string file;
  long long first_id = 0;
  std::vector<RawVertex> vertices;
};

/// Called when the .poly header declares 0 vertices; `header_line` is that
/// header's line. May throw InputError. Empty function: no .node available.
using NodeLoader = std::function<NodeFile(int header_line)>;

/// Parses a whole .poly text.
RawPoly parse_poly(PolyText& text, const NodeLoader& load_node);

/// Parses a whole .node text.
NodeFile parse_node(PolyText& text);

}  // namespace quadsplit::detail::poly
