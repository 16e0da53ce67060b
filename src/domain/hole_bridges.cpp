// Joining the inner walks of each domain face (holes, free leaders) to its
// outer walk by short visible bridges, so that every face is one walk.
//
// Candidates join a node occurrence of an inner walk to one of the nearest
// occurrences of another walk of the same face whose wedges both contain the
// bridge. They are taken cheapest first (Kruskal): a bridge is kept when it
// joins two walks not yet connected and crosses nothing.

#include <algorithm>
#include <cmath>

#include "core/union_find.hpp"
#include "domain/planar_graph.hpp"
#include "core/line_nodes.hpp"
#include "geometry/predicates.hpp"
#include "geometry/segment_grid.hpp"
#include "geometry/wedge.hpp"
#include "quadsplit/errors.hpp"
#include "smooth/parallel_ranges.hpp"

namespace quadsplit::detail {
namespace {

struct Occurrence {
  std::int32_t walk;  // index into the face's walk list
  NodeId node;
  NodeId prev, next;
};

struct Candidate {
  double cost;
  std::int32_t u, v;  // occurrence indices
};

double angle_of(const Point& from, const Point& to) { return std::atan2(to.y - from.y, to.x - from.x); }

// How far the direction p->q is from bisecting the wedge at occurrence o: 0..1.
double bisect_error(const WorkMesh& work, const Occurrence& o, const Point& q) {
  const Point& p = work.pts[o.node];
  constexpr double two_pi = 6.283185307179586;
  const double base = angle_of(p, work.pts[o.next]);
  double theta = angle_of(p, work.pts[o.prev]) - base;
  while (theta <= 0) theta += two_pi;
  double a = angle_of(p, q) - base;
  while (a < 0) a += two_pi;
  return std::fabs(theta - 2 * a) / theta;
}

// The occurrences' points in a uniform grid, for nearest-neighbour queries
// that only read it (so they may run on threads at once).
class OccurrenceGrid {
 public:
  OccurrenceGrid(const WorkMesh& work, const std::vector<Occurrence>& occ, const Point& lo, const Point& hi)
      : lo_(lo) {
    const double w = std::max(hi.x - lo.x, 1e-300), h = std::max(hi.y - lo.y, 1e-300);
    const double n = static_cast<double>(std::max<std::size_t>(occ.size(), 1));
    cell_ = std::sqrt(w * h / n) * 2.0;  // about four points per cell on a boundary-heavy bounding box
    if (!(cell_ > 0.0) || !std::isfinite(cell_)) cell_ = std::max(w, h);
    nx_ = std::clamp(static_cast<int>(w / cell_) + 1, 1, 1 << 12);
    ny_ = std::clamp(static_cast<int>(h / cell_) + 1, 1, 1 << 12);
    cell_ = std::max(w / nx_, h / ny_) * (1.0 + 1e-9);
    start_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_) + 1, 0);
    std::vector<std::int32_t> cell_of(occ.size());
    for (std::size_t i = 0; i < occ.size(); ++i) {
      const Point& p = work.pts[occ[i].node];
      cell_of[i] = static_cast<std::int32_t>(index(cx(p.x), cy(p.y)));
      ++start_[static_cast<std::size_t>(cell_of[i]) + 1];
    }
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    items_.resize(occ.size());
    std::vector<std::int32_t> fill(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < occ.size(); ++i)
      items_[static_cast<std::size_t>(fill[static_cast<std::size_t>(cell_of[i])]++)] = {
          work.pts[occ[i].node], static_cast<std::int32_t>(i), occ[i].walk};
  }

  // The k occurrences j not on `walk` for which admit(j) holds that are
  // nearest to p (by (distance, j)), nearest first, in `out`: rings of
  // cells around p's until the k-th found is nearer than any unvisited cell.
  template <class Admit>
  void nearest(std::int32_t walk, const Point& p, std::size_t k, std::vector<std::pair<double, std::int32_t>>& out,
               Admit&& admit) const {
    out.clear();
    const int x0 = cx(p.x), y0 = cy(p.y);
    const int last = std::max({x0, nx_ - 1 - x0, y0, ny_ - 1 - y0});
    auto visit = [&](int x, int y) {
      if (x < 0 || y < 0 || x >= nx_ || y >= ny_) return;
      const std::size_t c = index(x, y);
      for (std::int32_t t = start_[c]; t < start_[c + 1]; ++t) {
        const Item& it = items_[static_cast<std::size_t>(t)];
        if (it.walk == walk) continue;
        const std::pair<double, std::int32_t> cand{std::hypot(it.p.x - p.x, it.p.y - p.y), it.occ};
        if (out.size() == k && !(cand < out.back())) continue;
        if (!admit(it.occ)) continue;
        if (out.size() == k) out.pop_back();
        out.insert(std::upper_bound(out.begin(), out.end(), cand), cand);
      }
    };
    for (int m = 0; m <= last; ++m) {
      // Cells at ring m are at least (m - 1) cells from p (with a margin for rounding).
      if (k == 0 || (out.size() == k && out.back().first < (m - 1.5) * cell_)) break;
      if (m == 0) {
        visit(x0, y0);
        continue;
      }
      for (int x = x0 - m; x <= x0 + m; ++x) visit(x, y0 - m), visit(x, y0 + m);
      for (int y = y0 - m + 1; y <= y0 + m - 1; ++y) visit(x0 - m, y), visit(x0 + m, y);
    }
  }

