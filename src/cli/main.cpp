// garst: plans routes and schedules for a team of firefighting UAVs.
// Exit status: 0 done (an infeasible mission is a result), 2 bad usage or input, 130 interrupted
// (docs/cli.md#interrupts), 1 anything else.
#include <cstdio>
#include <exception>
#include <iostream>

#include "commands.hpp"
#include "garst/util/error.hpp"
#include "garst/util/text.hpp"
#include "interrupt.hpp"

int main(int argc, char** argv) {
  CLI::App app{"garst: routes and schedules for a team of firefighting UAVs"};
  app.set_version_flag("--version", std::string("garst ") + GARST_VERSION);
  app.require_subcommand(1);
  garst::cli::add_generate(app);
  garst::cli::add_solve(app);
  garst::cli::add_evaluate(app);
  garst::cli::add_compare(app);
  garst::cli::add_montecarlo(app);
  garst::cli::add_plot(app);
  garst::cli::add_import_firms(app);
  garst::cli::add_calibrate(app);
  garst::cli::add_solvers(app);
  garst::cli::add_simulate(app);
  garst::cli::add_replan(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // A first word that is no subcommand is left over, and CLI11 would only say that a
    // subcommand is required: name the word instead.
    const bool unknown_command = app.get_subcommands().empty() && !app.remaining().empty();
    const std::string message = unknown_command ? garst::in_quotes(app.remaining().front()) +
                                                      " is not a garst command (garst --help "
                                                      "lists them)"
                                                : std::string(e.what());
    std::cerr << "error: " << garst::one_line(message) << "\n";
    return 2;
  } catch (const garst::cli::Interrupted&) {
    return 130;
  } catch (const garst::InputError& e) {
    std::cerr << "error: " << garst::one_line(e.what()) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "error: " << garst::one_line(e.what()) << "\n";
    return 1;
  }
  return 0;
}
