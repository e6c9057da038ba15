#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>

namespace garst {

// Bad usage or bad input: the CLI prints "error: <what>" and exits with status 2.
// The message names the file, the field and the value, e.g.
// "s.json: fires[3].radius must be > 0 (got -2)".
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An error message made safe for one line of a terminal: control bytes (a newline in a file
// name, an escape sequence in a solver name) become \xNN. Other bytes, UTF-8 included, stay.
inline std::string one_line(std::string_view text) {
  std::string out;
  for (const unsigned char ch : text) {
    if (ch < 0x20 || ch == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", ch);
      out += hex;
    } else {
      out += static_cast<char>(ch);
    }
  }
  return out;
}

}  // namespace garst
