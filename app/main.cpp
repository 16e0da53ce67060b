// quadsplit command-line tool:
//   quadsplit mesh INPUT.poly|INPUT.json -o OUT [--size H] [--smooth N] [--smoother laplace|angle|optimize]
//                 [--no-cleanup] [--no-mapped] [--no-split-variants] [--threads N] [--report REPORT.json]
//   quadsplit INPUT -o OUT [...]    (the same: `mesh` is the default subcommand)
//   quadsplit check MESH [--poly INPUT] [--report CHECK.json]
// Exit codes: 0 success; 2 bad input or options; 1 meshing, output or other failure.
#include <CLI/CLI.hpp>
#include <sys/resource.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "quality_json.hpp"
#include "check_command.hpp"
#include "quadsplit/json_domain.hpp"
#include "quadsplit/quadsplit.hpp"

#ifndef QUADSPLIT_VERSION
#define QUADSPLIT_VERSION "0.1.0"
#endif

namespace {

using Clock = std::chrono::steady_clock;

/// Options of `quadsplit mesh`.
struct MeshCommand {
  std::string input;
  std::string output;
  double size = 0.0;
  bool size_given = false;
  int smooth = quadsplit::MeshOptions{}.smooth_sweeps;
  int threads = 0;
  std::string report;  ///< empty: no report
  std::string format;          ///< --format; empty: from the extension
  std::string abaqus_element;  ///< --abaqus-element; empty: CPS4
  bool picture_tags = false;      ///< --picture-tags
  bool picture_node_ids = false;  ///< --picture-node-ids
  // Quality stages (issue 5): --smoother laplace|angle|optimize, --no-cleanup.
  quadsplit::Smoother smoother = quadsplit::MeshOptions{}.smoother;
  bool no_cleanup = false;
  bool no_mapped = false;  ///< --no-mapped: split logical rectangles too (MeshOptions::mapped_patches)
  bool no_split_variants = false;  ///< --no-split-variants: default cost weights only (MeshOptions::split_variants)
  std::size_t max_quads = quadsplit::MeshOptions{}.max_quads;  ///< --max-quads; 0: no limit
};

/// The output format: --format if given, else the extension's.
quadsplit::MeshFormat output_format(const MeshCommand& cmd) {
  return cmd.format.empty() ? quadsplit::format_from_path(cmd.output) : quadsplit::format_from_name(cmd.format);
}

quadsplit::WriteOptions write_options(const MeshCommand& cmd) {
  quadsplit::WriteOptions options;
  if (!cmd.abaqus_element.empty()) options.abaqus_element = quadsplit::abaqus_element_from_name(cmd.abaqus_element);
  options.picture.tags = cmd.picture_tags;
  options.picture.node_ids = cmd.picture_node_ids;
  options.threads = cmd.threads;
  return options;
}

/// Seconds spent per stage (the report's "time_s").
struct Timings {
  double read = 0.0;
  double mesh = 0.0;
  double smooth = 0.0;
  double write = 0.0;
};

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Shortest text that reads back as `value` ("nan", "-1", "0.5").
std::string number_text(double value) {
  char text[32];
  return {text, std::to_chars(text, text + sizeof text, value).ptr};
}

/// Print "quadsplit: <kind>: <what>" on one line of stderr.
void print_diagnostic(const char* kind, std::string what) {
  std::replace(what.begin(), what.end(), '\n', ' ');
  std::cerr << "quadsplit: " << kind << ": " << what << '\n';
}

/// Throws InputError unless the folder that will hold `path` exists.
void require_folder_of(const std::string& path, const char* option) {
  std::string folder = std::filesystem::path(path).parent_path().string();
  if (folder.empty()) folder = ".";
  if (!std::filesystem::is_directory(folder)) {
    throw quadsplit::InputError(std::string("folder '") + folder + "' of " + option + " '" + path + "' does not exist",
                                "");
  }
}

/// Checks every option before any work is done; throws InputError.
void validate(const MeshCommand& cmd) {
  if (cmd.size_given && !(std::isfinite(cmd.size) && cmd.size > 0.0)) {
    throw quadsplit::InputError("--size must be a finite number > 0, got " + number_text(cmd.size), "");
  }
  if (cmd.smooth < 0) throw quadsplit::InputError("--smooth must be >= 0, got " + std::to_string(cmd.smooth), "");
  if (cmd.threads < 0) throw quadsplit::InputError("--threads must be >= 0, got " + std::to_string(cmd.threads), "");
  const quadsplit::MeshFormat format = output_format(cmd);
  write_options(cmd);
  if (!cmd.abaqus_element.empty() && format != quadsplit::MeshFormat::Abaqus) {
    throw quadsplit::InputError("--abaqus-element applies only to Abaqus output (.inp or --format inp)", "");
  }
  if ((cmd.picture_tags || cmd.picture_node_ids) && format != quadsplit::MeshFormat::Svg &&
      format != quadsplit::MeshFormat::Png) {
    throw quadsplit::InputError(std::string(cmd.picture_tags ? "--picture-tags" : "--picture-node-ids") +
                                    " applies only to pictures (.svg, .png or --format svg|png)",
                                "");
  }
  require_folder_of(cmd.output, "-o");
  if (!cmd.report.empty()) require_folder_of(cmd.report, "--report");
}

/// The process's peak resident memory so far, in bytes: VmHWM of /proc/self/status (this program image only),
/// else getrusage's ru_maxrss (KiB on Linux; after exec it can include the parent's memory at fork time).
long long peak_memory_bytes() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stoll(line.substr(6)) * 1024;  // "VmHWM:    1234 kB"
  }
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return -1;
  return static_cast<long long>(usage.ru_maxrss) * 1024;
}

