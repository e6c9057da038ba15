// A killed run never leaves a half-written output (docs/cli.md, issue 6 §3). garst writes every
// output file through io::write_file_atomic: the whole content goes to ".<name>.tmp.<pid>" in
// the same folder, which is then renamed over the target. SIGKILL can interrupt anything, so the
// test kills runs at delays spread over a run's length and checks that the target is either
// absent or byte-identical to the output of an uninterrupted run (the runs are deterministic).
// A leftover temporary file after SIGKILL cannot be avoided (no handler runs) and is accepted
// when it carries the killed process's id (docs/limits.md); after a normal run none may remain.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/run.hpp"

namespace garst::test {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

std::vector<std::string> temporary_files(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp.") != std::string::npos)
      names.push_back(e.path().filename().string());
  return names;
}

// Equal to the uninterrupted run's output, but for the measured "runtime_s" and "timing" of a
// solution.
bool same_output(const std::string& name, const std::string& got, const std::string& reference) {
  if (!name.ends_with(".json")) return got == reference;
  if (!nlohmann::json::accept(got)) return false;
  nlohmann::json a = nlohmann::json::parse(got), b = nlohmann::json::parse(reference);
  for (const char* measured : {"runtime_s", "timing"}) {
    a.erase(measured);
    b.erase(measured);
  }
  return a == b;
}

// Runs `args` once to the end (its output is the reference and its duration sets the delays),
// then kills it with SIGKILL at fractions of that duration.
void kill_at_several_delays(const std::string& name, const std::string& args,
                            const std::vector<std::string>& outputs) {
  const TempDir dir;
  const auto t0 = Clock::now();
  const CliRun full = garst(args, dir);
  const double duration = std::chrono::duration<double>(Clock::now() - t0).count();
  ASSERT_EQ(full.status, 0) << name << ": " << full.err;
  std::vector<std::string> reference;
  for (const auto& out : outputs) {
    ASSERT_TRUE(fs::exists(dir / out)) << out;
    reference.push_back(read_text(dir / out));
    if (out.ends_with(".json")) {
      EXPECT_TRUE(nlohmann::json::accept(reference.back())) << out;
    }
  }
  EXPECT_TRUE(temporary_files(dir).empty()) << name << ": a normal run left a temporary file";

  int complete = 0,
      absent = 0;  // reported, not asserted: which case a delay hits depends on timing
  for (const double fraction : {0.02, 0.1, 0.3, 0.5, 0.7, 0.85, 0.95, 1.0, 1.1}) {
    for (const auto& out : outputs) fs::remove(dir / out);
    Process run(garst_command(args), dir);
    const pid_t pid = run.pid();
    std::this_thread::sleep_for(std::chrono::duration<double>(fraction * duration));
    run.kill();
    run.wait();
    for (std::size_t k = 0; k < outputs.size(); ++k) {
      ++(fs::exists(dir / outputs[k]) ? complete : absent);
      if (fs::exists(dir / outputs[k])) {
        EXPECT_TRUE(same_output(outputs[k], read_text(dir / outputs[k]), reference[k]))
            << name << " killed at " << fraction << ": partial " << outputs[k];
      }
    }
    for (const auto& tmp : temporary_files(dir)) {
      // Only the killed process's own temporary file, named after one of the outputs.
      bool expected = false;
      for (const auto& out : outputs)
        expected = expected || tmp == "." + out + ".tmp." + std::to_string(pid);
      EXPECT_TRUE(expected) << tmp;
      fs::remove(dir / tmp);
    }
  }
  std::cout << name << ": outputs after SIGKILL: " << complete << " complete, " << absent
            << " absent\n";
}

TEST(Kill, MontecarloNeverLeavesAPartialOutput) {
  kill_at_several_delays("montecarlo",
                         "montecarlo --fires 8 --uavs 3 --runs 1000 --solver greedy --threads 1 -q"
                         " --json out.json --csv out.csv",
                         {"out.json", "out.csv"});
}

TEST(Kill, SolveNeverLeavesAPartialOutput) {
  const TempDir dir;
  ASSERT_EQ(garst("generate --fires 400 --uavs 20 --seed 3 -o big.json", dir).status, 0);
  const std::string scenario = (dir / "big.json").string();
  const std::string solve = "solve " + scenario + " --solver greedy -q -o out.json --svg out.svg";
  kill_at_several_delays("solve", solve, {"out.json", "out.svg"});
}

}  // namespace
}  // namespace garst::test
