#pragma once
/// \file adversarial_domains.hpp
/// Hostile meshing domains for the stress campaign (`make stress`) and its
/// ctest sample: sharp spikes, reflex notches, slits, near-collinear runs,
/// holes nearly touching, extreme edge-length ratios, thin channels, many
/// holes, many leaders, extreme scales and offsets, and deliberately invalid
/// domains. Every domain is reproducible from (kind, seed).

#include <cstdint>
#include <string>

#include "quadsplit/domain.hpp"

namespace quadsplit::testing {

/// The families of adversarial domains.
enum class StressKind {
  Star,          ///< star-shaped polygons with random angles and radii spanning 1e3
  RandomWalk,    ///< simple polygons from a random walk untangled by 2-opt moves
  Spikes,        ///< convex polygons with outward spikes of tip angle 1..30 degrees
  Notches,       ///< inward notches: reflex corners of 330..359 degrees
  Slits,         ///< thin slots (width 1e-6..1e-2) and crack leaders from the boundary
  NearCollinear, ///< subdivided edges with nodes off the line by up to 1e-12 relative
  TouchingHoles, ///< rectangular holes 1e-9..1e-3 of the box apart and from the boundary
  EdgeRatio,     ///< boundary edges whose adjacent lengths differ by up to 1e4
  ThinChannel,   ///< strips and dumbbells of aspect up to 1e4
  ManyHoles,     ///< a grid of up to 1000 small holes
  Leaders,       ///< many dangling leaders: cracks, trees, free polylines
  Invalid,       ///< broken on purpose: must be refused with an InputError
  Count
};

/// Lower-case name of a kind ("star", "random_walk", ...).
const char* stress_kind_name(StressKind kind);

/// One generated domain and what meshing it must give.
struct StressCase {
  Domain domain;
  bool expect_valid = true;  ///< false: meshing must throw InputError
  std::string note;          ///< what was generated (transform, mutation)
};

/// The domain of `kind` for `seed`. `scale` (1 = the campaign's full size)
/// shrinks node and hole counts for quick samples. About half the domains are
/// then scaled by 10^[-8, 8] and offset by up to 10^6 times their size.
StressCase adversarial_domain(StressKind kind, std::uint64_t seed, double scale = 1.0);

}  // namespace quadsplit::testing
