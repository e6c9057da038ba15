// Small text helpers shared by the readers of text formats (FIRMS CSV), the JSON reader's
// messages and the command line.
#pragma once

#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>

#include "garst/util/error.hpp"

namespace garst {

// The whole of `text` as a finite number ("12", "-1.5e3"), or nullopt: no sign '+', no spaces,
// no trailing characters, no inf or nan.
inline std::optional<double> finite_number(std::string_view text) {
  double value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

// A value for an error message: in double quotes, cut after 40 characters.
inline std::string in_quotes(std::string_view value) {
  std::string v(value.substr(0, 40));
  if (value.size() > 40) v += "...";
  return "\"" + v + "\"";
}

// `text` cut to at most `max_bytes` bytes, "..." marking the cut, which never splits a UTF-8
// character, so valid UTF-8 stays valid.
inline std::string shorten_utf8(std::string text, std::size_t max_bytes) {
  if (text.size() <= max_bytes) return text;
  std::size_t end = max_bytes > 3 ? max_bytes - 3 : 0;
  while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xc0) == 0x80) --end;
  text.resize(end);
  return text + "...";
}

// How every error reaches the user (src/cli/main.cpp): one line of valid UTF-8 (one_line), at
// most kMaxMessageBytes long, however long the key or value the message echoes (a 1 MB unknown
// key stays a readable line; docs/limits.md).
inline constexpr std::size_t kMaxMessageBytes = 400;
inline std::string message_line(std::string_view text) {
  return shorten_utf8(one_line(text), kMaxMessageBytes);
}

}  // namespace garst
