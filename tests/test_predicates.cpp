// Tests of the exact geometric predicates (orient2d, segments_intersect,
// on_segment, angle_less), the wedge test and strict convexity: concrete
// signs on simple cases, and exactness against integer arithmetic in
// __int128 on inputs where rounded arithmetic gets the sign wrong.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

#include "geometry/convex_quad.hpp"
#include "geometry/predicates.hpp"
#include "geometry/wedge.hpp"

namespace quadsplit::detail {
namespace {

__extension__ typedef __int128 i128;

/// An integer point; the double point is (x, y) * 2^scale.
struct IPt {
  std::int64_t x, y;
};

int sign(i128 v) { return v > 0 ? 1 : (v < 0 ? -1 : 0); }

/// Exact orientation of integer points.
int exact_orient(const IPt& a, const IPt& b, const IPt& c) {
  const i128 det = static_cast<i128>(a.x - c.x) * static_cast<i128>(b.y - c.y) -
                   static_cast<i128>(a.y - c.y) * static_cast<i128>(b.x - c.x);
  return sign(det);
}

Point to_point(const IPt& p, int scale = 0) {
  return {std::ldexp(static_cast<double>(p.x), scale), std::ldexp(static_cast<double>(p.y), scale)};
}

// ---------------------------------------------------------------- orient2d

TEST(Orient2d, SimpleSigns) {
  EXPECT_EQ(orient2d({0, 0}, {1, 0}, {0, 1}), 1);
  EXPECT_EQ(orient2d({0, 0}, {0, 1}, {1, 0}), -1);
  EXPECT_EQ(orient2d({0, 0}, {1, 1}, {2, 2}), 0);
  EXPECT_EQ(orient2d({0, 0}, {1, 1}, {-3, -3}), 0);
  EXPECT_EQ(orient2d({1, 1}, {1, 1}, {5, 7}), 0);  // repeated point
  EXPECT_EQ(orient2d({2, 3}, {2, 3}, {2, 3}), 0);
  // Cyclic rotation keeps the sign, a swap flips it.
  const Point a{0.3, 0.7}, b{-1.25, 4.5}, c{3.0, -2.0};
  const int s = orient2d(a, b, c);
  EXPECT_NE(s, 0);
  EXPECT_EQ(orient2d(b, c, a), s);
  EXPECT_EQ(orient2d(c, a, b), s);
  EXPECT_EQ(orient2d(b, a, c), -s);
  EXPECT_EQ(orient2d(a, c, b), -s);
}

// Kettner et al., "Classroom examples of robustness problems in geometric
// computations": p = (0.5 + i u, 0.5 + j u), u = 2^-53, q = (12, 12),
// r = (24, 24). Exactly: p is on the line y = x iff i == j, left of q->r
// iff j > i. Scaled by 2^53 every coordinate is an integer.
TEST(Orient2d, ClassroomExamplesNearCollinear) {
  const double u = std::ldexp(1.0, -53);
  const Point q{12, 12}, r{24, 24};
  const IPt qi{12LL << 53, 12LL << 53}, ri{24LL << 53, 24LL << 53};
  int naive_wrong = 0;
  for (int i = 0; i < 256; ++i) {
    for (int j = 0; j < 256; ++j) {
      const Point p{0.5 + i * u, 0.5 + j * u};
      ASSERT_EQ(p.x, std::ldexp(static_cast<double>((1LL << 52) + i), -53));  // exactly representable
      const IPt pi{(1LL << 52) + i, (1LL << 52) + j};
      const int expect = j > i ? 1 : (j < i ? -1 : 0);
      ASSERT_EQ(exact_orient(pi, qi, ri), expect);
      ASSERT_EQ(orient2d(p, q, r), expect) << "i=" << i << " j=" << j;
      ASSERT_EQ(orient2d(q, r, p), expect) << "i=" << i << " j=" << j;
      ASSERT_EQ(orient2d(r, p, q), expect) << "i=" << i << " j=" << j;
      ASSERT_EQ(orient2d(q, p, r), -expect) << "i=" << i << " j=" << j;
      const double naive = cross3(p, q, r);
      if ((naive > 0 ? 1 : (naive < 0 ? -1 : 0)) != expect) ++naive_wrong;
    }
  }
  // The inputs are hard: plain rounded arithmetic gets many of them wrong.
  EXPECT_GT(naive_wrong, 1000);
}

// Off the line by exactly one ulp in y only.
TEST(Orient2d, OneUlpOffTheLine) {
  const Point q{12, 12}, r{24, 24};
  const Point on{0.5, 0.5};
  EXPECT_EQ(orient2d(on, q, r), 0);
  EXPECT_EQ(orient2d({0.5, std::nextafter(0.5, 1.0)}, q, r), 1);
  EXPECT_EQ(orient2d({0.5, std::nextafter(0.5, 0.0)}, q, r), -1);
  // Far along the same line, one ulp off.
  const double big = 1.0e15;
  EXPECT_EQ(orient2d({big, big}, q, r), 0);
  EXPECT_EQ(orient2d({big, std::nextafter(big, 2e15)}, q, r), 1);
  EXPECT_EQ(orient2d({std::nextafter(big, 2e15), big}, q, r), -1);
}

TEST(Orient2d, AxisParallelLinesAndOneUlpOff) {
  // Decimal coordinates (not exact binary fractions): on a horizontal or
  // vertical line the determinant is exactly zero, one ulp off it is not.
  for (int k = 1; k < 50; ++k) {
    const double y = 0.1 * k, x0 = 0.003 * k, x1 = 0.7 + 0.01 * k, xm = 0.3 + 0.005 * k;
    EXPECT_EQ(orient2d({x0, y}, {x1, y}, {xm, y}), 0) << k;
    EXPECT_EQ(orient2d({x0, y}, {x1, y}, {xm, std::nextafter(y, INFINITY)}), 1) << k;
    EXPECT_EQ(orient2d({x0, y}, {x1, y}, {xm, std::nextafter(y, -INFINITY)}), -1) << k;
    EXPECT_EQ(orient2d({y, x0}, {y, x1}, {y, xm}), 0) << k;
    EXPECT_EQ(orient2d({y, x0}, {y, x1}, {std::nextafter(y, -INFINITY), xm}), 1) << k;
    EXPECT_EQ(orient2d({y, x0}, {y, x1}, {std::nextafter(y, INFINITY), xm}), -1) << k;
  }
}

TEST(Orient2d, RandomIntegerCoordinatesMatchExact) {
  std::mt19937_64 rng(12345);
  const std::int64_t lim = std::int64_t{1} << 26;
  std::uniform_int_distribution<std::int64_t> coord(-lim, lim);
  std::uniform_int_distribution<std::int64_t> small(-3, 3);
  std::uniform_real_distribution<double> t(-2.0, 3.0);
  int zeros = 0, pos = 0, neg = 0;
  for (int it = 0; it < 60000; ++it) {
    IPt a{coord(rng), coord(rng)}, b{coord(rng), coord(rng)}, c{};
    if (it % 3 == 0) {
      c = {coord(rng), coord(rng)};
    } else {
      // Near-collinear: c on or next to the line a-b.
      const double s = t(rng);
      c.x = static_cast<std::int64_t>(std::llround(static_cast<double>(a.x) + s * static_cast<double>(b.x - a.x))) +
            small(rng);
      c.y = static_cast<std::int64_t>(std::llround(static_cast<double>(a.y) + s * static_cast<double>(b.y - a.y))) +
            small(rng);
      if (it % 3 == 1) {
        // Exactly collinear: c = a + k (b - a) / g for the gcd g.
        std::int64_t dx = b.x - a.x, dy = b.y - a.y;
        std::int64_t g = std::gcd(dx < 0 ? -dx : dx, dy < 0 ? -dy : dy);
        if (g == 0) g = 1;
        const std::int64_t k = small(rng) * 5 + 1;
        c = {a.x + k * (dx / g), a.y + k * (dy / g)};
      }
    }
    const int expect = exact_orient(a, b, c);
    zeros += expect == 0;
    pos += expect > 0;
    neg += expect < 0;
    ASSERT_EQ(orient2d(to_point(a), to_point(b), to_point(c)), expect) << it;
    // Power-of-two scaling is exact and keeps the sign.
    for (int scale : {-300, -60, -1, 7, 60, 300}) {
      ASSERT_EQ(orient2d(to_point(a, scale), to_point(b, scale), to_point(c, scale)), expect)
          << it << " scale " << scale;
    }
  }
  EXPECT_GT(zeros, 10000);
  EXPECT_GT(pos, 10000);
  EXPECT_GT(neg, 10000);
}

/// x, y with a x + b y = gcd(a, b) (a, b not both 0); returns the gcd (> 0).
std::int64_t ext_gcd(std::int64_t a, std::int64_t b, std::int64_t& x, std::int64_t& y) {
  std::int64_t r0 = a, r1 = b, x0 = 1, x1 = 0, y0 = 0, y1 = 1;
  while (r1 != 0) {
    const std::int64_t q = r0 / r1;
    std::int64_t t = r0 - q * r1;
    r0 = r1;
    r1 = t;
    t = x0 - q * x1;
    x0 = x1;
    x1 = t;
    t = y0 - q * y1;
    y0 = y1;
    y1 = t;
  }
  if (r0 < 0) {
    r0 = -r0;
    x0 = -x0;
    y0 = -y0;
  }
  x = x0;
  y = y0;
  return r0;
}

// Points near (1e6, 1e6) that differ by tiny amounts: in units of
// u = 2^-33 (the ulp of 1e6) coordinates are integers near 1e6 * 2^33,
// exactly representable below 2^20. c is a lattice point next to the line
// a-b, at the smallest possible nonzero distance (cross product 1 unit^2
// against products of 2^90), on it, or on the other side: the classroom
// construction at an offset.
TEST(Orient2d, LargeOffsetTinyPerturbations) {
  const std::int64_t base = static_cast<std::int64_t>(1.0e6 * 0x1p33);
  ASSERT_EQ(std::ldexp(static_cast<double>(base), -33), 1.0e6);
  std::mt19937_64 rng(777);
  std::uniform_int_distribution<std::int64_t> span(-(std::int64_t{1} << 44), std::int64_t{1} << 44);
  std::uniform_int_distribution<std::int64_t> dir(-(std::int64_t{1} << 40), std::int64_t{1} << 40);
  std::uniform_int_distribution<int> num(-8, 16);
  std::uniform_int_distribution<int> side(-1, 1);
  int counts[3] = {0, 0, 0}, naive_wrong = 0;
  for (int it = 0; it < 30000; ++it) {
    const IPt a{base + span(rng), base + span(rng)};
    std::int64_t dx = dir(rng), dy = dir(rng);
    if (dx == 0 && dy == 0) dx = 1;
    std::int64_t s = 0, r = 0;  // dx s - dy r = g
    const std::int64_t g = ext_gcd(dx, -dy, s, r);
    dx /= g;
    dy /= g;
    // Now dx s - dy r = 1: e = (r, s) is one unit^2 left of d.
    const IPt b{a.x + 8 * dx, a.y + 8 * dy};
    const int k = num(rng), e = side(rng);
    const IPt c{a.x + k * dx + e * r, a.y + k * dy + e * s};
    const Point pa = to_point(a, -33), pb = to_point(b, -33), pc = to_point(c, -33);
    for (const IPt& q : {a, b, c}) {
      ASSERT_LT(q.x, std::int64_t{1} << 53);
      ASSERT_LT(q.y, std::int64_t{1} << 53);
    }
    const int expect = exact_orient(a, b, c);
    ASSERT_EQ(expect, e);  // the construction itself
    ++counts[expect + 1];
    ASSERT_EQ(orient2d(pa, pb, pc), expect) << it;
    ASSERT_EQ(orient2d(pb, pc, pa), expect) << it;
    ASSERT_EQ(orient2d(pc, pb, pa), -expect) << it;
    const double naive = cross3(pa, pb, pc);
    if ((naive > 0 ? 1 : (naive < 0 ? -1 : 0)) != expect) ++naive_wrong;
  }
  EXPECT_GT(counts[0], 5000);
  EXPECT_GT(counts[1], 5000);
  EXPECT_GT(counts[2], 5000);
  EXPECT_GT(naive_wrong, 3000);  // the cases are hard enough to need exactness
}

// BUG (src/geometry/predicates.cpp, orient2d_exact): the header promises
// exactness "for all finite inputs whose products do not overflow", but the
// products underflow for tiny coordinates: below about 1e-154 the fma error
// terms of two_product fall into the subnormal range and are rounded (or
// flushed to 0), so the exact stage returns the wrong sign. Triangle
// (0,0), (1e-170,0), (0,1e-170) comes out collinear. Nothing rejects such
// coordinates (read_poly bounds only large magnitudes, at 1e150), and
// mesh() then fails with a MeshingError (see test_domain_prep).
TEST(Orient2d, ExactForTinyCoordinates) {
  EXPECT_EQ(orient2d({0, 0}, {1e-170, 0}, {0, 1e-170}), 1);
  EXPECT_EQ(orient2d({0, 0}, {0, 1e-170}, {1e-170, 0}), -1);
  const double y = 1e-160;
  EXPECT_EQ(orient2d({1e-160, y}, {3e-160, y}, {1e-160, std::nextafter(y, 1.0)}), 1);
  // The classroom examples scaled by 2^-560: exact scaling, same signs.
  const Point q{std::ldexp(12.0, -560), std::ldexp(12.0, -560)}, r{std::ldexp(24.0, -560), std::ldexp(24.0, -560)};
  int wrong = 0;
  for (int i = 0; i < 16; ++i)
    for (int j = 0; j < 16; ++j) {
      const Point p{std::ldexp(0.5 + std::ldexp(i, -53), -560), std::ldexp(0.5 + std::ldexp(j, -53), -560)};
      wrong += orient2d(p, q, r) != (j > i ? 1 : (j < i ? -1 : 0));
    }
  EXPECT_EQ(wrong, 0);
}

// ---------------------------------------------------------------- segments

TEST(SegmentsIntersect, Cases) {
  // Proper crossing.
  EXPECT_TRUE(segments_intersect({0, 0}, {2, 2}, {0, 2}, {2, 0}));
  // Touching at a shared endpoint.
  EXPECT_TRUE(segments_intersect({0, 0}, {1, 0}, {1, 0}, {1, 1}));
  EXPECT_TRUE(segments_intersect({0, 0}, {1, 0}, {2, 5}, {0, 0}));
  // T-touch: an endpoint in the other's interior.
  EXPECT_TRUE(segments_intersect({0, 0}, {2, 0}, {1, 0}, {1, 3}));
  EXPECT_TRUE(segments_intersect({1, 3}, {1, 0}, {0, 0}, {2, 0}));
  // Collinear overlapping, and one containing the other.
  EXPECT_TRUE(segments_intersect({0, 0}, {2, 0}, {1, 0}, {3, 0}));
  EXPECT_TRUE(segments_intersect({0, 0}, {4, 4}, {1, 1}, {2, 2}));
  // Collinear touching at one end only.
  EXPECT_TRUE(segments_intersect({0, 0}, {1, 1}, {1, 1}, {3, 3}));
  // Collinear disjoint.
  EXPECT_FALSE(segments_intersect({0, 0}, {1, 0}, {2, 0}, {3, 0}));
  EXPECT_FALSE(segments_intersect({0, 0}, {1, 1}, {3, 3}, {2, 2}));
  // Parallel, not collinear.
  EXPECT_FALSE(segments_intersect({0, 0}, {2, 0}, {0, 1}, {2, 1}));
  // Would cross if extended, but do not.
  EXPECT_FALSE(segments_intersect({0, 0}, {1, 1}, {3, 0}, {2, 1}));
  // T that stops one ulp short.
  EXPECT_FALSE(segments_intersect({0, 0}, {2, 0}, {1, std::nextafter(0.0, 1.0)}, {1, 3}));
  EXPECT_FALSE(segments_intersect({0, 0}, {2, 0}, {1, 1e-300}, {1, 3}));
}

TEST(SegmentsIntersect, NearCollinearIsExact) {
  // The classroom line y = x: a segment from (0.5, 0.5 + u) to (30, 30 + u)
  // is parallel to and one ulp above the segment (12,12)-(24,24) at its start.
  const double above = std::nextafter(0.5, 1.0);
  EXPECT_FALSE(segments_intersect({0.5, above}, {0.5, 1.0}, {12, 12}, {24, 24}));
  EXPECT_TRUE(segments_intersect({0.5, 0.5}, {0.5, 1.0}, {0.25, 0.25}, {24, 24}));
  EXPECT_FALSE(segments_intersect({0.5, above}, {0.5, 1.0}, {0.25, 0.25}, {24, 24}));
}

TEST(OnSegment, Cases) {
  EXPECT_TRUE(on_segment({1, 1}, {0, 0}, {2, 2}));
  EXPECT_TRUE(on_segment({0, 0}, {0, 0}, {2, 2}));  // endpoints are on it
  EXPECT_TRUE(on_segment({2, 2}, {0, 0}, {2, 2}));
  EXPECT_FALSE(on_segment({3, 3}, {0, 0}, {2, 2}));   // collinear beyond
  EXPECT_FALSE(on_segment({-1, -1}, {0, 0}, {2, 2}));  // collinear before
  EXPECT_FALSE(on_segment({1, 1.5}, {0, 0}, {2, 2}));
  EXPECT_FALSE(on_segment({0.5, 0.5}, {24, 24}, {12, 12}));
  EXPECT_TRUE(on_segment({13, 13}, {24, 24}, {12, 12}));
  EXPECT_FALSE(on_segment({13, std::nextafter(13.0, 14.0)}, {24, 24}, {12, 12}));
  EXPECT_TRUE(on_segment({1.5, 0}, {0, 0}, {3, 0}));   // horizontal
  EXPECT_TRUE(on_segment({0, -2}, {0, -5}, {0, 5}));   // vertical
  EXPECT_FALSE(on_segment({0, 6}, {0, -5}, {0, 5}));
}

// ---------------------------------------------------------------- angle_less

TEST(AngleLess, EightDirectionsInOrder) {
  const Point o{3, -2};
  const std::array<Point, 8> dirs{{{1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}, {-1, -1}, {0, -1}, {1, -1}}};
  std::vector<Point> pts;
  for (const Point& d : dirs) pts.push_back({o.x + d.x, o.y + d.y});
  for (int i = 0; i < 8; ++i) {
    for (int j = 0; j < 8; ++j) {
      EXPECT_EQ(angle_less(o, pts[i], pts[j]), i < j) << i << " vs " << j;
    }
  }
  // Same direction at another distance: neither is less.
  const Point far{o.x + 5, o.y + 5};
  EXPECT_FALSE(angle_less(o, pts[1], far));
  EXPECT_FALSE(angle_less(o, far, pts[1]));
  // Sorting a shuffled copy restores the order.
  std::vector<Point> shuffled = pts;
  std::mt19937 rng(3);
  for (int rep = 0; rep < 10; ++rep) {
    std::shuffle(shuffled.begin(), shuffled.end(), rng);
    std::sort(shuffled.begin(), shuffled.end(), [&](const Point& u, const Point& v) { return angle_less(o, u, v); });
    EXPECT_EQ(shuffled, pts);
  }
  // Just below the positive x axis sorts last, just above it second.
  EXPECT_TRUE(angle_less(o, pts[7], {o.x + 1, std::nextafter(o.y, -10.0)}));
  EXPECT_TRUE(angle_less(o, {o.x + 1, o.y}, {o.x + 1e6, std::nextafter(o.y, 10.0)}));
  EXPECT_TRUE(angle_less(o, {o.x + 1e6, std::nextafter(o.y, 10.0)}, pts[1]));
}

// ---------------------------------------------------------------- in_wedge

TEST(InWedge, ConvexCorner) {
  // Counter-clockwise unit square, corner (1, 0): walk (0,0) -> (1,0) -> (1,1).
  const Point a{0, 0}, p{1, 0}, b{1, 1};
  EXPECT_TRUE(in_wedge(a, p, b, {0.5, 0.5}));
  EXPECT_TRUE(in_wedge(a, p, b, {0.0, 1.0}));
  EXPECT_TRUE(in_wedge(a, p, b, {0.999, 0.001}));
  EXPECT_FALSE(in_wedge(a, p, b, {2, 0.5}));   // outside, right
  EXPECT_FALSE(in_wedge(a, p, b, {1, -1}));    // outside, below
  EXPECT_FALSE(in_wedge(a, p, b, {0.5, -0.5}));
  EXPECT_FALSE(in_wedge(a, p, b, {1, 2}));     // along ray p->b
  EXPECT_FALSE(in_wedge(a, p, b, {-1, 0}));    // along ray p->a
}

TEST(InWedge, ReflexCorner) {
  // L shape (0,0),(2,0),(2,1),(1,1),(1,2),(0,2): reflex corner at (1,1).
  const Point a{2, 1}, p{1, 1}, b{1, 2};
  EXPECT_TRUE(in_wedge(a, p, b, {0.5, 0.5}));
  EXPECT_TRUE(in_wedge(a, p, b, {1.5, 0.5}));
  EXPECT_TRUE(in_wedge(a, p, b, {0.5, 1.5}));
  EXPECT_TRUE(in_wedge(a, p, b, {0, 1}));      // straight on, along the walk's extension
  EXPECT_TRUE(in_wedge(a, p, b, {1, 0}));
  EXPECT_FALSE(in_wedge(a, p, b, {1.5, 1.5}));  // the notch
  EXPECT_FALSE(in_wedge(a, p, b, {3, 1}));      // along ray p->a
  EXPECT_FALSE(in_wedge(a, p, b, {1, 3}));      // along ray p->b
}

TEST(InWedge, StraightCorner) {
  const Point a{0, 0}, p{1, 0}, b{2, 0};
  EXPECT_TRUE(in_wedge(a, p, b, {1, 1}));
  EXPECT_TRUE(in_wedge(a, p, b, {-5, 0.001}));
  EXPECT_FALSE(in_wedge(a, p, b, {1, -1}));
  EXPECT_FALSE(in_wedge(a, p, b, {3, 0}));
  EXPECT_FALSE(in_wedge(a, p, b, {-1, 0}));
  // Clockwise-going straight walk: region below.
  EXPECT_TRUE(in_wedge(b, p, a, {1, -1}));
  EXPECT_FALSE(in_wedge(b, p, a, {1, 1}));
}

TEST(InWedge, CuspIsFullTurnButTheRay) {
  // Free tip of a leader: walk a -> p -> a.
  const Point a{-1, 0}, p{0, 0};
  EXPECT_TRUE(in_wedge(a, p, a, {1, 0}));     // straight ahead, opposite the ray
  EXPECT_TRUE(in_wedge(a, p, a, {0, 1}));
  EXPECT_TRUE(in_wedge(a, p, a, {0, -1}));
  EXPECT_TRUE(in_wedge(a, p, a, {-1, 0.001}));
  EXPECT_TRUE(in_wedge(a, p, a, {-1, -0.001}));
  EXPECT_TRUE(in_wedge(a, p, a, {5, -3}));
  EXPECT_FALSE(in_wedge(a, p, a, {-2, 0}));   // on the ray p->a beyond a
  EXPECT_FALSE(in_wedge(a, p, a, {-0.5, 0}));  // on the ray between p and a
}

TEST(InWedge, ZeroAngleSpikeHasNoInterior) {
  // a -> p -> b with b on the ray p->a: a zero angle.
  const Point a{2, 0}, p{0, 0}, b{1, 0};
  EXPECT_FALSE(in_wedge(a, p, b, {1, 1}));
  EXPECT_FALSE(in_wedge(a, p, b, {1, -1}));
  EXPECT_FALSE(in_wedge(a, p, b, {-1, 0}));
}

// ---------------------------------------------------------------- convexity

TEST(StrictlyConvex, Cases) {
  EXPECT_TRUE(strictly_convex({0, 0}, {1, 0}, {1, 1}, {0, 1}));
  EXPECT_TRUE(strictly_convex({1, 0}, {1, 1}, {0, 1}, {0, 0}));  // any rotation
  EXPECT_FALSE(strictly_convex({0, 0}, {0, 1}, {1, 1}, {1, 0}));  // clockwise
  EXPECT_FALSE(strictly_convex({0, 0}, {1, 0}, {2, 0}, {1, 1}));  // 180-degree corner
  EXPECT_FALSE(strictly_convex({0, -1}, {2, 0}, {0, 1}, {0.5, 0}));  // dart
  EXPECT_FALSE(strictly_convex({0, 0}, {1, 1}, {1, 0}, {0, 1}));  // bow tie
  EXPECT_FALSE(strictly_convex({0, 0}, {1, 0}, {1, 0}, {0, 1}));  // repeated node
  // One ulp inward at the 180-degree corner makes it reflex, outward convex.
  EXPECT_FALSE(strictly_convex({0, 0}, {1, std::nextafter(0.0, 1.0)}, {2, 0}, {1, 1}));
  EXPECT_TRUE(strictly_convex({0, 0}, {1, -std::nextafter(0.0, 1.0)}, {2, 0}, {1, 1}));
}

TEST(QuadClearance, ConcreteValues) {
  EXPECT_DOUBLE_EQ(quad_clearance({0, 0}, {1, 0}, {1, 1}, {0, 1}), 1.0);
  EXPECT_DOUBLE_EQ(quad_clearance({0, 0}, {4, 0}, {4, 1}, {0, 1}), 1.0);
  // A 2 x 0.02 sliver: each corner is 0.02 from the long edge it does not touch.
  EXPECT_NEAR(quad_clearance({0, 0}, {2, 0}, {2, 0.02}, {0, 0.02}), 0.02, 1e-15);
  EXPECT_NEAR(distance_to_segment({1, 1}, {0, 0}, {2, 0}), 1.0, 1e-15);
  EXPECT_NEAR(distance_to_segment({3, 4}, {0, 0}, {0, 0}), 5.0, 1e-15);
  EXPECT_NEAR(distance_to_segment({-3, 4}, {0, 0}, {2, 0}), 5.0, 1e-15);
}

// ------------------------------------------- exhaustive degenerate configurations
//
// Every pair of segments with endpoints on a 4 x 4 integer grid (all the
// collinear, overlapping, touching and crossing configurations such a grid
// has), placed in five frames where rounded arithmetic goes wrong: tiny
// (2^-600) and huge (2^600) scales, and the grid spaced one ulp apart at an
// offset of 10^6, 2^40 and -3*2^50. The reference is independent of the
// predicates: exact parametric intersection in integers.

/// A frame maps grid point (i, j) to a double point exactly.
struct Frame {
  double ox, oy, step;
  Point at(const IPt& p) const {
    return {ox + static_cast<double>(p.x) * step, oy + static_cast<double>(p.y) * step};
  }
};

std::vector<Frame> degenerate_frames() {
  const double m = 1e6;
  return {{0, 0, 1},
          {0, 0, std::ldexp(1.0, -600)},
          {0, 0, std::ldexp(1.0, 600)},
          {m, -m, std::nextafter(m, 2 * m) - m},
          {std::ldexp(1.0, 40), std::ldexp(1.0, 40), std::ldexp(1.0, 40 - 52)},
          {-3 * std::ldexp(1.0, 50), std::ldexp(1.0, 50), 1.0}};
}

i128 cross(const IPt& o, const IPt& a, const IPt& b) {
  return static_cast<i128>(a.x - o.x) * (b.y - o.y) - static_cast<i128>(a.y - o.y) * (b.x - o.x);
}

/// Closed segments [a,b] and [c,d] share a point: solve a + t(b-a) = c + u(d-c)
/// exactly (t, u in [0, 1] as fractions), or compare projections if parallel.
bool reference_intersect(const IPt& a, const IPt& b, const IPt& c, const IPt& d) {
  const IPt r{b.x - a.x, b.y - a.y}, s{d.x - c.x, d.y - c.y}, q{c.x - a.x, c.y - a.y};
  const i128 den = static_cast<i128>(r.x) * s.y - static_cast<i128>(r.y) * s.x;
  const i128 tn = static_cast<i128>(q.x) * s.y - static_cast<i128>(q.y) * s.x;
  const i128 un = static_cast<i128>(q.x) * r.y - static_cast<i128>(q.y) * r.x;
  if (den != 0) {
    const auto in01 = [&](i128 n) { return den > 0 ? (n >= 0 && n <= den) : (n <= 0 && n >= den); };
    return in01(tn) && in01(un);
  }
  if (tn != 0) return false;  // parallel, on different lines
  // Collinear (or degenerate): overlap of the projections on both axes.
  const auto overlap = [](std::int64_t a0, std::int64_t a1, std::int64_t b0, std::int64_t b1) {
    return std::max(std::min(a0, a1), std::min(b0, b1)) <= std::min(std::max(a0, a1), std::max(b0, b1));
  };
  return overlap(a.x, b.x, c.x, d.x) && overlap(a.y, b.y, c.y, d.y);
}

bool reference_on_segment(const IPt& p, const IPt& a, const IPt& b) {
  return cross(a, b, p) == 0 && std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) &&
         std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y);
}

