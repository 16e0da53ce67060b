// Gmsh .msh reader for quad meshes: MSH 4.1 (ASCII and binary) and MSH 2.x
// (ASCII and binary). Reads $MeshFormat, $PhysicalNames, $Entities (4.1: the
// physical tags of each entity), $Nodes and $Elements; other sections are
// skipped. 4-node quads (type 3) are kept; 9- and 8-node quads (10, 16) by
// their corners, with a warning; other 2D and 3D elements are counted; line
// elements (1, 8, 26-28) tag the mesh edges between their end nodes.
#include <algorithm>
#include <string>
#include <unordered_map>
#include <vector>

#include "io/mesh_read_common.hpp"

namespace quadsplit::detail::reading {
namespace {

/// Nodes and dimension of a Gmsh element type; nodes 0 for an unknown type.
struct ElementType {
  int nodes;
  int dim;
};
ElementType element_type(std::int64_t type) {
  switch (type) {
    case 1: return {2, 1};
    case 2: return {3, 2};
    case 3: return {4, 2};
    case 4: return {4, 3};
    case 5: return {8, 3};
    case 6: return {6, 3};
    case 7: return {5, 3};
    case 8: return {3, 1};
    case 9: return {6, 2};
    case 10: return {9, 2};
    case 11: return {10, 3};
    case 12: return {27, 3};
    case 13: return {18, 3};
    case 14: return {14, 3};
    case 15: return {1, 0};
    case 16: return {8, 2};
    case 17: return {20, 3};
    case 18: return {15, 3};
    case 19: return {13, 3};
    case 20: return {9, 2};
    case 21: return {10, 2};
    case 22: return {12, 2};
    case 23: return {15, 2};
    case 24: return {15, 2};
    case 25: return {21, 2};
    case 26: return {4, 1};
    case 27: return {5, 1};
    case 28: return {6, 1};
    case 29: return {20, 3};
    case 30: return {35, 3};
    case 31: return {56, 3};
    case 36: return {16, 2};
    case 37: return {25, 2};
    case 92: return {64, 3};
    case 93: return {125, 3};
    default: return {0, 0};
  }
}

/// File node tag -> index into RawMesh::nodes.
class NodeIndex {
 public:
  void add(std::int64_t tag, std::int64_t index, Scanner& s) {
    if (tag < 0) s.fail("negative node tag " + std::to_string(tag));
    if (!map_.emplace(tag, index).second) s.fail("node tag " + std::to_string(tag) + " appears twice");
  }
  std::int64_t at(std::int64_t tag, Scanner& s) const {
    const auto it = map_.find(tag);
    if (it == map_.end()) s.fail("element refers to node " + std::to_string(tag) + ", which $Nodes does not define");
    return it->second;
  }
  void reserve(std::size_t n) { map_.reserve(n); }

 private:
  std::unordered_map<std::int64_t, std::int64_t> map_;
};

struct MshState {
  MshState(Scanner& scanner, RawMesh& mesh) : s(scanner), raw(mesh) {}
  Scanner& s;
  RawMesh& raw;
  bool binary = false;
  bool swap = false;
  bool v4 = true;
  NodeIndex index;
  std::map<std::pair<int, int>, int> entity_physical;  ///< (dim, entity) -> first physical tag
  std::map<int, std::string> curve_names;             ///< physical curve names
  std::size_t corner_only_quads = 0;
  bool have_nodes = false;

