// Mesh writers: golden files for the two-quad mesh in every text and binary
// format, number round-trip, the SVG stroke threshold, Abaqus set names and
// element types, the PNG header, format selection and atomic file writing.
// Set QUADSPLIT_REGENERATE_GOLDEN=1 to rewrite tests/data/golden/*.
#include <gtest/gtest.h>

#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "quadsplit/errors.hpp"
#include "quadsplit/io.hpp"
#include "sample_meshes.hpp"

namespace quadsplit {
namespace {

namespace fs = std::filesystem;

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string written(void (*writer)(const QuadMesh&, std::ostream&), const QuadMesh& mesh) {
  std::ostringstream out;
  writer(mesh, out);
  return out.str();
}

/// Compares `actual` with the golden file, or rewrites it when asked to.
void expect_golden(const std::string& actual, const std::string& name) {
  const fs::path golden = fs::path(QUADSPLIT_TEST_DATA) / "golden" / name;
  const char* regenerate = std::getenv("QUADSPLIT_REGENERATE_GOLDEN");
  if (regenerate != nullptr && std::string(regenerate) == "1") {
    std::ofstream(golden, std::ios::binary) << actual;
    GTEST_SKIP() << "regenerated " << golden;
  }
  ASSERT_TRUE(fs::exists(golden)) << golden << " is missing; run with QUADSPLIT_REGENERATE_GOLDEN=1";
  const std::string expected = read_file(golden);
  if (actual == expected) return;
  std::istringstream a(actual);
  std::istringstream e(expected);
  std::string la;
  std::string le;
  for (int line = 1;; ++line) {
    const bool more_a = static_cast<bool>(std::getline(a, la));
    const bool more_e = static_cast<bool>(std::getline(e, le));
    if (!more_a && !more_e) break;
    if (la != le || more_a != more_e) {
      ADD_FAILURE() << name << " differs from " << golden << " at line " << line << ":\n  got      '" << la
                    << "'\n  expected '" << le << "'";
      return;
    }
  }
  ADD_FAILURE() << name << " differs from " << golden;
}

TEST(writer_golden, msh41) { expect_golden(written(write_msh41, samples::two_quad_mesh()), "two_quads.msh"); }
TEST(writer_golden, vtu) { expect_golden(written(write_vtu, samples::two_quad_mesh()), "two_quads.vtu"); }
TEST(writer_golden, vtu_inline) {
  expect_golden(written(write_vtu_inline, samples::two_quad_mesh()), "two_quads_inline.vtu");
}
TEST(writer_golden, vtk_legacy_binary) {
  expect_golden(written(write_vtk_legacy_binary, samples::two_quad_mesh()), "two_quads_binary.vtk");
}
TEST(writer_golden, svg) { expect_golden(written(write_svg, samples::two_quad_mesh()), "two_quads.svg"); }
TEST(writer_golden, msh41_binary) {
  expect_golden(written(write_msh41_binary, samples::two_quad_mesh()), "two_quads_binary.msh");
}
TEST(writer_golden, msh22) { expect_golden(written(write_msh22, samples::two_quad_mesh()), "two_quads_22.msh"); }
TEST(writer_golden, vtk_legacy) {
  expect_golden(written(write_vtk_legacy, samples::two_quad_mesh()), "two_quads.vtk");
}
TEST(writer_golden, abaqus) {
  expect_golden(written([](const QuadMesh& m, std::ostream& o) { write_abaqus(m, o); }, samples::two_quad_mesh()),
                "two_quads.inp");
}

std::string abaqus(const QuadMesh& mesh, AbaqusElement element = AbaqusElement::CPS4) {
  std::ostringstream out;
  write_abaqus(mesh, out, element);
  return out.str();
}

TEST(writer_abaqus, element_type_and_coordinates_per_element) {
  const QuadMesh m = samples::two_quad_mesh();
  EXPECT_NE(abaqus(m).find("*ELEMENT, TYPE=CPS4, ELSET=DOMAIN\n1, 1, 2, 5, 4\n"), std::string::npos);
  EXPECT_NE(abaqus(m, AbaqusElement::CPE4).find("*ELEMENT, TYPE=CPE4, ELSET=DOMAIN\n"), std::string::npos);
  EXPECT_NE(abaqus(m, AbaqusElement::CAX4).find("*ELEMENT, TYPE=CAX4, ELSET=DOMAIN\n"), std::string::npos);
  const std::string shell = abaqus(m, AbaqusElement::S4R);
  EXPECT_NE(shell.find("*ELEMENT, TYPE=S4R, ELSET=DOMAIN\n"), std::string::npos);
  EXPECT_NE(shell.find("*NODE\n1, 0, 0, 0\n2, 1, 0, 0\n"), std::string::npos);  // shells get z
  EXPECT_NE(abaqus(m).find("*NODE\n1, 0, 0\n2, 1, 0\n"), std::string::npos);
}

TEST(writer_abaqus, set_names_are_made_safe_and_unique) {
  QuadMesh m = samples::two_quad_mesh();
  m.boundary_edges[2].tag = -2;  // right side
  m.boundary_edges[5].tag = 9;   // left side
  m.leader_edges[0].tag = 3;     // same tag as the wall boundary
  m.tag_names = {{3, "inlet wall (1)"}, {9, "2nd"}, {-2, "domain"}};
  const std::string text = abaqus(m);
  EXPECT_NE(text.find("*NSET, NSET=INLET_WALL__1_\n"), std::string::npos) << text;
  EXPECT_NE(text.find("*SURFACE, TYPE=ELEMENT, NAME=INLET_WALL__1_\n"), std::string::npos) << text;
  EXPECT_NE(text.find("*NSET, NSET=T_2ND\n"), std::string::npos) << text;
  EXPECT_NE(text.find("*NSET, NSET=DOMAIN_2\n"), std::string::npos) << text;  // DOMAIN is the element set
  EXPECT_NE(text.find("*NSET, NSET=INLET_WALL__1__2\n2, 5\n"), std::string::npos) << text;  // the leader
  m.tag_names.clear();
  const std::string unnamed = abaqus(m);
  EXPECT_NE(unnamed.find("*NSET, NSET=BOUNDARY_M2\n"), std::string::npos) << unnamed;
  EXPECT_NE(unnamed.find("*NSET, NSET=LEADER_3\n"), std::string::npos) << unnamed;
  const std::string long_name(200, 'a');
  m.tag_names = {{3, long_name}};
  const std::string cut = abaqus(m);
  EXPECT_NE(cut.find("*NSET, NSET=" + std::string(72, 'A') + "\n"), std::string::npos);
}

TEST(writer_abaqus, sixteen_ids_per_line_at_most) {
  const std::string text = abaqus(samples::warped_grid_mesh(40, 2));
  const auto start = text.find("*NSET, NSET=BOTTOM\n");
  ASSERT_NE(start, std::string::npos);
  std::istringstream in(text.substr(start));
  std::string line;
  std::getline(in, line);
  std::getline(in, line);
  EXPECT_EQ(line, "1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16");
  std::getline(in, line);
  EXPECT_EQ(line, "17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31, 32");
  std::getline(in, line);
  EXPECT_EQ(line, "33, 34, 35, 36, 37, 38, 39, 40, 41");
}

/// Little-endian UInt64 at `at`.
std::uint64_t le64(const std::string& s, std::size_t at) {
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < 8; ++i) v |= std::uint64_t{static_cast<unsigned char>(s[at + i])} << (8 * i);
  return v;
}

TEST(writer_vtu, raw_appended_arrays_in_reverse_order_of_the_xml) {
  const QuadMesh mesh = samples::two_quad_mesh();
  const std::string vtu = written(write_vtu, mesh);
  ASSERT_NE(vtu.find("byte_order=\"LittleEndian\" header_type=\"UInt64\""), std::string::npos);
  // Offsets as declared, in XML order: boundary_tag ... types.
  std::vector<std::uint64_t> offsets;
  for (std::size_t at = vtu.find("offset=\""); at != std::string::npos; at = vtu.find("offset=\"", at + 1)) {
    offsets.push_back(std::stoull(vtu.substr(at + 8)));
  }
  // Each array is an 8-byte size and its data, from the end of the XML: types (2 bytes) at 0, offsets
  // (16) at 10, connectivity (64) at 34, Points (144) at 106, the four measures (16 each) from 258 up,
  // boundary_tag (24) last at 354.
  EXPECT_EQ(offsets, (std::vector<std::uint64_t>{354, 330, 306, 282, 258, 106, 34, 10, 0}));
  const std::size_t data = vtu.find("<AppendedData encoding=\"raw\">\n   _");
  ASSERT_NE(data, std::string::npos);
  const std::size_t base = data + std::string("<AppendedData encoding=\"raw\">\n   _").size();
  EXPECT_EQ(le64(vtu, base), 2u);                        // types: 2 bytes
  EXPECT_EQ(vtu.substr(base + 8, 2), std::string("\x09\x09"));
  EXPECT_EQ(le64(vtu, base + offsets[0]), 6u * 4u);       // boundary_tag: 6 Int32
  EXPECT_EQ(base + offsets[0] + 8 + 24, vtu.size() - std::string("\n  </AppendedData>\n</VTKFile>\n").size());
  EXPECT_EQ(vtu.substr(vtu.size() - 30), "\n  </AppendedData>\n</VTKFile>\n");
}

TEST(writer_vtk_legacy, binary_is_big_endian_with_the_ascii_headers) {
  const std::string b = written(write_vtk_legacy_binary, samples::two_quad_mesh());
  const std::string header = "# vtk DataFile Version 4.2\nquadsplit mesh: 6 nodes, 2 quads\nBINARY\nDATASET UNSTR";
  ASSERT_EQ(b.substr(0, header.size()), header);
  const std::size_t cells = b.find("CELLS 2 10\n");
  ASSERT_NE(cells, std::string::npos);
  EXPECT_EQ(b.substr(cells + 11, 8), std::string("\0\0\0\x04\0\0\0\0", 8));  // 4, then node 0
  const std::size_t points = b.find("POINTS 6 double\n") + 16;
  EXPECT_EQ(b.substr(points + 24, 8), std::string("\x3f\xf0\0\0\0\0\0\0", 8));  // x of node 1 = 1.0
  EXPECT_EQ(b[cells - 1], '\n');
}

std::string svg_with(const QuadMesh& mesh, bool tags, bool node_ids) {
  std::ostringstream out;
  write_svg(mesh, out, PictureOptions{tags, node_ids});
  return out.str();
}

std::string png_with(const QuadMesh& mesh, bool tags, bool node_ids) {
  std::ostringstream out;
  write_png(mesh, out, PictureOptions{tags, node_ids});
  return out.str();
}

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

TEST(writer_picture, tags_colour_edges_and_list_the_names) {
  const QuadMesh two = samples::two_quad_mesh();
  const std::string plain = svg_with(two, false, false);
  EXPECT_EQ(plain, written(write_svg, two));
  EXPECT_EQ(plain.find(">wall<"), std::string::npos);
  const std::string tagged = svg_with(two, true, false);
  EXPECT_NE(tagged.find("<g class=\"tags\""), std::string::npos);
  EXPECT_NE(tagged.find(">wall</text>"), std::string::npos);
  EXPECT_NE(tagged.find(">ends</text>"), std::string::npos);
  EXPECT_NE(tagged.find(">leader_5 (leader)</text>"), std::string::npos);
  // One path per tag on the mesh (two boundary, one dashed leader) and one sample each in the legend.
  EXPECT_EQ(count(tagged, "stroke-dasharray=\"6 3\""), 2u);
  EXPECT_EQ(count(tagged, "stroke=\"#1f77b4\""), 2u);  // the first tag: wall
  EXPECT_EQ(tagged.find("stroke=\"#000000\" stroke-width=\"2\""), std::string::npos);  // no plain boundary
  EXPECT_EQ(tagged.find("node-ids"), std::string::npos);
}

TEST(writer_picture, tag_names_are_escaped_and_cut) {
  QuadMesh two = samples::two_quad_mesh();
  two.tag_names[3] = "a<b & \"c\"";
  two.tag_names[7] = std::string(60, 'x') + "\x01";
  const std::string svg = svg_with(two, true, false);
  EXPECT_NE(svg.find(">a&lt;b &amp; &quot;c&quot;</text>"), std::string::npos);
  EXPECT_NE(svg.find(">" + std::string(40, 'x') + "...</text>"), std::string::npos);
  EXPECT_EQ(svg.find('\x01'), std::string::npos);
  EXPECT_EQ(png_with(two, true, false).substr(1, 3), "PNG");
}

TEST(writer_picture, long_tag_lists_are_cut_in_the_legend) {
  QuadMesh grid = samples::warped_grid_mesh(20, 10);  // 60 boundary edges
  for (std::size_t i = 0; i < grid.boundary_edges.size(); ++i) grid.boundary_edges[i].tag = static_cast<int>(100 + i);
  const std::string svg = svg_with(grid, true, false);
  const std::size_t legend = svg.find("<g class=\"tags\"");
  ASSERT_NE(legend, std::string::npos);
  const std::string entries = svg.substr(legend, svg.find("</g>", legend) - legend);
  EXPECT_EQ(count(entries, "<path "), 24u);
  EXPECT_NE(entries.find(">boundary_100</text>"), std::string::npos);
  EXPECT_NE(entries.find(">+ 37 more tags</text>"), std::string::npos);  // 60 boundary + 1 leader - 24
  // Every tag is drawn on the mesh: 60 boundary paths and the dashed leader (not in the cut legend).
  EXPECT_EQ(count(svg, "stroke-width=\"3\" stroke-linecap"), 60u);
  EXPECT_EQ(count(svg, "stroke-width=\"3\" stroke-dasharray=\"6 3\" stroke-linecap"), 1u);
}

TEST(writer_picture, node_numbers_one_based_and_left_out_when_dense) {
  const std::string svg = svg_with(samples::two_quad_mesh(), false, true);
  const std::size_t group = svg.find("<g class=\"node-ids\"");
  ASSERT_NE(group, std::string::npos);
  const std::string ids = svg.substr(group, svg.find("</g>", group) - group);
  EXPECT_EQ(count(ids, "<text "), 6u);
  for (int id = 1; id <= 6; ++id) EXPECT_EQ(count(ids, "\">" + std::to_string(id) + "</text>"), 1u) << id;
  EXPECT_EQ(count(ids, "\">0</text>"), 0u);  // 1-based
  const QuadMesh dense = samples::warped_grid_mesh(50, 40);  // 2091 nodes
  const std::string many = svg_with(dense, false, true);
  EXPECT_EQ(many.find("node-ids"), std::string::npos);
  EXPECT_NE(many.find("mean SJ 0."), std::string::npos);
  EXPECT_NE(many.find("; node numbers left out: 2091 nodes &gt; 2000</text>"), std::string::npos);
  const std::string limit = svg_with(samples::warped_grid_mesh(43, 45), false, true);  // 44 * 46 = 2024 nodes
  EXPECT_EQ(limit.find("node-ids"), std::string::npos);
  const std::string below = svg_with(samples::warped_grid_mesh(39, 49), false, true);  // 40 * 50 = 2000 nodes
  EXPECT_EQ(count(below, "</text>\n"), 2000u + 5u);  // ids, the title, 0 / 0.5 / 1 and "scaled Jacobian"
}

TEST(writer_picture, png_changes_with_the_options) {
  const QuadMesh grid = samples::warped_grid_mesh(8, 5);
  const std::string plain = png_with(grid, false, false);
  EXPECT_EQ(plain, written(write_png, grid));
  const std::string tags = png_with(grid, true, false);
  const std::string ids = png_with(grid, false, true);
  EXPECT_NE(tags, plain);
  EXPECT_NE(ids, plain);
  EXPECT_NE(ids, tags);
  EXPECT_EQ(png_with(grid, true, true).substr(1, 3), "PNG");
}

TEST(writer_png, header_and_size) {
  std::ostringstream out;
  write_png(samples::warped_grid_mesh(20, 10), out);
  const std::string png = out.str();
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(png.substr(12, 4), "IHDR");
  const auto be32 = [&](std::size_t at) {
    return (std::uint32_t{static_cast<unsigned char>(png[at])} << 24) |
           (std::uint32_t{static_cast<unsigned char>(png[at + 1])} << 16) |
           (std::uint32_t{static_cast<unsigned char>(png[at + 2])} << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  // The SVG's layout at 1.5 pixels per unit: 800 units across the plot plus margins and legend.
  EXPECT_EQ(be32(16), static_cast<std::uint32_t>(std::ceil(1.5 * 950)));
  EXPECT_GT(be32(20), 300u);
}

TEST(writer_msh41_binary, header_declares_the_byte_order) {
  const std::string text = written(write_msh41_binary, samples::two_quad_mesh());
  ASSERT_EQ(text.substr(0, 20), std::string("$MeshFormat\n4.1 1 8\n"));
  std::int32_t one = 0;
  std::memcpy(&one, text.data() + 20, 4);
  EXPECT_EQ(one, 1);
  EXPECT_EQ(text.substr(24, 16), "\n$EndMeshFormat\n");
}

TEST(writer_msh, coordinates_read_back_exactly) {
  QuadMesh m = samples::two_quad_mesh();
  m.nodes[0] = {0.1, 1.0 / 3.0};
  m.nodes[5] = {2.0 + 1e-15, -1e-300};
  const std::string text = written(write_msh41, m);
  // Node coordinate lines follow the six node tag lines of the one node block.
  std::istringstream in(text.substr(text.find("$Nodes\n")));
  std::string line;
  for (int skip = 0; skip < 3 + 6; ++skip) std::getline(in, line);
  for (const Point& expected : m.nodes) {
    std::getline(in, line);
    Point p;
    const char* end = line.data() + line.size();
    auto r = std::from_chars(line.data(), end, p.x);
    ASSERT_EQ(r.ec, std::errc{}) << line;
    r = std::from_chars(r.ptr + 1, end, p.y);
    ASSERT_EQ(r.ec, std::errc{}) << line;
    EXPECT_EQ(p, expected) << line;
  }
}

// A 400 x 400 grid: enough nodes and quads for the text to be formatted in
// slices by up to three threads, over several rounds with a short last one.
QuadMesh big_grid() {
  constexpr int n = 400;
  QuadMesh m;
  const auto id = [](int i, int j) { return static_cast<std::int32_t>(j * (n + 1) + i); };
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.nodes.push_back({i + 0.3 * std::sin(0.37 * j), j / 7.0 + 1e-3 * i});
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) m.quads.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  for (int i = 0; i < n; ++i) m.boundary_edges.push_back({id(i, 0), id(i + 1, 0), 1});
  for (int j = 0; j < n; ++j) m.boundary_edges.push_back({id(n, j), id(n, j + 1), 2});
  for (int i = n; i > 0; --i) m.boundary_edges.push_back({id(i, n), id(i - 1, n), 1});
  for (int j = n; j > 0; --j) m.boundary_edges.push_back({id(0, j), id(0, j - 1), 2});
  return m;
}

template <class Writer>
std::string written_in(Writer writer, const QuadMesh& mesh, int threads) {
  std::ostringstream out;
  writer(mesh, out, threads);
  return out.str();
}

TEST(writer_msh, the_same_bytes_for_every_thread_count) {
  const QuadMesh m = big_grid();
  const std::string one = written(write_msh41, m);
  // The last node and the last quad, in order, ahead of the boundary lines.
  EXPECT_NE(one.find("\n160800\n160801\n0 0 0\n1 0.001 0\n"), std::string::npos);
  EXPECT_NE(one.find("\n160000 160399 160400 160801 160800\n1 1 1 800\n160001 1 2\n"), std::string::npos);
  const auto msh41 = [](const QuadMesh& mesh, std::ostream& out, int threads) { write_msh41(mesh, out, threads); };
  const auto msh22 = [](const QuadMesh& mesh, std::ostream& out, int threads) { write_msh22(mesh, out, threads); };
  const std::string one22 = written(write_msh22, m);
  EXPECT_NE(one22.find("\n160000 3 2 1 1 160399 160400 160801 160800\n160001 1 2 1 1 1 2\n"), std::string::npos);
  for (int threads : {1, 2, 3, 0}) {
    EXPECT_EQ(written_in(msh41, m, threads), one) << threads << " threads";
    EXPECT_EQ(written_in(msh22, m, threads), one22) << threads << " threads";
  }
}

TEST(writer_any, empty_mesh_is_written_in_every_format) {
  const QuadMesh empty;
  EXPECT_NE(written(write_msh41, empty).find("$Nodes\n0 0 0 0\n$EndNodes"), std::string::npos);
  EXPECT_NE(written(write_vtu, empty).find("NumberOfPoints=\"0\" NumberOfCells=\"0\""), std::string::npos);
  EXPECT_NE(written(write_svg, empty).find("0 quads, 0 nodes"), std::string::npos);
  EXPECT_NE(written(write_msh22, empty).find("$Nodes\n0\n$EndNodes\n$Elements\n0\n"), std::string::npos);
  EXPECT_NE(written(write_msh41_binary, empty).find("$EndElements"), std::string::npos);
  EXPECT_NE(written(write_vtk_legacy, empty).find("POINTS 0 double\nCELLS 0 0\n"), std::string::npos);
  EXPECT_NE(abaqus(empty).find("*ELEMENT, TYPE=CPS4, ELSET=DOMAIN\n"), std::string::npos);
  EXPECT_EQ(written(write_png, empty).substr(1, 3), "PNG");
}

TEST(writer_any, failing_stream_throws_output_error) {
  std::ostringstream broken;
  broken.setstate(std::ios::badbit);
  EXPECT_THROW(write_msh41(samples::two_quad_mesh(), broken), OutputError);
  EXPECT_THROW(write_vtu(samples::two_quad_mesh(), broken), OutputError);
  EXPECT_THROW(write_svg(samples::two_quad_mesh(), broken), OutputError);
  EXPECT_THROW(write_msh41_binary(samples::two_quad_mesh(), broken), OutputError);
  EXPECT_THROW(write_msh22(samples::two_quad_mesh(), broken), OutputError);
  EXPECT_THROW(write_vtk_legacy(samples::two_quad_mesh(), broken), OutputError);
  EXPECT_THROW(write_abaqus(samples::two_quad_mesh(), broken), OutputError);
  EXPECT_THROW(write_png(samples::two_quad_mesh(), broken), OutputError);
}

TEST(writer_svg, large_meshes_are_filled_without_quad_strokes) {
  const std::string stroked = written(write_svg, samples::warped_grid_mesh(200, 100));  // 20000 quads
  EXPECT_NE(stroked.find("<g stroke=\"#333333\""), std::string::npos);
  const std::string filled = written(write_svg, samples::warped_grid_mesh(201, 100));  // 20100 quads
  EXPECT_EQ(filled.find("<g stroke=\"#333333\""), std::string::npos);
  EXPECT_NE(filled.find("<g stroke=\"none\">"), std::string::npos);
  EXPECT_NE(filled.find(">20100 quads, 20402 nodes, min SJ "), std::string::npos);
}

TEST(writer_format, from_extension) {
  EXPECT_EQ(format_from_path("out/a.msh"), MeshFormat::Msh41);
  EXPECT_EQ(format_from_path("a.vtu"), MeshFormat::Vtu);
  EXPECT_EQ(format_from_path("a.b/c.SVG"), MeshFormat::Svg);
  EXPECT_EQ(format_from_path("a.vtk"), MeshFormat::VtkLegacy);
  EXPECT_EQ(format_from_path("a.inp"), MeshFormat::Abaqus);
  EXPECT_EQ(format_from_path("a.png"), MeshFormat::Png);
}

TEST(writer_format, from_name_and_back) {
  for (MeshFormat f : {MeshFormat::Msh41, MeshFormat::Vtu, MeshFormat::Svg, MeshFormat::Msh41Binary, MeshFormat::Msh22,
                       MeshFormat::VtkLegacy, MeshFormat::Abaqus, MeshFormat::Png}) {
    EXPECT_EQ(format_from_name(format_name(f)), f) << format_name(f);
  }
  EXPECT_EQ(format_from_name("MSH22"), MeshFormat::Msh22);
  EXPECT_THROW(format_from_name("msh3"), InputError);
  EXPECT_EQ(abaqus_element_from_name("s4r"), AbaqusElement::S4R);
  EXPECT_EQ(abaqus_element_from_name("CAX4"), AbaqusElement::CAX4);
  EXPECT_THROW(abaqus_element_from_name("C3D8"), InputError);
}

TEST(writer_format, unknown_extension_is_an_input_error) {
  try {
    format_from_path("dir/mesh.txt");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "unknown output extension '.txt' of 'dir/mesh.txt': use .msh, .vtu, .vtk, .inp, .svg or .png");
  }
  EXPECT_THROW(format_from_path("a.msh/mesh"), InputError);
}

/// A fresh empty folder per test.
class writer_file : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() /
              ("quadsplit-writer-" + std::to_string(::getpid()) + "-" +
               ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }
  std::size_t entries() const { return static_cast<std::size_t>(std::distance(fs::directory_iterator(folder_), {})); }

