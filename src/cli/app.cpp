#include "commands.hpp"
#include "garst/util/text.hpp"

namespace garst::cli {

void add_commands(CLI::App& app) {
  app.set_version_flag("--version", std::string("garst ") + GARST_VERSION);
  app.require_subcommand(1);
  add_generate(app);
  add_solve(app);
  add_evaluate(app);
  add_compare(app);
  add_montecarlo(app);
  add_plot(app);
  add_import_firms(app);
  add_calibrate(app);
  add_solvers(app);
  add_simulate(app);
  add_replan(app);
  add_serve(app);
}

std::string parse_error_message(const CLI::App& app, const CLI::ParseError& error) {
  // A first word that is no subcommand is left over, and CLI11 would only say that a
  // subcommand is required: name the word instead.
  const bool unknown_command = app.get_subcommands().empty() && !app.remaining().empty();
  if (!unknown_command) return error.what();
  return in_quotes(app.remaining().front()) + " is not a garst command (garst --help lists them)";
}

}  // namespace garst::cli
