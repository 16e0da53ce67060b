#pragma once
/// \file domain_generator.hpp
/// Random meshing domains for property tests, reproducible from a seed.

#include <cstdint>
#include <iosfwd>
#include <random>
#include <string>

#include "quadsplit/domain.hpp"

namespace quadsplit::testing {

/// Pseudo-random numbers that are the same on every standard library:
/// std::mt19937_64's output is fixed by the standard, but the std
/// distributions are not, so the distributions are written out here.
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [lo, hi), from the top 53 bits of one draw.
  double uniform(double lo, double hi);

  /// Uniform in [lo, hi] (inclusive), without modulo bias. Requires lo <= hi.
  int integer(int lo, int hi);

 private:
  std::mt19937_64 engine_;
};

/// A random star-shaped polygon: the curve of a random radius per angle (a
/// few cosine modes with random amplitudes and phases, radii 0.45..1.55),
/// sampled at 8..200 points of equal arc length (so edges are of about equal
/// length), with 0..3 holes.
Domain random_star_domain(std::uint64_t seed);

/// A random polyomino: 4..60 unit cells grown from one cell, keeping the
/// boundary one simple loop; its boundary with a vertex at every step of a
/// grid 2..4 times finer than the cells (integer coordinates, unit edges),
/// with 0..3 holes.
Domain random_polyomino_domain(std::uint64_t seed);

/// random_star_domain for even seeds, random_polyomino_domain for odd ones.
Domain random_domain(std::uint64_t seed);

// Common to both kinds:
// - loop 0 is the outer boundary, counter-clockwise, edge tag 1;
// - holes are circles or convex polygons strictly inside it, clockwise, tags
//   2, 3, ..., each a margin (at least the longer edge length) away from the
//   boundary and from the other holes; fewer than drawn when they do not fit;
//   domain.hole_points holds one point inside each;
// - the total boundary edge count is even (the longest edge is split at its
//   midpoint when it would be odd).

/// Write a domain as a Triangle .poly file (1-based; segment marker = edge
/// tag; hole points). Nodes shared by loops and leaders are written once.
void write_poly(const Domain& domain, std::ostream& out);

/// Same to a file; throws std::runtime_error if it cannot be written.
void write_poly(const Domain& domain, const std::string& path);

}  // namespace quadsplit::testing
