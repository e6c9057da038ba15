// Small text helpers shared by the readers of text formats (FIRMS CSV) and the command line.
#pragma once

#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>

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

}  // namespace garst
