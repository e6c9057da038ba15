// Solver options on the command line: `--option NAME=VALUE` (repeatable) and `--options FILE`,
// a JSON object keyed by solver name ({"memetic": {"population": 30}, "cbba": {...}}), so that
// one file serves solve, montecarlo and compare alike. The values reach the registry's
// make_solver(), which refuses an option the solver does not take (docs/cli.md#solver-options).
#pragma once

#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "garst/solvers/options.hpp"

namespace garst::cli {

struct SolverOptionArgs {
  std::vector<std::string> assignments;  // "NAME=VALUE" or "SOLVER.NAME=VALUE"
  std::string file;
};

// Adds --option and --options to `cmd`. `prefixed`: names must say their solver (compare).
void add_solver_options(CLI::App& cmd, SolverOptionArgs& args, bool prefixed);

// The options by solver name, the file's first and then --option's over them, for a command
// that runs `solvers`. An unprefixed --option belongs to the only solver of solve and
// montecarlo; an --option for a solver that does not run is refused, while the file's sections
// for other solvers are not used (one file can serve several commands). Checks every value
// against the solver's table; an error names the file or the --option it came from.
std::map<std::string, OptionMap> solver_option_map(const SolverOptionArgs& args,
                                                   const std::vector<std::string>& solvers);

}  // namespace garst::cli
