// The one way tests start a program, the garst binary above all: through /bin/sh, so that a test
// writes a command line as a user types it (quotes and $(...) included), in a folder of the
// test's choice, with stdin empty and stdout and stderr captured in a private temporary folder
// of the run's own (ctest runs tests in parallel: a shared capture file would let one test read
// another's output, and the test's own folder holds only what the program wrote).
#pragma once

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <signal.h>
#include <stdexcept>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <spawn.h>

#include "support/temp_dir.hpp"

extern char** environ;

namespace garst::test {

struct CliRun {
  int status = -1;  // the exit status; 128 + the signal's number when a signal ended the run
  std::string out, err;
  long max_rss_kb = 0;  // the process's peak resident memory (wait4's ru_maxrss)
};

// `text` as one shell word: single-quoted, so that nothing in it is expanded.
inline std::string shell_quoted(const std::string& text) {
  std::string word = "'";
  for (const char c : text) word += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return word + "'";
}

// A started command. A process that nobody waited for is killed and reaped with its owner, so a
// failed test leaves none behind.
class Process {
 public:
  // Runs `command`, a simple command (one program and its arguments), with /bin/sh in `cwd`.
  Process(const std::string& command, const std::filesystem::path& cwd) {
    const std::string line = "cd " + shell_quoted(cwd.string()) + " && " + command + " >" +
                             shell_quoted(capture_.file("stdout")) + " 2>" +
                             shell_quoted(capture_.file("stderr")) + " </dev/null";
    const char* argv[] = {"sh", "-c", line.c_str(), nullptr};
    const int error =
        ::posix_spawn(&pid_, "/bin/sh", nullptr, nullptr, const_cast<char* const*>(argv), environ);
    if (error != 0)
      throw std::runtime_error(std::string("cannot start /bin/sh: ") + std::strerror(error));
  }
  ~Process() {
    if (pid_ <= 0) return;
    kill();
    reap();
  }
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  pid_t pid() const { return pid_; }
  void kill() const {
    if (pid_ > 0) ::kill(pid_, SIGKILL);  // never kill(-1): that would signal every process
  }
  // Waits for the end of the run and returns its status and what it printed.
  CliRun wait() {
    CliRun r;
    rusage usage{};
    const int raw = reap(&usage);
    r.max_rss_kb = usage.ru_maxrss;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
    r.out = read_text(capture_ / "stdout");
    r.err = read_text(capture_ / "stderr");
    return r;
  }

 private:
  int reap(rusage* usage = nullptr) {
    int raw = 0;
    // Once only: waitpid(-1) would take any child.
    if (pid_ <= 0) throw std::logic_error("a Process is waited for once");
    while (::wait4(pid_, &raw, 0, usage) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    return raw;
  }

  TempDir capture_;  // declared first: it outlives the process
  pid_t pid_ = -1;
};

// Runs `command` (see Process) in `cwd` to its end; without a `cwd`, in a private folder.
inline CliRun run(const std::string& command, const std::filesystem::path& cwd) {
  return Process(command, cwd).wait();
}
inline CliRun run(const std::string& command) {
  const TempDir own;
  return run(command, own);
}

inline bool on_path(const std::string& program) { return run("command -v " + program).status == 0; }

// `args` is appended to the garst command line as is (quote what needs it). The shell execs
// garst, so a Process's pid is garst's own.
inline std::string garst_command(const std::string& args) {
  return "exec " + shell_quoted(GARST_BINARY) + " " + args;
}
inline CliRun garst(const std::string& args, const std::filesystem::path& cwd) {
  return run(garst_command(args), cwd);
}
inline CliRun garst(const std::string& args) { return run(garst_command(args)); }

inline std::string source_path(const std::string& relative) {
  return std::string(GARST_SOURCE_DIR) + "/" + relative;
}

}  // namespace garst::test
