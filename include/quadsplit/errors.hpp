#pragma once
/// \file errors.hpp
/// Typed errors. Every error says what is wrong and where.

#include <stdexcept>
#include <string>

namespace quadsplit {

/// Base class of all quadsplit errors.
class Error : public std::runtime_error {
 public:
  Error(const std::string& message, std::string where)
      : std::runtime_error(where.empty() ? message : where + ": " + message),
        message_(message),
        where_(std::move(where)) {}
  /// What is wrong and what to change, without the location.
  const std::string& message() const noexcept { return message_; }
  /// Where: "file:line", a JSON pointer, "loop 2, node 5", ... (may be empty).
  const std::string& where() const noexcept { return where_; }

 private:
  std::string message_;
  std::string where_;
};

/// The input cannot be meshed as given (bad file, odd edge count, crossing loops ...).
/// The CLI exits with code 2.
class InputError : public Error {
 public:
  using Error::Error;
};

/// Meshing failed on valid input: a bug. The CLI exits with code 1.
class MeshingError : public Error {
 public:
  using Error::Error;
};

/// Writing an output failed (I/O).
class OutputError : public Error {
 public:
  using Error::Error;
};

}  // namespace quadsplit
