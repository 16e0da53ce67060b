#pragma once
/// \file output_buffer.hpp
/// A large write buffer in front of a std::ostream with fast number formatting,
/// shared by the mesh writers.

#include <algorithm>
#include <charconv>
#include <concepts>
#include <cstring>
#include <ostream>
#include <string_view>
#include <vector>

#include "quadsplit/errors.hpp"

namespace quadsplit::detail {

/// A double printed with a fixed number of decimals (for drawings, not data).
struct Fixed {
  double value;
  int decimals;
};

/// Buffered text/binary output. Doubles are printed in the shortest form that
/// reads back to the same value. Call finish() at the end: the destructor does
/// not flush, so an abandoned write leaves nothing half-formatted behind.
class OutputBuffer {
 public:
  explicit OutputBuffer(std::ostream& out, std::size_t capacity = std::size_t{1} << 20)
      : out_(out), buffer_(std::max<std::size_t>(capacity, 64)) {}
  OutputBuffer(const OutputBuffer&) = delete;
  OutputBuffer& operator=(const OutputBuffer&) = delete;

  OutputBuffer& operator<<(std::string_view text) {
    bytes(text.data(), text.size());
    return *this;
  }
  OutputBuffer& operator<<(char c) {
    reserve(1);
    buffer_[used_++] = c;
    return *this;
  }
  template <std::integral T>
    requires(!std::same_as<T, char> && !std::same_as<T, bool>)
  OutputBuffer& operator<<(T value) {
    reserve(24);
    used_ = static_cast<std::size_t>(
        std::to_chars(free_begin(), free_end(), value).ptr - buffer_.data());
    return *this;
  }
  OutputBuffer& operator<<(double value) {
    reserve(32);
    used_ = static_cast<std::size_t>(
        std::to_chars(free_begin(), free_end(), value).ptr - buffer_.data());
    return *this;
  }
  OutputBuffer& operator<<(Fixed f) {
    // Fixed notation of a huge value can be long; fall back to the shortest form.
    reserve(64);
    const auto r = std::to_chars(free_begin(), free_end(), f.value, std::chars_format::fixed, f.decimals);
    if (r.ec != std::errc{}) return *this << f.value;
    used_ = static_cast<std::size_t>(r.ptr - buffer_.data());
    return *this;
  }

  /// Append raw bytes (binary data or text).
  void bytes(const void* data, std::size_t size) {
    const char* p = static_cast<const char*>(data);
    while (size > 0) {
      if (used_ == buffer_.size()) flush();
      const std::size_t n = std::min(size, buffer_.size() - used_);
      std::memcpy(buffer_.data() + used_, p, n);
      used_ += n;
      p += n;
      size -= n;
    }
  }

  /// Append the in-memory bytes of a trivially copyable value.
  template <typename T>
  void raw(const T& value) {
    bytes(&value, sizeof value);
  }

  /// Write out everything buffered and flush the stream; throws OutputError on failure.
  void finish() {
    flush();
    out_.flush();
    if (!out_) throw OutputError("writing failed", "");
  }

 private:
  char* free_begin() { return buffer_.data() + used_; }
  char* free_end() { return buffer_.data() + buffer_.size(); }
  void reserve(std::size_t n) {
    if (buffer_.size() - used_ < n) flush();
  }
  void flush() {
    out_.write(buffer_.data(), static_cast<std::streamsize>(used_));
    used_ = 0;
    if (!out_) throw OutputError("writing failed", "");
  }

  std::ostream& out_;
  std::vector<char> buffer_;
  std::size_t used_ = 0;
};

}  // namespace quadsplit::detail
