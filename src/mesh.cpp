// quadsplit::mesh: the pipeline from Domain to a checked QuadMesh.

#include "quadsplit/mesh.hpp"

#include <atomic>
#include <chrono>
#include <climits>
#include <cstdint>
#include <algorithm>
#include <cmath>
#include <utility>
#include <cstdio>
#include <string>

#include "check/float_judge.hpp"
#include "cleanup/best_of_stages.hpp"
#include "domain/prepare_domain.hpp"
#include "domain/quad_estimate.hpp"
#include "quadsplit/check.hpp"
#include "quadsplit/errors.hpp"
#include "quadsplit/quality.hpp"
#include "smooth/quality_stages.hpp"
#include "smooth/parallel_ranges.hpp"
#include "split/recursive_split.hpp"
#include "split_variants.hpp"

namespace quadsplit {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

void check_options(const MeshOptions& o) {
  if (o.smooth_sweeps < 0) throw InputError("smoothing sweeps must be >= 0", "options.smooth_sweeps");
  if (!(o.relaxation > 0.0 && o.relaxation < 2.0))
    throw InputError("relaxation must be in (0, 2)", "options.relaxation");
  if (o.threads < 0) throw InputError("threads must be >= 0 (0 = every core)", "options.threads");
  if (o.smoother != Smoother::laplace && o.smoother != Smoother::angle && o.smoother != Smoother::optimize)
    throw InputError("unknown smoother", "options.smoother");
  const CostWeights& w = o.weights;
  for (double c : {w.angle, w.structure, w.node_error, w.length, w.area})
    if (!(c >= 0.0) || !std::isfinite(c)) throw InputError("cost weights must be finite and >= 0", "options.weights");
  if (!(w.ramp_start >= 0.0 && w.ramp_start < w.ramp_end && w.ramp_end <= 360.0))
    throw InputError("angle ramp must satisfy 0 <= ramp_start < ramp_end <= 360 degrees", "options.weights");
}

// The public result, with nodes no quad uses dropped: nodes are numbered in
// the order of their first use by the quads. A large mesh is renumbered on
// `threads` threads (0 = every core): the first use of each node (atomic
// minimum of its corner positions), then per range of corners a count of
// first uses, a prefix sum and the ids; the same numbering for every count.
QuadMesh to_quad_mesh(const detail::WorkMesh& work, const detail::PreparedDomain& prep, const Domain& domain,
                      int threads) {
  std::vector<std::int32_t> remap(work.size(), -1);
  QuadMesh out;
  const std::size_t nq = work.quads.size();
  constexpr std::size_t kQuadsPerThread = 50000;  // below this a thread costs more than it saves
  const std::size_t chunks = detail::chunk_count(nq, threads, kQuadsPerThread);
  if (chunks <= 1 || 4 * nq >= static_cast<std::size_t>(INT32_MAX)) {
    out.quads.reserve(nq);
    for (const detail::Quad& q : work.quads) {
      std::array<std::int32_t, 4> r{};
      for (int i = 0; i < 4; ++i) {
        if (remap[q[i]] < 0) {
          remap[q[i]] = static_cast<std::int32_t>(out.nodes.size());
          out.nodes.push_back(work.pts[q[i]]);
        }
        r[i] = remap[q[i]];
      }
      out.quads.push_back(r);
    }
  } else {
    std::vector<std::int32_t>& first = remap;  // first corner position using the node, INT32_MAX if none
    std::fill(first.begin(), first.end(), INT32_MAX);
    detail::for_chunks(nq, chunks, [&](std::size_t b, std::size_t e, std::size_t) {
      for (std::size_t k = b; k < e; ++k)
        for (int i = 0; i < 4; ++i) {
          const auto pos = static_cast<std::int32_t>(4 * k + static_cast<std::size_t>(i));
          std::atomic_ref<std::int32_t> f(first[work.quads[k][i]]);
          std::int32_t cur = f.load(std::memory_order_relaxed);
          while (pos < cur && !f.compare_exchange_weak(cur, pos, std::memory_order_relaxed)) {
          }
        }
    });
    std::vector<std::size_t> count(chunks + 1, 0);
    detail::for_chunks(nq, chunks, [&](std::size_t b, std::size_t e, std::size_t c) {
      std::size_t n = 0;
      for (std::size_t k = b; k < e; ++k)
        for (int i = 0; i < 4; ++i) n += first[work.quads[k][i]] == static_cast<std::int32_t>(4 * k + static_cast<std::size_t>(i));
      count[c + 1] = n;
    });
    for (std::size_t c = 0; c < chunks; ++c) count[c + 1] += count[c];
    out.nodes.resize(count[chunks]);
    out.quads.resize(nq);
    // Each node's id, written by the range holding its first use; read below only after all are written.
    std::vector<std::int32_t> id(work.size(), -1);
    detail::for_chunks(nq, chunks, [&](std::size_t b, std::size_t e, std::size_t c) {
      auto next = static_cast<std::int32_t>(count[c]);
      for (std::size_t k = b; k < e; ++k)
        for (int i = 0; i < 4; ++i) {
          const detail::NodeId v = work.quads[k][i];
          if (first[v] != static_cast<std::int32_t>(4 * k + static_cast<std::size_t>(i))) continue;
          id[v] = next;
          out.nodes[static_cast<std::size_t>(next++)] = work.pts[v];
        }
    });
    detail::for_chunks(nq, chunks, [&](std::size_t b, std::size_t e, std::size_t) {
      for (std::size_t k = b; k < e; ++k)
        for (int i = 0; i < 4; ++i) out.quads[k][i] = id[work.quads[k][i]];
    });
    remap = std::move(id);
  }
  auto map_edges = [&](const std::vector<TaggedEdge>& in, std::vector<TaggedEdge>& dst) {
    dst.reserve(in.size());
    for (const TaggedEdge& e : in) {
      if (remap[e.a] < 0 || remap[e.b] < 0) throw MeshingError("an input edge is not in the mesh", "");
      dst.push_back({remap[e.a], remap[e.b], e.tag});
    }
  };
  map_edges(prep.boundary_edges, out.boundary_edges);
  map_edges(prep.leader_edges, out.leader_edges);
  out.tag_names = domain.tag_names;
  return out;
}


// The last stage that moves nodes: where a float64 checker working on the
// raw coordinates (e.g. numpy's shoelace near 10^6) would reject a valid
// quad, or call a node hanging within its tolerance, free nodes are nudged
// (check/float_judge.hpp). Undone if the exact check would then fail (it
// should not: every move keeps the quads around the node strictly convex).
// Listed in the stages only where a test failed before it.
void add_float_judge_stage(QuadMesh& out, const Domain& domain) {
  const auto t = Clock::now();
  detail::FloatJudgeCounts judged = detail::float_judge_repair(out);
  if (judged.bad_quads_before == 0 && judged.near_before == 0) return;  // listed only where it had work
  if (!judged.moved.empty() && !check_mesh(out, domain).ok()) {
    for (const auto& [v, p] : judged.moved) out.nodes[static_cast<std::size_t>(v)] = p;
    judged.moves = 0;
  }
  double sj = judged.min_sj;
  if (!out.stages.empty()) {
    sj = out.stages.back().min_sj_after;
  } else if (sj < 0.0) {
    sj = out.quads.empty() ? 0.0 : 1.0;
    for (std::size_t q = 0; q < out.quads.size(); ++q) sj = std::min(sj, scaled_jacobian(quad_points(out, q)));
  }
  out.stages.push_back({"float-judge", judged.moves, sj, sj, seconds_since(t)});
}

// Refuses, before any splitting, a domain that would need more quads than
// allowed; returns the estimate.
double check_quad_estimate(const detail::PreparedDomain& prep, const detail::WorkMesh& work, const MeshOptions& o) {
  const double estimate = detail::estimate_quad_count(prep, work);
  if (o.max_quads == 0) return estimate;
  if (!(estimate <= static_cast<double>(o.max_quads))) {
    char text[64];
    std::snprintf(text, sizeof text, "%.3g", estimate);
    throw InputError("the mesh would have about " + std::string(text) + " quads, more than the limit of " +
                         std::to_string(o.max_quads) +
                         " (MeshOptions::max_quads, the CLI's --max-quads); raise the limit (0 = none) or use "
                         "larger boundary edges / size sources",
                     "options.max_quads");
  }
  return estimate;
}

// Meshes a domain whose coordinates are of moderate magnitude.
QuadMesh mesh_scaled(const Domain& domain, const MeshOptions& options) {
  const auto t0 = Clock::now();
  detail::WorkMesh work;
  const detail::PreparedDomain prep = detail::prepare_domain(domain, work, options.threads);
  {  // the clean-up keeps these edges and may rotate other chords between input nodes
    std::vector<std::uint64_t> keys;
    keys.reserve(prep.boundary_edges.size() + prep.leader_edges.size());
    for (const auto* edges : {&prep.boundary_edges, &prep.leader_edges})
      for (const TaggedEdge& e : *edges) keys.push_back(detail::WorkMesh::edge_key(e.a, e.b));
    work.set_input_edges(std::move(keys));
  }
  const double estimate = check_quad_estimate(prep, work, options);
  // The split variants need the work mesh as it was before splitting; it is
  // kept only where they may apply (a small copy: input nodes only).
  const bool variants = detail::split_variants_apply(options) &&
                        estimate <= 2.0 * static_cast<double>(detail::kSplitVariantMaxQuads);
  const detail::WorkMesh prepared = variants ? work : detail::WorkMesh{};
  detail::split_all(prep.loops, work, options, prep.diagonal);
  double mesh_s = seconds_since(t0);
  const auto t1 = Clock::now();
  std::vector<StageReport> stages = detail::improve_quality_best_of(work, options);
  double smooth_s = seconds_since(t1);
  if (variants && work.quads.size() <= detail::kSplitVariantMaxQuads) {
    // Their time is splitting and smoothing in the proportion of the default's.
    const auto t2 = Clock::now();
    detail::best_of_split_variants(prepared, prep.loops, prep.diagonal, options, work, stages);
    const double extra = seconds_since(t2), share = mesh_s / std::max(mesh_s + smooth_s, 1e-30);
    mesh_s += share * extra;
    smooth_s += (1.0 - share) * extra;
  }
  const auto t3 = Clock::now();
  QuadMesh out = to_quad_mesh(work, prep, domain, options.threads);
  out.stages = std::move(stages);
  out.times.mesh = mesh_s;
  add_float_judge_stage(out, domain);
  out.times.smooth = smooth_s + seconds_since(t3);
  const CheckReport report = check_mesh(out, domain);
  if (!report.ok()) {
    std::string what = "the mesh failed its invariant check (" + std::to_string(report.problems.size()) +
                       " problems): " + report.problems.front();
    throw MeshingError(what, "");
  }
  return out;
}

// Power of two that brings the largest coordinate near 1, or 0 when the
// coordinates are already of moderate size. Scaling by it is exact, so the
// mesh is the same as in the original coordinates, without the underflow of
// squared lengths and areas of tiny domains (or overflow of huge ones).
int scale_exponent(const Domain& domain) {
  double m = 0.0;
  auto see = [&](const Point& p) {
    if (std::isfinite(p.x) && std::isfinite(p.y)) m = std::max({m, std::fabs(p.x), std::fabs(p.y)});
  };
  for (const Loop& l : domain.loops)
    for (const Point& p : l.nodes) see(p);
  for (const Leader& l : domain.leaders)
    for (const Point& p : l.nodes) see(p);
  if (m == 0.0) return 0;
  const int e = std::ilogb(m);
  return (e < -100 || e > 100) ? -e : 0;
}

Domain scaled(const Domain& domain, int k) {
  auto s = [k](Point& p) { p = {std::ldexp(p.x, k), std::ldexp(p.y, k)}; };
  Domain d = domain;
  for (Loop& l : d.loops)
    for (Point& p : l.nodes) s(p);
  for (Leader& l : d.leaders)
    for (Point& p : l.nodes) s(p);
  for (Point& p : d.hole_points) s(p);
  for (SizeSource& src : d.size_sources) {
    s(src.at);
    src.size = std::ldexp(src.size, k);
  }
  return d;
}

}  // namespace

QuadMesh mesh(const Domain& domain, const MeshOptions& options) {
  check_options(options);
  const int k = scale_exponent(domain);
  if (k == 0) return mesh_scaled(domain, options);
  QuadMesh out = mesh_scaled(scaled(domain, k), options);
  for (Point& p : out.nodes) p = {std::ldexp(p.x, -k), std::ldexp(p.y, -k)};
  return out;
}

}  // namespace quadsplit
