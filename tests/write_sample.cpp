// Writes the sample meshes in every format into a folder, for the reader checks
// (tests/readers/check_readers.py):  write_sample FOLDER
// or one row of N unit squares as .vtu:  write_sample --row N OUT.vtu
#include <cstdint>
#include <exception>
#include <iostream>
#include <string>

#include "quadsplit/io.hpp"
#include "sample_meshes.hpp"

namespace {

/// A row of `count` unit squares, every boundary edge tag 3 (counter-clockwise).
quadsplit::QuadMesh row_mesh(int count) {
  quadsplit::QuadMesh m;
  for (int j = 0; j <= 1; ++j) {
    for (int i = 0; i <= count; ++i) m.nodes.push_back({static_cast<double>(i), static_cast<double>(j)});
  }
  const auto top = [count](int i) { return static_cast<std::int32_t>(count + 1 + i); };
  for (int i = 0; i < count; ++i) m.quads.push_back({i, i + 1, top(i + 1), top(i)});
  for (int i = 0; i < count; ++i) m.boundary_edges.push_back({i, i + 1, 3});
  m.boundary_edges.push_back({count, top(count), 3});
  for (int i = count; i > 0; --i) m.boundary_edges.push_back({top(i), top(i - 1), 3});
  m.boundary_edges.push_back({top(0), 0, 3});
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::string(argv[1]) == "--row") {  // write_sample --row N OUT.vtu
    try {
      quadsplit::write_mesh(row_mesh(std::stoi(argv[2])), argv[3], quadsplit::MeshFormat::Vtu);
      return 0;
    } catch (const std::exception& e) {
      std::cerr << "write_sample: " << e.what() << '\n';
      return 1;
    }
  }
  if (argc != 2) {
    std::cerr << "usage: write_sample FOLDER | write_sample --row N OUT.vtu\n";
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
      bool labels = false;  ///< pictures with boundary tags and node numbers
    };
    using quadsplit::AbaqusElement;
    using quadsplit::MeshFormat;
    const Output outputs[] = {
        {".msh", MeshFormat::Msh41, AbaqusElement::CPS4},     {"_b.msh", MeshFormat::Msh41Binary, AbaqusElement::CPS4},
        {"_22.msh", MeshFormat::Msh22, AbaqusElement::CPS4},  {".vtu", MeshFormat::Vtu, AbaqusElement::CPS4},
        {".vtk", MeshFormat::VtkLegacy, AbaqusElement::CPS4}, {".inp", MeshFormat::Abaqus, AbaqusElement::CPS4},
        {"_s4r.inp", MeshFormat::Abaqus, AbaqusElement::S4R}, {"_cpe4.inp", MeshFormat::Abaqus, AbaqusElement::CPE4},
        {".svg", MeshFormat::Svg, AbaqusElement::CPS4},       {".png", MeshFormat::Png, AbaqusElement::CPS4},
        {"_inline.vtu", MeshFormat::VtuInline, AbaqusElement::CPS4},
        {"_b.vtk", MeshFormat::VtkLegacyBinary, AbaqusElement::CPS4},
        {"_labels.svg", MeshFormat::Svg, AbaqusElement::CPS4, true},
        {"_labels.png", MeshFormat::Png, AbaqusElement::CPS4, true},
    };
    for (const Output& o : outputs) {
      quadsplit::WriteOptions options;
      options.abaqus_element = o.element;
      options.picture.tags = o.labels;
      options.picture.node_ids = o.labels;
      quadsplit::write_mesh(two, folder + "/two_quads" + o.suffix, o.format, options);
      quadsplit::write_mesh(grid, folder + "/grid" + o.suffix, o.format, options);
    }
  } catch (const std::exception& e) {
    std::cerr << "write_sample: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