std::vector<IPt> grid_points(int n) {
  std::vector<IPt> g;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) g.push_back({i, j});
  return g;
}

TEST(Degenerate, OrientationOfEveryGridTriple) {
  const std::vector<IPt> g = grid_points(4);
  for (const Frame& f : degenerate_frames()) {
    int mismatches = 0, collinear = 0;
    for (const IPt& a : g)
      for (const IPt& b : g)
        for (const IPt& c : g) {
          const int want = exact_orient(a, b, c);
          collinear += want == 0;
          if (orient2d(f.at(a), f.at(b), f.at(c)) != want) ++mismatches;
        }
    EXPECT_EQ(mismatches, 0) << "frame step " << f.step << " offset " << f.ox;
    EXPECT_GE(collinear, 1000);  // the grid really is degenerate
  }
}

TEST(Degenerate, SegmentIntersectionOfEveryGridPair) {
  const std::vector<IPt> g = grid_points(4);
  for (const Frame& f : degenerate_frames()) {
    int mismatches = 0, touching = 0;
    for (std::size_t i = 0; i < g.size(); ++i)
      for (std::size_t j = i + 1; j < g.size(); ++j)
        for (std::size_t k = 0; k < g.size(); ++k)
          for (std::size_t l = k + 1; l < g.size(); ++l) {
            const bool want = reference_intersect(g[i], g[j], g[k], g[l]);
            const bool got = segments_intersect(f.at(g[i]), f.at(g[j]), f.at(g[k]), f.at(g[l]));
            const bool swapped = segments_intersect(f.at(g[l]), f.at(g[k]), f.at(g[j]), f.at(g[i]));
            if (got != want || swapped != want) ++mismatches;
            touching += want && (cross(g[i], g[j], g[k]) == 0 || cross(g[i], g[j], g[l]) == 0);
          }
    EXPECT_EQ(mismatches, 0) << "frame step " << f.step << " offset " << f.ox;
    EXPECT_GT(touching, 1000);
  }
}

