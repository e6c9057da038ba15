#pragma once

#include <stdexcept>
#include <string>

namespace garst {

// Bad usage or bad input: the CLI prints "error: <what>" and exits with status 2.
// The message names the file, the field and the value, e.g.
// "s.json: fires[3].radius must be > 0 (got -2)".
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace garst
