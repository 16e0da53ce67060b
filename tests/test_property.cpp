// Property test: every generated domain (random star-shaped and polyomino
// polygons with 0-3 holes, even edge counts, fixed seeds) gives a mesh that
// passes the invariant check.

#include <gtest/gtest.h>

#include <fstream>

#include "quadsplit/quadsplit.hpp"
#include "support/domain_generator.hpp"

namespace {

constexpr std::uint64_t kSeeds = 1000;

TEST(Property, EveryGeneratedDomainMeshesValidly) {
  std::size_t failures = 0;
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) {
    const quadsplit::Domain domain = quadsplit::testing::random_domain(seed);
    std::string problem;
    try {
      const quadsplit::QuadMesh mesh = quadsplit::mesh(domain);
      const auto report = quadsplit::check_mesh(mesh, domain);
      if (!report.ok()) problem = report.problems.front();
      if (mesh.quads.empty()) problem = "no quads";
    } catch (const std::exception& e) {
      problem = e.what();
    }
    if (!problem.empty()) {
      ++failures;
      const std::string repro = "property_seed_" + std::to_string(seed) + ".poly";
      quadsplit::testing::write_poly(domain, repro);
      ADD_FAILURE() << "seed " << seed << ": " << problem << " (domain written to " << repro << ")";
      if (failures > 10) break;
    }
  }
  EXPECT_EQ(failures, 0u);
}

}  // namespace
