// Reading JSON fields with errors that name the file, the field and the value:
//   "s.json: fires[3].radius must be > 0 (got -2)"
#pragma once

#include <initializer_list>
#include <istream>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "garst/util/json_text.hpp"

namespace garst::io {

class Fields {
 public:
  // `where` is the path of `object` inside the file ("" for the top level, "fires[3]").
  Fields(const nlohmann::json& object, std::string file, std::string where);

  // Throws unless every key is one of `known`.
  void allow_only(std::initializer_list<std::string_view> known) const;
  bool has(std::string_view key) const;

  double number(std::string_view key) const;     // any finite number (J, FER)
  double positive(std::string_view key) const;   // finite, in [kMinMagnitude, kMaxMagnitude]
  int whole_number(std::string_view key) const;  // a count: a whole number in [0, 2^31)
  // An index into a list of `count` things, e.g. what = "fire": "must be a fire index in [0, 15)".
  int index(std::string_view key, std::size_t count, std::string_view what) const;
  bool boolean(std::string_view key) const;  // true or false
  std::optional<double> optional_positive(std::string_view key) const;
  // Absent: nullopt; else a number in [lo, hi] ("must be in [0, 100] m/s (got 120)").
  std::optional<double> optional_in_range(std::string_view key, double lo, double hi,
                                          std::string_view unit) const;
  double coordinate(std::string_view key) const;    // finite, |value| ≤ kMaxCoordinate
  double time_or_zero(std::string_view key) const;  // absent: 0; else in [0, kMaxTime] s
  // A time in [0, kMaxTime] s strictly after the time `after_key` gives (time_or_zero).
  std::optional<double> optional_loss_time(std::string_view key, std::string_view after_key) const;
  std::optional<std::string> optional_string(std::string_view key) const;
  // An id (model/ids.hpp): a non-empty string, or a whole number kept as its decimal text, so
  // that 7 and "7" are one id in every reader.
  std::optional<std::string> optional_id(std::string_view key) const;
  const nlohmann::json& array(std::string_view key, std::size_t max_size) const;
  const nlohmann::json& object(std::string_view key) const;

  std::string path(std::string_view key) const;  // "fires[3].radius"
  [[noreturn]] void fail(std::string_view key, const std::string& what) const;

  static constexpr double kMaxCoordinate = 1e8;  // m: 100 000 km, far past any mission
  static constexpr double kMaxTime = 1e9;        // s: 31 years, far past any mission
  // Speeds, rates, radii, areas and sizes, in SI units. Within these every derived quantity
  // (critical area, deadline, quench time, FER) stays a finite double.
  static constexpr double kMinMagnitude = 1e-12, kMaxMagnitude = 1e12;

 private:
  const nlohmann::json& require(std::string_view key) const;

  const nlohmann::json& object_;
  std::string file_, where_;
};

// The value as it would appear in the file, shortened to keep the error on one line.
inline std::string show(const nlohmann::json& value) { return show_json(value); }

// Limits of every JSON reader (docs/limits.md). The parser is iterative, but dump(), copies and
// comparisons of nlohmann::json recurse, so nesting is capped far above what any garst file needs
// (4 levels); the value count bounds memory (a legitimate 10^6-generation history has 6·10^6).
inline constexpr std::size_t kMaxFileBytes = 256u << 20;  // 256 MiB
inline constexpr int kMaxJsonDepth = 64;
inline constexpr std::size_t kMaxJsonValues = 10'000'000;

// Parse JSON text; InputError naming `file` on bad JSON (truncated, invalid UTF-8, binary), an
// object key given twice (nlohmann would silently keep the last), nesting deeper than
// kMaxJsonDepth or more than kMaxJsonValues values.
nlohmann::json parse_json_text(std::string_view text, const std::string& file);

// The whole of a file that a reader is about to parse, for every reader (JSON, FIRMS CSV): one
// place that refuses a directory, a missing file, and anything larger than `max_bytes` — from
// its size when it has one, else (a pipe, /dev/zero) after reading max_bytes + 1 bytes, so an
// endless device is refused without reading it all. "s.json: is larger than the limit of 256 MiB".
// "-" is stdin, under the same limit.
std::string read_input_file(const std::string& path, std::size_t max_bytes);

// Parse a whole file as JSON; InputError with the file name on a missing file, a file larger
// than kMaxFileBytes, or any error of parse_json_text. "-" is stdin, under the same limit.
nlohmann::json read_json_file(const std::string& path);

// The whole of `in`, or InputError "<file>: is larger than the limit of N MiB" past `max_bytes`
// (read no further: an endless stream is refused, not read to the end).
std::string read_stream_capped(std::istream& in, const std::string& file, std::size_t max_bytes);

}  // namespace garst::io
