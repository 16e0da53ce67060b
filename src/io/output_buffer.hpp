#pragma once
/// \file output_buffer.hpp
/// A large write buffer in front of a std::ostream with fast number formatting,
/// shared by the mesh writers.

#include <algorithm>
#include <charconv>
#include <concepts>
#include <cstring>
#include <exception>
#include <ostream>
#include <string_view>
#include <vector>

#include "quadsplit/errors.hpp"
#include "smooth/parallel_ranges.hpp"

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

/// Text formatted into memory with OutputBuffer's number forms (the same
/// bytes), for the slices of a file that threads format at once.
class TextChunk {
 public:
  TextChunk& operator<<(std::string_view text) {
    std::memcpy(room(text.size()), text.data(), text.size());
    used_ += text.size();
    return *this;
  }
  TextChunk& operator<<(char c) {
    *room(1) = c;
    ++used_;
    return *this;
  }
  template <std::integral T>
    requires(!std::same_as<T, char> && !std::same_as<T, bool>)
  TextChunk& operator<<(T value) {
    char* p = room(24);
    used_ = static_cast<std::size_t>(std::to_chars(p, p + 24, value).ptr - buffer_.data());
    return *this;
  }
  TextChunk& operator<<(double value) {
    char* p = room(32);
    used_ = static_cast<std::size_t>(std::to_chars(p, p + 32, value).ptr - buffer_.data());
    return *this;
  }
  const char* data() const { return buffer_.data(); }
  std::size_t size() const { return used_; }
  void clear() { used_ = 0; }

 private:
  char* room(std::size_t n) {
    if (buffer_.size() - used_ < n) buffer_.resize(std::max<std::size_t>(2 * buffer_.size(), used_ + n + 4096));
    return buffer_.data() + used_;
  }
  std::vector<char> buffer_;
  std::size_t used_ = 0;
};

/// Writes the text of items [0, n) in item order: format(sink, begin, end)
/// appends the text of items [begin, end) to sink (an OutputBuffer or a
/// TextChunk: write it with a generic lambda). With threads > 1 (0: every
/// core) and enough items, the threads format consecutive slices at once,
/// each into its own chunk, and the calling thread writes the chunks in
/// order (those of one round while the next round is formatted): the bytes
/// are the same for every thread count. Memory: two slices of text per thread.
template <class F>
void write_items(OutputBuffer& out, std::size_t n, int threads, F&& format) {
  constexpr std::size_t kSlice = std::size_t{1} << 15;  // items per thread and round
  const std::size_t t = chunk_count(n, threads, kSlice);
  if (t <= 1) {
    format(out, std::size_t{0}, n);
    return;
  }
  std::vector<TextChunk> chunks(2 * t);  // rounds alternate between the halves
  const std::size_t per_round = t * kSlice, rounds = (n + per_round - 1) / per_round;
  for (std::size_t r = 0; r <= rounds; ++r) {
    std::exception_ptr failed;  // a write error, rethrown once the threads are joined
    for_chunks(t, t, [&](std::size_t, std::size_t, std::size_t k) {
      if (k == 0 && r > 0) {
        try {
          for (std::size_t j = 0; j < t; ++j) {
            const TextChunk& c = chunks[((r - 1) & 1) * t + j];
            out.bytes(c.data(), c.size());
          }
        } catch (...) {
          failed = std::current_exception();
          return;
        }
      }
      if (r == rounds) return;
      const std::size_t b = std::min(n, r * per_round + k * kSlice), e = std::min(n, b + kSlice);
      TextChunk& c = chunks[(r & 1) * t + k];
      c.clear();
      format(c, b, e);
    });
    if (failed) std::rethrow_exception(failed);
  }
}

}  // namespace quadsplit::detail
