// Small measures of a WorkMesh for tests of the clean-up moves: its worst
// quad quality, and how many quads a node has.
#pragma once

#include <algorithm>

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

}  // namespace quadsplit::testing
