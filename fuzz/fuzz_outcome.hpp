#pragma once
// What every fuzz target accepts: a valid mesh, or a typed quadsplit::Error
// (InputError; MeshingError too unless QUADSPLIT_FUZZ_STRICT=1 is set, which
// hunts for valid inputs the mesher gives up on). Any other exception, a mesh
// that fails check_mesh, or a sanitizer report is a crash.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <string>
#include <vector>

#include "quadsplit/quadsplit.hpp"

namespace quadsplit::fuzz {

/// Largest domain the targets mesh (boundary plus leader nodes), so one input stays fast.
constexpr std::size_t kMaxMeshNodes = 400;

[[noreturn]] inline void crash(const char* what, const char* detail) {
  std::fprintf(stderr, "quadsplit fuzz: %s: %s\n", what, detail);
  std::fflush(stderr);
  std::abort();
}

inline std::size_t node_count(const Domain& d) {
  std::size_t n = 0;
  for (const Loop& l : d.loops) n += l.nodes.size();
  for (const Leader& l : d.leaders) n += l.nodes.size();
  return n;
}

/// Mesh the domain (if small enough) and abort on anything but a valid mesh or an InputError.
inline void mesh_or_refuse(const Domain& d, int smooth_sweeps = 3) {
  if (node_count(d) > kMaxMeshNodes) return;
  MeshOptions options;
  options.smooth_sweeps = smooth_sweeps;
  options.threads = 1;
  options.max_quads = 20000;
  try {
    const QuadMesh m = quadsplit::mesh(d, options);
    const CheckReport report = check_mesh(m, d);
    if (!report.ok()) crash("mesh() returned a mesh that fails check_mesh", report.problems.front().c_str());
    if (m.quads.empty()) crash("mesh() returned no quads", "");
  } catch (const InputError&) {
  } catch (const MeshingError& e) {
    static const bool strict = std::getenv("QUADSPLIT_FUZZ_STRICT") != nullptr;
    if (strict) crash("MeshingError", e.what());
  }
}

/// The reader targets: parse the bytes as text with `read(in, name, warnings)`;
/// a refused file ends the input, a read domain goes to mesh_or_refuse.
template <class Read>
int read_then_mesh(const std::uint8_t* data, std::size_t size, Read read) {
  if (size > 20000) return 0;
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  std::vector<std::string> warnings;
  Domain domain;
  try {
    domain = read(in, &warnings);
  } catch (const InputError&) {
    return 0;
  }
  mesh_or_refuse(domain);
  return 0;
}

}  // namespace quadsplit::fuzz
