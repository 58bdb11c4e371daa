#pragma once
/// @file error.h  symhex's exceptions. Every failure says what and where; none is a bare bool.
#include <cstdint>
#include <stdexcept>
#include <string>

namespace symhex {

/// Exit codes of the `symhex` command, one per error family.
enum class ErrorCode : int {
  kUsage = 2,     ///< bad command line or option value
  kInput = 1,     ///< a file that cannot be read or a component that fails validation
  kGeometry = 1,  ///< input that is valid but not meshable as asked (no common axis, interpenetration...)
  kInternal = 3,  ///< a broken invariant inside symhex: a bug
};

/// Base of all symhex exceptions; what() is one line, ready to print.
class Error : public std::runtime_error {
 public:
  Error(ErrorCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ErrorCode code() const { return code_; }
  int exit_code() const { return static_cast<int>(code_); }

 private:
  ErrorCode code_;
};

/// Bad usage: an unknown option, a malformed number, a zero axis direction.
class UsageError : public Error {
 public:
  explicit UsageError(const std::string& message) : Error(ErrorCode::kUsage, message) {}
};

/// A file that cannot be read or a component that fails validation. The message is
/// `file[:line]: [component 'name': ]what`, e.g.
/// `bracket.obj:128: face references vertex 412, only 400 defined`.
class InputError : public Error {
 public:
  explicit InputError(const std::string& message) : Error(ErrorCode::kInput, message) {}
};

/// Valid input that cannot be processed as asked; names component and element.
class GeometryError : public Error {
 public:
  explicit GeometryError(const std::string& message) : Error(ErrorCode::kGeometry, message) {}
};

/// A broken invariant: always a symhex bug.
class InternalError : public Error {
 public:
  explicit InternalError(const std::string& message) : Error(ErrorCode::kInternal, message) {}
};

}  // namespace symhex
