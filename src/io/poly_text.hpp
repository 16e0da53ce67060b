#pragma once
// Line and token reading for Triangle's .poly/.node text: '#' starts a comment
// anywhere on a line, blank lines are skipped, tokens are separated by blanks.
// Every failure is an InputError located "FILE:LINE".

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "quadsplit/domain.hpp"

namespace quadsplit::detail::poly {

/// Throws InputError(message, "file:line").
[[noreturn]] void fail_at(const std::string& file, int line, const std::string& message);

/// Throws InputError(message, "file").
[[noreturn]] void fail_in(const std::string& file, const std::string& message);

/// Shortest text that reads back as the same double.
std::string format_number(double value);

/// "(x, y)" with format_number.
std::string format_point(const Point& p);

/// One meaningful line: its 1-based number in the file and its tokens.
struct TextLine {
  int number = 0;
  std::vector<std::string_view> tokens;
};

/// The whole text of one file, read line by line.
class PolyText {
 public:
  PolyText(std::string content, std::string file_name);
  PolyText(const PolyText&) = delete;
  PolyText& operator=(const PolyText&) = delete;

  /// The next non-blank line after comments are removed, or nullptr at the end.
  /// The returned line stays valid until the next call.
  const TextLine* next_line();

  /// The file's name as used in messages.
  const std::string& file() const { return file_; }
  /// Size of the text in bytes: an upper bound for any count the file can back.
  std::size_t bytes() const { return content_.size(); }
  /// Number of the last physical line read (for messages at the end of the file).
  int last_line_number() const { return physical_line_; }

  /// Token `index` of `line` as an integer; `what` names the value in messages.
  long long integer(const TextLine& line, std::size_t index, const std::string& what) const;
  /// Token `index` of `line` as a finite number.
  double finite_number(const TextLine& line, std::size_t index, const std::string& what) const;
  /// Token `index` of `line` as a coordinate: finite and at most 1e150 in
  /// magnitude, so the exact predicates' products cannot overflow.
  double coordinate(const TextLine& line, std::size_t index, const std::string& what) const;
  /// Token `index` of `line` as any number (NaN/Inf accepted).
  double any_number(const TextLine& line, std::size_t index, const std::string& what) const;

  /// Requires exactly `expected` tokens on `line`; `layout` spells them for the message
  /// ("<id> <x> <y>") and `hint` says which header to fix if the count is wrong.
  void expect_tokens(const TextLine& line, std::size_t expected, const std::string& what,
                     const std::string& layout, const std::string& hint) const;

  /// Throws the error for a line at `line` of this file.
  [[noreturn]] void fail(int line, const std::string& message) const {
    fail_at(file_, line, message);
  }

 private:
  std::string content_;
  std::string file_;
  std::size_t pos_ = 0;
  int physical_line_ = 0;
  TextLine current_;
};

/// Upper bound for reserving `count` items of a file: never more than the
/// file could possibly hold (a header count is not trusted for allocation).
std::size_t safe_reserve(long long count, const PolyText& text);

}  // namespace quadsplit::detail::poly
