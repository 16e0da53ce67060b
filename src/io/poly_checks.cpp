#include "io/poly_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <tuple>

#include "geometry/predicates.hpp"
#include "quadsplit/errors.hpp"

namespace quadsplit::detail::poly {
namespace {

const Point& end_a(const RawPoly& poly, const RawSegment& s) { return poly.vertices[s.a].p; }
const Point& end_b(const RawPoly& poly, const RawSegment& s) { return poly.vertices[s.b].p; }

void check_duplicate_segments(const RawPoly& poly) {
  std::vector<std::tuple<int, int, int>> keys;  // (low vertex, high vertex, segment)
  keys.reserve(poly.segments.size());
  for (std::size_t i = 0; i < poly.segments.size(); ++i) {
    const RawSegment& s = poly.segments[i];
    keys.emplace_back(std::min(s.a, s.b), std::max(s.a, s.b), static_cast<int>(i));
  }
  std::sort(keys.begin(), keys.end());
  for (std::size_t k = 1; k < keys.size(); ++k) {
    const auto [a0, b0, first] = keys[k - 1];
    const auto [a1, b1, second] = keys[k];
    if (a0 != a1 || b0 != b1) continue;
    fail_at(poly.file, poly.segments[second].line,
            poly.describe_segment(second) + " repeats " + poly.describe_segment(first) + ": both join vertices " +
                std::to_string(poly.first_id + a1) + " and " + std::to_string(poly.first_id + b1) +
                "; remove one of them");
  }
}

void check_duplicate_vertices(const RawPoly& poly) {
  std::vector<char> used(poly.vertices.size(), 0);
  for (const RawSegment& s : poly.segments) used[s.a] = used[s.b] = 1;
  std::vector<int> order;
  for (std::size_t i = 0; i < used.size(); ++i)
    if (used[i]) order.push_back(static_cast<int>(i));
  const auto at = [&](int i) -> const Point& { return poly.vertices[i].p; };
  std::sort(order.begin(), order.end(), [&](int l, int r) {
    return std::tie(at(l).x, at(l).y, l) < std::tie(at(r).x, at(r).y, r);
  });
  for (std::size_t k = 1; k < order.size(); ++k) {
    if (!(at(order[k - 1]) == at(order[k]))) continue;
    const int first = std::min(order[k - 1], order[k]);
    const int second = std::max(order[k - 1], order[k]);
    throw InputError(poly.describe_vertex(second) + " and " + poly.describe_vertex(first) + " both lie at " +
                         format_point(at(first)) + " and both are used by segments; use one id for both in the "
                         "segments (the mesher identifies nodes by coordinates) or move one",
                     poly.vertex_file + ":" + std::to_string(poly.vertices[second].line));
  }
}

// ---------------------------------------------------------------------------
// Candidate pairs from a uniform grid. Each segment is entered into every cell
// whose rectangle comes within a small margin of it, so two segments that
// share a point always share a cell; the exact test then decides.

struct Box {
  double x0, y0, x1, y1;
};

Box box_of(const Point& a, const Point& b) {
  return {std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x), std::max(a.y, b.y)};
}

bool boxes_meet(const Box& l, const Box& r) {
  return l.x0 <= r.x1 && r.x0 <= l.x1 && l.y0 <= r.y1 && r.y0 <= l.y1;
}

class SegmentCells {
 public:
  explicit SegmentCells(const std::vector<Box>& boxes, const std::vector<double>& lengths);

  /// Calls visit(cell) for every cell near segment a-b (cells may repeat).
  template <class Visit>
  void for_cells(const Point& a, const Point& b, Visit&& visit) const;

 private:
  std::int64_t column(double x) const { return clamp_index((x - origin_x_) / cell_, columns_); }
  std::int64_t row(double y) const { return clamp_index((y - origin_y_) / cell_, rows_); }
  static std::int64_t clamp_index(double t, std::int64_t count) {
    if (!(t > 0.0)) return 0;
    if (t >= static_cast<double>(count - 1)) return count - 1;
    return static_cast<std::int64_t>(t);
  }

