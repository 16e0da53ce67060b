#include "io/poly_nesting.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/predicates.hpp"

namespace quadsplit::detail::poly {

LoopLocator::LoopLocator(const std::vector<Point>& points, const std::vector<Chain>& loops)
    : parity_(loops.size(), 0) {
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const Chain& loop = loops[l];
    const std::size_t n = loop.vertices.size();
    for (std::size_t k = 0; k < n; ++k)
      edges_.push_back({points[loop.vertices[k]], points[loop.vertices[(k + 1) % n]], static_cast<int>(l),
                        loop.segments[k]});
  }
  if (edges_.empty()) {
    slab_start_.assign(2, 0);
    return;
  }
  double y1 = edges_.front().a.y, spans = 0.0;
  y0_ = y1;
  for (const Edge& e : edges_) {
    y0_ = std::min({y0_, e.a.y, e.b.y});
    y1 = std::max({y1, e.a.y, e.b.y});
    spans += std::fabs(e.b.y - e.a.y);
  }
  // About one slab per edge, but tall enough that all edges together enter
  // at most about 2n slabs.
  const double n = static_cast<double>(edges_.size());
  slab_height_ = std::max((y1 - y0_) / n, spans / n);
  if (!(slab_height_ > 0.0)) slab_height_ = 1.0;
  slab_count_ = static_cast<std::size_t>(std::min(n, (y1 - y0_) / slab_height_)) + 1;

  slab_start_.assign(slab_count_ + 1, 0);
  for (const Edge& e : edges_)
    for (std::size_t s = slab_of(std::min(e.a.y, e.b.y)); s <= slab_of(std::max(e.a.y, e.b.y)); ++s)
      ++slab_start_[s + 1];
  for (std::size_t s = 0; s < slab_count_; ++s) slab_start_[s + 1] += slab_start_[s];
  slab_edges_.resize(slab_start_.back());
  std::vector<std::size_t> fill(slab_start_.begin(), slab_start_.end() - 1);
  for (std::size_t i = 0; i < edges_.size(); ++i) {
    const Edge& e = edges_[i];
    for (std::size_t s = slab_of(std::min(e.a.y, e.b.y)); s <= slab_of(std::max(e.a.y, e.b.y)); ++s)
      slab_edges_[fill[s]++] = static_cast<int>(i);
  }
}

// Monotone in y, so an edge spanning [ylo, yhi] is in the slab of every y in between.
std::size_t LoopLocator::slab_of(double y) const {
  const double t = (y - y0_) / slab_height_;
  if (!(t > 0.0)) return 0;
  if (t >= static_cast<double>(slab_count_ - 1)) return slab_count_ - 1;
  return static_cast<std::size_t>(t);
}

LoopLocator::Location LoopLocator::locate(const Point& p, int skip) {
  Location result;
  if (edges_.empty()) return result;
  const std::size_t s = slab_of(p.y);
  for (std::size_t k = slab_start_[s]; k < slab_start_[s + 1]; ++k) {
    const Edge& e = edges_[slab_edges_[k]];
    if (e.loop == skip || std::max(e.a.x, e.b.x) < p.x) continue;
    const bool in_box = std::min(e.a.x, e.b.x) <= p.x && std::min(e.a.y, e.b.y) <= p.y &&
                        p.y <= std::max(e.a.y, e.b.y);
    if (in_box && on_segment(p, e.a, e.b)) {
      for (int l : touched_) parity_[l] = 0;
      touched_.clear();
      result.on_segment = e.segment;
      return result;
    }
    // Ray from p towards +x; half-open in y so a vertex on the ray counts once.
    if ((e.a.y > p.y) == (e.b.y > p.y)) continue;
    const int side = orient2d(e.a, e.b, p);
    const bool upward = e.b.y > e.a.y;
    if ((upward && side > 0) || (!upward && side < 0)) {
      char& state = parity_[e.loop];  // bit 0: crossing parity, bit 1: listed in touched_
      if (!(state & 2)) {
        state |= 2;
        touched_.push_back(e.loop);
      }
      state ^= 1;
    }
  }
  for (int l : touched_) {
    if (parity_[l] & 1) result.inside.push_back(l);
    parity_[l] = 0;
  }
  touched_.clear();
  return result;
}

Nesting compute_nesting(LoopLocator& locator, const std::vector<Point>& points, const std::vector<Chain>& loops) {
  // Loops share no vertex and do not cross, so any vertex of a loop tells
  // which other loops contain it.
  std::vector<std::vector<int>> containers(loops.size());
  Nesting nesting;
  nesting.depth.resize(loops.size());
  nesting.parent.assign(loops.size(), -1);
  for (std::size_t l = 0; l < loops.size(); ++l) {
    containers[l] = locator.locate(points[loops[l].vertices.front()], static_cast<int>(l)).inside;
    nesting.depth[l] = static_cast<int>(containers[l].size());
  }
  for (std::size_t l = 0; l < loops.size(); ++l)
    for (int c : containers[l])
      if (nesting.parent[l] < 0 || nesting.depth[c] > nesting.depth[nesting.parent[l]]) nesting.parent[l] = c;
  return nesting;
}

}  // namespace quadsplit::detail::poly
