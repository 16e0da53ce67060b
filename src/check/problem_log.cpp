#include "check/problem_log.hpp"

#include <algorithm>

namespace quadsplit::detail::checking {

void ProblemLog::add(const std::string& kind, const std::string& detail) {
  // Few kinds exist, so a linear search is cheaper than a map.
  auto it = std::find_if(kinds_.begin(), kinds_.end(), [&](const Kind& k) { return k.name == kind; });
  if (it == kinds_.end()) {
    kinds_.push_back(Kind{kind, {}, 0});
    it = kinds_.end() - 1;
  }
  ++it->count;
  if (it->shown.size() < kMaxShown) it->shown.push_back(detail);
}

std::vector<std::string> ProblemLog::finish() const {
  std::vector<std::string> lines;
  for (const Kind& k : kinds_) {
    for (const std::string& detail : k.shown) lines.push_back(k.name + ": " + detail);
    if (k.count > k.shown.size()) {
      lines.push_back(k.name + ": " + std::to_string(k.count - k.shown.size()) + " more (" +
                      std::to_string(k.count) + " in total)");
    }
  }
  return lines;
}

}  // namespace quadsplit::detail::checking
