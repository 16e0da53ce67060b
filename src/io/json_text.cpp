#include "io/json_text.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <set>

namespace quadsplit::detail::json {
namespace {

/// A forward reader over a valid JSON text (with comments).
class Scanner {
 public:
  explicit Scanner(std::string_view text) : text_(text) {
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;
  }
  std::size_t pos() const { return pos_; }
  void seek(std::size_t pos) { pos_ = pos; }
  char peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }
  void advance() {
    if (pos_ < text_.size()) ++pos_;
  }
  bool at_end() const { return pos_ >= text_.size(); }

  void skip_blanks() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
        ++pos_;
      } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '/') {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '*') {
        const std::size_t close = text_.find("*/", pos_ + 2);
        pos_ = close == std::string_view::npos ? text_.size() : close + 2;
      } else {
        return;
      }
    }
  }

  /// At a '"': the decoded string; leaves the position after the closing quote.
  std::string read_string() {
    std::string out;
    advance();
    while (pos_ < text_.size() && text_[pos_] != '"') {
      char c = text_[pos_++];
      if (c != '\\' || pos_ >= text_.size()) {
        out.push_back(c);
        continue;
      }
      c = text_[pos_++];
      switch (c) {
        case 'b': out.push_back('\b'); break;
        case 'f': out.push_back('\f'); break;
        case 'n': out.push_back('\n'); break;
        case 'r': out.push_back('\r'); break;
        case 't': out.push_back('\t'); break;
        case 'u': append_utf8(out, read_code_point()); break;
        default: out.push_back(c); break;
      }
    }
    advance();
    return out;
  }

  /// At the start of a value: moves past it.
  void skip_value() {
    int depth = 0;
    do {
      skip_blanks();
      const char c = peek();
      if (c == '"') {
        read_string();
      } else if (c == '{' || c == '[') {
        ++depth;
        advance();
      } else if (c == '}' || c == ']') {
        --depth;
        advance();
      } else if (c == ',' || c == ':') {
        advance();
      } else if (c == '\0') {
        return;
      } else {
        while (!at_end() && std::string_view(" \t\r\n,:]}/").find(peek()) == std::string_view::npos) advance();
      }
    } while (depth > 0);
  }

 private:
  unsigned hex4() {
    unsigned v = 0;
    for (int i = 0; i < 4 && pos_ < text_.size(); ++i) {
      const char c = text_[pos_++];
      v = v * 16 + static_cast<unsigned>(std::isdigit(static_cast<unsigned char>(c)) ? c - '0'
                                                                                     : (std::tolower(c) - 'a' + 10));
    }
    return v;
  }
  unsigned read_code_point() {
    unsigned cp = hex4();
    if (cp >= 0xD800 && cp < 0xDC00 && text_.substr(pos_, 2) == "\\u") {
      pos_ += 2;
      const unsigned low = hex4();
      cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
    }
    return cp;
  }
  static void append_utf8(std::string& out, unsigned cp) {
    if (cp < 0x80) {
      out.push_back(static_cast<char>(cp));
    } else if (cp < 0x800) {
      out.push_back(static_cast<char>(0xC0 | (cp >> 6)));
      out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    } else if (cp < 0x10000) {
      out.push_back(static_cast<char>(0xE0 | (cp >> 12)));
      out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
      out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    } else {
      out.push_back(static_cast<char>(0xF0 | (cp >> 18)));
      out.push_back(static_cast<char>(0x80 | ((cp >> 12) & 0x3F)));
      out.push_back(static_cast<char>(0x80 | ((cp >> 6) & 0x3F)));
      out.push_back(static_cast<char>(0x80 | (cp & 0x3F)));
    }
  }

  std::string_view text_;
  std::size_t pos_ = 0;
};

std::vector<std::string> pointer_tokens(std::string_view pointer) {
  std::vector<std::string> tokens;
  std::size_t i = 0;
  while (i < pointer.size() && pointer[i] == '/') {
    const std::size_t next = std::min(pointer.find('/', i + 1), pointer.size());
    std::string token;
    for (std::size_t k = i + 1; k < next; ++k) {
      if (pointer[k] == '~' && k + 1 < next) {
        token.push_back(pointer[k + 1] == '1' ? '/' : '~');
        ++k;
      } else {
        token.push_back(pointer[k]);
      }
    }
    tokens.push_back(std::move(token));
    i = next;
  }
  return tokens;
}

char lower(char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); }

}  // namespace

std::string line_column(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  std::size_t line = 1, line_start = 0;
  for (std::size_t i = 0; i < offset; ++i)
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  return std::to_string(line) + ":" + std::to_string(offset - line_start + 1);
}