 private:
  struct Item {
    Point p;
    std::int32_t occ, walk;
  };
  int cx(double x) const { return std::clamp(static_cast<int>(std::floor((x - lo_.x) / cell_)), 0, nx_ - 1); }
  int cy(double y) const { return std::clamp(static_cast<int>(std::floor((y - lo_.y) / cell_)), 0, ny_ - 1); }
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(x); }
  Point lo_;
  double cell_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<std::int32_t> start_;
  std::vector<Item> items_;
};

class BridgeBuilder {
 public:
  BridgeBuilder(PlanarGraph& g, WorkMesh& work, int threads)
      : g_(g), work_(work), threads_(threads), edges_(g.lo, g.hi, g.edges.size()) {
    for (std::size_t e = 0; e < g.edges.size(); ++e)
      edges_.insert(static_cast<std::int32_t>(e), work.pts[g.edges[e].a], work.pts[g.edges[e].b]);
    segments_.reserve(g.edges.size());
    for (const GraphEdge& e : g.edges) segments_.push_back({e.a, e.b});
  }

  void bridge_face(const FaceWalks& fw, const std::vector<std::int32_t>& walks) {
    occ_.clear();
    for (std::size_t w = 0; w < walks.size(); ++w) {
      const auto& walk = fw.walks[walks[w]];
      const std::size_t n = walk.size();
      for (std::size_t j = 0; j < n; ++j)
        occ_.push_back({static_cast<std::int32_t>(w), he_origin(g_, walk[j]), he_origin(g_, walk[(j + n - 1) % n]),
                        he_dest(g_, walk[j])});
    }
    groups_ = UnionFind(static_cast<int>(walks.size()));
    std::size_t groups = walks.size();
    std::vector<Candidate> cands = nearest_candidates(6);
    groups -= connect(cands);
    if (groups > 1) {
      cands = all_candidates_of_unjoined();
      groups -= connect(cands);
    }
    if (groups > 1)
      throw MeshingError("could not join a hole or free leader to the boundary by a visible bridge near " +
                             describe(work_.pts[occ_.back().node]),
                         "");
  }

  /// Adds the chosen bridges, with their nodes, to the graph.
  void commit() {
    std::vector<double> fractions, sizes;
    for (const auto& [a, b] : bridges_) {
      const Point pa = work_.pts[a], pb = work_.pts[b];  // copies: add_node may reallocate
      const int k = std::clamp(static_cast<int>(std::lround(wanted_edges(work_, a, b))), 1, 1 << 20);
      line_node_fractions(work_, a, b, k, fractions, sizes);
      NodeId prev = a;
      for (int t = 0; t + 1 < k; ++t) {
        const double s = fractions[t];
        const NodeId v = work_.add_node({pa.x + (pb.x - pa.x) * s, pa.y + (pb.y - pa.y) * s}, sizes[t], false, 4);
        work_.valence[v] = 2;
        g_.edges.push_back({prev, v, 0, EdgeKind::Bridge, -1});
        prev = v;
      }
      g_.edges.push_back({prev, b, 0, EdgeKind::Bridge, -1});
      ++work_.valence[a];
      ++work_.valence[b];
    }
    bridges_.clear();
  }

 private:
  bool wedges_admit(const Occurrence& u, const Occurrence& v) const {
    const Point& pu = work_.pts[u.node];
    const Point& pv = work_.pts[v.node];
    return u.node != v.node && in_wedge(work_.pts[u.prev], pu, work_.pts[u.next], pv) &&
           in_wedge(work_.pts[v.prev], pv, work_.pts[v.next], pu);
  }

  Candidate make(std::int32_t u, std::int32_t v) const {
    const Point& pu = work_.pts[occ_[u].node];
    const Point& pv = work_.pts[occ_[v].node];
    const double len = std::hypot(pv.x - pu.x, pv.y - pu.y);
    const double skew = bisect_error(work_, occ_[u], pv) + bisect_error(work_, occ_[v], pu);
    return {len * (1.0 + 0.25 * skew), u, v};
  }

