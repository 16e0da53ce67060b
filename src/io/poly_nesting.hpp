#pragma once
// Which loops contain a point: exact ray crossing against the loop edges,
// bucketed into horizontal slabs so each query only sees nearby edges.

#include <vector>

#include "io/poly_graph.hpp"
#include "quadsplit/domain.hpp"

namespace quadsplit::detail::poly {

class LoopLocator {
 public:
  /// `points` must outlive the locator.
  LoopLocator(const std::vector<Point>& points, const std::vector<Chain>& loops);

  struct Location {
    std::vector<int> inside;  ///< loops (indices) strictly containing the point
    int on_segment = -1;      ///< segment the point lies on (then `inside` is empty)
  };
  /// Locates p, ignoring loop `skip` (-1: none).
  Location locate(const Point& p, int skip = -1);

 private:
  struct Edge {
    Point a, b;
    int loop, segment;
  };
  std::size_t slab_of(double y) const;

  std::vector<Edge> edges_;
  double y0_ = 0.0, slab_height_ = 1.0;
  std::size_t slab_count_ = 1;
  std::vector<std::size_t> slab_start_;  ///< CSR over slabs into slab_edges_
  std::vector<int> slab_edges_;
  std::vector<char> parity_;  ///< per loop, scratch for locate()
  std::vector<int> touched_;
};

/// Nesting of the loops: depth[i] = number of loops containing loop i,
/// parent[i] = the innermost of them (-1 for none).
struct Nesting {
  std::vector<int> depth;
  std::vector<int> parent;
};
Nesting compute_nesting(LoopLocator& locator, const std::vector<Point>& points, const std::vector<Chain>& loops);

}  // namespace quadsplit::detail::poly
