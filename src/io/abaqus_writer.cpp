// Abaqus .inp writer: *NODE, one *ELEMENT block (ELSET=DOMAIN), and per
// boundary tag an *NSET of its nodes, an *ELSET of the quads on it, one
// *ELSET per element face number and a *SURFACE, TYPE=ELEMENT over them, so
// loads and boundary conditions can be applied by name. Per leader tag an
// *NSET. Ids are 1-based: node i is i + 1, quad q is q + 1.
//
// Abaqus quad faces: S1 runs node 1 -> 2, S2 2 -> 3, S3 3 -> 4, S4 4 -> 1.
// A boundary edge a -> b has the domain on its left, so it runs the same way
// as its quad, and its face is the k with quad[k] == a, quad[k+1] == b.
#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include "io/output_buffer.hpp"
#include "quadsplit/io.hpp"

namespace quadsplit {
namespace {

constexpr std::size_t max_name_length = 80;  ///< Abaqus limit on set and surface names
constexpr std::size_t ids_per_line = 16;     ///< Abaqus reads at most 16 entries per data line

const char* element_name(AbaqusElement element) {
  switch (element) {
    case AbaqusElement::CPS4: return "CPS4";
    case AbaqusElement::CPE4: return "CPE4";
    case AbaqusElement::CAX4: return "CAX4";
    case AbaqusElement::S4R: return "S4R";
  }
  return "CPS4";
}

/// Upper case, only letters, digits and '_', starting with a letter, short
/// enough for a "_S4" suffix within the limit.
std::string safe_name(const std::string& wanted) {
  std::string name;
  for (const char c : wanted) {
    const auto u = static_cast<unsigned char>(c);
    name += std::isalnum(u) != 0 && u < 128 ? static_cast<char>(std::toupper(u)) : '_';
  }
  if (name.empty() || std::isalpha(static_cast<unsigned char>(name[0])) == 0) name = std::string("T_") += name;
  name.resize(std::min(name.size(), max_name_length - 8));
  return name;
}

/// safe_name made unique against `taken` (which it joins) by a numeric suffix.
std::string unique_name(const std::string& wanted, std::vector<std::string>& taken) {
  const std::string base = safe_name(wanted);
  std::string name = base;
  for (int k = 2; std::find(taken.begin(), taken.end(), name) != taken.end(); ++k) {
    name = base;
    name += '_';
    name += std::to_string(k);
  }
  taken.push_back(name);
  return name;
}

/// prefix + tag, a negative tag as "M<abs>". Appended piecewise: GCC 12 warns
/// falsely (-Wrestrict) on "literal" + std::string.
std::string tag_name(const char* prefix, int tag) {
  std::string name(prefix);
  if (tag < 0) name += 'M';
  name += std::to_string(tag < 0 ? -static_cast<long long>(tag) : static_cast<long long>(tag));
  return name;
}

/// The edges of one tag and the set name they get.
struct TagGroup {
  int tag = 0;
  std::string name;
  std::vector<const TaggedEdge*> edges;
};

std::vector<TagGroup> group_by_tag(const QuadMesh& mesh, const std::vector<TaggedEdge>& edges, const char* prefix,
                                   std::vector<std::string>& taken) {
  std::map<int, std::vector<const TaggedEdge*>> by_tag;
  for (const TaggedEdge& e : edges) by_tag[e.tag].push_back(&e);
  std::vector<TagGroup> groups;
  for (auto& [tag, list] : by_tag) {
    const auto it = mesh.tag_names.find(tag);
    const std::string wanted = it != mesh.tag_names.end() && !it->second.empty() ? it->second : tag_name(prefix, tag);
    groups.push_back({tag, unique_name(wanted, taken), std::move(list)});
  }
  return groups;
}

/// Writes 1-based ids, at most 16 a line.
void write_id_lines(detail::OutputBuffer& out, const std::vector<std::int64_t>& ids) {
  for (std::size_t i = 0; i < ids.size(); ++i) {
    out << ids[i];
    out << ((i + 1) % ids_per_line == 0 || i + 1 == ids.size() ? "\n" : ", ");
  }
}

std::vector<std::int64_t> sorted_unique(std::vector<std::int64_t> ids) {
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  return ids;
}

std::vector<std::int64_t> node_set(const TagGroup& group) {
  std::vector<std::int64_t> ids;
  ids.reserve(2 * group.edges.size());
  for (const TaggedEdge* e : group.edges) {
    ids.push_back(std::int64_t{e->a} + 1);
    ids.push_back(std::int64_t{e->b} + 1);
  }
  return sorted_unique(std::move(ids));
}

std::uint64_t edge_key(std::int32_t a, std::int32_t b) {
  return (std::uint64_t{static_cast<std::uint32_t>(a)} << 32) | static_cast<std::uint32_t>(b);
}

/// (quad, face 0..3) of every boundary edge, found by its direction; quad -1
/// for an edge no quad runs a -> b (not a valid mesh; the edge gets no face).
std::vector<std::array<std::int64_t, 2>> boundary_faces(const QuadMesh& mesh) {
  std::unordered_map<std::uint64_t, std::size_t> index;
  index.reserve(mesh.boundary_edges.size());
  for (std::size_t i = 0; i < mesh.boundary_edges.size(); ++i) {
    index.emplace(edge_key(mesh.boundary_edges[i].a, mesh.boundary_edges[i].b), i);
  }
  std::vector<std::array<std::int64_t, 2>> faces(mesh.boundary_edges.size(), {-1, -1});
  for (std::size_t q = 0; q < mesh.quads.size(); ++q) {
    for (std::size_t k = 0; k < 4; ++k) {
      const auto it = index.find(edge_key(mesh.quads[q][k], mesh.quads[q][(k + 1) % 4]));
      if (it != index.end()) faces[it->second] = {static_cast<std::int64_t>(q), static_cast<std::int64_t>(k)};
    }
  }
  return faces;
}

}  // namespace

void write_abaqus(const QuadMesh& mesh, std::ostream& stream, AbaqusElement element) {
  std::vector<std::string> taken{"DOMAIN"};
  const std::vector<TagGroup> boundary = group_by_tag(mesh, mesh.boundary_edges, "BOUNDARY_", taken);
  const std::vector<TagGroup> leaders = group_by_tag(mesh, mesh.leader_edges, "LEADER_", taken);
  const auto faces = boundary_faces(mesh);
  const bool shell = element == AbaqusElement::S4R;

  detail::OutputBuffer out(stream);
  out << "*HEADING\nquadsplit mesh: " << mesh.nodes.size() << " nodes, " << mesh.quads.size() << " "
      << element_name(element) << " elements\n** Written by quadsplit. Node and element ids are 1-based.\n";
  out << "*NODE\n";
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
    out << i + 1 << ", " << mesh.nodes[i].x << ", " << mesh.nodes[i].y << (shell ? ", 0\n" : "\n");
  }
  out << "*ELEMENT, TYPE=" << element_name(element) << ", ELSET=DOMAIN\n";
  for (std::size_t q = 0; q < mesh.quads.size(); ++q) {
    const auto& quad = mesh.quads[q];
    out << q + 1 << ", " << quad[0] + 1 << ", " << quad[1] + 1 << ", " << quad[2] + 1 << ", " << quad[3] + 1 << '\n';
  }

