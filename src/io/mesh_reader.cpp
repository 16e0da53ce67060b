// read_mesh: picks the reader by extension, then turns what it found into a
// QuadMesh: drops nodes no quad uses, derives the boundary edges (used by one
// quad, oriented with it) and tags them from the file's line elements.
#include <algorithm>
#include <cmath>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include "io/mesh_read_common.hpp"

namespace quadsplit {
namespace detail::reading {
namespace {

std::uint64_t undirected_key(std::int32_t a, std::int32_t b) {
  const auto lo = static_cast<std::uint32_t>(std::min(a, b));
  const auto hi = static_cast<std::uint32_t>(std::max(a, b));
  return (std::uint64_t{lo} << 32) | hi;
}

std::string number_text(double v) {
  char text[32];
  return {text, std::to_chars(text, text + sizeof text, v).ptr};
}

}  // namespace

QuadMesh finish_mesh(RawMesh raw, const std::string& path, MeshReadInfo* info) {
  const std::size_t n = raw.nodes.size();
  for (const auto& q : raw.quads) {
    for (std::int64_t id : q) {
      if (id < 0 || static_cast<std::size_t>(id) >= n) throw InputError("quad refers to a missing node", path);
    }
  }
  // Keep the nodes quads use, in file order.
  std::vector<std::int64_t> new_index(n, -1);
  for (const auto& q : raw.quads) {
    for (std::int64_t id : q) new_index[static_cast<std::size_t>(id)] = 0;
  }
  QuadMesh mesh;
  std::size_t unused = 0;
  bool z_varies = false;
  double z0 = 0.0;
  bool have_z = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (new_index[i] < 0) {
      ++unused;
      continue;
    }
    if (mesh.nodes.size() >= static_cast<std::size_t>(INT32_MAX)) throw InputError("too many nodes", path);
    new_index[i] = static_cast<std::int64_t>(mesh.nodes.size());
    mesh.nodes.push_back(raw.nodes[i]);
    const double z = i < raw.z.size() ? raw.z[i] : 0.0;
    if (!have_z) {
      z0 = z;
      have_z = true;
    } else if (z != z0) {
      z_varies = true;
    }
  }
  if (z_varies) throw InputError("the mesh is not planar (node z coordinates differ): only 2D meshes in the xy plane can be checked", path);
  if (have_z && z0 != 0.0) raw.warnings.push_back("every node has z = " + number_text(z0) + "; z is ignored");

  mesh.quads.reserve(raw.quads.size());
  for (const auto& q : raw.quads) {
    mesh.quads.push_back({static_cast<std::int32_t>(new_index[q[0]]), static_cast<std::int32_t>(new_index[q[1]]),
                          static_cast<std::int32_t>(new_index[q[2]]), static_cast<std::int32_t>(new_index[q[3]])});
  }

  // Tags of the file's edges, by undirected node pair.
  std::unordered_map<std::uint64_t, int> edge_tag;
  edge_tag.reserve(raw.edges.size());
  for (const RawEdge& e : raw.edges) {
    if (e.a < 0 || e.b < 0 || static_cast<std::size_t>(e.a) >= n || static_cast<std::size_t>(e.b) >= n) continue;
    const std::int64_t a = new_index[e.a];
    const std::int64_t b = new_index[e.b];
    if (a < 0 || b < 0 || a == b) continue;  // an edge off the quads
    edge_tag.emplace(undirected_key(static_cast<std::int32_t>(a), static_cast<std::int32_t>(b)), e.tag);
  }

  // Uses per undirected quad side; a side used once is a boundary edge in its quad's direction.
  struct Use {
    int count = 0;
    std::int32_t from = 0;
    std::int32_t to = 0;
  };
  std::unordered_map<std::uint64_t, Use> uses;
  uses.reserve(2 * mesh.quads.size() + 16);
  for (const auto& q : mesh.quads) {
    for (std::size_t k = 0; k < 4; ++k) {
      const std::int32_t a = q[k];
      const std::int32_t b = q[(k + 1) % 4];
      if (a == b) continue;
      Use& u = uses[undirected_key(a, b)];
      if (u.count++ == 0) {
        u.from = a;
        u.to = b;
      }
    }
  }
  for (const auto& q : mesh.quads) {
    for (std::size_t k = 0; k < 4; ++k) {
      const std::int32_t a = q[k];
      const std::int32_t b = q[(k + 1) % 4];
      if (a == b) continue;
      const std::uint64_t key = undirected_key(a, b);
      const Use& u = uses[key];
      if (u.count != 1) continue;
      const auto t = edge_tag.find(key);
      mesh.boundary_edges.push_back({a, b, t == edge_tag.end() ? 0 : t->second});
    }
  }
  for (const auto& [key, tag] : edge_tag) {
    const auto u = uses.find(key);
    if (u != uses.end() && u->second.count == 2) mesh.leader_edges.push_back({u->second.from, u->second.to, tag});
  }
  std::sort(mesh.leader_edges.begin(), mesh.leader_edges.end(), [](const TaggedEdge& x, const TaggedEdge& y) {
    return x.tag != y.tag ? x.tag < y.tag : (x.a != y.a ? x.a < y.a : x.b < y.b);
  });
  mesh.tag_names = std::move(raw.tag_names);

  if (info != nullptr) {
    info->format = raw.format;
    info->quad_ids = std::move(raw.quad_ids);
    info->other_cells = raw.other_cells;
    info->unused_nodes = unused;
    info->warnings = std::move(raw.warnings);
  }
  return mesh;
}

}  // namespace detail::reading

QuadMesh read_mesh(const std::string& path, MeshReadInfo* info) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot open the mesh file", path);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw InputError("cannot read the mesh file", path);
  const std::string bytes = std::move(buffer).str();
  std::string extension = std::filesystem::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".msh") return detail::reading::finish_msh(path, bytes, info);
  if (extension == ".vtu") return detail::reading::finish_vtu(path, bytes, info);
  if (extension == ".inp") return detail::reading::finish_inp(path, bytes, info);
  if (extension == ".vtk") return detail::reading::finish_vtk(path, bytes, info);
  throw InputError("unknown mesh extension '" + extension + "': use .msh, .vtu, .vtk or .inp", path);
}

}  // namespace quadsplit
