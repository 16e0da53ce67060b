#include "cleanup/best_of_stages.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <thread>
#include <utility>

#include "cleanup/bad_quad_repair.hpp"
#include "cleanup/boundary_fan.hpp"
#include "cleanup/flat_vertex_insert.hpp"
#include "cleanup/topological_cleanup.hpp"
#include "quadsplit/quality.hpp"
#include "smooth/quality_stages.hpp"

namespace quadsplit::detail {

IrregularCount count_irregular(const WorkMesh& work) { return count_irregular_vertices(work.size(), work.quads); }

FinalQuality judge_final_quality(const WorkMesh& work) {
  // One pass for the minimum and the count below 0.5 (meshes here are small).
  double min_sj = 2.0;
  std::size_t bad = 0;
  for (const Quad& q : work.quads) {
    const double sj = scaled_jacobian({work.pts[q[0]], work.pts[q[1]], work.pts[q[2]], work.pts[q[3]]});
    min_sj = std::min(min_sj, sj);
    bad += sj < 0.5 ? 1 : 0;
  }
  const IrregularCount irregular = count_irregular(work);
  return {min_sj, irregular.irregular, irregular.interior, bad};
}

bool pareto_better(const FinalQuality& a, const FinalQuality& b) {
  constexpr double kEps = 1e-9;
  if (a.min_sj < b.min_sj - kEps || a.irregular > b.irregular || a.below_half > b.below_half) return false;
  return a.min_sj > b.min_sj + kEps || a.irregular < b.irregular || a.below_half < b.below_half;
}

namespace {

// One run of the stages from the split mesh with a variant clean-up.
struct Run {
  WorkMesh work;
  std::vector<StageReport> stages;
  FinalQuality outcome{};
  bool done = false;
};

void run_variant_stages(Run& run, const CleanupRules& rules, const MeshOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  StageReport cleanup;
  cleanup.name = "cleanup";
  cleanup.min_sj_before = min_scaled_jacobian(run.work, 1);
  const CleanupStats s = topological_cleanup(run.work, 3, cleanup.min_sj_before, rules);
  cleanup.moves = s.collapses + s.swaps + s.removals;  // a pair move is two swaps
  cleanup.min_sj_after = min_scaled_jacobian(run.work, 1);
  cleanup.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  MeshOptions rest = options;
  rest.cleanup = false;
  rest.threads = 1;
  run.stages = improve_quality(run.work, rest);
  if (!run.stages.empty()) {  // as improve_quality does with the clean-up on (its last stage)
    run.stages.back().moves += boundary_fans(run.work).moves;
    run.stages.back().min_sj_after = min_scaled_jacobian(run.work, 1);
  }
  run.stages.insert(run.stages.begin(), cleanup);
  run.outcome = judge_final_quality(run.work);
  run.done = true;
}

// An alternative that fails (out of memory) is skipped: the default result stands.
void run_variant(Run& run, const CleanupRules& rules, const MeshOptions& options) noexcept {
  try {
    run_variant_stages(run, rules, options);
  } catch (...) {
    run.done = false;
  }
}

// On the mesh chosen: input corners above 150 degrees in too few quads get
// a new interior node (src/cleanup/flat_vertex_insert.hpp), reported as a stage.
std::vector<StageReport> with_flat_insertions(WorkMesh& work, const MeshOptions& options,
                                              std::vector<StageReport> stages) {
  if (!options.cleanup || options.smooth_sweeps <= 0 || work.quads.empty()) return stages;
  const auto start = std::chrono::steady_clock::now();
  StageReport r;
  r.name = "flat_insert";
  r.min_sj_before = stages.empty() ? min_scaled_jacobian(work, options.threads) : stages.back().min_sj_after;
  r.moves = insert_at_flat_vertices(work).moves;
  if (r.moves > 0 && work.quads.size() <= kBestOfMaxQuads) {
    // The new nodes are valence 3: a second clean-up (with the pair moves)
    // and smoothing from this mesh may pair them away; kept if no worse.
    WorkMesh again = work;
    CleanupRules rules;
    rules.pair_moves = true;
    const CleanupStats c = topological_cleanup(again, 3, min_scaled_jacobian(again, 1), rules);
    MeshOptions rest = options;
    rest.cleanup = false;
    rest.threads = 1;
    const std::vector<StageReport> more = improve_quality(again, rest);
    std::size_t moves = c.collapses + c.swaps + c.removals + boundary_fans(again).moves;
    moves += insert_at_flat_vertices(again).moves;
    for (const StageReport& m : more) moves += m.moves;
    if (pareto_better(judge_final_quality(again), judge_final_quality(work))) {
      work = std::move(again);
      r.moves += moves;
    }
  }
  // Then the quads still below 0.5: a rotation or re-placement at each
  // (src/cleanup/bad_quad_repair.hpp), counted in this stage's moves.
  // (none when the stage's minimum is already at the limit: no scan of every quad then).
  if (r.moves > 0 || !(r.min_sj_before >= 0.5)) r.moves += repair_bad_quads(work).moves;
  r.min_sj_after = r.moves > 0 ? min_scaled_jacobian(work, options.threads) : r.min_sj_before;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  stages.push_back(r);
  return stages;
}

}  // namespace

std::vector<StageReport> improve_quality_best_of(WorkMesh& work, const MeshOptions& options) {
  const bool alternatives = options.cleanup && options.smooth_sweeps > 0 && !work.quads.empty() &&
                            work.quads.size() <= kBestOfMaxQuads;
  if (!alternatives) return with_flat_insertions(work, options, improve_quality(work, options));

  // The alternatives: quads piled onto an interior node above valence 5
  // (or 4) made expensive. (Without the boundary moves at all never won on
  // the development cases: up to 50 % more irregular nodes.)
  // With the pair moves (src/cleanup/pair_moves.hpp), alone and with the
  // valence-5 rule: fewer irregular nodes, taken where the final mesh is no worse.
  // (A fifth variant, pairs between free nodes only, won on three more cases
  // but took the stress campaign's touching_holes past its CPU-time bound.)
  CleanupRules rules[4];
  rules[0].high_valence_above = 5;
  rules[1].high_valence_above = 4;
  rules[2].pair_moves = true;
  rules[3].pair_moves = true;
  rules[3].high_valence_above = 5;
  std::vector<Run> runs(4);
  for (Run& r : runs) r.work = work;
  // The variants run beside the default stages when threads are allowed;
  // each run is deterministic and the choice below is in a fixed order, so
  // the result does not depend on the thread count.
  const bool parallel = options.threads != 1 && std::thread::hardware_concurrency() > 1;
  std::vector<std::thread> pool;
  pool.reserve(runs.size());
  std::vector<std::uint8_t> started(runs.size(), 0);
  for (std::size_t i = 0; i < runs.size() && parallel; ++i) {
    try {
      pool.emplace_back([&, i] { run_variant(runs[i], rules[i], options); });
      started[i] = 1;
    } catch (...) {  // no thread to be had: run it below instead
    }
  }
  std::vector<StageReport> stages;
  FinalQuality best{};
  try {
    stages = improve_quality(work, options);
    best = judge_final_quality(work);
  } catch (...) {
    for (std::thread& t : pool) t.join();
    throw;
  }
  for (std::thread& t : pool) t.join();
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (!started[i]) run_variant(runs[i], rules[i], options);
    if (!runs[i].done || !pareto_better(runs[i].outcome, best)) continue;
    best = runs[i].outcome;
    work = std::move(runs[i].work);
    stages = std::move(runs[i].stages);
  }
  return with_flat_insertions(work, options, std::move(stages));
}

}  // namespace quadsplit::detail
