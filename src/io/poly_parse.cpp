#include "io/poly_parse.hpp"

#include <climits>

namespace quadsplit::detail::poly {
namespace {

std::string plural_of(const std::string& word) { return word == "vertex" ? "vertices" : word + "s"; }

std::string plural(long long n, const std::string& word) {
  return std::to_string(n) + " " + (n == 1 ? word : plural_of(word));
}

/// A count from a header: a non-negative integer.
long long read_count(const PolyText& text, const TextLine& line, std::size_t index, const std::string& what) {
  const long long count = text.integer(line, index, what);
  if (count < 0)
    text.fail(line.number, "the " + what + " is " + std::to_string(count) + "; a count cannot be negative");
  return count;
}

/// A 0/1 flag from a header.
bool read_flag(const PolyText& text, const TextLine& line, std::size_t index, const std::string& what) {
  const long long flag = text.integer(line, index, what);
  if (flag != 0 && flag != 1)
    text.fail(line.number, "the " + what + " is " + std::to_string(flag) + "; it must be 0 or 1");
  return flag == 1;
}

/// The id a numbered item must carry, given the first item's id.
void check_sequence(const PolyText& text, const TextLine& line, long long id, long long index,
                    long long& first_id, const std::string& item) {
  if (index == 0) {
    if (id != 0 && id != 1)
      text.fail(line.number, "the first " + item + " id is " + std::to_string(id) +
                                 "; ids must start at 0 or 1: renumber the " + plural_of(item));
    first_id = id;
    return;
  }
  const long long expected = first_id + index;
  if (id != expected)
    text.fail(line.number, item + " id " + std::to_string(id) + " is out of sequence: expected " +
                               std::to_string(expected) + " (ids must be consecutive from " +
                               std::to_string(first_id) + "); renumber the " + plural_of(item));
}

/// Next line of a section of `count` items announced at `header_line`; throws
/// at the end of the file, saying how many were found.
const TextLine& next_item(PolyText& text, long long done, long long count, int header_line,
                          const std::string& item) {
  const TextLine* line = text.next_line();
  if (line == nullptr)
    text.fail(header_line, "the file ends after " + plural(done, item) + " but this header declares " +
                               std::to_string(count) + "; add the missing " + item +
                               " lines or correct the count here");
  return *line;
}

struct VertexHeader {
  long long count = 0;
  long long attributes = 0;
  bool markers = false;
  int line = 0;
};

VertexHeader read_vertex_header(const PolyText& text, const TextLine& line) {
  if (line.tokens.size() > 4)
    text.fail(line.number, "the vertex header has " + std::to_string(line.tokens.size()) +
                               " values but at most 4 are expected (<#vertices> <dimension> <#attributes> "
                               "<#boundary markers>): remove the extra '" +
                               std::string(line.tokens[4]) + "'");
  VertexHeader header;
  header.line = line.number;
  header.count = read_count(text, line, 0, "number of vertices");
  if (line.tokens.size() > 1) {
    const long long dim = text.integer(line, 1, "dimension");
    if (dim != 2)
      text.fail(line.number, "the dimension is " + std::to_string(dim) +
                                 "; only 2D files are supported: the second header value must be 2");
  }
  if (line.tokens.size() > 2) {
    header.attributes = read_count(text, line, 2, "number of vertex attributes");
    constexpr long long kMaxAttributes = 1 << 20;
    if (header.attributes > kMaxAttributes)
      text.fail(line.number, "the header declares " + std::to_string(header.attributes) +
                                 " attributes per vertex, which is not plausible; give the real number");
  }
  if (line.tokens.size() > 3) header.markers = read_flag(text, line, 3, "number of vertex boundary markers");
  return header;
}

/// The vertex lines after a vertex header.
std::vector<RawVertex> read_vertices(PolyText& text, const VertexHeader& header, long long& first_id) {
  std::vector<RawVertex> vertices;
  vertices.reserve(safe_reserve(header.count, text));
  const auto expected = static_cast<std::size_t>(3 + header.attributes + (header.markers ? 1 : 0));
  const std::string layout = "<id> <x> <y>" + std::string(header.attributes > 0 ? " <attributes...>" : "") +
                             (header.markers ? " <marker>" : "");
  const std::string hint = "correct the header at line " + std::to_string(header.line) + " (" +
                           plural(header.attributes, "attribute") + ", " +
                           (header.markers ? "1 marker" : "0 markers") + " per vertex)";
  for (long long i = 0; i < header.count; ++i) {
    const TextLine& line = next_item(text, i, header.count, header.line, "vertex");
    text.expect_tokens(line, expected, "vertex line", layout, hint);
    const long long id = text.integer(line, 0, "vertex id");
    check_sequence(text, line, id, i, first_id, "vertex");
    const std::string name = "vertex " + std::to_string(id);
    RawVertex v;
    v.p.x = text.coordinate(line, 1, "x coordinate of " + name);
    v.p.y = text.coordinate(line, 2, "y coordinate of " + name);
    for (long long k = 0; k < header.attributes; ++k)
      text.any_number(line, static_cast<std::size_t>(3 + k), "attribute " + std::to_string(k + 1) + " of " + name);
    if (header.markers) text.integer(line, expected - 1, "boundary marker of " + name);
    v.line = line.number;
    vertices.push_back(v);
  }
  return vertices;
}

/// Converts a vertex id of a segment line to an index, checking its range.
int vertex_index(const PolyText& text, const TextLine& line, std::size_t token, long long segment_id,
                 const RawPoly& poly) {
  const long long id = text.integer(line, token, "vertex id of segment " + std::to_string(segment_id));
  const long long count = static_cast<long long>(poly.vertices.size());
  const long long index = id - poly.first_id;
  if (count == 0)
    text.fail(line.number, "segment " + std::to_string(segment_id) + " refers to vertex " + std::to_string(id) +
                               " but there are no vertices (a vertex count of 0 means they are in a .node "
                               "file, which only read_poly(path) can read); list the vertices in this file");
  if (index < 0 || index >= count)
    text.fail(line.number, "segment " + std::to_string(segment_id) + " refers to vertex " + std::to_string(id) +
                               ", which does not exist: vertex ids run from " + std::to_string(poly.first_id) +
                               " to " + std::to_string(poly.first_id + count - 1) + "; use an existing id");
  return static_cast<int>(index);
}

void read_segments(PolyText& text, const TextLine header, RawPoly& poly) {
  if (header.tokens.size() > 2)
    text.fail(header.number, "the segment header has " + std::to_string(header.tokens.size()) +
                                 " values but at most 2 are expected (<#segments> <#boundary markers>): "
                                 "remove the extra '" + std::string(header.tokens[2]) + "'");
  const long long count = read_count(text, header, 0, "number of segments");
  poly.segment_markers = header.tokens.size() > 1 && read_flag(text, header, 1, "number of segment boundary markers");
  poly.segment_header_line = header.number;
  poly.segments.reserve(safe_reserve(count, text));
  const std::size_t expected = poly.segment_markers ? 4 : 3;
  const std::string layout = poly.segment_markers ? "<id> <v1> <v2> <marker>" : "<id> <v1> <v2>";
  const std::string hint = "correct the segment header at line " + std::to_string(header.number);
  for (long long i = 0; i < count; ++i) {
    const TextLine& line = next_item(text, i, count, header.number, "segment");
    text.expect_tokens(line, expected, "segment line", layout, hint);
    const long long id = text.integer(line, 0, "segment id");
    check_sequence(text, line, id, i, poly.first_segment_id, "segment");
    RawSegment s;
    s.a = vertex_index(text, line, 1, id, poly);
    s.b = vertex_index(text, line, 2, id, poly);
    if (s.a == s.b)
      text.fail(line.number, "segment " + std::to_string(id) + " joins vertex " + std::string(line.tokens[1]) +
                                 " to itself; remove it or fix its second vertex");
    if (poly.segment_markers) {
      const long long marker = text.integer(line, 3, "boundary marker of segment " + std::to_string(id));
      if (marker < INT_MIN || marker > INT_MAX)
        text.fail(line.number, "the boundary marker " + std::to_string(marker) + " does not fit in an int; use a smaller marker");
      s.marker = static_cast<int>(marker);
    }
    s.line = line.number;
    poly.segments.push_back(s);
  }
}

void read_holes(PolyText& text, const TextLine header, RawPoly& poly) {
  text.expect_tokens(header, 1, "hole header", "<#holes>", "");
  const long long count = read_count(text, header, 0, "number of holes");
  poly.holes.reserve(safe_reserve(count, text));
  long long first_id = 0;
  for (long long i = 0; i < count; ++i) {
    const TextLine& line = next_item(text, i, count, header.number, "hole");
    text.expect_tokens(line, 3, "hole line", "<id> <x> <y>",
                       "correct the hole count at line " + std::to_string(header.number));
    const long long id = text.integer(line, 0, "hole id");
    check_sequence(text, line, id, i, first_id, "hole");
    RawHole h;
    h.p.x = text.coordinate(line, 1, "x coordinate of hole " + std::to_string(id));
    h.p.y = text.coordinate(line, 2, "y coordinate of hole " + std::to_string(id));
    h.line = line.number;
    poly.holes.push_back(h);
  }
}

// The section readers take their header line by value: the text's line
// buffer is reused by every next_line().

/// The optional regional attributes: checked for shape, then ignored.
void skip_regions(PolyText& text, const TextLine header) {
  text.expect_tokens(header, 1, "regional attribute header", "<#regions>", "");
  const long long count = read_count(text, header, 0, "number of regional attributes");
  for (long long i = 0; i < count; ++i) next_item(text, i, count, header.number, "region");
}

void expect_end(PolyText& text, const std::string& after) {
  if (const TextLine* extra = text.next_line())
    text.fail(extra->number, "unexpected line after the " + after + ", which end the file; remove it "
                             "(or fix the count of the section before)");
}

}  // namespace

std::string RawPoly::describe_vertex(int index) const {
  const RawVertex& v = vertices.at(static_cast<std::size_t>(index));
  const std::string where = vertex_file == file ? "line " + std::to_string(v.line)
                                                : vertex_file + ":" + std::to_string(v.line);
  return "vertex " + std::to_string(first_id + index) + " (" + where + ")";
}

std::string RawPoly::describe_segment(int index) const {
  return "segment " + std::to_string(segment_id(index)) + " (line " +
         std::to_string(segments.at(static_cast<std::size_t>(index)).line) + ")";
}

RawPoly parse_poly(PolyText& text, const NodeLoader& load_node) {
  RawPoly poly;
  poly.file = text.file();
  poly.vertex_file = text.file();
  const TextLine* line = text.next_line();
  if (line == nullptr)
    fail_in(text.file(), "the file is empty (or only comments); a .poly file starts with the header "
                         "<#vertices> 2 <#attributes> <#markers>");
  const VertexHeader header = read_vertex_header(text, *line);
  if (header.count == 0 && load_node) {
    NodeFile node = load_node(header.line);
    poly.vertex_file = std::move(node.file);
    poly.first_id = node.first_id;
    poly.vertices = std::move(node.vertices);
  } else {
    poly.vertices = read_vertices(text, header, poly.first_id);
  }

  line = text.next_line();
  if (line == nullptr)
    fail_at(text.file(), text.last_line_number(),
            "the file ends before the segment header <#segments> <#boundary markers>; add the segments");
  read_segments(text, *line, poly);

  line = text.next_line();
  if (line == nullptr) return poly;  // no holes section: 0 holes
  read_holes(text, *line, poly);

  line = text.next_line();
  if (line == nullptr) return poly;
  skip_regions(text, *line);
  expect_end(text, "regional attributes");
  return poly;
}

NodeFile parse_node(PolyText& text) {
  NodeFile node;
  node.file = text.file();
  const TextLine* line = text.next_line();
  if (line == nullptr)
    fail_in(text.file(), "the .node file is empty; it starts with the header <#vertices> 2 <#attributes> <#markers>");
  const VertexHeader header = read_vertex_header(text, *line);
  node.vertices = read_vertices(text, header, node.first_id);
  expect_end(text, "vertices");
  return node;
}

}  // namespace quadsplit::detail::poly
