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
    // name suffix + extension -> format
    struct Output {
      const char* suffix;
      quadsplit::MeshFormat format;
      quadsplit::AbaqusElement element;
    };
    using quadsplit::AbaqusElement;
    using quadsplit::MeshFormat;
    const Output outputs[] = {
        {".msh", MeshFormat::Msh41, AbaqusElement::CPS4},     {"_b.msh", MeshFormat::Msh41Binary, AbaqusElement::CPS4},
        {"_22.msh", MeshFormat::Msh22, AbaqusElement::CPS4},  {".vtu", MeshFormat::Vtu, AbaqusElement::CPS4},
        {".vtk", MeshFormat::VtkLegacy, AbaqusElement::CPS4}, {".inp", MeshFormat::Abaqus, AbaqusElement::CPS4},
        {"_s4r.inp", MeshFormat::Abaqus, AbaqusElement::S4R}, {"_cpe4.inp", MeshFormat::Abaqus, AbaqusElement::CPE4},
        {".svg", MeshFormat::Svg, AbaqusElement::CPS4},       {".png", MeshFormat::Png, AbaqusElement::CPS4},
    };
    for (const Output& o : outputs) {
      quadsplit::WriteOptions options;
      options.abaqus_element = o.element;
      quadsplit::write_mesh(two, folder + "/two_quads" + o.suffix, o.format, options);
      quadsplit::write_mesh(grid, folder + "/grid" + o.suffix, o.format, options);
    }
  } catch (const std::exception& e) {
    std::cerr << "write_sample: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