  // For each occurrence on an inner walk, the k nearest admissible
  // occurrences of other walks, nearest first (ties: lower index): each
  // inner occurrence on its own, in ranges of them on threads; the result
  // does not depend on the thread count.
  std::vector<Candidate> nearest_candidates(std::size_t k) {
    const OccurrenceGrid grid(work_, occ_, g_.lo, g_.hi);
    std::vector<std::size_t> inner;
    for (std::size_t i = 0; i < occ_.size(); ++i)
      if (occ_[i].walk != 0) inner.push_back(i);  // the outer walk is only a target
    constexpr std::size_t kPerThread = 2000;
    const std::size_t chunks = chunk_count(inner.size(), threads_, kPerThread);
    std::vector<std::vector<Candidate>> parts(chunks);
    for_chunks(inner.size(), chunks, [&](std::size_t b, std::size_t e, std::size_t c) {
      std::vector<std::pair<double, std::int32_t>> near;
      for (std::size_t t = b; t < e; ++t) {
        const std::size_t i = inner[t];
        grid.nearest(occ_[i].walk, work_.pts[occ_[i].node], k, near,
                     [&](std::int32_t j) { return wedges_admit(occ_[i], occ_[j]); });
        for (const auto& [d, j] : near) parts[c].push_back(make(static_cast<std::int32_t>(i), j));
      }
    });
    std::vector<Candidate> out;
    for (const std::vector<Candidate>& part : parts) out.insert(out.end(), part.begin(), part.end());
    return out;
  }

  // Every admissible pair between a walk not yet joined to the outer walk
  // and any other group: the slow path when the nearest were all blocked.
  std::vector<Candidate> all_candidates_of_unjoined() {
    std::vector<Candidate> out;
    const int outer = groups_.find(0);
    for (std::size_t i = 0; i < occ_.size(); ++i) {
      const int gi = groups_.find(occ_[i].walk);
      if (gi == outer) continue;
      for (std::size_t j = 0; j < occ_.size(); ++j)
        if (groups_.find(occ_[j].walk) != gi && wedges_admit(occ_[i], occ_[j]))
          out.push_back(make(static_cast<std::int32_t>(i), static_cast<std::int32_t>(j)));
    }
    return out;
  }

  std::size_t connect(std::vector<Candidate>& cands) {
    std::sort(cands.begin(), cands.end(), [](const Candidate& a, const Candidate& b) {
      return a.cost < b.cost || (a.cost == b.cost && (a.u < b.u || (a.u == b.u && a.v < b.v)));
    });
    std::size_t joined = 0;
    for (const Candidate& c : cands) {
      const int gu = groups_.find(occ_[c.u].walk);
      const int gv = groups_.find(occ_[c.v].walk);
      if (gu == gv) continue;
      const NodeId a = occ_[c.u].node, b = occ_[c.v].node;
      if (!visible(a, b)) continue;
      groups_.unite(gu, gv);
      ++joined;
      bridges_.push_back({a, b});
      edges_.insert(static_cast<std::int32_t>(segments_.size()), work_.pts[a], work_.pts[b]);
      segments_.push_back({a, b});
    }
    return joined;
  }

  bool visible(NodeId a, NodeId b) {
    const Point& pa = work_.pts[a];
    const Point& pb = work_.pts[b];
    bool ok = true;
    edges_.query(pa, pb, [&](std::int32_t s) {
      if (!ok) return;
      const auto [c, d] = segments_[s];
      const bool sc = c == a || c == b, sd = d == a || d == b;
      if (sc && sd) {
        ok = false;  // the same segment already exists
        return;
      }
      if (sc || sd) {
        const NodeId shared = sc ? c : d, other = sc ? d : c;
        const NodeId mine = shared == a ? b : a;
        const Point& s0 = work_.pts[shared];
        const Point& m = work_.pts[mine];
        const Point& o = work_.pts[other];
        const double dot = (m.x - s0.x) * (o.x - s0.x) + (m.y - s0.y) * (o.y - s0.y);
        if (orient2d(s0, m, o) == 0 && dot > 0.0) ok = false;
        return;
      }
      if (segments_intersect(pa, pb, work_.pts[c], work_.pts[d])) ok = false;
    });
    return ok;
  }

  PlanarGraph& g_;
  WorkMesh& work_;
  int threads_ = 1;
  SegmentGrid edges_;
  std::vector<std::pair<NodeId, NodeId>> segments_;
  std::vector<std::pair<NodeId, NodeId>> bridges_;
  std::vector<Occurrence> occ_;
  UnionFind groups_{0};
};

}  // namespace

void bridge_inner_walks(PlanarGraph& g, WorkMesh& work, const FaceWalks& fw, const FaceClasses& fc, int threads) {
  std::vector<std::vector<std::int32_t>> inner_of(fw.walks.size());
  bool any = false;
  for (std::size_t w = 0; w < fw.walks.size(); ++w)
    if (fc.inner[w] && fc.in_domain[w]) {
      inner_of[fc.owner[w]].push_back(static_cast<std::int32_t>(w));
      any = true;
    }
  if (!any) return;
  BridgeBuilder builder(g, work, threads);
  for (std::size_t f = 0; f < fw.walks.size(); ++f) {
    if (inner_of[f].empty()) continue;
    std::vector<std::int32_t> walks{static_cast<std::int32_t>(f)};
    walks.insert(walks.end(), inner_of[f].begin(), inner_of[f].end());
    builder.bridge_face(fw, walks);
  }
  builder.commit();
}

}  // namespace quadsplit::detail
