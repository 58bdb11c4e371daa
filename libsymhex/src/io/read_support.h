#pragma once
// Internal helpers of the readers: a line cursor over a buffer, number parsing without
// iostreams, and the `file:line: what` error.
#include <charconv>
#include <cstdint>
#include <string>
#include <string_view>

#include "symhex/core/error.h"

namespace symhex::detail {

[[noreturn]] inline void throw_read_error(const std::string& source, int line, const std::string& what) {
  throw InputError(source + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + what);
}

inline bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

/// Walks a buffer line by line; tokens inside the current line.
class LineCursor {
 public:
  explicit LineCursor(std::string_view text) : p_(text.data()), end_(text.data() + text.size()) {}

  /// Advances to the next line; false at the end of the buffer.
  bool next_line() {
    if (p_ >= end_) return false;
    ++line_;
    ls_ = p_;
    const char* nl = static_cast<const char*>(memchr_(p_, end_));
    le_ = nl ? nl : end_;
    p_ = nl ? nl + 1 : end_;
    q_ = ls_;
    return true;
  }
  int line() const { return line_; }

  /// Next whitespace-separated token of the line (empty at its end).
  std::string_view token() {
    while (q_ < le_ && is_blank(*q_)) ++q_;
    const char* s = q_;
    while (q_ < le_ && !is_blank(*q_)) ++q_;
    return std::string_view(s, static_cast<std::size_t>(q_ - s));
  }
  /// The rest of the line, trimmed.
  std::string_view rest() {
    while (q_ < le_ && is_blank(*q_)) ++q_;
    const char* e = le_;
    while (e > q_ && is_blank(e[-1])) --e;
    std::string_view r(q_, static_cast<std::size_t>(e - q_));
    q_ = le_;
    return r;
  }
  bool at_line_end() {
    while (q_ < le_ && is_blank(*q_)) ++q_;
    return q_ >= le_;
  }

 private:
  static const void* memchr_(const char* p, const char* e) {
    return __builtin_memchr(p, '\n', static_cast<std::size_t>(e - p));
  }
  const char* p_;
  const char* end_;
  const char* ls_ = nullptr;
  const char* le_ = nullptr;
  const char* q_ = nullptr;
  int line_ = 0;
};

/// A whole token as a double (accepts a leading '+', nan and inf); false if malformed.
inline bool parse_double(std::string_view t, double& out) {
  if (t.empty()) return false;
  const char* b = t.data();
  const char* e = b + t.size();
  if (*b == '+') ++b;
  auto r = std::from_chars(b, e, out);
  return r.ec == std::errc() && r.ptr == e;
}

/// A leading integer of a token (stops at '/'); false if malformed.
inline bool parse_index(std::string_view t, long long& out, bool stop_at_slash) {
  if (t.empty()) return false;
  const char* b = t.data();
  const char* e = b + t.size();
  if (*b == '+') ++b;
  auto r = std::from_chars(b, e, out);
  if (r.ec != std::errc() || r.ptr == b) return false;
  return r.ptr == e || (stop_at_slash && *r.ptr == '/');
}

inline bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    char x = a[i], y = b[i];
    if (x >= 'A' && x <= 'Z') x = static_cast<char>(x - 'A' + 'a');
    if (y >= 'A' && y <= 'Z') y = static_cast<char>(y - 'A' + 'a');
    if (x != y) return false;
  }
  return true;
}

inline std::string quoted(std::string_view s) {
  std::string r = "'";
  r.append(s.substr(0, 40));
  if (s.size() > 40) r += "...";
  return r + "'";
}

}  // namespace symhex::detail
