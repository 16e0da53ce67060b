#pragma once
// The float64 tests of a plain numpy mesh checker (qmcheck.py), replicated
// operation for operation, and a repair that moves free nodes until a mesh
// passes them.
//
// Our own check (invariants.cpp) is exact: a quad is valid if its corners
// turn left. A checker that evaluates the shoelace area on raw coordinates
// in float64 cannot resolve a quad of area 1e-4 at coordinates near 1e6 (the
// products x*y ~ 1e12 are rounded to 1.2e-4): it reports valid quads as
// "non-positive area". The same checker calls a node "hanging" when it lies
// within 1e-9 of the bounding-box diagonal of another cell's edge, and two
// nodes "duplicates" within 1e-12 of it. This stage evaluates those tests
// exactly as the checker does and, where a mesh fails one only by rounding
// or by a tolerance, moves the free nodes (not on a boundary or leader
// edge) by a few units in the last place, or away from the edge, keeping
// every quad strictly convex (exact test).
//
// The file float_judge.cpp is compiled with -ffp-contract=off: a fused
// multiply-add would round differently from numpy's separate operations.

#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "quadsplit/mesh.hpp"

namespace quadsplit::detail {

/// qmcheck's signed quad area, 0.5 * sum(x * roll(y, -1) - roll(x, -1) * y):
/// the four terms t_i = x_i * y_{i+1} - x_{i+1} * y_i, each operation
/// rounded, summed left to right as numpy does for a length-4 axis,
/// ((t0 + t1) + t2) + t3, times 0.5.
double float_quad_area(const std::array<Point, 4>& p);

/// qmcheck's scaled Jacobian at corner i: e1 = p[i+1] - p[i], e2 = p[i-1] - p[i],
/// (e1.x * e2.y - e1.y * e2.x) / (hypot(e1) * hypot(e2)); -1 where that is not finite.
double float_corner_sj(const std::array<Point, 4>& p, int i);

/// True if the quad passes qmcheck's per-quad tests: area > 0 and a scaled
/// Jacobian > 0 at every corner (evaluated as float_quad_area and float_corner_sj).
bool float_quad_ok(const std::array<Point, 4>& p);

/// What the float judge found and did.
struct FloatJudgeCounts {
  std::size_t bad_quads_before = 0;  ///< quads failing float_quad_ok before the repair
  std::size_t bad_quads_after = 0;   ///< ... and after it
  std::size_t near_before = 0;       ///< nodes the checker calls hanging or duplicate, before
  std::size_t near_after = 0;        ///< ... and after
  std::size_t moves = 0;             ///< accepted node moves
  double min_sj = -1.0;              ///< the mesh's minimum scaled_jacobian, if the repair computed it (else -1)
  std::vector<std::pair<std::int32_t, Point>> moved;  ///< where each moved node was (to undo the repair)
};

/// The checker's verdicts on a mesh, without changing it.
FloatJudgeCounts float_judge_count(const QuadMesh& mesh);

/// Repairs the mesh where free nodes allow; deterministic (sequential, in quad
/// and node order). Touches nothing when every test passes, which costs one
/// pass over the quads. Every accepted move keeps all quads around the node
/// strictly convex (exact) and passing the float tests.
FloatJudgeCounts float_judge_repair(QuadMesh& mesh);

}  // namespace quadsplit::detail