  // Edge pointers of a group index into mesh.boundary_edges, which `faces` follows.
  for (const TagGroup& group : boundary) {
    out << "** boundary tag " << group.tag << '\n';
    out << "*NSET, NSET=" << group.name << '\n';
    write_id_lines(out, node_set(group));
    std::array<std::vector<std::int64_t>, 4> by_face;
    std::vector<std::int64_t> all;
    for (const TaggedEdge* e : group.edges) {
      const auto [quad, face] = faces[static_cast<std::size_t>(e - mesh.boundary_edges.data())];
      if (quad < 0) continue;
      by_face[static_cast<std::size_t>(face)].push_back(quad + 1);
      all.push_back(quad + 1);
    }
    all = sorted_unique(std::move(all));
    if (all.empty()) continue;
    out << "*ELSET, ELSET=" << group.name << '\n';
    write_id_lines(out, all);
    for (std::size_t k = 0; k < 4; ++k) {
      if (by_face[k].empty()) continue;
      out << "*ELSET, ELSET=" << group.name << "_S" << k + 1 << '\n';
      by_face[k] = sorted_unique(by_face[k]);
      write_id_lines(out, by_face[k]);
    }
    out << "*SURFACE, TYPE=ELEMENT, NAME=" << group.name << '\n';
    for (std::size_t k = 0; k < 4; ++k) {
      if (!by_face[k].empty()) out << group.name << "_S" << k + 1 << ", S" << k + 1 << '\n';
    }
  }
  for (const TagGroup& group : leaders) {
    out << "** leader tag " << group.tag << '\n';
    out << "*NSET, NSET=" << group.name << '\n';
    write_id_lines(out, node_set(group));
  }
  out.finish();
}

}  // namespace quadsplit
