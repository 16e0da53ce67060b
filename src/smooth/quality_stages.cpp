#include "smooth/quality_stages.hpp"

#include <algorithm>
#include <chrono>
#include <optional>
#include <thread>
#include <vector>

#include "cleanup/boundary_fan.hpp"
#include "cleanup/topological_cleanup.hpp"
#include "quadsplit/quality.hpp"
#include "smooth/node_rings.hpp"
#include "smooth/quality_optimization.hpp"
#include "smooth/smoothing_sweeps.hpp"

namespace quadsplit::detail {
namespace {

using Clock = std::chrono::steady_clock;

// Times a stage and records the mesh minimum before and after it.
class StageTimer {
 public:
  StageTimer(const WorkMesh& work, std::vector<StageReport>& out, const char* name, double before, int threads)
      : work_(work), out_(out), threads_(threads), start_(Clock::now()) {
    report_.name = name;
    report_.min_sj_before = before;
  }
  double finish(std::size_t moves) {
    report_.moves = moves;
    // A stage that moved nothing left the mesh as it was (the clean-up undoes
    // every trial it refuses): its minimum is the one before, without a pass
    // over every quad (on a structured mesh, all three stages).
    report_.min_sj_after = moves == 0 ? report_.min_sj_before : min_scaled_jacobian(work_, threads_);
    report_.seconds = std::chrono::duration<double>(Clock::now() - start_).count();
    out_.push_back(report_);
    return report_.min_sj_after;
  }

 private:
  const WorkMesh& work_;
  std::vector<StageReport>& out_;
  int threads_;
  Clock::time_point start_;
  StageReport report_;
};

}  // namespace

double min_scaled_jacobian(const WorkMesh& work, int threads) {
  const auto range_min = [&work](std::size_t begin, std::size_t end) {
    double m = 2.0;
    for (std::size_t i = begin; i < end; ++i) {
      const Quad& q = work.quads[i];
      m = std::min(m, scaled_jacobian({work.pts[q[0]], work.pts[q[1]], work.pts[q[2]], work.pts[q[3]]}));
    }
    return m;
  };
  const std::size_t n = work.quads.size();
  std::size_t t = threads > 0 ? static_cast<std::size_t>(threads) : std::max(1u, std::thread::hardware_concurrency());
  constexpr std::size_t kQuadsPerThread = 50000;  // below this a thread costs more than it saves
  t = std::min(t, std::max<std::size_t>(1, n / kQuadsPerThread));
  if (t <= 1) return range_min(0, n);
  // Exact minimum of the ranges' minima (std::min skips NaN the same way in
  // both): the result is the same for every thread count.
  std::vector<double> minima(t, 2.0);
  std::vector<std::thread> pool;
  pool.reserve(t - 1);
  for (std::size_t k = 1; k < t; ++k)
    pool.emplace_back([&, k] { minima[k] = range_min(n * k / t, n * (k + 1) / t); });
  minima[0] = range_min(0, n / t);
  for (std::thread& th : pool) th.join();
  double m = 2.0;
  for (double v : minima) m = std::min(m, v);
  return m;
}

std::vector<StageReport> improve_quality(WorkMesh& work, const MeshOptions& options) {
  std::vector<StageReport> stages;
  if (work.quads.empty()) return stages;
  double current = min_scaled_jacobian(work, options.threads);
  if (options.cleanup) {
    StageTimer t(work, stages, "cleanup", current, options.threads);
    const CleanupStats s = topological_cleanup(work, 3, current, {}, options.threads);
    current = t.finish(s.collapses + s.swaps + s.removals);
  }
  if (options.smooth_sweeps <= 0) return stages;
  // The rings are built inside each timed stage that needs them first.
  std::optional<NodeRings> rings;
  std::vector<double> cache;  // per-quad checked scaled Jacobian, shared by smoothing and optimisation
  if (options.smoother != Smoother::optimize) {
    const bool angle = options.smoother == Smoother::angle;
    StageTimer t(work, stages, angle ? "smooth:angle" : "smooth:laplace", current, options.threads);
    rings.emplace(work, options.threads);
    SweepOptions o;
    o.kind = angle ? SweepKind::angle : SweepKind::laplace;
    o.sweeps = options.smooth_sweeps;
    o.relaxation = options.relaxation;
    o.tolerance = kSmoothTolerance;
    o.quality_guard = true;
    o.threads = options.threads;
    const SmoothStats s = smoothing_sweeps(work, *rings, o, &cache);
    current = t.finish(s.moves);
  }
  {
    StageTimer t(work, stages, "optimize", current, options.threads);
    if (!rings) rings.emplace(work, options.threads);
    const bool everywhere = options.smoother == Smoother::optimize;
    const OptimizeStats s = optimize_worst_quality(work, *rings, everywhere ? options.smooth_sweeps : kOptimizeSweeps,
                                                   everywhere ? 1.0 : kOptimizeTarget, &cache, options.threads);
    // Boundary vertices near 180 degrees in one quad get a second (src/cleanup/boundary_fan.hpp).
    const std::size_t fans = options.cleanup ? boundary_fans(work).moves : 0;
    current = t.finish(s.moves + fans);
  }
  return stages;
}

}  // namespace quadsplit::detail