std::size_t locate_pointer(std::string_view text, std::string_view pointer, bool* exact) {
  Scanner scan(text);
  scan.skip_blanks();
  std::size_t found = scan.pos();
  if (exact) *exact = true;
  for (const std::string& token : pointer_tokens(pointer)) {
    scan.seek(found);
    const char open = scan.peek();
    std::size_t match = std::string_view::npos;
    if (open == '{') {
      scan.advance();
      for (;;) {
        scan.skip_blanks();
        if (scan.peek() != '"') break;
        const std::string key = scan.read_string();
        scan.skip_blanks();
        scan.advance();  // ':'
        scan.skip_blanks();
        if (key == token) match = scan.pos();
        scan.skip_value();
        scan.skip_blanks();
        if (scan.peek() != ',') break;
        scan.advance();
      }
    } else if (open == '[') {
      std::size_t index = 0;
      const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), index);
      if (ec == std::errc() && end == token.data() + token.size()) {
        scan.advance();
        for (std::size_t k = 0;; ++k) {
          scan.skip_blanks();
          if (scan.peek() == ']' || scan.at_end()) break;
          if (k == index) {
            match = scan.pos();
            break;
          }
          scan.skip_value();
          scan.skip_blanks();
          if (scan.peek() != ',') break;
          scan.advance();
        }
      }
    }
    if (match == std::string_view::npos) {
      if (exact) *exact = false;
      return found;
    }
    found = match;
  }
  return found;
}

std::optional<RepeatedKey> find_repeated_key(std::string_view text) {
  struct Frame {
    bool object;
    std::string pointer;
    std::set<std::string> keys;
    std::size_t index = 0;
  };
  Scanner scan(text);
  std::vector<Frame> stack;
  std::string here;  // pointer of the value about to be read
  bool want_value = true;
  // Reads the key at the scanner (inside stack.back()); returns a repeat if any.
  const auto read_key = [&]() -> std::optional<RepeatedKey> {
    Frame& top = stack.back();
    const std::size_t at = scan.pos();
    std::string key = scan.read_string();
    scan.skip_blanks();
    scan.advance();  // ':'
    if (!top.keys.insert(key).second) return RepeatedKey{at, key, top.pointer};
    here = top.pointer + "/" + pointer_token(key);
    return std::nullopt;
  };
  for (;;) {
    scan.skip_blanks();
    if (scan.at_end()) return std::nullopt;
    const char c = scan.peek();
    if (want_value) {
      if (c == '{' || c == '[') {
        scan.advance();
        stack.push_back({c == '{', here, {}, 0});
        scan.skip_blanks();
        const char next = scan.peek();
        if (next == '}' || next == ']') {
          scan.advance();
          stack.pop_back();
          want_value = false;
          continue;
        }
        if (c == '{') {
          if (auto repeat = read_key()) return repeat;
        } else {
          here = stack.back().pointer + "/0";
        }
        continue;
      }
      scan.skip_value();
      want_value = false;
      continue;
    }
    if (stack.empty()) return std::nullopt;
    scan.advance();
    if (c == ',') {
      Frame& top = stack.back();
      if (top.object) {
        scan.skip_blanks();
        if (auto repeat = read_key()) return repeat;
      } else {
        here = top.pointer + "/" + std::to_string(++top.index);
      }
      want_value = true;
    } else {
      stack.pop_back();  // '}' or ']'
    }
  }
}

std::optional<std::pair<std::size_t, std::string>> find_overflowing_number(std::string_view text) {
  Scanner scan(text);
  for (;;) {
    scan.skip_blanks();
    if (scan.at_end()) return std::nullopt;
    const char c = scan.peek();
    if (c == '"') {
      scan.read_string();
      continue;
    }
    if (std::string_view("{}[],:").find(c) != std::string_view::npos) {
      scan.advance();
      continue;
    }
    const std::size_t start = scan.pos();
    while (!scan.at_end() && std::string_view(" \t\r\n,:]}[{\"/").find(scan.peek()) == std::string_view::npos) scan.advance();
    const std::string literal(text.substr(start, scan.pos() - start));
    if (literal.empty()) {
      scan.advance();
      continue;
    }
    if (c == '-' || std::isdigit(static_cast<unsigned char>(c))) {
      const double value = std::strtod(literal.c_str(), nullptr);
      if (!std::isfinite(value)) return std::make_pair(start, literal);
    }
  }
}

std::optional<std::size_t> find_too_deep(std::string_view text, int limit) {
  Scanner scan(text);
  int depth = 0;
  for (;;) {
    scan.skip_blanks();
    if (scan.at_end()) return std::nullopt;
    const char c = scan.peek();
    if (c == '"') {
      scan.read_string();
      continue;
    }
    if (c == '[' || c == '{') {
      if (++depth > limit) return scan.pos();
    } else if (c == ']' || c == '}') {
      --depth;
    }
    scan.advance();
  }
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t change = prev[j - 1] + (lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, change});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string suggest_key(std::string_view key, const std::vector<std::string>& valid) {
  std::size_t best = std::string_view::npos, best_d = std::string_view::npos;
  for (std::size_t i = 0; i < valid.size(); ++i) {
    const std::size_t d = edit_distance(key, valid[i]);
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  if (best != std::string_view::npos) {
    const std::size_t limit = std::clamp<std::size_t>(std::max(key.size(), valid[best].size()) / 3, 1, 3);
    if (best_d <= limit) return " (did you mean \"" + valid[best] + "\"?)";
  }
  std::string list;
  for (const std::string& v : valid) list += (list.empty() ? "" : ", ") + v;
  return " (valid keys here: " + list + ")";
}

std::string pointer_token(std::string_view key) {
  std::string out;
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out.push_back(c);
  }
  return out;
}

}  // namespace quadsplit::detail::json
