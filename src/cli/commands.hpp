// The command-line front end: one file per subcommand, each adding itself to the app.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

namespace garst::cli {

// Every subcommand and the --version flag (src/cli/app.cpp): the app of main.cpp, and of
// fuzz/fuzz_cli.cpp, which parses fuzzed command lines without running them.
void add_commands(CLI::App& app);
// What main prints after "error: " when the command line does not parse.
std::string parse_error_message(const CLI::App& app, const CLI::ParseError& error);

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
void add_serve(CLI::App& app);

}  // namespace garst::cli