  fs::path folder_;
};

TEST_F(writer_file, write_mesh_leaves_exactly_the_file) {
  const fs::path out = folder_ / "mesh.msh";
  write_mesh(samples::two_quad_mesh(), out.string(), MeshFormat::Msh41);
  EXPECT_EQ(read_file(out), written(write_msh41, samples::two_quad_mesh()));
  EXPECT_EQ(entries(), 1u);
}

TEST_F(writer_file, missing_folder_is_an_output_error_naming_the_path) {
  const std::string out = (folder_ / "missing" / "mesh.vtu").string();
  try {
    write_mesh(samples::two_quad_mesh(), out, MeshFormat::Vtu);
    FAIL() << "no error";
  } catch (const OutputError& e) {
    EXPECT_EQ(e.where(), out);
    EXPECT_NE(e.message().find("does not exist"), std::string::npos) << e.what();
  }
  EXPECT_EQ(entries(), 0u);
}

TEST_F(writer_file, failed_write_keeps_the_old_file_and_removes_the_temporary) {
  const fs::path out = folder_ / "report.json";
  std::ofstream(out) << "old";
  EXPECT_THROW(write_file_atomic(out.string(),
                                 [](std::ostream& s) {
                                   s << "partial";
                                   throw OutputError("disk full", "");
                                 }),
               OutputError);
  EXPECT_EQ(read_file(out), "old");
  EXPECT_EQ(entries(), 1u);
}

TEST_F(writer_file, other_exceptions_pass_through_and_clean_up) {
  const fs::path out = folder_ / "mesh.svg";
  EXPECT_THROW(write_file_atomic(out.string(), [](std::ostream&) { throw std::bad_alloc(); }), std::bad_alloc);
  EXPECT_EQ(entries(), 0u);
}

TEST_F(writer_file, rewrite_replaces_the_file) {
  const fs::path out = folder_ / "mesh.svg";
  std::ofstream(out) << "old";
  write_file_atomic(out.string(), [](std::ostream& s) { s << "new"; });
  EXPECT_EQ(read_file(out), "new");
  EXPECT_EQ(entries(), 1u);
}

}  // namespace
}  // namespace quadsplit