/// The REPORT.json document; key order is part of the contract.
nlohmann::ordered_json make_report(const quadsplit::QuadMesh& mesh, const quadsplit::QualityOverview& q,
                                   const Timings& t) {
  nlohmann::ordered_json report;
  report["nodes"] = mesh.nodes.size();
  report["quads"] = mesh.quads.size();
  report["boundary_edges"] = mesh.boundary_edges.size();
  report["time_s"] = {{"read", t.read}, {"mesh", t.mesh}, {"smooth", t.smooth}, {"write", t.write}};
  report["quality"] = quality_json(q.summary);
  const auto histogram = [](const quadsplit::Histogram& h) {
    return nlohmann::ordered_json{
        {"min", h.min}, {"max", h.max}, {"counts", h.counts}, {"below", h.below}, {"above", h.above}};
  };
  report["histograms"] = {{"scaled_jacobian", histogram(q.scaled_jacobian)}, {"angle_deg", histogram(q.angle_deg)}};
  nlohmann::ordered_json stages = nlohmann::ordered_json::array();
  for (const quadsplit::StageReport& st : mesh.stages)
    stages.push_back({{"name", st.name},
                      {"moves", st.moves},
                      {"min_scaled_jacobian_before", st.min_sj_before},
                      {"min_scaled_jacobian_after", st.min_sj_after},
                      {"seconds", st.seconds}});
  report["stages"] = stages;
  report["peak_memory_bytes"] = peak_memory_bytes();  // last key: measured after meshing and writing
  return report;
}

