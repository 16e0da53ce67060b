// Abaqus .inp reader for quad meshes: *NODE, *ELEMENT (4-node quad types
// kept, other types with three or more nodes counted, 2-node ones skipped),
// *ELSET (ids, GENERATE, or names of other sets) and *SURFACE, TYPE=ELEMENT
// (an element set or element with a face S1..S4), whose faces tag the
// boundary: surfaces get tags 1, 2, ... in file order, named after them.
// Keywords are case-insensitive; "**" lines are comments; a data line ending
// in ',' continues on the next. *INCLUDE and parts/instances with their own
// numbering are not supported.
#include <algorithm>
#include <cctype>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "io/mesh_read_common.hpp"

namespace quadsplit::detail::reading {
namespace {

std::string upper(std::string_view s) {
  std::string u(s);
  std::transform(u.begin(), u.end(), u.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return u;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && Scanner::is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && Scanner::is_space(s.back())) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split_commas(std::string_view line) {
  std::vector<std::string_view> parts;
  while (true) {
    const auto comma = line.find(',');
    parts.push_back(trim(line.substr(0, comma)));
    if (comma == std::string_view::npos) break;
    line.remove_prefix(comma + 1);
  }
  return parts;
}

/// A keyword line: the keyword (upper case, no '*') and its parameters (keys upper case).
struct Keyword {
  std::string name;
  std::unordered_map<std::string, std::string> parameters;
  bool has(const std::string& key) const { return parameters.count(key) != 0; }
  std::string get(const std::string& key) const {
    const auto it = parameters.find(key);
    return it == parameters.end() ? std::string() : it->second;
  }
};

Keyword parse_keyword(std::string_view line) {
  Keyword k;
  const auto parts = split_commas(line.substr(1));
  k.name = upper(parts[0]);
  for (std::size_t i = 1; i < parts.size(); ++i) {
    const auto eq = parts[i].find('=');
    if (eq == std::string_view::npos) {
      k.parameters[upper(parts[i])] = "";
    } else {
      k.parameters[upper(trim(parts[i].substr(0, eq)))] = std::string(trim(parts[i].substr(eq + 1)));
    }
  }
  return k;
}

/// Abaqus element types of 4-node quadrilaterals (by prefix: CPS4R, S4R5, ... match).
bool is_quad_type(const std::string& type) {
  static const char* const prefixes[] = {"CPS4", "CPE4", "CAX4", "CGAX4", "CPEG4", "S4", "M3D4", "R3D4", "SFM3D4",
                                         "DC2D4", "DCAX4", "AC2D4", "ACAX4", "DS4", "CGPE4", "CPE4P", "CAX4P"};
  for (const char* p : prefixes) {
    const std::string_view prefix(p);
    if (type.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string_view rest = std::string_view(type).substr(prefix.size());
    // A digit right after the 4 would be another element (S4 vs. S45 does not exist, but CPS4 vs. none).
    if (rest.empty() || !std::isdigit(static_cast<unsigned char>(rest[0])) || prefix == "S4") return true;
  }
  return false;
}

struct InpState {
  InpState(Scanner& scanner, RawMesh& mesh) : s(scanner), raw(mesh) {}
  Scanner& s;
  RawMesh& raw;
  std::unordered_map<std::int64_t, std::int64_t> node_index;     ///< node number -> index
  std::unordered_map<std::int64_t, std::size_t> quad_index;      ///< element number -> quad
  std::unordered_map<std::string, std::vector<std::int64_t>> elsets;  ///< upper-case name -> element numbers
  int next_surface_tag = 1;
};

/// Logical data lines (continuations joined) until the next keyword line.
std::vector<std::string> data_lines(Scanner& s) {
  std::vector<std::string> lines;
  std::string pending;
  while (!s.at_end()) {
    const std::size_t start = s.position();
    const std::string_view line = trim(s.line());
    if (line.rfind("**", 0) == 0) continue;
    if (!line.empty() && line[0] == '*') {
      s.seek(start);
      break;
    }
    if (line.empty()) continue;
    pending += line;
    if (line.back() == ',') continue;
    lines.push_back(std::move(pending));
    pending.clear();
  }
  if (!pending.empty()) lines.push_back(std::move(pending));
  return lines;
}

std::int64_t integer_of(std::string_view text, const Scanner& s, const char* what) {
  Scanner n(text, s.path());
  const std::int64_t v = n.integer(what);
  n.skip_space();
  if (!n.at_end()) s.fail(std::string("expected ") + what + ", got '" + std::string(text) + "'");
  return v;
}

double real_of(std::string_view text, const Scanner& s) {
  Scanner n(text, s.path());
  const double v = n.real("a coordinate");
  n.skip_space();
  if (!n.at_end()) s.fail("expected a coordinate, got '" + std::string(text) + "'");
  return v;
}

void read_nodes(InpState& st) {
  for (const std::string& line : data_lines(st.s)) {
    const auto parts = split_commas(line);
    const std::int64_t id = integer_of(parts[0], st.s, "a node number");
    double c[3] = {0.0, 0.0, 0.0};
    for (std::size_t k = 1; k < parts.size() && k <= 3; ++k) {
      if (!parts[k].empty()) c[k - 1] = real_of(parts[k], st.s);
    }
    if (!st.node_index.emplace(id, static_cast<std::int64_t>(st.raw.nodes.size())).second) {
      st.s.fail("node " + std::to_string(id) + " is defined twice");
    }
    st.raw.nodes.push_back({c[0], c[1]});
    st.raw.z.push_back(c[2]);
  }
}

void read_elements(InpState& st, const Keyword& k) {
  const std::string type = upper(k.get("TYPE"));
  if (type.empty()) st.s.fail("*ELEMENT without TYPE");
  const bool quad = is_quad_type(type);
  std::vector<std::int64_t> numbers;
  for (const std::string& line : data_lines(st.s)) {
    std::vector<std::int64_t> ids;
    for (std::string_view part : split_commas(line)) {
      if (!part.empty()) ids.push_back(integer_of(part, st.s, "an element or node number"));
    }
    if (ids.empty()) continue;
    numbers.push_back(ids[0]);
    const std::size_t nodes = ids.size() - 1;
    if (quad && nodes == 4) {
      std::array<std::int64_t, 4> q{};
      for (std::size_t i = 0; i < 4; ++i) {
        const auto it = st.node_index.find(ids[i + 1]);
        if (it == st.node_index.end()) {
          st.s.fail("element " + std::to_string(ids[0]) + " uses node " + std::to_string(ids[i + 1]) +
                    ", which no *NODE defines");
        }
        q[i] = it->second;
      }
      if (!st.quad_index.emplace(ids[0], st.raw.quads.size()).second) {
        st.s.fail("element " + std::to_string(ids[0]) + " is defined twice");
      }
      st.raw.quads.push_back(q);
      st.raw.quad_ids.push_back(static_cast<long long>(ids[0]));
    } else if (nodes >= 3) {
      ++st.raw.other_cells;
    }
  }
  if (k.has("ELSET")) {
    auto& set = st.elsets[upper(k.get("ELSET"))];
    set.insert(set.end(), numbers.begin(), numbers.end());
  }
}

void read_elset(InpState& st, const Keyword& k) {
  auto& set = st.elsets[upper(k.get("ELSET"))];
  const bool generate = k.has("GENERATE");
  for (const std::string& line : data_lines(st.s)) {
    const auto parts = split_commas(line);
    if (generate) {
      if (parts.size() < 2) st.s.fail("GENERATE needs first, last[, step]");
      const std::int64_t first = integer_of(parts[0], st.s, "a first element");
      const std::int64_t last = integer_of(parts[1], st.s, "a last element");
      const std::int64_t step = parts.size() > 2 && !parts[2].empty() ? integer_of(parts[2], st.s, "a step") : 1;
      if (step <= 0 || last < first || last - first > std::int64_t{1} << 31) st.s.fail("bad GENERATE range");
      for (std::int64_t e = first; e <= last; e += step) set.push_back(e);
      continue;
    }
    for (std::string_view part : parts) {
      if (part.empty()) continue;
      if (std::isdigit(static_cast<unsigned char>(part[0])) != 0 || part[0] == '-') {
        set.push_back(integer_of(part, st.s, "an element number"));
      } else {
        const auto other = st.elsets.find(upper(part));
        if (other != st.elsets.end()) set.insert(set.end(), other->second.begin(), other->second.end());
      }
    }
  }
}

void read_surface(InpState& st, const Keyword& k) {
  const std::string type = k.has("TYPE") ? upper(k.get("TYPE")) : "ELEMENT";
  const std::vector<std::string> lines = data_lines(st.s);
  if (type != "ELEMENT") return;
  const int tag = st.next_surface_tag++;
  st.raw.tag_names[tag] = k.get("NAME");
  for (const std::string& line : lines) {
    const auto parts = split_commas(line);
    if (parts.size() < 2) continue;
    const std::string face = upper(parts[1]);
    if (face.size() != 2 || face[0] != 'S' || face[1] < '1' || face[1] > '4') continue;
    const std::size_t side = static_cast<std::size_t>(face[1] - '1');
    std::vector<std::int64_t> elements;
    if (!parts[0].empty() && (std::isdigit(static_cast<unsigned char>(parts[0][0])) != 0)) {
      elements.push_back(integer_of(parts[0], st.s, "an element number"));
    } else {
      const auto set = st.elsets.find(upper(parts[0]));
      if (set == st.elsets.end()) st.s.fail("*SURFACE refers to element set '" + std::string(parts[0]) + "', which is not defined before it");
      elements = set->second;
    }
    for (std::int64_t e : elements) {
      const auto q = st.quad_index.find(e);
      if (q == st.quad_index.end()) continue;
      const auto& quad = st.raw.quads[q->second];
      st.raw.edges.push_back({quad[side], quad[(side + 1) % 4], tag});
    }
  }
}

}  // namespace

QuadMesh finish_inp(const std::string& path, const std::string& bytes, MeshReadInfo* info) {
  Scanner s(bytes, path);
  RawMesh raw;
  raw.format = "inp";
  InpState st(s, raw);
  bool any_keyword = false;
  while (!s.at_end()) {
    const std::string_view line = trim(s.line());
    if (line.empty() || line.rfind("**", 0) == 0) continue;
    if (line[0] != '*') continue;  // data of a keyword we skip
    any_keyword = true;
    const Keyword k = parse_keyword(line);
    if (k.name == "NODE") {
      read_nodes(st);
    } else if (k.name == "ELEMENT") {
      read_elements(st, k);
    } else if (k.name == "ELSET") {
      read_elset(st, k);
    } else if (k.name == "SURFACE") {
      read_surface(st, k);
    } else if (k.name == "INCLUDE") {
      s.fail("*INCLUDE is not supported");
    } else if (k.name == "INSTANCE" && !raw.nodes.empty()) {
      s.fail("several parts or instances are not supported");
    }
  }
  if (!any_keyword) s.fail("not an Abaqus input file: no keyword lines");
  if (raw.nodes.empty()) s.fail("no *NODE data");
  return finish_mesh(std::move(raw), path, info);
}

}  // namespace quadsplit::detail::reading
