#pragma once
// Positions in a JSON text: byte offsets to line:column, the place of a JSON
// pointer, repeated keys; and "did you mean" suggestions for unknown keys.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace quadsplit::detail::json {

/// "LINE:COLUMN" (both 1-based, the column in bytes) of byte `offset` of `text`.
std::string line_column(std::string_view text, std::size_t offset);

/// Byte offset where the value at JSON pointer `pointer` ("/loops/0/size")
/// starts in `text` (a syntactically valid JSON text, '//' and '/* */'
/// comments allowed). If the pointer does not exist, the offset of its
/// deepest existing ancestor; *exact (if given) says which. For a key that
/// appears more than once, its last occurrence (the one the parser keeps).
std::size_t locate_pointer(std::string_view text, std::string_view pointer, bool* exact = nullptr);

/// The first key that appears twice in one object, if any.
struct RepeatedKey {
  std::size_t offset = 0;  ///< of the second occurrence
  std::string key;
  std::string object_pointer;  ///< JSON pointer of the object
};
std::optional<RepeatedKey> find_repeated_key(std::string_view text);

/// The first number literal that does not fit a finite double (1e999), if any:
/// (byte offset, literal).
std::optional<std::pair<std::size_t, std::string>> find_overflowing_number(std::string_view text);

/// Byte offset of the first '[' or '{' nested deeper than `limit`, if any.
std::optional<std::size_t> find_too_deep(std::string_view text, int limit);

/// Levenshtein distance between a and b (case-insensitive).
std::size_t edit_distance(std::string_view a, std::string_view b);

/// " (did you mean \"x\"?)" for the closest of `valid` to `key` when it is
/// close enough, else " (valid keys: a, b, c)".
std::string suggest_key(std::string_view key, const std::vector<std::string>& valid);

/// A JSON pointer token: '~' and '/' escaped.
std::string pointer_token(std::string_view key);

}  // namespace quadsplit::detail::json
