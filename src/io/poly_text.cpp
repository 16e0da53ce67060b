#include "io/poly_text.hpp"

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <system_error>

#include "quadsplit/errors.hpp"

namespace quadsplit::detail::poly {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// from_chars rejects a leading '+', which number writers sometimes emit.
std::string_view without_plus(std::string_view token) {
  if (token.size() > 1 && token.front() == '+' && token[1] != '-' && token[1] != '+')
    token.remove_prefix(1);
  return token;
}

std::string quoted(std::string_view token) {
  constexpr std::size_t kMaxShown = 40;
  // Built by appending: GCC 12 reports a false -Wrestrict for "'" + string.
  std::string shown;
  shown.reserve(kMaxShown + 5);
  shown.push_back('\'');
  shown.append(token.substr(0, kMaxShown));
  if (token.size() > kMaxShown) shown.append("...");
  shown.push_back('\'');
  return shown;
}

}  // namespace

void fail_at(const std::string& file, int line, const std::string& message) {
  throw InputError(message, file + ":" + std::to_string(line));
}

void fail_in(const std::string& file, const std::string& message) { throw InputError(message, file); }

std::string format_number(double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

std::string format_point(const Point& p) {
  std::string text("(");
  text.append(format_number(p.x)).append(", ").append(format_number(p.y)).push_back(')');
  return text;
}

PolyText::PolyText(std::string content, std::string file_name)
    : content_(std::move(content)), file_(std::move(file_name)) {
  // Line numbers are ints; a text this large is not a boundary description.
  if (content_.size() > static_cast<std::size_t>(INT_MAX))
    fail_in(file_, "the file is larger than 2 GiB; this is not a plausible .poly file");
}

const TextLine* PolyText::next_line() {
  while (pos_ < content_.size()) {
    const std::size_t end = std::min(content_.find('\n', pos_), content_.size());
    std::string_view text(content_.data() + pos_, end - pos_);
    pos_ = end + 1;
    ++physical_line_;
    text = text.substr(0, text.find('#'));
    current_.tokens.clear();
    std::size_t i = 0;
    while (i < text.size()) {
      while (i < text.size() && is_blank(text[i])) ++i;
      const std::size_t start = i;
      while (i < text.size() && !is_blank(text[i])) ++i;
      if (i > start) current_.tokens.push_back(text.substr(start, i - start));
    }
    if (!current_.tokens.empty()) {
      current_.number = physical_line_;
      return &current_;
    }
  }
  return nullptr;
}

long long PolyText::integer(const TextLine& line, std::size_t index, const std::string& what) const {
  const std::string_view token = without_plus(line.tokens.at(index));
  long long value = 0;
  const auto result = std::from_chars(token.data(), token.data() + token.size(), value);
  if (result.ec == std::errc::result_out_of_range)
    fail(line.number, "the " + what + " " + quoted(token) + " is out of range; use a smaller integer");
  if (result.ec != std::errc() || result.ptr != token.data() + token.size())
    fail(line.number, "expected an integer for the " + what + ", found " + quoted(line.tokens[index]) +
                          "; write it as a whole number");
  return value;
}

double PolyText::any_number(const TextLine& line, std::size_t index, const std::string& what) const {
  const std::string_view token = without_plus(line.tokens.at(index));
  double value = 0.0;
  const auto result = std::from_chars(token.data(), token.data() + token.size(), value);
  if (result.ec == std::errc::result_out_of_range)
    fail(line.number, "the " + what + " " + quoted(token) + " is out of the range of a double; use a smaller value");
  if (result.ec != std::errc() || result.ptr != token.data() + token.size())
    fail(line.number, "expected a number for the " + what + ", found " + quoted(line.tokens[index]) +
                          "; write it as a decimal number such as 1.5 or 2e-3");
  return value;
}

double PolyText::finite_number(const TextLine& line, std::size_t index, const std::string& what) const {
  const double value = any_number(line, index, what);
  if (!std::isfinite(value))
    fail(line.number, "the " + what + " is " + quoted(line.tokens[index]) +
                          ", not a finite number; give a finite value");
  return value;
}

double PolyText::coordinate(const TextLine& line, std::size_t index, const std::string& what) const {
  constexpr double kMaxMagnitude = 1e150;
  const double value = finite_number(line, index, what);
  if (std::fabs(value) > kMaxMagnitude)
    fail(line.number, "the " + what + " is " + quoted(line.tokens[index]) +
                          ", too large for exact geometry (at most 1e150 in magnitude); rescale the coordinates");
  return value;
}

void PolyText::expect_tokens(const TextLine& line, std::size_t expected, const std::string& what,
                             const std::string& layout, const std::string& hint) const {
  const std::size_t found = line.tokens.size();
  if (found == expected) return;
  std::string message = "the " + what + " has " + std::to_string(found) + " value" + (found == 1 ? "" : "s") +
                        " but " + std::to_string(expected) + " are expected (" + layout + ")";
  if (found > expected)
    message += ": remove the extra " + quoted(line.tokens[expected]) + (hint.empty() ? "" : " or " + hint);
  else
    message += ": add the missing value" + std::string(expected - found == 1 ? "" : "s") +
               (hint.empty() ? "" : " or " + hint);
  fail(line.number, message);
}

std::size_t safe_reserve(long long count, const PolyText& text) {
  if (count <= 0) return 0;
  // Every item needs at least a digit and a line break.
  return std::min(static_cast<std::size_t>(count), text.bytes() / 2 + 1);
}

}  // namespace quadsplit::detail::poly
