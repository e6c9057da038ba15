// The command-line front end: one file per subcommand, each adding itself to the app.
#pragma once

#include <CLI/CLI.hpp>

namespace garst::cli {

void add_generate(CLI::App& app);
void add_solve(CLI::App& app);
void add_evaluate(CLI::App& app);
void add_compare(CLI::App& app);
void add_montecarlo(CLI::App& app);
void add_plot(CLI::App& app);
void add_import_firms(CLI::App& app);
void add_calibrate(CLI::App& app);
void add_solvers(CLI::App& app);
void add_simulate(CLI::App& app);
void add_replan(CLI::App& app);

}  // namespace garst::cli
