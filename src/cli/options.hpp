// Options shared by several subcommands.
#pragma once

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <string>
#include <type_traits>

#include <CLI/CLI.hpp>

#include "garst/options/table.hpp"
#include "garst/schedule/evaluator.hpp"
#include "garst/util/text.hpp"

namespace garst::cli {

namespace detail {

// The shortest of %.15g and %.17g that reads back as `v` (1e-06, not 9.9999999999999995e-07).
inline std::string bound_text(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.15g", v);
  if (std::strtod(text, nullptr) != v) std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}
inline std::string bound_text(std::int64_t v) { return std::to_string(v); }
inline std::string bound_text(std::uint64_t v) { return std::to_string(v); }

// The whole of `text` as an integer of type T, "" if it is one, else why not.
template <class T>
std::string whole_number_error(const std::string& text, T& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec == std::errc::result_out_of_range) return "is not";  // digits, but too many
  return ec == std::errc() && ptr == end ? "" : "needs a whole number";
}

}  // namespace detail

// The check of every numeric option: the whole value is a finite number (a whole number for an
// integer option) in [lo, hi]; otherwise one line that shows the value and the range, which
// CLI11 prefixes with the option's name ("--kappa: \"nan\" is not a finite number in [0, 1e12]").
// CLI::Range is not enough: every comparison with NaN is false, so it lets NaN through, and it
// calls "2.5" for an integer option "not in range".
template <class T>
CLI::Validator finite_range(T lo, T hi) {
  using Bound =
      std::conditional_t<std::is_integral_v<T>,
                         std::conditional_t<std::is_signed_v<T>, std::int64_t, std::uint64_t>,
                         double>;
  const std::string range =
      "[" + detail::bound_text(Bound(lo)) + ", " + detail::bound_text(Bound(hi)) + "]";
  auto check = [lo, hi, range](std::string& input) -> std::string {
    if constexpr (std::is_integral_v<T>) {
      T value{};
      const std::string why = detail::whole_number_error(input, value);
      if (!why.empty() || value < lo || value > hi)
        return in_quotes(input) + " " + (why.empty() ? "is not" : why) + " in " + range;
    } else {
      const auto value = finite_number(input);
      if (!value || *value < lo || *value > hi)
        return in_quotes(input) + " is not a finite number in " + range;
    }
    return "";
  };
  return CLI::Validator(check, "in " + range);
}

// The check of an option whose range is in the table (garst/options/table.hpp).
template <class T>
CLI::Validator finite_range(const options::Range<T>& range) {
  return finite_range(range.lo, range.hi);
}

// A whole number of type T, its range checked elsewhere: "1.5" is refused as no whole number.
template <class T>
CLI::Validator whole_number() {
  auto check = [](std::string& input) -> std::string {
    T value{};
    const std::string why = detail::whole_number_error(input, value);
    return why.empty() ? "" : in_quotes(input) + " " + why;
  };
  return CLI::Validator(check, "");
}

// A seed: a whole number in [0, 2^64 - 1]; CLI11 alone would wrap -1 to 2^64 - 1.
inline CLI::Validator seed_value() {
  return finite_range(std::uint64_t{0}, std::numeric_limits<std::uint64_t>::max());
}

// A choice among the names of `choices` (case ignored), turned into its value. Unlike a bare
// CLI::CheckedTransformer, the help and the error list only the names, in the table's order,
// not CLI11's map of names to enum numbers ({skip->0,visit->1}).
template <class E, std::size_t N>
CLI::Validator one_of(const Choices<E, N>& choices) {
  std::map<std::string, E> by_name;
  std::string names;
  for (const auto& [name, value] : choices) {
    by_name.emplace(name, value);
    names += (names.empty() ? "" : ", ") + std::string(name);
  }
  const CLI::Validator lookup = CLI::CheckedTransformer(by_name, CLI::ignore_case);
  auto pick = [lookup, names](std::string& input) -> std::string {
    std::string value = input;
    if (!lookup(value).empty()) return in_quotes(input) + " is not one of " + names;
    input = value;
    return "";
  };
  return CLI::Validator(pick, "{" + names + "}");
}

inline void add_evaluation_options(CLI::App& cmd, EvaluationOptions& e) {
  cmd.add_option("--policy", e.policy,
                 "What a UAV does with a task it reaches too late: skip (default) or visit")
      ->transform(one_of(kInfeasiblePolicies));
  cmd.add_option("--kappa", e.kappa, "Penalty per infeasible task in J, s")
      ->capture_default_str()
      ->check(finite_range(options::kKappa));
}

// --width and --height of generated scenarios.
inline void add_area_options(CLI::App& cmd, double& width, double& height) {
  cmd.add_option("--width", width, "Area width, m")
      ->capture_default_str()
      ->check(finite_range(options::kAreaSide));
  cmd.add_option("--height", height, "Area height, m")
      ->capture_default_str()
      ->check(finite_range(options::kAreaSide));
}

// --evaluation-limit N: a solver's budget in plans scored (SolveOptions::evaluation_limit).
inline void add_evaluation_limit_option(CLI::App& cmd, std::int64_t& limit) {
  cmd.add_option("--evaluation-limit", limit,
                 "Stop after about this many plans scored (0 = none); unlike the clock, the "
                 "same on every machine")
      ->check(finite_range(options::kEvaluationLimit));
}

}  // namespace garst::cli
