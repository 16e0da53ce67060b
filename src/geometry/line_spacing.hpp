#pragma once
// Node spacing along a new line whose ends want edge lengths ha and hb: the
// edge length varies linearly along the line, so edges grow geometrically.

namespace quadsplit::detail {

/// The real-valued number of edges that fit on a line of length len whose
/// target edge length goes linearly from ha to hb (integral of 1/h).
double edges_on_line(double len, double ha, double hb);

/// Distance from the start of the t-th of k nodes (0 < t < k) on such a line.
double node_offset(int t, int k, double len, double ha, double hb);

}  // namespace quadsplit::detail
