#include "smooth/quality_stages.hpp"

#include <algorithm>
#include <chrono>
#include <optional>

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
  StageTimer(const WorkMesh& work, std::vector<StageReport>& out, const char* name, double before)
      : work_(work), out_(out), start_(Clock::now()) {
    report_.name = name;
    report_.min_sj_before = before;
  }
  double finish(std::size_t moves) {
    report_.moves = moves;
    report_.min_sj_after = min_scaled_jacobian(work_);
    report_.seconds = std::chrono::duration<double>(Clock::now() - start_).count();
    out_.push_back(report_);
    return report_.min_sj_after;
  }

 private:
  const WorkMesh& work_;
  std::vector<StageReport>& out_;
  Clock::time_point start_;
  StageReport report_;
};

}  // namespace

double min_scaled_jacobian(const WorkMesh& work) {
  double m = 2.0;
  for (const Quad& q : work.quads)
    m = std::min(m, scaled_jacobian({work.pts[q[0]], work.pts[q[1]], work.pts[q[2]], work.pts[q[3]]}));
  return m;
}

std::vector<StageReport> improve_quality(WorkMesh& work, const MeshOptions& options) {
  std::vector<StageReport> stages;
  if (work.quads.empty()) return stages;
  double current = min_scaled_jacobian(work);
  if (options.cleanup) {
    StageTimer t(work, stages, "cleanup", current);
    const CleanupStats s = topological_cleanup(work, 3, current);
    current = t.finish(s.collapses + s.swaps + s.removals);
  }
  if (options.smooth_sweeps <= 0) return stages;
  // The rings are built inside each timed stage that needs them first.
  std::optional<NodeRings> rings;
  std::vector<double> cache;  // per-quad checked scaled Jacobian, shared by smoothing and optimisation
  if (options.smoother != Smoother::optimize) {
    const bool angle = options.smoother == Smoother::angle;
    StageTimer t(work, stages, angle ? "smooth:angle" : "smooth:laplace", current);
    rings.emplace(work);
    SweepOptions o;
    o.kind = angle ? SweepKind::angle : SweepKind::laplace;
    o.sweeps = options.smooth_sweeps;
    o.relaxation = options.relaxation;
    o.tolerance = kSmoothTolerance;
    o.quality_guard = true;
    const SmoothStats s = smoothing_sweeps(work, *rings, o, &cache);
    current = t.finish(s.moves);
  }
  {
    StageTimer t(work, stages, "optimize", current);
    if (!rings) rings.emplace(work);
    const bool everywhere = options.smoother == Smoother::optimize;
    const OptimizeStats s = optimize_worst_quality(work, *rings, everywhere ? options.smooth_sweeps : kOptimizeSweeps,
                                                   everywhere ? 1.0 : kOptimizeTarget, &cache);
    current = t.finish(s.moves);
  }
  return stages;
}

}  // namespace quadsplit::detail
