// Runs the garst executable as a user would and captures what it printed.
#pragma once

#include <unistd.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace garst::test {

struct CliRun {
  int status = -1;
  std::string out, err;
};

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_text(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

// A fresh scratch folder per test.
inline std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("garst-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Runs garst in `dir`, capturing its output in files under `dir`.
inline CliRun garst_in(const std::string& args, const std::filesystem::path& dir) {
  const auto out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd = "cd '" + dir.string() + "' && " + std::string(GARST_BINARY) + " " + args + " >'" +
                          out.string() + "' 2>'" + err.string() + "' </dev/null";
  const int raw = std::system(cmd.c_str());
  CliRun r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

// `args` is appended to the garst command line as is (quote paths yourself if needed). Without a
// `dir`, the run gets a private folder of its own: ctest runs tests in parallel, and a shared
// capture file lets one test read another's output.
inline CliRun garst(const std::string& args, const std::filesystem::path& dir = {}) {
  if (!dir.empty()) return garst_in(args, dir);
  static int calls = 0;
  const auto own = scratch("run-" + std::to_string(++calls));
  CliRun r = garst_in(args, own);
  std::filesystem::remove_all(own);
  return r;
}

inline std::string source_path(const std::string& relative) { return std::string(GARST_SOURCE_DIR) + "/" + relative; }

}  // namespace garst::test
