// `garst plot` end to end: each view writes an SVG; a bad solution or history is refused with
// exit status 2, one line on stderr naming the file and the field, and no output file.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "support/run.hpp"

namespace garst::test {
namespace {

namespace fs = std::filesystem;

class PlotCli : public ::testing::Test {
 protected:
  void SetUp() override {
    write("s.json", R"({"name": "cli", "speed": 20, "quench_rate": 20, "spread_rate": 0.07,
      "uavs": [{"x": 0, "y": 0}], "fires": [{"x": 100, "y": 0, "radius": 10}, {"x": 200, "y": 0, "radius": 10}]})");
  }

  void write(const std::string& name, const std::string& text) const { dir_.write(name, text); }
  std::string path(const std::string& name) const { return dir_.file(name); }
  std::string read(const std::string& name) const { return read_text(dir_ / name); }

  const TempDir dir_;
};

TEST_F(PlotCli, DrawsEveryView) {
  write("sol.json",
        R"({"routes": [[0, 1]], "history": [{"generation": 0, "best_J": 100, "mean_J": 150}]})");
  for (const std::string view : {"map", "gantt", "convergence", "areas"}) {
    const CliRun r = garst("plot s.json sol.json -o " + view + ".svg --view " + view, dir_);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(read(view + ".svg").find("</svg>"), std::string::npos) << view;
  }
  EXPECT_NE(read("map.svg").find("cli: route map"), std::string::npos);
}

TEST_F(PlotCli, BadHistoryIsExitTwoWithOneLine) {
  write(
      "sol.json",
      R"({"routes": [[0, 1]], "history": [{"generation": 0, "best_J": 1, "mean_J": 2}, {"generation": 1, "best_J": null, "mean_J": 2}]})");
  const CliRun r = garst("plot " + path("s.json") + " " + path("sol.json") + " -o " +
                         path("c.svg") + " --view convergence");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            "error: " + path("sol.json") + ": history[1].best_J must be a number (got null)\n");
  EXPECT_FALSE(fs::exists(dir_ / "c.svg"));
}

TEST_F(PlotCli, BadRoutesAreExitTwoWithOneLine) {
  write("sol.json", R"({"routes": [[0, 7]]})");
  const CliRun r =
      garst("plot " + path("s.json") + " " + path("sol.json") + " -o " + path("m.svg"));
  EXPECT_EQ(r.status, 2);
  const std::string& err = r.err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find("sol.json: routes[0][1] must be a fire index in [0, 2) (got 7)"),
            std::string::npos)
      << err;
  EXPECT_FALSE(fs::exists(dir_ / "m.svg"));
}

TEST_F(PlotCli, SolveWritesTheRouteMap) {
  const CliRun r = garst("solve s.json --solver greedy -q -o sol.json --svg r.svg", dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(read("r.svg").find("class=\"uav-path\""), std::string::npos);
}

}  // namespace
}  // namespace garst::test
