#include "split_variants.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <thread>
#include <utility>

#include "cleanup/best_of_stages.hpp"
#include "smooth/quality_stages.hpp"
#include "split/recursive_split.hpp"
#include "split/six_node.hpp"

namespace quadsplit::detail {
namespace {

// The settings tried beside the defaults (angle, structure, node error,
// length, area; angle ramp). Chosen on the 32 development cases below 5000
// quads (docs/quality.md, "Split variants"): a longer-line-tolerant, less
// area-driven cost; a wider angle ramp; a cost with less weight on the angle
// term. Each won on several cases; together they cover those the others won.
CostWeights variant_weights(int i) {
  CostWeights w;
  switch (i) {
    case 1:
      w.length = 0.25, w.area = 0.06;
      break;
    case 2:
      w.ramp_start = 60.0, w.ramp_end = 150.0;
      break;
    case 3:
      w.angle = 0.30, w.structure = 0.20, w.length = 0.25, w.area = 0.25;
      break;
    default:  // the ring variant: default weights
      break;
  }
  return w;
}
constexpr int kVariants = 4;
// The last variant is the default split with the ring patch at poor 6-node
// leaves (split/six_node.hpp): the top bar of p2t_letter_j, 0.388 -> 0.501.
// Tried only where the default mesh breaks the 30-150 degree rule somewhere.
constexpr int kRingVariant = 4;
constexpr double kRingVariantBelowSJ = 0.5;
// A variant whose split has more than twice the default mesh's quads is a
// cascade of slivers (stress notches seed 277: 1,867 and 1,032 quads against
// 116, min SJ 0, ten times the CPU of everything else): dropped before its
// quality stages, which is where its time would go.
constexpr std::size_t kVariantMaxQuadGrowth = 2;

struct VariantRun {
  WorkMesh work;
  std::vector<StageReport> stages;
  FinalQuality quality{};
  bool done = false;
};

// A variant that fails (a MeshingError of its own split, out of memory) is
// skipped: the default result stands.
void run_variant(VariantRun& run, const WorkMesh& prepared, const std::vector<Walk>& loops, double diagonal,
                 const MeshOptions& options, int i, std::size_t default_quads) noexcept {
  try {
    MeshOptions o = options;
    o.weights = variant_weights(i);
    o.threads = 1;
    run.work = prepared;
    {
      std::optional<RingSixNodeLeaves> ring;
      if (i == kRingVariant) ring.emplace();
      split_all(loops, run.work, o, diagonal);  // o.threads == 1: on this thread
    }
    if (run.work.quads.size() > kVariantMaxQuadGrowth * default_quads) {
      run.done = false;
      return;
    }
    run.stages = improve_quality_best_of(run.work, o);
    run.quality = judge_final_quality(run.work);
    run.done = true;
  } catch (...) {
    run.done = false;
  }
}

// a is at least as good as b in minimum SJ, share of irregular interior
// nodes (what the report gives; different splits have different node counts)
// and quads below SJ 0.5, and better in one of them.
bool variant_better(const FinalQuality& a, const FinalQuality& b) {
  constexpr double kEps = 1e-9;
  // a.irregular / a.interior against b.irregular / b.interior, exactly.
  const auto share_a = static_cast<unsigned long long>(a.irregular) * b.interior;
  const auto share_b = static_cast<unsigned long long>(b.irregular) * a.interior;
  if (a.min_sj < b.min_sj - kEps || share_a > share_b || a.below_half > b.below_half) return false;
  return a.min_sj > b.min_sj + kEps || share_a < share_b || a.below_half < b.below_half;
}

bool default_weights(const CostWeights& w) {
  const CostWeights d;
  return w.angle == d.angle && w.structure == d.structure && w.node_error == d.node_error && w.length == d.length &&
         w.area == d.area && w.ramp_start == d.ramp_start && w.ramp_end == d.ramp_end;
}

}  // namespace

bool split_variants_apply(const MeshOptions& options) {
  return options.split_variants && options.cleanup && options.smooth_sweeps > 0 && default_weights(options.weights);
}

int best_of_split_variants(const WorkMesh& prepared, const std::vector<Walk>& loops, double diagonal,
                           const MeshOptions& options, WorkMesh& work, std::vector<StageReport>& stages) {
  FinalQuality best = judge_final_quality(work);
  // A mesh that is poor already (sharp input corners, slivers) gains little
  // from another split and is where the stages cost most: left as it is.
  if (!(best.min_sj >= kSplitVariantMinSJ)) return 0;
  const std::size_t default_quads = work.quads.size();
  std::array<VariantRun, kVariants> runs;
  const bool parallel = options.threads != 1 && std::thread::hardware_concurrency() > 1;
  std::vector<std::thread> pool;
  std::array<bool, kVariants> started{};
  std::array<bool, kVariants> wanted{};
  for (int i = 0; i < kVariants; ++i) wanted[i] = i + 1 != kRingVariant || best.min_sj < kRingVariantBelowSJ;
  for (int i = 0; i < kVariants && parallel; ++i) {
    if (!wanted[i]) continue;
    try {
      pool.emplace_back([&, i] { run_variant(runs[i], prepared, loops, diagonal, options, i + 1, default_quads); });
      started[i] = true;
    } catch (...) {  // no thread to be had: run it below instead
    }
  }
  for (std::thread& t : pool) t.join();
  int chosen = 0;
  for (int i = 0; i < kVariants; ++i) {
    if (!wanted[i]) continue;
    if (!started[i]) run_variant(runs[i], prepared, loops, diagonal, options, i + 1, default_quads);
    if (!runs[i].done || !variant_better(runs[i].quality, best)) continue;
    best = runs[i].quality;
    work = std::move(runs[i].work);
    stages = std::move(runs[i].stages);
    chosen = i + 1;
  }
  return chosen;
}

}  // namespace quadsplit::detail
