#include "garst/solvers/options.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "garst/util/json_text.hpp"

namespace garst::detail {
namespace {

using nlohmann::json;

// "solver "cbba": option "reward" must be a number in [0, 1e+12] (got "x")".
[[noreturn]] void refuse(std::string_view solver, const OptionInfo& info, const json& value) {
  std::string what = info.type == "boolean"   ? "true or false"
                     : info.type == "integer" ? "a whole number"
                                              : "a number";
  if (info.type != "boolean")
    what += " in [" + show_value(info.min) + ", " + show_value(info.max) + "]";
  throw InputError("solver \"" + std::string(solver) + "\": option \"" + info.name + "\" must be " +
                   what + " (got " + show_json(value) + ")");
}

double checked_number(const json& value, std::string_view solver, const OptionInfo& info) {
  if (!value.is_number()) refuse(solver, info, value);
  const double d = value.get<double>();
  if (!std::isfinite(d) || d < info.min || d > info.max) refuse(solver, info, value);
  return d;
}

}  // namespace

void set_option(int& target, const json& value, std::string_view solver, const OptionInfo& info) {
  std::int64_t wide = 0;
  set_option(wide, value, solver, info);
  if (wide < std::numeric_limits<int>::min() || wide > std::numeric_limits<int>::max())
    refuse(solver, info, value);
  target = static_cast<int>(wide);
}

void set_option(std::int64_t& target, const json& value, std::string_view solver,
                const OptionInfo& info) {
  if (!value.is_number_integer()) refuse(solver, info, value);
  checked_number(value, solver, info);
  target = value.get<std::int64_t>();
}

void set_option(double& target, const json& value, std::string_view solver,
                const OptionInfo& info) {
  target = checked_number(value, solver, info);
}

void set_option(bool& target, const json& value, std::string_view solver, const OptionInfo& info) {
  if (!value.is_boolean()) refuse(solver, info, value);
  target = value.get<bool>();
}

void set_option(std::optional<double>& target, const json& value, std::string_view solver,
                const OptionInfo& info) {
  target = checked_number(value, solver, info);
}

std::string type_of(int) { return "integer"; }
std::string type_of(std::int64_t) { return "integer"; }
std::string type_of(double) { return "number"; }
std::string type_of(bool) { return "boolean"; }
std::string type_of(const std::optional<double>&) { return "number"; }

std::string show_value(double value) {
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char text[32];
  std::snprintf(text, sizeof text, "%.15g", value);
  return text;
}

std::string unknown_option(std::string_view solver, std::string_view name,
                           const std::vector<std::string>& known) {
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
  return "solver \"" + std::string(solver) + "\" has no option " +
         show_json(json(std::string(name))) + " (" +
         (known.empty() ? std::string("it takes none") : "it takes " + list) + ")";
}

}  // namespace garst::detail
