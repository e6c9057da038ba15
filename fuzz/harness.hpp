// The one pattern of every garst fuzz target: feed the bytes to a reader as the contents of a
// file; an InputError is the reader doing its job, anything else escaping (another exception,
// a crash, a sanitizer report, a hang) is a bug libFuzzer reports. A new reader's target is:
//
//   #include "harness.hpp"
//   GARST_FUZZ_READER(text) { garst::io::parse_my_format(text, "fuzz.input"); }
//
// in fuzz/fuzz_<name>.cpp; fuzz/CMakeLists.txt and scripts/fuzz.sh pick it up by its name.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "garst/util/error.hpp"

namespace garst::fuzz {
void read_input(std::string_view text);  // defined by GARST_FUZZ_READER
}  // namespace garst::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    garst::fuzz::read_input(std::string_view(reinterpret_cast<const char*>(data), size));
  } catch (const garst::InputError&) {
    // Rejected with a message: the expected outcome for most inputs.
  }
  return 0;
}

#define GARST_FUZZ_READER(text) void garst::fuzz::read_input(std::string_view text)
