#pragma once
/// \file check_command.hpp
/// `quadsplit check MESH [--poly INPUT] [--report REPORT.json]`: read a quad
/// mesh back, run the invariant check and print a quality summary.

#include <CLI/CLI.hpp>

#include <string>

namespace quadsplit::cli {

/// Options of `quadsplit check`.
struct CheckCommand {
  std::string mesh;
  std::string poly;    ///< empty: check the mesh alone
  double size = 0.0;   ///< --size the mesh was made with (read_poly's subdivision)
  std::string report;  ///< empty: no JSON report
};

/// Adds the `check` subcommand, filling `cmd` when parsed.
CLI::App* add_check_command(CLI::App& app, CheckCommand& cmd);

/// Runs it: prints the summary to stdout and diagnostics to stderr; returns
/// the exit code (0 valid, 1 invalid, 2 unreadable mesh or domain or bad options).
int run_check(const CheckCommand& cmd);

}  // namespace quadsplit::cli