  // Values of the 4.1 binary types (int: 4 bytes, size_t: 8 bytes), or text.
  std::int64_t get_int(const char* what) {
    return binary ? std::int64_t{s.binary<std::int32_t>(swap, what)} : s.integer(what);
  }
  std::int64_t get_size(const char* what) {
    if (!binary) return s.integer(what);
    const std::uint64_t v = s.binary<std::uint64_t>(swap, what);
    if (v > (std::uint64_t{1} << 62)) s.fail(std::string("implausible ") + what);
    return static_cast<std::int64_t>(v);
  }
  double get_double(const char* what) { return binary ? s.binary<double>(swap, what) : s.real(what); }
  std::int64_t count(const char* what) {
    const std::int64_t n = get_size(what);
    if (n < 0 || static_cast<std::size_t>(n) > s.bytes().size()) s.fail(std::string("implausible ") + what);
    return n;
  }
};

void read_format(MshState& st) {
  Scanner& s = st.s;
  const std::string_view version = s.word();
  const std::int64_t file_type = s.integer("file type");
  const std::int64_t data_size = s.integer("data size");
  if (version == "4.1") {
    st.v4 = true;
  } else if (version.size() >= 2 && version.substr(0, 2) == "2.") {
    st.v4 = false;
  } else {
    s.fail("MSH version " + std::string(version) + " is not supported: use 4.1 or 2.2");
  }
  if (file_type != 0 && file_type != 1) s.fail("file type must be 0 (ASCII) or 1 (binary)");
  st.binary = file_type == 1;
  if (st.binary && data_size != 8) s.fail("binary data size must be 8");
  if (st.binary) {
    s.line();  // rest of the header line
    const auto one = s.binary<std::int32_t>(false, "the byte-order integer");
    if (one == 1) {
      st.swap = false;
    } else if (one == 0x01000000) {
      st.swap = true;
    } else {
      s.fail("bad byte-order integer after the binary header");
    }
  }
  st.raw.format = std::string(st.v4 ? "msh41" : "msh22") + (st.binary ? "b" : "");
}

void read_physical_names(MshState& st) {
  Scanner& s = st.s;
  const std::int64_t n = s.integer("number of physical names");
  for (std::int64_t i = 0; i < n; ++i) {
    const std::int64_t dim = s.integer("physical dimension");
    const std::int64_t tag = s.integer("physical tag");
    s.skip_blanks();
    std::string_view rest = s.line();
    if (rest.size() >= 2 && rest.front() == '"') {
      const auto close = rest.find('"', 1);
      rest = rest.substr(1, close == std::string_view::npos ? std::string_view::npos : close - 1);
    }
    if (dim == 1) st.curve_names[static_cast<int>(tag)] = std::string(rest);
  }
}

void read_entities(MshState& st) {
  std::int64_t counts[4];
  for (std::int64_t& c : counts) c = st.count("number of entities");
  for (int dim = 0; dim < 4; ++dim) {
    for (std::int64_t e = 0; e < counts[dim]; ++e) {
      const auto tag = static_cast<int>(st.get_int("entity tag"));
      for (int k = 0; k < (dim == 0 ? 3 : 6); ++k) st.get_double("entity coordinates");
      const std::int64_t physicals = st.count("number of physical tags");
      for (std::int64_t p = 0; p < physicals; ++p) {
        const auto physical = static_cast<int>(st.get_int("physical tag"));
        if (p == 0) st.entity_physical[{dim, tag}] = physical;
      }
      if (dim > 0) {
        const std::int64_t bounding = st.count("number of bounding entities");
        for (std::int64_t b = 0; b < bounding; ++b) st.get_int("bounding entity");
      }
    }
  }
}

void add_node(MshState& st, std::int64_t tag, double x, double y, double z) {
  st.index.add(tag, static_cast<std::int64_t>(st.raw.nodes.size()), st.s);
  st.raw.nodes.push_back({x, y});
  st.raw.z.push_back(z);
}

void read_nodes_v4(MshState& st) {
  const std::int64_t blocks = st.count("number of node blocks");
  const std::int64_t total = st.count("number of nodes");
  st.get_size("minimum node tag");
  st.get_size("maximum node tag");
  st.index.reserve(static_cast<std::size_t>(total));
  st.raw.nodes.reserve(static_cast<std::size_t>(total));
  st.raw.z.reserve(static_cast<std::size_t>(total));
  std::vector<std::int64_t> tags;
  for (std::int64_t b = 0; b < blocks; ++b) {
    const std::int64_t dim = st.get_int("entity dimension");
    st.get_int("entity tag");
    const std::int64_t parametric = st.get_int("parametric flag");
    const std::int64_t n = st.count("number of nodes in block");
    tags.resize(static_cast<std::size_t>(n));
    for (std::int64_t& t : tags) t = st.get_size("node tag");
    const std::int64_t extra = parametric != 0 ? dim : 0;
    for (std::int64_t t : tags) {
      const double x = st.get_double("x");
      const double y = st.get_double("y");
      const double z = st.get_double("z");
      for (std::int64_t k = 0; k < extra; ++k) st.get_double("parametric coordinate");
      add_node(st, t, x, y, z);
    }
  }
  st.have_nodes = true;
}

void read_nodes_v2(MshState& st) {
  Scanner& s = st.s;
  const std::int64_t n = s.integer("number of nodes");
  if (n < 0 || static_cast<std::size_t>(n) > s.bytes().size()) s.fail("implausible number of nodes");
  st.index.reserve(static_cast<std::size_t>(n));
  if (st.binary) s.line();
  for (std::int64_t i = 0; i < n; ++i) {
    const std::int64_t tag = st.binary ? std::int64_t{s.binary<std::int32_t>(st.swap, "node tag")} : s.integer("node tag");
    const double x = st.get_double("x");
    const double y = st.get_double("y");
    const double z = st.get_double("z");
    add_node(st, tag, x, y, z);
  }
  st.have_nodes = true;
}

/// One element: its type, file id, the line tag (for lines) and node tags.
void add_element(MshState& st, std::int64_t type, std::int64_t id, int line_tag, const std::int64_t* nodes) {
  const ElementType et = element_type(type);
  if (et.dim == 2) {
    if (type != 3 && type != 10 && type != 16) {
      ++st.raw.other_cells;
      return;
    }
    if (type != 3) ++st.corner_only_quads;
    std::array<std::int64_t, 4> q{};
    for (std::size_t k = 0; k < 4; ++k) q[k] = st.index.at(nodes[k], st.s);
    st.raw.quads.push_back(q);
    st.raw.quad_ids.push_back(static_cast<long long>(id));
  } else if (et.dim == 3) {
    ++st.raw.other_cells;
  } else if (et.dim == 1) {
    st.raw.edges.push_back({st.index.at(nodes[0], st.s), st.index.at(nodes[1], st.s), line_tag});
  }
}

void read_elements_v4(MshState& st) {
  if (!st.have_nodes) st.s.fail("$Elements before $Nodes");
  const std::int64_t blocks = st.count("number of element blocks");
  const std::int64_t total = st.count("number of elements");
  st.get_size("minimum element tag");
  st.get_size("maximum element tag");
  st.raw.quads.reserve(static_cast<std::size_t>(total));
  std::vector<std::int64_t> nodes;
  for (std::int64_t b = 0; b < blocks; ++b) {
    const auto dim = static_cast<int>(st.get_int("entity dimension"));
    const auto entity = static_cast<int>(st.get_int("entity tag"));
    const std::int64_t type = st.get_int("element type");
    const std::int64_t n = st.count("number of elements in block");
    const ElementType et = element_type(type);
    if (et.nodes == 0) st.s.fail("unknown element type " + std::to_string(type));
    const auto physical = st.entity_physical.find({dim, entity});
    const int line_tag = physical != st.entity_physical.end() ? physical->second : entity;
    nodes.resize(static_cast<std::size_t>(et.nodes));
    for (std::int64_t e = 0; e < n; ++e) {
      const std::int64_t id = st.get_size("element tag");
      for (std::int64_t& node : nodes) node = st.get_size("node tag");
      add_element(st, type, id, line_tag, nodes.data());
    }
  }
}

void read_elements_v2(MshState& st) {
  Scanner& s = st.s;
  if (!st.have_nodes) s.fail("$Elements before $Nodes");
  const std::int64_t total = s.integer("number of elements");
  if (total < 0 || static_cast<std::size_t>(total) > s.bytes().size()) s.fail("implausible number of elements");
  std::vector<std::int64_t> tags;
  std::vector<std::int64_t> nodes;
  auto element = [&](std::int64_t id, std::int64_t type) {
    int line_tag = 0;
    if (!tags.empty()) line_tag = static_cast<int>(tags[0] != 0 || tags.size() < 2 ? tags[0] : tags[1]);
    add_element(st, type, id, line_tag, nodes.data());
  };
  if (!st.binary) {
    for (std::int64_t e = 0; e < total; ++e) {
      const std::int64_t id = s.integer("element id");
      const std::int64_t type = s.integer("element type");
      const ElementType et = element_type(type);
      if (et.nodes == 0) s.fail("unknown element type " + std::to_string(type));
      const std::int64_t ntags = s.integer("number of element tags");
      if (ntags < 0 || ntags > 100) s.fail("implausible number of element tags");
      tags.resize(static_cast<std::size_t>(ntags));
      for (std::int64_t& t : tags) t = s.integer("element tag");
      nodes.resize(static_cast<std::size_t>(et.nodes));
      for (std::int64_t& node : nodes) node = s.integer("node tag");
      element(id, type);
    }
    return;
  }
  s.line();
  for (std::int64_t done = 0; done < total;) {
    const std::int64_t type = s.binary<std::int32_t>(st.swap, "element type");
    const std::int64_t n = s.binary<std::int32_t>(st.swap, "number of elements");
    const std::int64_t ntags = s.binary<std::int32_t>(st.swap, "number of tags");
    const ElementType et = element_type(type);
    if (et.nodes == 0) s.fail("unknown element type " + std::to_string(type));
    if (n <= 0 || n > total - done || ntags < 0 || ntags > 100) s.fail("bad element block header");
    tags.resize(static_cast<std::size_t>(ntags));
    nodes.resize(static_cast<std::size_t>(et.nodes));
    for (std::int64_t e = 0; e < n; ++e) {
      const std::int64_t id = s.binary<std::int32_t>(st.swap, "element id");
      for (std::int64_t& t : tags) t = s.binary<std::int32_t>(st.swap, "element tag");
      for (std::int64_t& node : nodes) node = s.binary<std::int32_t>(st.swap, "node tag");
      element(id, type);
    }
    done += n;
  }
}

/// Moves past "$End<name>", which must follow (after white space) unless `search`.
void end_section(Scanner& s, std::string_view name, bool search) {
  const std::string marker = "$End" + std::string(name);
  if (search) {
    const auto at = s.bytes().find(marker, s.position());
    if (at == std::string_view::npos) s.fail("missing " + marker);
    s.seek(at + marker.size());
    return;
  }
  if (s.word() != marker) s.fail("expected " + marker);
}

}  // namespace

QuadMesh finish_msh(const std::string& path, const std::string& bytes, MeshReadInfo* info) {
  Scanner s(bytes, path);
  RawMesh raw;
  MshState st(s, raw);
  bool have_format = false;
  while (true) {
    s.skip_space();
    if (s.at_end()) break;
    const std::string_view header = s.line();
    if (header.empty() || header[0] != '$') s.fail("expected a $Section line");
    std::string_view name = header.substr(1);
    while (!name.empty() && Scanner::is_space(name.back())) name.remove_suffix(1);
    if (name == "MeshFormat") {
      read_format(st);
      have_format = true;
      end_section(s, name, false);
      continue;
    }
    if (!have_format) s.fail("the file does not start with $MeshFormat");
    if (name == "PhysicalNames") {
      read_physical_names(st);
      end_section(s, name, false);
    } else if (name == "Entities" && st.v4) {
      read_entities(st);
      end_section(s, name, false);
    } else if (name == "Nodes") {
      st.v4 ? read_nodes_v4(st) : read_nodes_v2(st);
      end_section(s, name, false);
    } else if (name == "Elements") {
      st.v4 ? read_elements_v4(st) : read_elements_v2(st);
      end_section(s, name, false);
    } else if (name == "PartitionedEntities") {
      s.fail("partitioned meshes are not supported");
    } else {
      end_section(s, name, true);
    }
  }
  if (!have_format) s.fail("not a Gmsh mesh: no $MeshFormat");
  if (!st.have_nodes) s.fail("no $Nodes section");
  if (st.corner_only_quads > 0) {
    raw.warnings.push_back(std::to_string(st.corner_only_quads) + " higher-order quads checked by their corners");
  }
  for (const auto& [tag, name] : st.curve_names) raw.tag_names[tag] = name;
  return finish_mesh(std::move(raw), path, info);
}

}  // namespace quadsplit::detail::reading
