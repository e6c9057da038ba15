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

// A mission file (it has "tasks" and "flights") is drawn as the executed mission.
class MissionPlotCli : public PlotCli {
 protected:
  void SetUp() override {
    write(
        "d.json",
        R"({"name": "dyn", "speed": 20, "quench_rate": 20, "spread_rate": 0.07, "uavs": [{"x": 0, "y": 0}, {"x": 0, "y": 300, "lost_s": 30}],
      "fires": [{"x": 100, "y": 0, "radius": 10}, {"x": 200, "y": 0, "radius": 10},
                {"x": 100, "y": 200, "radius": 8, "appears_s": 40}]})");
    const CliRun r = garst("simulate d.json --solver greedy -o m.json", dir_);
    ASSERT_EQ(r.status, 0) << r.err;
  }
};

TEST_F(MissionPlotCli, DrawsTheMissionMapAndSchedule) {
  for (const std::string view : {"map", "gantt", "areas"}) {
    const CliRun r = garst("plot d.json m.json -o " + view + ".svg --view " + view, dir_);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(read(view + ".svg").find("</svg>"), std::string::npos) << view;
  }
  EXPECT_NE(read("map.svg").find("dyn: mission map"), std::string::npos);
  EXPECT_NE(read("map.svg").find("class=\"leg"), std::string::npos);
  EXPECT_NE(read("gantt.svg").find("dyn: mission schedule"), std::string::npos);
  EXPECT_NE(read("gantt.svg").find("class=\"replan-line\""), std::string::npos);
}

TEST_F(MissionPlotCli, ConvergenceOfAMissionIsExitTwoWithOneLine) {
  const CliRun r = garst("plot d.json m.json -o c.svg --view convergence", dir_);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            "error: m.json: is a mission file (it has \"tasks\" or \"flights\"); draw it with "
            "--view map, gantt or areas\n");
  EXPECT_FALSE(fs::exists(dir_ / "c.svg"));
}

TEST_F(MissionPlotCli, FireIndexOutOfRangeIsExitTwoWithOneLine) {
  std::string text = read("m.json");
  const std::string key = "\"fire\": ";
  const auto at = text.find(key);  // the first record naming a fire index
  ASSERT_NE(at, std::string::npos) << text.substr(0, 300);
  const auto end = text.find_first_of(",\n}", at + key.size());
  text.replace(at + key.size(), end - at - key.size(), "9");
  write("bad.json", text);
  const CliRun r = garst("plot d.json bad.json -o m.svg", dir_);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("bad.json: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("must be a fire index in [0, 3) (got 9)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "m.svg"));
}

}  // namespace
}  // namespace garst::test
