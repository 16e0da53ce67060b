// `quadsplit check`: reads a quad mesh (.msh 4.1/2.2, .vtu, .vtk, .inp) with the
// project's own readers, runs check_mesh (with --poly against the domain too)
// and prints the quality summary and the worst quads.
#include "check_command.hpp"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "quality_json.hpp"
#include "quadsplit/json_domain.hpp"
#include "quadsplit/quadsplit.hpp"

namespace quadsplit::cli {
namespace {

constexpr std::size_t worst_count = 5;
constexpr std::size_t printed_problems = 20;

std::string fixed(double v, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}

std::string one_line(std::string what) {
  std::replace(what.begin(), what.end(), '\n', ' ');
  return what;
}

nlohmann::ordered_json histogram_json(const Histogram& h) {
  return {{"min", h.min}, {"max", h.max}, {"counts", h.counts}, {"below", h.below}, {"above", h.above}};
}

/// A mesh whose quads all run clockwise (a consistent orientation, the plane
/// seen from below) is checked with every quad and boundary edge reversed, so
/// the measures are those of its counter-clockwise twin. Returns whether it was.
bool reverse_if_all_clockwise(QuadMesh& mesh) {
  if (mesh.quads.empty()) return false;
  for (const auto& q : mesh.quads) {
    const Point& a = mesh.nodes[q[0]];
    const Point& b = mesh.nodes[q[1]];
    const Point& c = mesh.nodes[q[2]];
    const Point& d = mesh.nodes[q[3]];
    const double twice_area = (c.x - a.x) * (d.y - b.y) - (c.y - a.y) * (d.x - b.x);
    if (!(twice_area < 0.0)) return false;
  }
  for (auto& q : mesh.quads) std::swap(q[1], q[3]);
  for (TaggedEdge& e : mesh.boundary_edges) std::swap(e.a, e.b);
  return true;
}

}  // namespace

CLI::App* add_check_command(CLI::App& app, CheckCommand& cmd) {
  CLI::App* check = app.add_subcommand(
      "check", "Read a quad mesh (.msh 4.1/2.2, .vtu, .vtk, .inp), check it and print its quality.");
  check->add_option("MESH", cmd.mesh, "mesh file: Gmsh .msh (4.1 or 2.2, ASCII or binary), VTK .vtu, legacy VTK .vtk (ASCII or binary) "
                    "or Abaqus .inp")
      ->required();
  check->add_option("--poly,--domain", cmd.poly,
                    "also check against this domain (.poly or .json): nodes, edges, boundary, area");
  check->add_option("--size", cmd.size, "the --size the mesh was made with, to read the domain the same way")
      ->check(CLI::PositiveNumber);
  check->add_option("--report", cmd.report, "write the validity, problems and quality as JSON");
  return check;
}

int run_check(const CheckCommand& cmd) {
  MeshReadInfo info;
  QuadMesh mesh;
  Domain domain;
  try {
    mesh = read_mesh(cmd.mesh, &info);
    if (!cmd.poly.empty()) domain = read_domain(cmd.poly, cmd.size);
  } catch (const std::exception& e) {
    std::cerr << "quadsplit: error: " << one_line(e.what()) << '\n';
    return 2;
  }
  for (const std::string& w : info.warnings) std::cerr << "quadsplit: warning: " << cmd.mesh << ": " << w << '\n';
  const bool mirrored = reverse_if_all_clockwise(mesh);

  CheckReport report = cmd.poly.empty() ? check_mesh(mesh) : check_mesh(mesh, domain);
  if (info.other_cells > 0) {
    report.problems.insert(report.problems.begin(),
                           "not all quads: " + std::to_string(info.other_cells) + " other 2D/3D cells (not checked)");
  }
  if (mesh.quads.empty()) report.problems.insert(report.problems.begin(), "no quads in the mesh");
  const bool valid = report.ok();
  const QualityOverview overview = quality_overview(mesh, 0);
  const QualitySummary& q = overview.summary;
  const std::vector<WorstQuad> worst = worst_quads(mesh, worst_count);
  const auto file_id = [&](std::size_t quad) { return quad < info.quad_ids.size() ? info.quad_ids[quad] : static_cast<long long>(quad); };

  std::cout << cmd.mesh << ": " << info.format << ", " << mesh.nodes.size() << " nodes, " << mesh.quads.size()
            << " quads, " << mesh.boundary_edges.size() << " boundary edges";
  if (info.unused_nodes > 0) std::cout << " (" << info.unused_nodes << " nodes used by no quad ignored)";
  std::cout << '\n';
  if (mirrored) std::cout << "note: every quad runs clockwise; checked with the orientation reversed\n";
  if (valid) {
    std::cout << "valid: yes" << (cmd.poly.empty() ? "" : " (and matches " + cmd.poly + ")") << '\n';
  } else {
    std::cout << "valid: no, " << report.problems.size() << " problem" << (report.problems.size() == 1 ? "" : "s")
              << '\n';
    for (std::size_t i = 0; i < report.problems.size() && i < printed_problems; ++i) {
      std::cout << "  " << one_line(report.problems[i]) << '\n';
    }
    if (report.problems.size() > printed_problems) {
      std::cout << "  ... " << report.problems.size() - printed_problems << " more\n";
    }
  }
  if (!mesh.quads.empty()) {
    std::cout << "scaled Jacobian: min " << fixed(q.min_scaled_jacobian, 4) << ", mean "
              << fixed(q.mean_scaled_jacobian, 4) << ", 5th percentile " << fixed(q.p5_scaled_jacobian, 4) << '\n';
    std::cout << "angles: " << fixed(q.min_angle_deg, 2) << " to " << fixed(q.max_angle_deg, 2) << " degrees, "
              << fixed(100.0 * q.fraction_angles_45_135, 1) << "% of quads with all angles in 45-135\n";
    std::cout << "aspect ratio: max " << fixed(q.max_aspect_ratio, 3) << ", mean " << fixed(q.mean_aspect_ratio, 3)
              << '\n';
    std::cout << "irregular interior vertices: " << fixed(100.0 * q.irregular_vertex_fraction, 1) << "%\n";
    std::cout << "worst quads (file id: scaled Jacobian at centre):\n";
    for (const WorstQuad& w : worst) {
      std::cout << "  " << file_id(w.quad) << ": " << fixed(w.scaled_jacobian, 4) << " at (" << w.centre.x << ", "
                << w.centre.y << ")\n";
    }
  }

  if (!cmd.report.empty()) {
    nlohmann::ordered_json json;
    json["mesh"] = cmd.mesh;
    json["format"] = info.format;
    json["valid"] = valid;
    json["orientation_reversed"] = mirrored;
    json["problems"] = report.problems;
    json["nodes"] = mesh.nodes.size();
    json["quads"] = mesh.quads.size();
    json["boundary_edges"] = mesh.boundary_edges.size();
    json["quality"] = quality_json(q);
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const WorstQuad& w : worst) {
      list.push_back({{"id", file_id(w.quad)}, {"scaled_jacobian", w.scaled_jacobian}, {"centre", {w.centre.x, w.centre.y}}});
    }
    json["worst_quads"] = list;
    json["histograms"] = {{"scaled_jacobian", histogram_json(overview.scaled_jacobian)},
                          {"angle_deg", histogram_json(overview.angle_deg)}};
    try {
      write_file_atomic(cmd.report, [&](std::ostream& out) { out << json.dump(2) << '\n'; });
    } catch (const std::exception& e) {
      std::cerr << "quadsplit: error: " << one_line(e.what()) << '\n';
      return 2;
    }
  }
  return valid ? 0 : 1;
}

}  // namespace quadsplit::cli
