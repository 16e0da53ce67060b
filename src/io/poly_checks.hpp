#pragma once
// Geometric validity of a .poly's segments, decided with exact predicates.

#include "io/poly_parse.hpp"

namespace quadsplit::detail::poly {

/// Throws InputError (naming the lines) if two segments join the same pair of
/// vertices, two vertices used by segments share coordinates, or two segments
/// meet anywhere but at a shared end vertex (crossing, overlapping, or a
/// vertex inside another segment). Runs in about O(n log n) for n segments.
void check_segment_geometry(const RawPoly& poly);

}  // namespace quadsplit::detail::poly
