// garst: plans routes and schedules for a team of firefighting UAVs.
// Exit status: 0 done (an infeasible mission is a result); otherwise that of the error's kind
// (garst/util/error.hpp, docs/cli.md#exit-status): 2 bad usage or input, 3 a valid instance
// refused, 130 interrupted (docs/cli.md#interrupts), 1 anything else.
#include <cstdio>
#include <exception>
#include <iostream>

#include "commands.hpp"
#include "garst/util/error.hpp"
#include "garst/util/text.hpp"
#include "interrupt.hpp"

int main(int argc, char** argv) {
  CLI::App app{"garst: routes and schedules for a team of firefighting UAVs"};
  garst::cli::add_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    const std::string message = garst::cli::parse_error_message(app, e);
    std::cerr << "error: " << garst::message_line(message) << "\n";
    return 2;
  } catch (const std::exception& e) {
    const garst::ErrorKind kind = garst::error_kind(e);
    // An interrupted command has said so ("interrupted: ...") and written its outputs.
    if (kind != garst::ErrorKind::interrupted)
      std::cerr << "error: " << garst::message_line(e.what()) << "\n";
    return garst::exit_status(kind);
  }
  return 0;
}
