// MeshOptions::max_quads: the quad-count estimate is refused before any
// splitting, with an InputError naming the estimate, the limit and the option.

#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "quadsplit/quadsplit.hpp"

namespace {

/// The unit square with n equal edges per side.
quadsplit::Domain square(int n) {
  quadsplit::Domain d;
  quadsplit::Loop loop;
  const quadsplit::Point corners[] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}};
  for (int s = 0; s < 4; ++s)
    for (int i = 0; i < n; ++i) {
      const double t = static_cast<double>(i) / n;
      loop.nodes.push_back({corners[s].x + t * (corners[s + 1].x - corners[s].x),
                            corners[s].y + t * (corners[s + 1].y - corners[s].y)});
    }
  d.loops.push_back(loop);
  return d;
}

std::string refusal(const quadsplit::Domain& d, const quadsplit::MeshOptions& o) {
  try {
    quadsplit::mesh(d, o);
  } catch (const quadsplit::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MaxQuads, RefusedAboveTheLimitWithEstimateLimitAndOption) {
  quadsplit::MeshOptions o;
  o.max_quads = 50;
  const std::string what = refusal(square(10), o);  // about 100 quads
  ASSERT_FALSE(what.empty());
  EXPECT_NE(what.find("about 100 quads"), std::string::npos) << what;
  EXPECT_NE(what.find("limit of 50"), std::string::npos) << what;
  EXPECT_NE(what.find("--max-quads"), std::string::npos) << what;
  EXPECT_NE(what.find("max_quads"), std::string::npos) << what;
}

TEST(MaxQuads, MeshesWithinTheLimitAndWithoutOne) {
  quadsplit::MeshOptions o;
  o.max_quads = 200;
  EXPECT_EQ(quadsplit::mesh(square(10), o).quads.size(), 100u);
  o.max_quads = 0;
  EXPECT_EQ(quadsplit::mesh(square(10), o).quads.size(), 100u);
}

TEST(MaxQuads, EstimateIsCloseToTheRealCount) {
  // Real count within a factor 2 of the estimate, so a limit means what it says.
  for (int n : {2, 5, 13, 30}) {
    const std::size_t quads = quadsplit::mesh(square(n)).quads.size();
    quadsplit::MeshOptions o;
    o.max_quads = quads / 2;
    EXPECT_FALSE(refusal(square(n), o).empty()) << n;
    o.max_quads = quads * 2;
    EXPECT_TRUE(refusal(square(n), o).empty()) << n;
  }
}

TEST(MaxQuads, SizeSourcesCount) {
  quadsplit::Domain d = square(10);
  quadsplit::MeshOptions o;
  o.max_quads = 5000;
  EXPECT_TRUE(refusal(d, o).empty());
  d.size_sources.push_back({{0.5, 0.5}, 1e-4, 1.0});  // no growth: 10^8 quads at 1e-4
  EXPECT_NE(refusal(d, o).find("quads"), std::string::npos);
  d.size_sources.back().growth = 1.05;  // a disc of fine edges growing slowly still needs about 15000
  EXPECT_NE(refusal(d, o).find("quads"), std::string::npos);
}

TEST(MaxQuads, DefaultLimitRefusesHugeDomainsQuickly) {
  // 40000 boundary edges of 1e-4: about 10^8 quads, over the default 5e7.
  const quadsplit::Domain d = square(10000);
  const auto t0 = std::chrono::steady_clock::now();
  const std::string what = refusal(d, {});
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_NE(what.find("about 1e+08 quads"), std::string::npos) << what;
  EXPECT_LT(s, 30.0);  // generous for sanitizer builds; the meshing itself would take minutes
}

}  // namespace
