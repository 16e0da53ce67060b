// Small measures of a WorkMesh for tests of the clean-up moves: its worst
// quad quality, how many quads a node has, and whether it is conforming.
#pragma once

#include <algorithm>
#include <set>
#include <utility>

#include "core/work_mesh.hpp"
#include "smooth/ring_quality.hpp"

namespace quadsplit::testing {

inline double min_quality(const detail::WorkMesh& w) {
  double m = 2.0;
  for (const detail::Quad& q : w.quads)
    m = std::min(m, detail::checked_quad_quality(w.pts[q[0]], w.pts[q[1]], w.pts[q[2]], w.pts[q[3]], w.clearance));
  return m;
}

inline int quads_at(const detail::WorkMesh& w, detail::NodeId v) {
  int n = 0;
  for (const detail::Quad& q : w.quads) n += static_cast<int>(std::count(q.begin(), q.end(), v));
  return n;
}

// A conforming mesh: no directed edge twice (two quads on one side of an edge,
// or a quad folded over one) and every quad's four nodes distinct.
inline bool conforming(const detail::WorkMesh& w) {
  std::set<std::pair<detail::NodeId, detail::NodeId>> seen;
  for (const detail::Quad& q : w.quads) {
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        if (q[i] == q[j]) return false;
    for (int k = 0; k < 4; ++k)
      if (!seen.insert({q[k], q[(k + 1) & 3]}).second) return false;
  }
  return true;
}

}  // namespace quadsplit::testing
