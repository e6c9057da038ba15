// `garst serve`: the planning service of a ground station (docs/service.md).
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "garst/service/server.hpp"
#include "interrupt.hpp"

namespace garst::cli {

void add_serve(CLI::App& app) {
  struct Args {
    service::ServeOptions options;
    bool quiet = false;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "serve", "Run the planning service: missions, events and plans over HTTP (docs/service.md)");
  cmd->add_option("--db", args->options.db, "Mission database (SQLite; created if absent)")
      ->required();
  cmd->add_option("--port", args->options.port, "Port to listen on (0: any free port)")
      ->capture_default_str()
      ->check(CLI::Range(0, 65535));
  cmd->add_option("--host", args->options.host,
                  "Address to listen on (the default serves this machine only)")
      ->capture_default_str();
  cmd->add_option("--token-file", args->options.token_file,
                  "Bearer token file: read, or created (mode 0600) with a new token "
                  "(default: DB.token)");
  cmd->add_option("--threads", args->options.threads,
                  "Requests served at once (each open stream holds one)")
      ->capture_default_str()
      ->check(CLI::Range(2, 256));
  cmd->add_option("--tiles", args->options.tiles_url,
                  "Live map of GeoJSON missions: a tile server URL with {z}/{x}/{y} (fetched when "
                  "the page is viewed; local servers too), as plot --tiles");
  cmd->add_flag("-q,--quiet", args->quiet, "No log lines");
  cmd->callback([args] {
    if (!args->quiet)
      args->options.log = [](const std::string& line) {
        std::cerr << "serve: " << line << std::endl;
      };
    const std::atomic<bool>* stop = catch_interrupts();
    service::serve(args->options, *stop);
  });
}

}  // namespace garst::cli
