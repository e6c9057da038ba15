// `garst solve --solver garst|random` end to end: the same seed gives the same solution file but
// for the timing, and the file carries the GA's history and facts.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/run.hpp"

namespace garst::test {
namespace {

namespace fs = std::filesystem;

nlohmann::json read_json(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

class SolveGaSolvers : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(garst("generate --fires 12 --uavs 3 --seed 5 -o s.json", dir_).status, 0);
  }

  nlohmann::json solve(const std::string& solver, const std::string& out) {
    const CliRun r = garst("solve s.json -q --solver " + solver + " --seed 3 -o " + out, dir_);
    EXPECT_EQ(r.status, 0) << r.err;
    nlohmann::json doc = read_json(dir_ / out);
    doc.erase("runtime_s");
    doc.erase("timing");  // measured, like runtime_s
    return doc;
  }

  const TempDir dir_;
};

TEST_F(SolveGaSolvers, GarstIsReproducibleAndWritesItsHistory) {
  const nlohmann::json a = solve("garst", "a.json"), b = solve("garst", "b.json");
  EXPECT_EQ(a, b);
  EXPECT_EQ(a["solver"], "garst");
  ASSERT_TRUE(a.contains("history"));
  EXPECT_EQ(a["history"].size(), 51u);  // generations 0..50
  EXPECT_EQ(a["info"]["iterations"], 50);
  EXPECT_TRUE(a["info"].contains("evaluations"));
}

TEST_F(SolveGaSolvers, RandomIsReproducible) {
  const nlohmann::json a = solve("random", "a.json"), b = solve("random", "b.json");
  EXPECT_EQ(a, b);
  EXPECT_EQ(a["solver"], "random");
  EXPECT_EQ(a["info"]["evaluations"], 4510);
}

}  // namespace
}  // namespace garst::test
