#pragma once
/// \file mesh.hpp
/// The mesher's entry point: quadsplit::mesh(domain, options) -> QuadMesh.

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "quadsplit/domain.hpp"

namespace quadsplit {

/// Weights of the splitting-line cost F = angle*phi + structure*sigma +
/// node_error*eta + length*l + area*alpha (Bastian & Li 2003 defaults).
struct CostWeights {
  double angle = 0.52;       ///< c1, perpendicularity / angle bisection (phi)
  double structure = 0.17;   ///< c2, ideal element count at the end nodes (sigma)
  double node_error = 0.0;   ///< c3, node-count error of the new line (eta)
  double length = 0.17;      ///< c4, split length over the domain's bounding-box diagonal
  double area = 0.14;        ///< c5, area balance of the two halves (alpha)
  /// The angle ramp of phi: an end whose interior angle is below ramp_start
  /// (degrees) is too sharp to cut (phi = 1), above ramp_end it is fully
  /// open (phi = psi), linear in between (docs/quality.md tunes these).
  double ramp_start = 90.0;
  double ramp_end = 120.0;
};

/// Node smoothing after splitting (and clean-up); docs/quality.md compares them.
enum class Smoother {
  laplace,   ///< the paper's SOR Laplacian: each node towards the mean of its edge neighbours
  angle,     ///< angle-based (Zhou & Shimada 2000): towards the bisectors of the neighbours' angles
  optimize,  ///< local optimisation only: every node to where its quads' worst scaled Jacobian is highest
};

/// Options of quadsplit::mesh.
struct MeshOptions {
  CostWeights weights;
  int smooth_sweeps = 10;     ///< Laplacian sweeps; 0 skips smoothing
  double relaxation = 1.0;    ///< SOR factor of each smoothing move (0, 2)
  /// Worker threads for the splitting, 0 = every core, 1 = sequential. The
  /// result is byte-identical for every value: once the large loops are
  /// split, the small loops left are independent tasks whose nodes and quads
  /// are appended in a fixed order.
  int threads = 0;
  /// Which smoother runs smooth_sweeps sweeps (laplace and angle are followed
  /// by the local optimisation of the worst quads). Every stage is guarded:
  /// it never lowers the mesh's minimum scaled Jacobian.
  Smoother smoother = Smoother::laplace;
  /// Topological clean-up after splitting (edge swaps, diagonal collapses of
  /// quads between two valence-3 nodes) where it lowers irregularity or raises
  /// the worst quality; never touches input nodes or edges.
  bool cleanup = true;
  /// Refuse a domain whose estimated quad count (about area / mean boundary
  /// edge length^2, plus what the size sources add) exceeds this, with an
  /// InputError before any splitting; 0 = no limit. The CLI's --max-quads.
  std::size_t max_quads = 50'000'000;
  /// Fill every loop met during splitting that is a logical rectangle (4
  /// corners of 45..135 degrees, the other nodes within 30 degrees of
  /// straight, opposite sides with equal edge counts) with its structured
  /// grid by transfinite interpolation, in O(quads), instead of splitting it
  /// line by line; kept only if every quad is strictly convex with scaled
  /// Jacobian >= 0.5, else the loop is split as usual. The CLI's --no-mapped
  /// turns it off.
  bool mapped_patches = true;
  /// On small meshes (up to 300 quads after splitting, default mesh with
  /// minimum scaled Jacobian >= 0.3) with the default cost weights, clean-up
  /// and smoothing: split the domain again with three other cost settings and
  /// keep a result only if its final mesh is no worse in minimum scaled
  /// Jacobian, share of irregular interior nodes and quads below scaled
  /// Jacobian 0.5 and better in one (docs/quality.md, "Split variants"). The
  /// CLI's --no-split-variants turns it off.
  bool split_variants = true;
};

/// A mesh edge with the tag of the input edge it came from.
struct TaggedEdge {
  std::int32_t a = 0;
  std::int32_t b = 0;
  int tag = 0;
};

/// Seconds spent in each stage of mesh().
struct StageTimes {
  double mesh = 0.0;    ///< boundary preparation, hole bridging, splitting
  double smooth = 0.0;  ///< smoothing and clean-up
};

/// What one quality stage did (the report's "stages").
struct StageReport {
  std::string name;            ///< "cleanup", "smooth:laplace", "smooth:angle", "optimize"
  std::size_t moves = 0;       ///< accepted node moves or topological changes
  double min_sj_before = 0.0;  ///< minimum scaled Jacobian of the mesh the stage was given
  double min_sj_after = 0.0;   ///< ... and of the mesh it returned (never lower)
  double seconds = 0.0;
};

/// The result: flat arrays.
struct QuadMesh {
  std::vector<Point> nodes;                       ///< node coordinates
  std::vector<std::array<std::int32_t, 4>> quads; ///< node indices, counter-clockwise
  std::vector<TaggedEdge> boundary_edges;         ///< one per input loop edge, a->b with the domain on the left
  std::vector<TaggedEdge> leader_edges;           ///< one per input leader edge
  std::map<int, std::string> tag_names;           ///< copied from the domain
  StageTimes times;
  std::vector<StageReport> stages;  ///< the quality stages in the order they ran
};

/// Mesh a domain into convex quadrilaterals that keep every input node and edge.
/// Throws InputError for a domain that cannot be meshed as given and
/// MeshingError if the result would fail check_mesh (never returns such a mesh).
QuadMesh mesh(const Domain& domain, const MeshOptions& options = {});

}  // namespace quadsplit
