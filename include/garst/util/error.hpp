#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>

namespace garst {

// The kinds of error, each with one exit status of the command line (docs/cli.md#exit-status),
// one Python exception (docs/python.md#errors) and one behaviour in the studies, where a
// refused instance is that run's refusal and any other error stops the study:
//   bad_input    InputError: a file, field, option or value is wrong. Exit 2; garst.InputError,
//                a ValueError.
//   refused      RefusedError: the input is valid, but the solver or the study will not take it
//                (exact's reach, a study estimated beyond a year, an instance too large for the
//                memory). Exit 3; garst.RefusedError, a garst.InputError.
//   interrupted  Interrupted: Ctrl-C or SIGTERM; the outputs so far are written. Exit 130;
//                KeyboardInterrupt.
//   internal     anything else: a bug, or the system (a full disk). Exit 1; RuntimeError.
enum class ErrorKind { bad_input, refused, interrupted, internal };

// Bad usage or bad input. The message names the file, the field and the value, e.g.
// "s.json: fires[3].radius must be > 0 (got -2)"; the CLI prints "error: <what>".
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A valid instance that a solver or a study refuses, e.g. "exact: instance out of reach (30
// fires (at most 26))". An InputError too, so that code catching bad input catches it.
class RefusedError : public InputError {
 public:
  using InputError::InputError;
};

// The work was interrupted (Ctrl-C, SIGTERM) and its outputs so far are written.
class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted") {}
};

inline ErrorKind error_kind(const std::exception& e) {
  if (dynamic_cast<const RefusedError*>(&e)) return ErrorKind::refused;
  if (dynamic_cast<const InputError*>(&e)) return ErrorKind::bad_input;
  if (dynamic_cast<const Interrupted*>(&e)) return ErrorKind::interrupted;
  return ErrorKind::internal;
}

inline int exit_status(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::bad_input: return 2;
    case ErrorKind::refused: return 3;
    case ErrorKind::interrupted: return 130;  // 128 + SIGINT
    case ErrorKind::internal: return 1;
  }
  return 1;
}

// Throws the error of `kind` with `message` (an error carried across threads or processes as
// its kind and text, e.g. a study's failed run).
[[noreturn]] inline void throw_error(ErrorKind kind, const std::string& message) {
  switch (kind) {
    case ErrorKind::bad_input: throw InputError(message);
    case ErrorKind::refused: throw RefusedError(message);
    case ErrorKind::interrupted: throw Interrupted();
    case ErrorKind::internal: break;
  }
  throw std::runtime_error(message);
}

// The one escaping rule for text that garst shows or copies from its input (error messages, a
// file name put into a scenario): control bytes (a newline in a file name, an escape sequence in
// a solver name) and bytes that are not part of well-formed UTF-8 (a stray 0xff from a binary
// file) become \xNN; everything else, UTF-8 letters included, stays. The result is one line of
// valid UTF-8, safe for a terminal and for a JSON string. (util/xml.hpp's xml_escape is a
// different job: XML markup, applied on top.)
inline std::string one_line(std::string_view text) {
  auto continuation = [&](std::size_t at) {
    return at < text.size() && (static_cast<unsigned char>(text[at]) & 0xc0) == 0x80;
  };
  // Length of the well-formed UTF-8 sequence starting at `at` (RFC 3629), 0 if there is none.
  auto sequence = [&](std::size_t at) -> std::size_t {
    const auto lead = static_cast<unsigned char>(text[at]);
    const auto next = at + 1 < text.size() ? static_cast<unsigned char>(text[at + 1]) : 0;
    std::size_t length = 0;
    if (lead >= 0xc2 && lead <= 0xdf)
      length = 2;
    else if (lead >= 0xe0 && lead <= 0xef)
      length = 3;
    else if (lead >= 0xf0 && lead <= 0xf4)
      length = 4;
    if (length == 0) return 0;
    // No overlong forms, no surrogates, nothing above U+10FFFF.
    if ((lead == 0xe0 && next < 0xa0) || (lead == 0xed && next > 0x9f) ||
        (lead == 0xf0 && next < 0x90) || (lead == 0xf4 && next > 0x8f))
      return 0;
    for (std::size_t k = 1; k < length; ++k)
      if (!continuation(at + k)) return 0;
    return length;
  };
  std::string out;
  for (std::size_t at = 0; at < text.size();) {
    const auto ch = static_cast<unsigned char>(text[at]);
    const std::size_t length = ch >= 0x80 ? sequence(at) : (ch < 0x20 || ch == 0x7f ? 0 : 1);
    if (length == 0) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", ch);
      out += hex;
      ++at;
    } else {
      out.append(text.substr(at, length));
      at += length;
    }
  }
  return out;
}

}  // namespace garst
