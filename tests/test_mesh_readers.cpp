// Mesh readers (read_mesh): every writer's output reads back to the same
// nodes, quads, boundary and leader edges with their tags and names; files
// of other producers' shapes (sparse ids, higher-order or mixed cells, VTK's
// appended data, Abaqus continuation lines and GENERATE sets); and errors.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <bit>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "quadsplit/check.hpp"
#include "quadsplit/errors.hpp"
#include "quadsplit/io.hpp"
#include "sample_meshes.hpp"

namespace quadsplit {
namespace {

namespace fs = std::filesystem;

class mesh_readers : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("quadsplit-readers-" + std::to_string(::getpid()) + "-" +
                                           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  std::string file(const std::string& name, const std::string& text) const {
    const std::string path = (folder_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  std::string written(const QuadMesh& mesh, const std::string& name, MeshFormat format) const {
    const std::string path = (folder_ / name).string();
    write_mesh(mesh, path, format);
    return path;
  }

  fs::path folder_;
};

std::vector<std::tuple<std::int32_t, std::int32_t, int>> edges_of(const std::vector<TaggedEdge>& edges) {
  std::vector<std::tuple<std::int32_t, std::int32_t, int>> result;
  for (const TaggedEdge& e : edges) result.emplace_back(e.a, e.b, e.tag);
  std::sort(result.begin(), result.end());
  return result;
}

/// Same nodes and quads; boundary edges the same set (tags compared when `tags`).
void expect_same_mesh(const QuadMesh& read, const QuadMesh& original, bool tags, bool leaders) {
  EXPECT_EQ(read.nodes, original.nodes);
  EXPECT_EQ(read.quads, original.quads);
  auto a = edges_of(read.boundary_edges);
  auto b = edges_of(original.boundary_edges);
  if (!tags) {
    for (auto* list : {&a, &b}) {
      for (auto& e : *list) std::get<2>(e) = 0;
      std::sort(list->begin(), list->end());
    }
  }
  EXPECT_EQ(a, b);
  if (leaders) {
    EXPECT_EQ(edges_of(read.leader_edges), edges_of(original.leader_edges));
  }
  EXPECT_TRUE(check_mesh(read).ok());
}

/// `text` with the first `from` replaced by `to` (which must be there).
std::string replaced(const std::string& text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at == std::string::npos) return text;
  return text.substr(0, at) + to + text.substr(at + from.size());
}

TEST_F(mesh_readers, msh_variants_round_trip_with_tags_and_names) {
  const QuadMesh grid = samples::warped_grid_mesh(12, 7);
  for (const auto& [name, format, tag] : {std::tuple{"a.msh", MeshFormat::Msh41, "msh41"},
                                          std::tuple{"b.msh", MeshFormat::Msh41Binary, "msh41b"},
                                          std::tuple{"c.msh", MeshFormat::Msh22, "msh22"}}) {
    MeshReadInfo info;
    const QuadMesh read = read_mesh(written(grid, name, format), &info);
    EXPECT_EQ(info.format, tag);
    EXPECT_EQ(info.other_cells, 0u);
    EXPECT_EQ(info.unused_nodes, 0u);
    ASSERT_EQ(info.quad_ids.size(), grid.quads.size());
    EXPECT_EQ(info.quad_ids.front(), 1);
    expect_same_mesh(read, grid, false, false);
    // Tags become the curves' physical tags (1, 2, ... by boundary tag, then leaders), names kept.
    std::map<std::string, std::size_t> per_name;
    for (const TaggedEdge& e : read.boundary_edges) ++per_name[read.tag_names.at(e.tag)];
    EXPECT_EQ(per_name, (std::map<std::string, std::size_t>{{"bottom", 12}, {"right", 7}, {"top", 12}, {"boundary_4", 7}}));
    ASSERT_EQ(read.leader_edges.size(), 7u);
    EXPECT_EQ(read.tag_names.at(read.leader_edges[0].tag), "cut");
  }
}

TEST_F(mesh_readers, vtu_and_inp_round_trip) {
  const QuadMesh grid = samples::warped_grid_mesh(9, 5);
  MeshReadInfo info;
  expect_same_mesh(read_mesh(written(grid, "g.vtu", MeshFormat::Vtu), &info), grid, false, false);
  EXPECT_EQ(info.format, "vtu");
  EXPECT_EQ(info.quad_ids.front(), 0);  // cell index

  const QuadMesh inp = read_mesh(written(grid, "g.inp", MeshFormat::Abaqus), &info);
  EXPECT_EQ(info.format, "inp");
  expect_same_mesh(inp, grid, false, false);
  std::map<std::string, std::size_t> per_name;
  for (const TaggedEdge& e : inp.boundary_edges) ++per_name[inp.tag_names.at(e.tag)];
  EXPECT_EQ(per_name, (std::map<std::string, std::size_t>{{"BOTTOM", 9}, {"RIGHT", 5}, {"TOP", 9}, {"BOUNDARY_4", 5}}));
}

TEST_F(mesh_readers, two_quads_in_every_readable_format) {
  const QuadMesh two = samples::two_quad_mesh();
  for (const auto& [name, format] : {std::pair{"t.msh", MeshFormat::Msh41}, std::pair{"tb.msh", MeshFormat::Msh41Binary},
                                     std::pair{"t22.msh", MeshFormat::Msh22}, std::pair{"t.vtu", MeshFormat::Vtu},
                                     std::pair{"t.inp", MeshFormat::Abaqus}, std::pair{"ti.vtu", MeshFormat::VtuInline},
                                     std::pair{"t.vtk", MeshFormat::VtkLegacy},
                                     std::pair{"tb.vtk", MeshFormat::VtkLegacyBinary}}) {
    SCOPED_TRACE(name);
    expect_same_mesh(read_mesh(written(two, name, format)), two, false, false);
  }
}

TEST_F(mesh_readers, gmsh_style_msh41_with_sparse_tags_points_and_triangles) {
  // Node tags out of order and sparse, a point element, a triangle, entities
  // without physical groups (line tags fall back to the entity tag).
  const std::string text =
      "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
      "$Entities\n1 1 1 0\n7 0 0 0 0\n3 0 0 0 2 0 0 0 0\n1 0 0 0 2 1 0 0 0\n$EndEntities\n"
      "$Nodes\n2 7 10 90\n0 7 0 1\n90\n0 0 0\n2 1 0 6\n10\n20\n30\n40\n50\n60\n1 0 0\n2 0 0\n0 1 0\n1 1 0\n2 1 0\n"
      "3 3 0\n$EndNodes\n"
      "$Elements\n4 5 1 9\n0 7 15 1\n9 90\n1 3 1 1\n8 90 10\n2 1 3 2\n1 90 10 40 30\n2 10 20 50 40\n"
      "2 1 2 1\n5 50 60 20\n$EndElements\n";
  MeshReadInfo info;
  const QuadMesh m = read_mesh(file("g.msh", text), &info);
  EXPECT_EQ(info.other_cells, 1u);  // the triangle
  EXPECT_EQ(info.unused_nodes, 1u);  // (3, 3) is used only by the triangle
  EXPECT_EQ(m.nodes.size(), 6u);
  EXPECT_EQ(m.quads.size(), 2u);
  EXPECT_EQ(info.quad_ids, (std::vector<long long>{1, 2}));
  EXPECT_EQ(m.boundary_edges.size(), 6u);
  const auto tagged = std::count_if(m.boundary_edges.begin(), m.boundary_edges.end(), [](const TaggedEdge& e) { return e.tag == 3; });
  EXPECT_EQ(tagged, 1);
  EXPECT_TRUE(check_mesh(m).ok());
}

TEST_F(mesh_readers, msh22_physical_then_elementary_tags_and_quad9_corners) {
  const std::string text =
      "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n1\n1 5 \"inlet\"\n$EndPhysicalNames\n"
      "$Nodes\n9\n1 0 0 0\n2 2 0 0\n3 2 2 0\n4 0 2 0\n5 1 0 0\n6 2 1 0\n7 1 2 0\n8 0 1 0\n9 1 1 0\n$EndNodes\n"
      "$Elements\n3\n1 8 2 5 1 1 2 5\n2 1 2 0 4 2 3\n3 10 2 0 1 1 2 3 4 5 6 7 8 9\n$EndElements\n";
  MeshReadInfo info;
  const QuadMesh m = read_mesh(file("q9.msh", text), &info);
  EXPECT_EQ(m.quads.size(), 1u);
  EXPECT_EQ(info.unused_nodes, 5u);
  ASSERT_EQ(info.warnings.size(), 1u);
  EXPECT_NE(info.warnings[0].find("higher-order"), std::string::npos);
  std::map<int, int> tags;
  for (const TaggedEdge& e : m.boundary_edges) ++tags[e.tag];
  EXPECT_EQ(tags, (std::map<int, int>{{0, 2}, {4, 1}, {5, 1}}));
  EXPECT_EQ(m.tag_names.at(5), "inlet");
}

TEST_F(mesh_readers, vtu_ascii_and_appended_raw) {
  const std::string ascii =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\">\n<UnstructuredGrid>\n"
      "<Piece NumberOfPoints=\"5\" NumberOfCells=\"2\">\n<Points>\n"
      "<DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 1 1 0 0 1 0 5 5 0</DataArray>\n"
      "</Points>\n<Cells>\n<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1 2 3 4</DataArray>\n"
      "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">4 5</DataArray>\n"
      "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">9 1</DataArray>\n</Cells>\n</Piece>\n"
      "</UnstructuredGrid>\n</VTKFile>\n";
  MeshReadInfo info;
  const QuadMesh m = read_mesh(file("a.vtu", ascii), &info);
  EXPECT_EQ(m.quads.size(), 1u);
  EXPECT_EQ(info.unused_nodes, 1u);  // the vertex cell's point
  EXPECT_EQ(info.other_cells, 0u);   // vertices are not counted
  EXPECT_TRUE(check_mesh(m).ok());
  // Numbers that are no valid offsets, ids or types are errors or other cells, never conversions of NaN.
  for (const auto& [from, to] : {std::pair{"\">4 5</", "\">nan 5</"}, std::pair{"\">4 5</", "\">1e300 5</"},
                                 std::pair{"\">0 1 2 3 4</", "\">0 nan 2 3 4</"}}) {
    EXPECT_THROW(read_mesh(file("bad.vtu", replaced(ascii, from, to))), InputError) << to;
  }
  read_mesh(file("type.vtu", replaced(ascii, "\">9 1</", "\">9 1e300</")), &info);
  EXPECT_EQ(info.other_cells, 1u);

  // Appended raw data, UInt32 headers: points (4 x 3 Float64), connectivity, offsets (Int64), types.
  std::string data;
  const auto put = [&](const void* p, std::size_t n) { data.append(static_cast<const char*>(p), n); };
  const auto header = [&](std::uint32_t n) { put(&n, 4); };
  std::vector<std::size_t> offsets;
  offsets.push_back(data.size());
  header(96);
  for (double v : {0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 2.0, 1.0, 0.0, 0.0, 1.0, 0.0}) put(&v, 8);
  offsets.push_back(data.size());
  header(32);
  for (std::int64_t v : {0, 1, 2, 3}) put(&v, 8);
  offsets.push_back(data.size());
  header(8);
  const std::int64_t four = 4;
  put(&four, 8);
  offsets.push_back(data.size());
  header(1);
  data += '\x09';
  const std::string appended =
      "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt32\">\n"
      "<UnstructuredGrid><Piece NumberOfPoints=\"4\" NumberOfCells=\"1\"><Points>"
      "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"appended\" offset=\"" + std::to_string(offsets[0]) +
      "\"/></Points><Cells><DataArray type=\"Int64\" Name=\"connectivity\" format=\"appended\" offset=\"" +
      std::to_string(offsets[1]) + "\"/><DataArray type=\"Int64\" Name=\"offsets\" format=\"appended\" offset=\"" +
      std::to_string(offsets[2]) + "\"/><DataArray type=\"UInt8\" Name=\"types\" format=\"appended\" offset=\"" +
      std::to_string(offsets[3]) + "\"/></Cells></Piece></UnstructuredGrid>\n<AppendedData encoding=\"raw\">\n_" +
      data + "\n</AppendedData>\n</VTKFile>\n";
  if (std::endian::native != std::endian::little) GTEST_SKIP() << "the raw data above is little-endian";
  const QuadMesh r = read_mesh(file("r.vtu", appended));
  EXPECT_EQ(r.nodes, (std::vector<Point>{{0, 0}, {2, 0}, {2, 1}, {0, 1}}));
  EXPECT_EQ(r.quads.size(), 1u);
  EXPECT_EQ(r.boundary_edges.size(), 4u);
}

TEST_F(mesh_readers, inp_continuations_generate_and_surfaces) {
  const std::string text =
      "*Heading\n** a comment\n*Node, nset=all\n 10, 0., 0.\n 20, 1., 0.\n 30, 1., 1.\n 40, 0., 1.\n 50, 2., 0.\n 60, 2., 1.\n"
      "*Element, type=CPS4R, elset=plate\n 1, 10, 20,\n 30, 40\n 2, 20, 50, 60, 30\n"
      "*Element, type=T2D2\n 7, 10, 20\n"
      "*Elset, elset=both, generate\n 1, 2, 1\n*Elset, elset=left\n 1\n"
      "*Surface, type=ELEMENT, name=Bottom\n both, S1\n*Surface, name=Left\n left, S4\n 2, S2\n";
  MeshReadInfo info;
  const QuadMesh m = read_mesh(file("m.inp", text), &info);
  EXPECT_EQ(m.quads.size(), 2u);
  EXPECT_EQ(info.quad_ids, (std::vector<long long>{1, 2}));
  EXPECT_EQ(info.other_cells, 0u);  // the 2-node truss is skipped
  std::map<std::string, int> per_name;
  for (const TaggedEdge& e : m.boundary_edges) {
    if (e.tag != 0) ++per_name[m.tag_names.at(e.tag)];
  }
  EXPECT_EQ(per_name, (std::map<std::string, int>{{"Bottom", 2}, {"Left", 2}}));
  EXPECT_TRUE(check_mesh(m).ok());
}

TEST_F(mesh_readers, clockwise_quads_are_read_as_they_are_and_fail_the_check) {
  QuadMesh two = samples::two_quad_mesh();
  for (auto& q : two.quads) std::reverse(q.begin(), q.end());
  two.boundary_edges.clear();
  two.leader_edges.clear();
  const std::string path = (folder_ / "cw.msh").string();
  write_mesh(two, path, MeshFormat::Msh41);
  const QuadMesh m = read_mesh(path);
  EXPECT_EQ(m.quads, two.quads);
  const CheckReport report = check_mesh(m);
  ASSERT_FALSE(report.ok());
  EXPECT_NE(report.problems[0].find("clockwise"), std::string::npos) << report.problems[0];
}

TEST_F(mesh_readers, vtu_raw_appended_and_inline_read_the_same) {
  const QuadMesh grid = samples::warped_grid_mesh(13, 6);
  MeshReadInfo info;
  expect_same_mesh(read_mesh(written(grid, "raw.vtu", MeshFormat::Vtu), &info), grid, false, false);
  EXPECT_EQ(info.quad_ids.back(), 13 * 6 - 1);
  expect_same_mesh(read_mesh(written(grid, "inline.vtu", MeshFormat::VtuInline)), grid, false, false);
}

TEST_F(mesh_readers, legacy_vtk_ascii_and_binary_round_trip) {
  const QuadMesh grid = samples::warped_grid_mesh(11, 4);
  MeshReadInfo info;
  expect_same_mesh(read_mesh(written(grid, "a.vtk", MeshFormat::VtkLegacy), &info), grid, false, false);
  EXPECT_EQ(info.format, "vtk");
  EXPECT_EQ(info.quad_ids.size(), 44u);
  expect_same_mesh(read_mesh(written(grid, "b.vtk", MeshFormat::VtkLegacyBinary), &info), grid, false, false);
  EXPECT_EQ(info.format, "vtk-binary");
  EXPECT_EQ(info.quad_ids.back(), 43);
}

TEST_F(mesh_readers, legacy_vtk_5_layout_lines_metadata_and_fields) {
  // As meshio 5+ writes it (CELLS n+1 m with OFFSETS and CONNECTIVITY), with a
  // dataset FIELD, a METADATA block as VTK 9 writes, and a line cell (ignored).
  const std::string text =
      "# vtk DataFile Version 5.1\nwritten by hand\nASCII\nDATASET UNSTRUCTURED_GRID\n"
      "FIELD FieldData 1\nTIME 1 1 double\n0.5\n"
      "POINTS 6 float\n0 0 0 1 0 0 2 0 0\n0 1 0 1 1 0 2 1 0\n"
      "METADATA\nINFORMATION 0\n\n"
      "CELLS 4 10\nOFFSETS vtktypeint64\n0\n4\n8\n10\nCONNECTIVITY vtktypeint64\n0 1 4 3\n1 2 5 4\n0 1\n"
      "CELL_TYPES 3\n9\n9\n3\nCELL_DATA 3\nSCALARS a int 1\nLOOKUP_TABLE default\n1 2 3\n";
  MeshReadInfo info;
  const QuadMesh read = read_mesh(file("m51.vtk", text), &info);
  EXPECT_EQ(read.quads, samples::two_quad_mesh().quads);
  EXPECT_EQ(read.nodes, samples::two_quad_mesh().nodes);
  EXPECT_EQ(info.other_cells, 0u);
  EXPECT_EQ(info.quad_ids, (std::vector<long long>{0, 1}));
  // A triangle makes it "other".
  read_mesh(file("tri.vtk", replaced(text, "9\n9\n3\n", "9\n9\n5\n")), &info);
  EXPECT_EQ(info.other_cells, 1u);
}

TEST_F(mesh_readers, legacy_vtk_errors_name_file_and_line) {
  const auto expect_error = [&](const std::string& name, const std::string& text, const std::string& where,
                                const std::string& part) {
    const std::string path = file(name, text);
    try {
      read_mesh(path);
      ADD_FAILURE() << name << ": no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path + where), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  const std::string good = [&] {
    std::ostringstream out;
    write_vtk_legacy(samples::two_quad_mesh(), out);
    return out.str();
  }();
  expect_error("empty.vtk", "", ":1", "not a legacy VTK file");
  expect_error("poly.vtk", "# vtk DataFile Version 4.2\nt\nASCII\nDATASET POLYDATA\n", ":4", "POLYDATA");
  expect_error("fmt.vtk", "# vtk DataFile Version 4.2\nt\nTEXT\n", ":3", "ASCII or BINARY");
  // Truncated inside the cell list: its size no longer fits the file.
  expect_error("cut.vtk", good.substr(0, good.find("4 1 2 5")), ":12", "CELLS size 10 is more than the rest of the file");
  // A cell type missing: the next keyword is read as one (line 17).
  expect_error("types.vtk", replaced(good, "9\n9\nCELL_DATA", "9\nCELL_DATA"), ":17", "expected a cell type");
  // A garbled coordinate on line 7.
  expect_error("garbled.vtk", replaced(good, "1 0 0\n", "x 0 0\n"), ":7", "expected a point coordinate");
  expect_error("huge.vtk", replaced(good, "POINTS 6", "POINTS 600000000"), ":5", "more than the rest of the file");
  expect_error("id.vtk", replaced(good, "4 1 2 5 4", "4 1 2 9 4"), "", "refers to point 9");
  std::ostringstream binary;
  write_vtk_legacy_binary(samples::two_quad_mesh(), binary);
  const std::string b = binary.str();
  expect_error("cutb.vtk", b.substr(0, b.find("CELLS") + 20), ":7", "CELLS size 10 is more than the rest of the file");
  expect_error("cutb2.vtk", b.substr(0, b.find("CELL_TYPES") + 20), "", "file ends inside a cell type");
  expect_error("nocells.vtk", good.substr(0, good.find("CELLS")), "", "no CELLS");
  expect_error("nan.vtk", replaced(good, "CELL_TYPES 2\n9\n", "CELL_TYPES 2\nnan\n"), ":16", "a cell type must be a whole number");
  expect_error("big.vtk", replaced(good, "4 1 2 5 4", "4 1 2 1e300 4"), ":14", "a cell list entry must be a whole number");
}

TEST_F(mesh_readers, errors_name_the_file) {
  const auto expect_error = [&](const std::string& name, const std::string& text, const std::string& part) {
    const std::string path = file(name, text);
    try {
      read_mesh(path);
      ADD_FAILURE() << name << ": no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  expect_error("garbage.msh", "hello\n", "$Section");
  expect_error("v3.msh", "$MeshFormat\n3.0 0 8\n$EndMeshFormat\n", "version 3.0");
  expect_error("nonodes.msh", "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n", "no $Nodes");
  expect_error("missing.msh",
               "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 0 0 0\n$EndNodes\n$Elements\n1\n1 3 0 1 2 3 4\n$EndElements\n",
               "node 2");
  expect_error("cut.msh", "$MeshFormat\n4.1 1 8\n\x01", "byte-order");
  expect_error("z.msh",
               "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 1 1 1\n4 0 1 0\n$EndNodes\n"
               "$Elements\n1\n1 3 0 1 2 3 4\n$EndElements\n",
               "not planar");
  expect_error("x.vtu", "<VTKFile type=\"PolyData\">", "UnstructuredGrid");
  expect_error("z.vtu", "<VTKFile type=\"UnstructuredGrid\" compressor=\"vtkLZMADataCompressor\">",
               "compressor 'vtkLZMADataCompressor' is not supported");
  {
    // zlib: a header of one 8-byte block stored in 4 bytes that are no zlib stream.
    std::string garbled = "<VTKFile type=\"UnstructuredGrid\" compressor=\"vtkZLibDataCompressor\" "
                          "header_type=\"UInt32\" byte_order=\"LittleEndian\"><UnstructuredGrid>"
                          "<Piece NumberOfPoints=\"1\" NumberOfCells=\"0\"><Points><DataArray type=\"Float64\" "
                          "NumberOfComponents=\"3\" format=\"appended\" offset=\"0\"/></Points><Cells></Cells>"
                          "</Piece></UnstructuredGrid><AppendedData encoding=\"raw\">_";
    for (std::uint32_t v : {1u, 24u, 24u, 4u}) garbled.append(reinterpret_cast<const char*>(&v), 4);
    garbled += "abcd\n</AppendedData></VTKFile>\n";
    if (std::endian::native == std::endian::little) expect_error("zg.vtu", garbled, "does not inflate");
    std::string huge = garbled;
    const std::uint32_t big = 4000000000u;
    for (std::size_t item : {1, 2}) {  // block size and last block size
      huge.replace(huge.find(">_") + 2 + 4 * item, 4, reinterpret_cast<const char*>(&big), 4);
    }
    if (std::endian::native == std::endian::little) expect_error("zh.vtu", huge, "compressed DataArray header claims");
  }
  expect_error("e.inp", "nothing here\n", "no keyword");
  expect_error("n.inp", "*NODE\n1, 0, 0\n*ELEMENT, TYPE=CPS4\n1, 1, 2, 3, 4\n", "node 2");
  expect_error("m.obj", "", "unknown mesh extension");
  try {
    read_mesh((folder_ / "absent.msh").string());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

}  // namespace
}  // namespace quadsplit
