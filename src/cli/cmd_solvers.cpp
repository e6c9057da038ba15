#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "garst/solvers/solver.hpp"

namespace garst::cli {
namespace {

void print_text(std::ostream& out) {
  for (const SolverInfo& s : solver_catalogue()) {
    out << s.name << ": " << s.summary << "\n";
    if (s.options.empty()) out << "  (no options)\n";
    for (const OptionInfo& o : s.options) {
      out << "  " << o.name << " = " << o.default_value << "  (" << o.type;
      if (o.type != "boolean")
        out << " in [" << detail::show_value(o.min) << ", " << detail::show_value(o.max) << "]";
      out << ") " << o.help << "\n";
    }
  }
}

nlohmann::json to_json() {
  nlohmann::json doc = nlohmann::json::array();
  for (const SolverInfo& s : solver_catalogue()) {
    nlohmann::json options = nlohmann::json::array();
    for (const OptionInfo& o : s.options)
      options.push_back({{"name", o.name},
                         {"type", o.type},
                         {"min", o.min},
                         {"max", o.max},
                         {"default", o.default_value},
                         {"help", o.help}});
    doc.push_back({{"name", s.name}, {"summary", s.summary}, {"options", options}});
  }
  return doc;
}

}  // namespace

void add_solvers(CLI::App& app) {
  auto json_out = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand(
      "solvers", "List the solvers and the options each takes (--option NAME=VALUE)");
  cmd->add_flag("--json", *json_out, "As JSON");
  cmd->callback([json_out] {
    if (*json_out)
      std::cout << to_json().dump(2) << "\n";
    else
      print_text(std::cout);
  });
}

}  // namespace garst::cli
