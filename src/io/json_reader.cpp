// The .json domain format (docs/input-format.md): text -> CurveDomain ->
// discretize(). Every error is one InputError located "FILE:LINE:COLUMN",
// followed by the JSON pointer of the value when there is one.
//
// Choices made here:
//  * '//' and '/* */' comments are accepted (nlohmann's ignore_comments);
//    a key repeated in one object is an error (the parser would keep the last).
//  * Keys are checked against the keys valid at their place; an unknown key
//    is an error that suggests the closest valid key (edit distance).
//  * Syntax and types are checked here; values (radius > 0, closed loops,
//    crossings, sizes) by discretize(), whose pointers are the same.

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <istream>
#include <nlohmann/json.hpp>

#include "io/json_text.hpp"
#include "io/poly_text.hpp"
#include "quadsplit/errors.hpp"
#include "quadsplit/io.hpp"
#include "quadsplit/json_domain.hpp"

namespace quadsplit {
namespace {

using Json = nlohmann::ordered_json;
using detail::json::pointer_token;
using detail::json::suggest_key;
using detail::poly::format_number;

constexpr std::size_t kMaxFileBytes = std::size_t{1} << 30;  // 1 GiB
constexpr double kMaxNodes = 5e7;

[[noreturn]] void fail(const std::string& pointer, const std::string& message) { throw InputError(message, pointer); }

std::string type_of(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::boolean: return j.get<bool>() ? "true" : "false";
    case Json::value_t::string: return "a string";
    case Json::value_t::array: return "an array";
    case Json::value_t::object: return "an object";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float: return "the number " + j.dump();
    default: return "something else";
  }
}

std::string child(const std::string& ptr, const std::string& key) { return ptr + "/" + pointer_token(key); }
std::string child(const std::string& ptr, std::size_t index) { return ptr + "/" + std::to_string(index); }

void check_keys(const Json& obj, const std::string& ptr, const std::vector<std::string>& valid, const std::string& what) {
  for (auto it = obj.begin(); it != obj.end(); ++it)
    if (std::find(valid.begin(), valid.end(), it.key()) == valid.end())
      fail(child(ptr, it.key()), "unknown key \"" + it.key() + "\" in " + what + suggest_key(it.key(), valid));
}

const Json& require_object(const Json& j, const std::string& ptr, const std::string& what) {
  if (!j.is_object()) fail(ptr, what + " must be an object {...}, not " + type_of(j));
  return j;
}

const Json& require_array(const Json& j, const std::string& ptr, const std::string& what) {
  if (!j.is_array()) fail(ptr, what + " must be an array [...], not " + type_of(j));
  return j;
}

double number(const Json& j, const std::string& ptr, const std::string& what) {
  if (!j.is_number()) fail(ptr, what + " must be a number, not " + type_of(j));
  const double v = j.get<double>();
  if (!std::isfinite(v)) fail(ptr, what + " is not a finite number; give a finite value");
  return v;
}

Point point(const Json& j, const std::string& ptr) {
  if (!j.is_array() || j.size() != 2)
    fail(ptr, "a point must be an array of two numbers [x, y], not " +
                  (j.is_array() ? "an array of " + std::to_string(j.size()) : type_of(j)));
  return {number(j[0], child(ptr, 0), "x"), number(j[1], child(ptr, 1), "y")};
}

std::vector<Point> points(const Json& j, const std::string& ptr) {
  require_array(j, ptr, "\"points\"");
  std::vector<Point> out;
  out.reserve(j.size());
  for (std::size_t i = 0; i < j.size(); ++i) out.push_back(point(j[i], child(ptr, i)));
  return out;
}

std::string name(const Json& j, const std::string& ptr) {
  if (!j.is_string()) fail(ptr, "a name must be a string, not " + type_of(j));
  std::string s = j.get<std::string>();
  if (s.empty()) fail(ptr, "the name is empty; give a name or leave the key out");
  return s;
}

double positive_size(const Json& j, const std::string& ptr, const std::string& what) {
  const double v = number(j, ptr, what);
  if (!(v > 0.0)) fail(ptr, what + " is " + format_number(v) + "; give an edge length > 0");
  return v;
}

/// "size": h, or [from, to] when `pair` is allowed.
void size(const Json& j, const std::string& ptr, bool pair, double& from, double& to) {
  if (pair && j.is_array()) {
    if (j.size() != 2)
      fail(ptr, "a graded size must be a pair [from, to] of edge lengths, not an array of " + std::to_string(j.size()));
    from = positive_size(j[0], child(ptr, 0), "the size at the start");
    to = positive_size(j[1], child(ptr, 1), "the size at the end");
    return;
  }
  if (!j.is_number())
    fail(ptr, std::string("the size must be a number") + (pair ? " or a pair [from, to]" : "") + ", not " + type_of(j));
  from = positive_size(j, ptr, "the size");
}

int nodes(const Json& j, const std::string& ptr) {
  if (!j.is_number()) fail(ptr, "nodes must be a whole number (an edge count), not " + type_of(j));
  const double v = j.get<double>();
  if (v != std::floor(v)) fail(ptr, "nodes is " + j.dump() + "; give a whole number of edges >= 1");
  if (v < 1.0) fail(ptr, "nodes is " + j.dump() + "; give an edge count >= 1");
  if (v > kMaxNodes)
    fail(ptr, "nodes is " + j.dump() + ", more than the limit of 50000000 boundary nodes; give fewer");
  return static_cast<int>(v);
}

const std::vector<std::string> kPieceTypes{"line", "polyline", "arc", "circle", "spline"};

CurvePiece piece(const Json& j, const std::string& ptr) {
  require_object(j, ptr, "a piece");
  CurvePiece p;
  if (!j.contains("type"))
    fail(ptr, "the piece has no \"type\"; give one of line, polyline, arc, circle, spline");
  const Json& type = j["type"];
  if (!type.is_string()) fail(child(ptr, "type"), "the type must be a string, not " + type_of(type));
  const std::string t = type.get<std::string>();
  std::vector<std::string> keys{"type", "name", "nodes", "size", "comment"};
  if (t == "line" || t == "polyline") {
    p.kind = t == "line" ? PieceKind::Line : PieceKind::Polyline;
    keys.insert(keys.end(), {"points"});
  } else if (t == "spline") {
    p.kind = PieceKind::Spline;
    keys.insert(keys.end(), {"points", "method"});
  } else if (t == "arc") {
    p.kind = PieceKind::Arc;
    keys.insert(keys.end(), {"center", "radius", "start", "end", "points"});
  } else if (t == "circle") {
    p.kind = PieceKind::Circle;
    keys.insert(keys.end(), {"center", "radius", "start"});
  } else {
    std::string hint = suggest_key(t, kPieceTypes);
    if (hint.find("did you mean") == std::string::npos) hint = " (types: line, polyline, arc, circle, spline)";
    fail(child(ptr, "type"), "unknown piece type \"" + t + "\"" + hint);
  }
  check_keys(j, ptr, keys, "a " + t + " piece");
  const auto need = [&](const char* key, const std::string& hint) -> const Json& {
    if (!j.contains(key)) fail(ptr, "the " + t + " has no \"" + key + "\"; " + hint);
    return j[key];
  };
  if (p.kind == PieceKind::Arc && j.contains("points")) {
    for (const char* key : {"center", "radius", "start", "end"})
      if (j.contains(key))
        fail(child(ptr, key), "an arc is given either by \"points\" (start, a point on it, end) or by \"center\", "
                              "\"radius\", \"start\" and \"end\", not both; remove \"" + std::string(key) + "\"");
    p.points = points(j["points"], child(ptr, "points"));
  } else if (p.kind == PieceKind::Arc || p.kind == PieceKind::Circle) {
    const std::string hint = p.kind == PieceKind::Arc
                                 ? "an arc needs \"center\", \"radius\", \"start\" and \"end\" (angles in degrees), "
                                   "or \"points\": [start, a point on the arc, end]"
                                 : "a circle needs \"center\" [x, y] and \"radius\"";
    p.center = point(need("center", hint), child(ptr, "center"));
    p.radius = number(need("radius", hint), child(ptr, "radius"), "the radius");
    if (p.kind == PieceKind::Arc) {
      p.start_deg = number(need("start", hint), child(ptr, "start"), "the start angle");
      p.end_deg = number(need("end", hint), child(ptr, "end"), "the end angle");
    } else if (j.contains("start")) {
      p.start_deg = number(j["start"], child(ptr, "start"), "the start angle");
    }
  } else {
    p.points = points(need("points", "give its points as [[x0, y0], [x1, y1], ...]"), child(ptr, "points"));
  }
  if (j.contains("method")) {
    const Json& m = j["method"];
    const std::string mp = child(ptr, "method");
    if (!m.is_string()) fail(mp, "the method must be a string, not " + type_of(m));
    const std::string method = m.get<std::string>();
    if (method == "catmull-rom")
      p.method = SplineMethod::CatmullRom;
    else if (method == "natural")
      p.method = SplineMethod::Natural;
    else
      fail(mp, "unknown spline method \"" + method + "\"; use \"catmull-rom\" or \"natural\"");
  }
  if (j.contains("name")) p.name = name(j["name"], child(ptr, "name"));
  if (j.contains("nodes")) p.nodes = nodes(j["nodes"], child(ptr, "nodes"));
  if (j.contains("size")) {
    double from = 0.0, to = 0.0;
    size(j["size"], child(ptr, "size"), true, from, to);
    p.size = from;
    p.size_end = to;
    if (p.nodes > 0 && to == 0.0)
      fail(child(ptr, "size"), "give either \"nodes\" or a single \"size\", not both (with \"nodes\", \"size\" may be "
                               "a pair [from, to] that only sets the grading)");
  }
  return p;
}

/// "pieces", "name", "size" of a loop or leader.
template <class Chain>
Chain chain(const Json& j, const std::string& ptr, const std::string& what) {
  require_object(j, ptr, what);
  check_keys(j, ptr, {"pieces", "name", "size", "comment"}, what);
  Chain c;
  if (!j.contains("pieces"))
    fail(ptr, what + " has no \"pieces\"; give them as \"pieces\": [{\"type\": \"line\", \"points\": [...]}, ...]");
  const Json& ps = require_array(j["pieces"], child(ptr, "pieces"), "\"pieces\"");
  if (ps.empty()) fail(child(ptr, "pieces"), "\"pieces\" is empty; give at least one piece");
  for (std::size_t k = 0; k < ps.size(); ++k) c.pieces.push_back(piece(ps[k], child(child(ptr, "pieces"), k)));
  if (j.contains("name")) c.name = name(j["name"], child(ptr, "name"));
  if (j.contains("size")) {
    double to = 0.0;
    size(j["size"], child(ptr, "size"), false, c.size, to);
  }
  return c;
}

CurveSizeSource size_source(const Json& j, const std::string& ptr) {
  require_object(j, ptr, "a size source");
  check_keys(j, ptr, {"point", "line", "size", "growth", "comment"}, "a size source");
  CurveSizeSource s;
  if (j.contains("point") == j.contains("line"))
    fail(ptr, "a size source needs exactly one of \"point\": [x, y] or \"line\": [[x0, y0], [x1, y1]]");
  if (j.contains("point")) {
    s.points.push_back(point(j["point"], child(ptr, "point")));
  } else {
    const Json& line = j["line"];
    if (!line.is_array() || line.size() != 2)
      fail(child(ptr, "line"), "a line source must be two points [[x0, y0], [x1, y1]], not " +
                                   (line.is_array() ? "an array of " + std::to_string(line.size()) : type_of(line)));
    s.points = points(line, child(ptr, "line"));
  }
  if (!j.contains("size")) fail(ptr, "the size source has no \"size\"; give the edge length wanted at it");
  s.size = positive_size(j["size"], child(ptr, "size"), "the size");
  if (j.contains("growth")) {
    s.growth = number(j["growth"], child(ptr, "growth"), "the growth");
    if (!(s.growth >= 1.0))
      fail(child(ptr, "growth"), "the growth is " + format_number(s.growth) +
                                     "; give a rate >= 1 (1.2: edges 20% longer per edge length of distance)");
  }
  return s;
}

CurveDomain domain_of(const Json& root) {
  if (!root.is_object())
    fail("", "the top level must be an object such as {\"loops\": [...]}, not " + type_of(root));
  check_keys(root, "",
             {"$schema", "version", "description", "comment", "size", "tolerance", "loops", "leaders", "size_sources"},
             "the top level");
  CurveDomain d;
  if (root.contains("version")) {
    const Json& v = root["version"];
    if (!(v.is_number_integer() || v.is_number_unsigned()) || v.get<long long>() != 1)
      fail("/version", "version is " + v.dump() + "; this reader knows version 1 (or leave it out)");
  }
  for (const char* key : {"$schema", "description", "comment"})
    if (root.contains(key) && !root[key].is_string())
      fail(child("", key), std::string("\"") + key + "\" must be a string, not " + type_of(root[key]));
  if (root.contains("size")) {
    double to = 0.0;
    size(root["size"], "/size", false, d.size, to);
  }
  if (root.contains("tolerance")) d.tolerance = number(root["tolerance"], "/tolerance", "the tolerance");
  if (!root.contains("loops"))
    fail("", "there is no \"loops\"; give the outer boundary (and any holes) as \"loops\": [{\"pieces\": [...]}]");
  const Json& loops = require_array(root["loops"], "/loops", "\"loops\"");
  if (loops.empty()) fail("/loops", "\"loops\" is empty; give the outer boundary as the first loop");
  for (std::size_t l = 0; l < loops.size(); ++l)
    d.loops.push_back(chain<CurveLoop>(loops[l], child("/loops", l), l == 0 ? "the outer loop" : "a hole loop"));
  if (root.contains("leaders")) {
    const Json& leaders = require_array(root["leaders"], "/leaders", "\"leaders\"");
    for (std::size_t l = 0; l < leaders.size(); ++l)
      d.leaders.push_back(chain<CurveLeader>(leaders[l], child("/leaders", l), "a leader"));
  }
  if (root.contains("size_sources")) {
    const Json& sources = require_array(root["size_sources"], "/size_sources", "\"size_sources\"");
    for (std::size_t k = 0; k < sources.size(); ++k)
      d.size_sources.push_back(size_source(sources[k], child("/size_sources", k)));
  }
  return d;
}

/// An error located by a JSON pointer, moved to "FILE:LINE:COLUMN (pointer)".
[[noreturn]] void relocate(const InputError& e, const std::string& text, const std::string& file) {
  const std::string& pointer = e.where();
  if (!pointer.empty() && pointer.front() != '/') throw e;
  if (pointer.empty()) throw InputError(e.message(), file);
  const std::size_t at = detail::json::locate_pointer(text, pointer);
  throw InputError(e.message(), file + ":" + detail::json::line_column(text, at) + " (" + pointer + ")");
}

Json parse_text(const std::string& text, const std::string& file) {
  constexpr int kMaxDepth = 64;  // a domain nests 5 deep; this keeps every scan linear
  if (const auto deep = detail::json::find_too_deep(text, kMaxDepth))
    throw InputError("arrays and objects are nested more than " + std::to_string(kMaxDepth) +
                         " deep here; a domain file nests at most 5 levels, so check the brackets",
                     file + ":" + detail::json::line_column(text, *deep));
  if (const auto number = detail::json::find_overflowing_number(text))
    throw InputError("the number " + number->second.substr(0, 40) +
                         " is too large for a double (not finite); give a finite value",
                     file + ":" + detail::json::line_column(text, number->first));
  Json root;
  try {
    root = Json::parse(text, nullptr, true, true);
  } catch (const nlohmann::json::parse_error& e) {
    std::string what = e.what();
    const std::size_t colon = what.find(": ", what.find("parse error"));
    what = colon == std::string::npos ? what : what.substr(colon + 2);
    const std::size_t offset = e.byte > 0 ? e.byte - 1 : 0;
    throw InputError("invalid JSON: " + what +
                         " (look for a missing or extra comma, an unquoted key, a missing bracket, or NaN/Infinity, "
                         "which JSON does not allow)",
                     file + ":" + detail::json::line_column(text, offset));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(std::string("invalid JSON: ") + e.what(), file);
  }
  if (const auto repeat = detail::json::find_repeated_key(text))
    throw InputError("the key \"" + repeat->key + "\" appears twice in this object; keep one",
                     file + ":" + detail::json::line_column(text, repeat->offset) + " (" +
                         (repeat->object_pointer.empty() ? "/" : repeat->object_pointer) + ")");
  return root;
}

std::string read_stream(std::istream& in, const std::string& name) {
  std::string content;
  std::array<char, 1 << 16> chunk;
  while (in.read(chunk.data(), chunk.size()) || in.gcount() > 0) {
    content.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
    if (content.size() > kMaxFileBytes)
      throw InputError("the file is larger than 1 GiB; this is not a plausible domain file", name);
  }
  if (in.bad()) throw InputError("reading failed; check that the file is readable", name);
  return content;
}

Domain read_text(const std::string& text, const std::string& name, const DiscretizeOptions& options) {
  const CurveDomain model = parse_json_domain(text, name);
  try {
    return discretize(model, options);
  } catch (const InputError& e) {
    relocate(e, text, name);
  }
}

}  // namespace

CurveDomain parse_json_domain(const std::string& text, const std::string& name) {
  const Json root = parse_text(text, name);
  try {
    return domain_of(root);
  } catch (const InputError& e) {
    relocate(e, text, name);
  }
}

Domain read_json_domain(std::istream& in, const std::string& name, const DiscretizeOptions& options,
                        std::vector<std::string>* /*warnings*/) {
  return read_text(read_stream(in, name), name, options);
}

Domain read_json_domain(const std::string& path, const DiscretizeOptions& options, std::vector<std::string>* warnings) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot open the file; check the path and its permissions", path);
  return read_json_domain(in, path, options, warnings);
}

Domain read_domain(const std::string& path, double size, std::vector<std::string>* warnings) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".json") return read_json_domain(path, DiscretizeOptions{size}, warnings);
  return read_poly(path, PolyReadOptions{size}, warnings);
}

}  // namespace quadsplit
