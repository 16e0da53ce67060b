// The library example of README.md, kept compiling and working.

#include <gtest/gtest.h>

#include <filesystem>

#include "quadsplit/quadsplit.hpp"

TEST(ReadmeExample, MeshesTheTwoSquareStripAndWritesIt) {
  const std::string out = (std::filesystem::temp_directory_path() / "quadsplit_readme_out.msh").string();
  // --- as in README.md ---
  quadsplit::Domain domain;
  domain.loops.push_back({{{0, 0}, {1, 0}, {2, 0}, {2, 1}, {1, 1}, {0, 1}}, {}});
  quadsplit::MeshOptions options;
  options.smooth_sweeps = 10;
  quadsplit::QuadMesh mesh = quadsplit::mesh(domain, options);
  quadsplit::write_mesh(mesh, out, quadsplit::MeshFormat::Msh41);
  auto quality = quadsplit::summarize_quality(mesh);
  // ---
  EXPECT_EQ(mesh.quads.size(), 2u);
  EXPECT_DOUBLE_EQ(quality.min_scaled_jacobian, 1.0);
  EXPECT_GT(std::filesystem::file_size(out), 0u);
  std::filesystem::remove(out);
}