TEST(Degenerate, OnSegmentOfEveryGridPointAndSegment) {
  const std::vector<IPt> g = grid_points(5);
  for (const Frame& f : degenerate_frames()) {
    int mismatches = 0;
    for (const IPt& p : g)
      for (std::size_t i = 0; i < g.size(); ++i)
        for (std::size_t j = i + 1; j < g.size(); ++j)
          if (on_segment(f.at(p), f.at(g[i]), f.at(g[j])) != reference_on_segment(p, g[i], g[j])) ++mismatches;
    EXPECT_EQ(mismatches, 0) << "frame step " << f.step << " offset " << f.ox;
  }
}

TEST(Degenerate, NearlyCollinearRunsOffByOneUlp) {
  // Points of the line y = x/3 + 10^6 nudged by -1, 0, +1 ulp: the sign must
  // follow the nudge even though the rounded determinant is pure noise.
  const double m = 1e6;
  for (int k = 1; k < 200; ++k) {
    const Point a{0.1 * k, m + 0.1 * k / 3};
    const Point b{0.1 * k + 7.5, m + (0.1 * k + 7.5) / 3};
    for (int nudge : {-1, 0, 1}) {
      // c on the line a-b only when exact: use the exact midpoint of a and b
      // (representable when the halves are), then nudge its y by ulps.
      Point c{0.5 * a.x + 0.5 * b.x, 0.5 * a.y + 0.5 * b.y};
      const int base = orient2d(a, b, c);
      if (nudge > 0) c.y = std::nextafter(c.y, 2 * m);
      if (nudge < 0) c.y = std::nextafter(c.y, 0.0);
      const int got = orient2d(a, b, c);
      // Moving c up (down) can only move the sign up (down), by exactness.
      if (nudge > 0) {
        EXPECT_GE(got, base) << k;
      }
      if (nudge < 0) {
        EXPECT_LE(got, base) << k;
      }
      EXPECT_EQ(orient2d(b, c, a), got);  // cyclic symmetry
      EXPECT_EQ(orient2d(a, c, b), -got); // antisymmetry
    }
  }
}

}  // namespace
}  // namespace quadsplit::detail