  double origin_x_ = 0.0, origin_y_ = 0.0, cell_ = 1.0, margin_ = 0.0;
  std::int64_t columns_ = 1, rows_ = 1;
};

SegmentCells::SegmentCells(const std::vector<Box>& boxes, const std::vector<double>& lengths) {
  Box all = boxes.front();
  for (const Box& b : boxes) all = {std::min(all.x0, b.x0), std::min(all.y0, b.y0), std::max(all.x1, b.x1), std::max(all.y1, b.y1)};
  std::vector<double> sorted = lengths;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  const double median = sorted[sorted.size() / 2];
  const double total = std::accumulate(lengths.begin(), lengths.end(), 0.0);
  const double extent = std::max(all.x1 - all.x0, all.y1 - all.y0);
  constexpr double kMaxCellsPerSide = 1 << 20;
  // Cells about one typical segment long, but never so small that long
  // segments enter more than a few cells per segment on average.
  cell_ = std::max({median, total / (4.0 * static_cast<double>(lengths.size())), extent / kMaxCellsPerSide});
  origin_x_ = all.x0;
  origin_y_ = all.y0;
  columns_ = static_cast<std::int64_t>((all.x1 - all.x0) / cell_) + 2;
  rows_ = static_cast<std::int64_t>((all.y1 - all.y0) / cell_) + 2;
  const double magnitude = std::max({std::fabs(all.x0), std::fabs(all.x1), std::fabs(all.y0), std::fabs(all.y1)});
  margin_ = 1e-3 * cell_ + 1e-12 * magnitude;
}

template <class Visit>
void SegmentCells::for_cells(const Point& a, const Point& b, Visit&& visit) const {
  const Box box = box_of(a, b);
  const std::int64_t c0 = column(box.x0 - margin_), c1 = column(box.x1 + margin_);
  for (std::int64_t c = c0; c <= c1; ++c) {
    // The part of the segment over this column (widened by the margin).
    const double left = std::max(box.x0, origin_x_ + static_cast<double>(c) * cell_ - margin_);
    const double right = std::min(box.x1, origin_x_ + static_cast<double>(c + 1) * cell_ + margin_);
    double low = box.y0, high = box.y1;
    if (a.x != b.x && left <= right) {
      const double slope = (b.y - a.y) / (b.x - a.x);
      const double y_left = a.y + (left - a.x) * slope;
      const double y_right = a.y + (right - a.x) * slope;
      // A nearly vertical segment may overflow the slope: keep the whole box then.
      if (std::isfinite(y_left) && std::isfinite(y_right)) {
        low = std::max(box.y0, std::min(y_left, y_right));
        high = std::min(box.y1, std::max(y_left, y_right));
      }
    }
    const std::int64_t r0 = row(low - margin_), r1 = row(high + margin_);
    for (std::int64_t r = r0; r <= r1; ++r) visit(c * rows_ + r);
  }
}

/// For each segment, the list of grid cells (as dense group numbers) it lies in.
struct CellIndex {
  std::vector<std::int32_t> segment_start;  ///< CSR over segments into segment_cells
  std::vector<std::int32_t> segment_cells;  ///< group numbers
  std::vector<std::int32_t> group_start;    ///< CSR over groups into group_segments
  std::vector<std::int32_t> group_segments;
};

CellIndex build_cell_index(const RawPoly& poly, const std::vector<Box>& boxes) {
  std::vector<double> lengths;
  lengths.reserve(poly.segments.size());
  for (const RawSegment& s : poly.segments) {
    const Point& a = end_a(poly, s);
    const Point& b = end_b(poly, s);
    lengths.push_back(std::hypot(b.x - a.x, b.y - a.y));
  }
  const SegmentCells grid(boxes, lengths);
  std::vector<std::pair<std::int64_t, std::int32_t>> entries;  // (cell, segment)
  entries.reserve(poly.segments.size() * 3);
  for (std::size_t i = 0; i < poly.segments.size(); ++i) {
    grid.for_cells(end_a(poly, poly.segments[i]), end_b(poly, poly.segments[i]),
                   [&](std::int64_t cell) { entries.emplace_back(cell, static_cast<std::int32_t>(i)); });
  }
  std::sort(entries.begin(), entries.end());
  entries.erase(std::unique(entries.begin(), entries.end()), entries.end());

  CellIndex index;
  std::vector<std::int32_t> group_of(entries.size());
  for (std::size_t k = 0; k < entries.size(); ++k) {
    if (k == 0 || entries[k].first != entries[k - 1].first)
      index.group_start.push_back(static_cast<std::int32_t>(k));
    group_of[k] = static_cast<std::int32_t>(index.group_start.size() - 1);
    index.group_segments.push_back(entries[k].second);
  }
  index.group_start.push_back(static_cast<std::int32_t>(entries.size()));

  index.segment_start.assign(poly.segments.size() + 1, 0);
  for (const auto& e : entries) ++index.segment_start[e.second + 1];
  std::partial_sum(index.segment_start.begin(), index.segment_start.end(), index.segment_start.begin());
  index.segment_cells.resize(entries.size());
  std::vector<std::int32_t> fill(index.segment_start.begin(), index.segment_start.end() - 1);
  for (std::size_t k = 0; k < entries.size(); ++k)
    index.segment_cells[fill[static_cast<std::size_t>(entries[k].second)]++] = group_of[k];
  return index;
}

// ---------------------------------------------------------------------------
// Exact classification of a pair of segments.

[[noreturn]] void fail_pair(const RawPoly& poly, int i, int j, const std::string& what) {
  const int later = poly.segments[i].line > poly.segments[j].line ? i : j;
  const int other = later == i ? j : i;
  fail_at(poly.file, poly.segments[later].line,
          poly.describe_segment(later) + " and " + poly.describe_segment(other) + " " + what);
}

/// Segments i and j share end vertex `shared`; their other ends are p and q.
void check_adjacent_pair(const RawPoly& poly, int i, int j, int shared, int p, int q) {
  const Point& s = poly.vertices[shared].p;
  const Point& a = poly.vertices[p].p;
  const Point& b = poly.vertices[q].p;
  if (orient2d(s, a, b) != 0) return;
  if (on_segment(b, s, a) || on_segment(a, s, b))
    fail_pair(poly, i, j,
              "overlap: both leave " + poly.describe_vertex(shared) +
                  " in the same direction; remove the overlapping part (split the longer one at the "
                  "shorter one's end vertex and drop the repeated piece)");
}

/// Vertex v (an end of one segment) lies on segment k: which message fits.
void fail_touch(const RawPoly& poly, int i, int j, int v, int k) {
  fail_pair(poly, i, j,
            "touch: " + poly.describe_vertex(v) + " lies inside " + poly.describe_segment(k) +
                "; segments may meet only at shared end vertices: split " + poly.describe_segment(k) +
                " into two segments at that vertex");
}

void check_pair(const RawPoly& poly, int i, int j) {
  const RawSegment& s = poly.segments[i];
  const RawSegment& t = poly.segments[j];
  if (s.a == t.a) return check_adjacent_pair(poly, i, j, s.a, s.b, t.b);
  if (s.a == t.b) return check_adjacent_pair(poly, i, j, s.a, s.b, t.a);
  if (s.b == t.a) return check_adjacent_pair(poly, i, j, s.b, s.a, t.b);
  if (s.b == t.b) return check_adjacent_pair(poly, i, j, s.b, s.a, t.a);
  const Point &a = end_a(poly, s), &b = end_b(poly, s), &c = end_a(poly, t), &d = end_b(poly, t);
  if (!segments_intersect(a, b, c, d)) return;
  if (orient2d(a, b, c) == 0 && orient2d(a, b, d) == 0)
    fail_pair(poly, i, j, "overlap along a line; remove the overlapping part or move one of them");
  if (on_segment(c, a, b)) fail_touch(poly, i, j, t.a, i);
  if (on_segment(d, a, b)) fail_touch(poly, i, j, t.b, i);
  if (on_segment(a, c, d)) fail_touch(poly, i, j, s.a, j);
  if (on_segment(b, c, d)) fail_touch(poly, i, j, s.b, j);
  fail_pair(poly, i, j, "cross each other; segments may meet only at shared end vertices: "
                        "add a vertex at the crossing and split both, or move one");
}

void check_crossings(const RawPoly& poly) {
  if (poly.segments.size() < 2) return;
  std::vector<Box> boxes;
  boxes.reserve(poly.segments.size());
  for (const RawSegment& s : poly.segments) boxes.push_back(box_of(end_a(poly, s), end_b(poly, s)));
  const CellIndex index = build_cell_index(poly, boxes);
  // Each pair is tested once: by its lower segment, the first time they meet in a cell.
  std::vector<std::int32_t> last_tested_by(poly.segments.size(), -1);
  for (std::int32_t i = 0; i < static_cast<std::int32_t>(poly.segments.size()); ++i) {
    for (std::int32_t k = index.segment_start[i]; k < index.segment_start[i + 1]; ++k) {
      const std::int32_t group = index.segment_cells[k];
      for (std::int32_t m = index.group_start[group]; m < index.group_start[group + 1]; ++m) {
        const std::int32_t j = index.group_segments[m];
        if (j <= i || last_tested_by[j] == i) continue;
        last_tested_by[j] = i;
        if (boxes_meet(boxes[i], boxes[j])) check_pair(poly, i, j);
      }
    }
  }
}

}  // namespace

void check_segment_geometry(const RawPoly& poly) {
  check_duplicate_segments(poly);
  check_duplicate_vertices(poly);
  check_crossings(poly);
}

}  // namespace quadsplit::detail::poly
