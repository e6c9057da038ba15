// Named solver options. Each solver keeps its settings in a plain parameter struct and
// describes its fields once, in an OptionTable; the registry fills the struct from named values,
// whether they come from the command line, a JSON parameter file or (later) Python, and refuses a
// name the solver does not take. docs/contributing.md#adding-a-solver shows the whole path.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "garst/util/error.hpp"

namespace garst {

// Option values by name, as JSON holds them (numbers and booleans). Ordered, so that the first
// bad name is the same whatever the source.
using OptionMap = std::map<std::string, nlohmann::json>;

// One option, as `garst solvers` lists it.
struct OptionInfo {
  std::string name;
  std::string type;  // "integer", "number" or "boolean"
  double min = 0, max = 0;
  std::string default_value;  // as JSON text, or the words of the help for a derived default
  std::string help;
};

namespace detail {
// Each sets `target` from `value`, or throws InputError naming the solver, option and value.
void set_option(int& target, const nlohmann::json& value, std::string_view solver,
                const OptionInfo& info);
void set_option(std::int64_t& target, const nlohmann::json& value, std::string_view solver,
                const OptionInfo& info);
void set_option(double& target, const nlohmann::json& value, std::string_view solver,
                const OptionInfo& info);
void set_option(bool& target, const nlohmann::json& value, std::string_view solver,
                const OptionInfo& info);
void set_option(std::optional<double>& target, const nlohmann::json& value, std::string_view solver,
                const OptionInfo& info);
std::string type_of(int);
std::string type_of(std::int64_t);
std::string type_of(double);
std::string type_of(bool);
std::string type_of(const std::optional<double>&);
// A value as `garst solvers` shows it (JSON text; "inf" for an infinite number).
std::string show_value(double value);
inline std::string show_value(int value) { return std::to_string(value); }
inline std::string show_value(std::int64_t value) { return std::to_string(value); }
inline std::string show_value(bool value) { return value ? "true" : "false"; }
std::string unknown_option(std::string_view solver, std::string_view name,
                           const std::vector<std::string>& known);
}  // namespace detail

template <class Params>
class OptionTable {
 public:
  using Member = std::variant<int Params::*, std::int64_t Params::*, double Params::*,
                              bool Params::*, std::optional<double> Params::*>;

  // Declares option `name` as the field `member`, accepted in [min, max]. For an optional field
  // `unset_default` says in words what an unset value means (e.g. "kappa").
  OptionTable& add(std::string name, Member member, double min, double max, std::string help,
                   std::string unset_default = "") {
    entries_.push_back(
        {std::move(name), member, min, max, std::move(help), std::move(unset_default)});
    return *this;
  }

  // Every option with its default as `defaults` has it.
  std::vector<OptionInfo> describe(const Params& defaults = {}) const {
    std::vector<OptionInfo> out;
    for (const Entry& e : entries_) out.push_back(info(e, defaults));
    return out;
  }

  // `params` with every option in `values` set; throws InputError at the first name the solver
  // does not take or value out of its range.
  Params fill(std::string_view solver, const OptionMap& values, Params params = {}) const {
    for (const auto& given : values) {  // not a structured binding: clang 14 cannot capture one
      const Entry* e = find(given.first);
      if (!e) throw InputError(detail::unknown_option(solver, given.first, names()));
      const OptionInfo described = info(*e, params);
      const nlohmann::json& value = given.second;
      std::visit([&](auto member) { detail::set_option(params.*member, value, solver, described); },
                 e->member);
    }
    return params;
  }

 private:
  struct Entry {
    std::string name;
    Member member;
    double min, max;
    std::string help, unset_default;
  };

  const Entry* find(std::string_view name) const {
    for (const Entry& e : entries_)
      if (e.name == name) return &e;
    return nullptr;
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const Entry& e : entries_) out.push_back(e.name);
    return out;
  }
  static OptionInfo info(const Entry& e, const Params& defaults) {
    OptionInfo i{e.name, "", e.min, e.max, "", e.help};
    std::visit(
        [&](auto member) {
          const auto& value = defaults.*member;
          i.type = detail::type_of(value);
          if constexpr (std::is_same_v<std::decay_t<decltype(value)>, std::optional<double>>)
            i.default_value = value ? detail::show_value(*value) : e.unset_default;
          else
            i.default_value = detail::show_value(value);
        },
        e.member);
    return i;
  }

  std::vector<Entry> entries_;
};

}  // namespace garst
