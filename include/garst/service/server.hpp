// `garst serve` (docs/service.md): the planning service of a ground station. It keeps missions in
// a database (store.hpp), applies the events posted to them (live_mission.hpp), re-plans each
// mission in the background within its budget, and serves the plans over HTTP/JSON on
// 127.0.0.1. A plan is served only once it is on disk, and reading it never waits for a
// re-plan.
#pragma once

#include <atomic>
#include <cstddef>
#include <functional>
#include <string>

namespace garst::service {

struct ServeOptions {
  std::string db;
  std::string host = "127.0.0.1";
  int port = 8750;  // 0: any free port (the log line says which)
  // The bearer token's file: read when it exists, else created (mode 0600) with a new token.
  // "" = "<db>.token".
  std::string token_file;
  std::size_t max_body_bytes = 32u << 20;  // a request body past it gets 413
  int threads = 8;                         // requests served at once (streams hold one each)
  // A tile server for the live map of GeoJSON missions ({z}/{x}/{y} URL, plot --tiles); "" = the
  // offline basemap only.
  std::string tiles_url;
  std::function<void(const std::string&)> log;  // one line per start, plan and stop
};

// Runs until `stop` is raised (a signal handler's flag), then finishes the request under way,
// stops the planner at its next check and returns. InputError when the database or the token
// file cannot be used, or the port cannot be bound.
void serve(const ServeOptions& options, const std::atomic<bool>& stop);

// The token in `path`, or a new one written there (0600) when there is no such file. InputError
// naming the file when it cannot be read or written, or holds no token.
std::string read_or_create_token(const std::string& path);

}  // namespace garst::service