/// read -> mesh -> write -> report. Throws quadsplit errors.
void run_mesh(const MeshCommand& cmd) {
  Timings timings;
  std::vector<std::string> warnings;
  auto start = Clock::now();
  const quadsplit::Domain domain = quadsplit::read_domain(cmd.input, cmd.size, &warnings);
  timings.read = seconds_since(start);
  for (const std::string& w : warnings) print_diagnostic("warning", w);

  quadsplit::MeshOptions options;
  options.smooth_sweeps = cmd.smooth;
  options.threads = cmd.threads;
  options.smoother = cmd.smoother;
  options.cleanup = !cmd.no_cleanup;
  options.mapped_patches = !cmd.no_mapped;
  options.split_variants = !cmd.no_split_variants;
  options.max_quads = cmd.max_quads;
  const quadsplit::QuadMesh mesh = quadsplit::mesh(domain, options);
  timings.mesh = mesh.times.mesh;
  timings.smooth = mesh.times.smooth;

  start = Clock::now();
  quadsplit::write_mesh(mesh, cmd.output, output_format(cmd), write_options(cmd));
  timings.write = seconds_since(start);

  const quadsplit::QualityOverview overview = quadsplit::quality_overview(mesh, cmd.threads);
  const quadsplit::QualitySummary& quality = overview.summary;
  if (!cmd.report.empty()) {
    const auto report = make_report(mesh, overview, timings);
    quadsplit::write_file_atomic(cmd.report, [&](std::ostream& out) { out << report.dump(2) << '\n'; });
  }
  std::cout << std::fixed << std::setprecision(3) << mesh.quads.size() << " quads, " << mesh.nodes.size()
            << " nodes, min SJ " << quality.min_scaled_jacobian << ", mean SJ " << quality.mean_scaled_jacobian
            << ", " << timings.read + timings.mesh + timings.smooth + timings.write << " s -> " << cmd.output << '\n';
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Turns a 2D domain (.poly or .json) into an all-quadrilateral mesh by recursive domain splitting.",
               "quadsplit"};
  app.set_version_flag("--version", "quadsplit " QUADSPLIT_VERSION);
  app.require_subcommand(1);

  MeshCommand cmd;
  CLI::App* mesh = app.add_subcommand("mesh", "Mesh a domain and write the mesh (and a report).");
  mesh->add_option("INPUT", cmd.input, "input domain: Triangle .poly, or .json (docs/input-format.md)")
      ->required()
      ->check(CLI::ExistingFile);
  mesh->add_option("-o,--output", cmd.output,
                   "output: .msh (Gmsh 4.1), .vtu (VTK XML, raw appended), .vtk (legacy VTK), .inp (Abaqus), "
                   ".svg or .png (picture)")
      ->required();
  mesh->add_option("--format", cmd.format,
                   "output format instead of the extension's: msh41, msh41b (binary), msh22, vtu, "
                   "vtu-inline (base64), vtk, vtk-binary, inp, svg, png");
  mesh->add_option("--abaqus-element", cmd.abaqus_element, "Abaqus element type: CPS4 (default), CPE4, CAX4 or S4R");
  mesh->add_flag("--picture-tags", cmd.picture_tags,
                 "pictures: colour boundary and leader edges by tag, with a legend of the tag names");
  mesh->add_flag("--picture-node-ids", cmd.picture_node_ids,
                 "pictures: write node numbers (1-based, as in .msh/.inp); left out above 2000 nodes");
  CLI::Option* size = mesh->add_option(
      "--size", cmd.size,
      "target boundary edge length (.poly: default keeps the segments; .json: replaces the file's default size)");
  mesh->add_option("--smooth", cmd.smooth, "smoothing sweeps, 0 for none")->capture_default_str();
  mesh->add_option("--threads", cmd.threads, "worker threads, 0 for every core")->capture_default_str();
  mesh->add_option("--report", cmd.report, "write a JSON report of sizes, times and quality");
  const std::map<std::string, quadsplit::Smoother> smoothers{{"laplace", quadsplit::Smoother::laplace},
                                                             {"angle", quadsplit::Smoother::angle},
                                                             {"optimize", quadsplit::Smoother::optimize}};
  mesh->add_option("--smoother", cmd.smoother,
                   "laplace (SOR Laplacian, default), angle (angle-based) or optimize (worst-quality optimisation "
                   "of every node); laplace and angle are followed by optimisation of the worst quads")
      ->transform(CLI::CheckedTransformer(smoothers, CLI::ignore_case));
  mesh->add_flag("--no-cleanup", cmd.no_cleanup, "skip the topological clean-up (edge swaps, diagonal collapses)");
  mesh->add_flag("--no-mapped", cmd.no_mapped,
                 "split 4-sided sub-loops line by line instead of filling them with their structured grid");
  mesh->add_flag("--no-split-variants", cmd.no_split_variants,
                 "small meshes: keep the default split-cost weights instead of the best of three more settings");
  mesh->add_option("--max-quads", cmd.max_quads,
                   "refuse (exit 2) a domain whose estimated quad count is above this, before meshing; 0 for no limit")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();

  quadsplit::cli::CheckCommand check_cmd;
  CLI::App* check = quadsplit::cli::add_check_command(app, check_cmd);

  app.footer("Without a subcommand, `quadsplit INPUT -o OUT [options]` is `quadsplit mesh INPUT -o OUT [options]`.");
  // `mesh` is the default subcommand: put it in front unless the first argument
  // is a subcommand or --help / --version.
  std::vector<char*> args(argv, argv + argc);
  static char mesh_name[] = "mesh";
  if (argc > 1) {
    const std::string first = argv[1];
    if (first != "mesh" && first != "check" && first != "-h" && first != "--help" && first != "--version") {
      args.insert(args.begin() + 1, mesh_name);
    }
  }

  try {
    app.parse(static_cast<int>(args.size()), args.data());
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);  // --help, --version
    print_diagnostic("error", e.what());
    return 2;
  }
  if (check->parsed()) return quadsplit::cli::run_check(check_cmd);
  cmd.size_given = size->count() > 0;

  try {
    validate(cmd);
    run_mesh(cmd);
    return 0;
  } catch (const quadsplit::InputError& e) {
    print_diagnostic("error", e.what());
    return 2;
  } catch (const std::exception& e) {
    print_diagnostic("error", e.what());
    return 1;
  }
}
