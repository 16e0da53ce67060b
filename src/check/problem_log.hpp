#pragma once
// Collects the problems found by check_mesh, a few messages per kind.

#include <cstddef>
#include <string>
#include <vector>

namespace quadsplit::detail::checking {

/// Problems grouped by kind. Each kind keeps its first kMaxShown messages and
/// counts the rest; finish() turns them into the report's flat list.
class ProblemLog {
 public:
  static constexpr std::size_t kMaxShown = 5;

  /// Record one problem of `kind` (a short fixed phrase such as "clockwise quad").
  void add(const std::string& kind, const std::string& detail);

  /// "kind: detail" lines in the order the kinds first occurred, each kind
  /// followed by "kind: N more (M in total)" when some were not shown.
  std::vector<std::string> finish() const;

 private:
  struct Kind {
    std::string name;
    std::vector<std::string> shown;
    std::size_t count = 0;
  };
  std::vector<Kind> kinds_;
};

}  // namespace quadsplit::detail::checking
