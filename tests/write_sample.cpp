// Writes the sample meshes in every format into a folder, for the reader checks
// (tests/readers/check_readers.py):  write_sample FOLDER
#include <exception>
#include <iostream>
#include <string>

#include "quadsplit/io.hpp"
#include "sample_meshes.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: write_sample FOLDER\n";
    return 2;
  }
  try {
    const std::string folder = argv[1];
    const quadsplit::QuadMesh two = quadsplit::samples::two_quad_mesh();
    const quadsplit::QuadMesh grid = quadsplit::samples::warped_grid_mesh(20, 10);
    for (const char* ext : {".msh", ".vtu", ".svg"}) {
      const std::string two_path = folder + "/two_quads" + ext;
      const std::string grid_path = folder + "/grid" + ext;
      quadsplit::write_mesh(two, two_path, quadsplit::format_from_path(two_path));
      quadsplit::write_mesh(grid, grid_path, quadsplit::format_from_path(grid_path));
    }
  } catch (const std::exception& e) {
    std::cerr << "write_sample: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
