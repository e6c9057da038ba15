#include "solver_options.hpp"

#include <algorithm>

#include "garst/io/json_fields.hpp"
#include "garst/solvers/solver.hpp"
#include "garst/util/error.hpp"

namespace garst::cli {
namespace {

using nlohmann::json;

// The value of NAME=VALUE: JSON text (3, 0.5, true), else the text itself as a string, which
// the solver's table then refuses with the value shown.
json parse_value(const std::string& text) {
  json value = json::parse(text, nullptr, /*allow_exceptions=*/false);
  return value.is_discarded() ? json(text) : value;
}

void read_file(const std::string& path, std::map<std::string, OptionMap>& out) {
  const json doc = io::read_json_file(path);
  if (!doc.is_object())
    throw InputError(path + ": must be an object of solver names (got " + io::show(doc) + ")");
  const std::vector<std::string> known = solver_names();
  for (const auto& [solver, values] : doc.items()) {
    if (std::find(known.begin(), known.end(), solver) == known.end())
      throw InputError(path + ": " + io::show(json(solver)) + " is not a solver");
    if (!values.is_object())
      throw InputError(path + ": " + solver + " must be an object of options (got " +
                       io::show(values) + ")");
    for (const auto& [name, value] : values.items()) out[solver][name] = value;
  }
}

}  // namespace

void add_solver_options(CLI::App& cmd, SolverOptionArgs& args, bool prefixed) {
  cmd.add_option("--option", args.assignments,
                 prefixed
                     ? "A solver option, SOLVER.NAME=VALUE (repeatable; `garst solvers` lists them)"
                     : "A solver option, NAME=VALUE (repeatable; `garst solvers` lists them)");
  cmd.add_option("--options", args.file,
                 "JSON file of solver options: {\"SOLVER\": {\"NAME\": VALUE, ...}, ...}");
}

std::map<std::string, OptionMap> solver_option_map(const SolverOptionArgs& args,
                                                   const std::vector<std::string>& solvers) {
  const std::string solver = solvers.size() == 1 ? solvers.front() : "";
  std::map<std::string, OptionMap> out;
  if (!args.file.empty()) {
    read_file(args.file, out);
    try {
      for (const auto& [name, values] : out) make_solver(name, values);
    } catch (const InputError& e) {
      throw InputError(args.file + ": " + e.what());
    }
  }
  for (const std::string& a : args.assignments) {
    const auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("--option must be NAME=VALUE (got " + io::show(json(a)) + ")");
    std::string name = a.substr(0, eq), owner = solver;
    if (const auto dot = name.find('.'); dot != std::string::npos) {
      owner = name.substr(0, dot);
      name = name.substr(dot + 1);
    } else if (solver.empty()) {
      throw InputError("--option must name its solver, SOLVER.NAME=VALUE (got " +
                       io::show(json(a)) + ")");
    }
    if (std::find(solvers.begin(), solvers.end(), owner) == solvers.end())
      throw InputError("--option " + io::show(json(a)) + " is for solver " + io::show(json(owner)) +
                       ", which does not run here");
    out[owner][name] = parse_value(a.substr(eq + 1));
  }
  for (const auto& [name, values] : out) make_solver(name, values);  // checks every value
  return out;
}

}  // namespace garst::cli
