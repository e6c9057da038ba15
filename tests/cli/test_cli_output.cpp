// The command line's files (docs/cli.md#atomic-output, #standard-streams): "-" for stdin and
// stdout, outputs that must not destroy what they point at, bad outputs refused with exit 2
// before any work, all-or-none outputs, and the KML plan read by GDAL.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <string>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "support/run.hpp"

namespace garst {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::garst;
using test::shell_quoted;
using test::TempDir;

const char* const kScenario =
    R"({"name": "three", "speed": 20, "quench_rate": 20, "spread_rate": 0.07,
        "uavs": [{"x": 0, "y": 0, "id": "north"}, {"x": 300, "y": 0}],
        "fires": [{"x": 100, "y": 50, "radius": 8, "id": "A"}, {"x": 250, "y": -80, "radius": 6},
                  {"x": 400, "y": 200, "radius": 10, "id": 7}]})";

const char* const kGeoScenario =
    R"({"type": "FeatureCollection", "features": [
      {"type": "Feature", "geometry": {"type": "Point", "coordinates": [-122.50, 38.50]},
       "properties": {"role": "uav", "id": "base"}},
      {"type": "Feature", "geometry": {"type": "Point", "coordinates": [-122.46, 38.52]},
       "properties": {"role": "fire", "radius": 6, "id": "glass"}},
      {"type": "Feature", "geometry": {"type": "Point", "coordinates": [-122.52, 38.47]},
       "properties": {"role": "fire", "radius": 5, "id": "oak"}},
      {"type": "Feature", "geometry": null,
       "properties": {"role": "mission", "name": "two", "speed": 20, "quench_rate": 20,
                      "spread_rate": 0.07}}]})";

// `command` (a garst command line) run with stdin from `file`.
test::CliRun with_stdin(const std::string& command, const std::string& file, const fs::path& cwd) {
  return test::run(
      "sh -c " + shell_quoted(test::garst_command(command) + " < " + shell_quoted(file)), cwd);
}

TEST(CliStdio, SolveReadsStdinAndWritesStdout) {
  TempDir dir;
  const std::string scenario = dir.write("s.json", kScenario);
  const auto r = with_stdin("solve - -o - --solver greedy", scenario, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const json solution = json::parse(r.out);  // stdout is the solution alone
  EXPECT_EQ(solution["routes"].size(), 2u);
  EXPECT_NE(r.err.find("solver greedy"), std::string::npos) << r.err;  // the summary: stderr
  EXPECT_NE(r.err.find("solution written to stdout"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "-"));
  // A GeoJSON scenario on stdin is told by its content, and its plan can go to stdout.
  const std::string geo = dir.write("g.geojson", kGeoScenario);
  const auto g = with_stdin("solve - -o s.json --geojson - --solver greedy -q", geo, dir);
  ASSERT_EQ(g.status, 0) << g.err;
  EXPECT_EQ(json::parse(g.out)["type"], "FeatureCollection");
  EXPECT_TRUE(fs::exists(dir / "s.json"));
}

TEST(CliStdio, OtherCommandsTakeDashToo) {
  TempDir dir;
  const auto generated = garst("generate --fires 3 --uavs 2 -o -", dir);
  ASSERT_EQ(generated.status, 0) << generated.err;
  EXPECT_EQ(json::parse(generated.out)["fires"].size(), 3u);
  const std::string scenario = dir.write("s.json", kScenario);
  const std::string plan = dir.write("plan.json", R"({"routes": [[0, 1], [2]]})");
  const auto evaluated = with_stdin("evaluate - plan.json", scenario, dir);
  ASSERT_EQ(evaluated.status, 0) << evaluated.err;
  EXPECT_EQ(json::parse(evaluated.out)["infeasible"].is_number(), true);
  const auto plotted = garst("plot s.json plan.json -o -", dir);
  ASSERT_EQ(plotted.status, 0) << plotted.err;
  EXPECT_EQ(plotted.out.rfind("<?xml", 0), 0u) << plotted.out.substr(0, 80);
  EXPECT_FALSE(fs::exists(dir / "-"));
}

TEST(CliStdio, AtMostOneOutputAndOneInputIsDash) {
  TempDir dir;
  dir.write("s.json", kScenario);
  const auto two_out = garst("solve s.json -o - --svg - --solver greedy", dir);
  EXPECT_EQ(two_out.status, 2);
  EXPECT_EQ(two_out.err, "error: - (stdout) is given for 2 outputs; at most one may be -\n");
  const auto two_in = garst("evaluate - -", dir);
  EXPECT_EQ(two_in.status, 2);
  EXPECT_EQ(two_in.err, "error: - (stdin) is given for 2 inputs; at most one may be -\n");
}

// Issue 12: as root, `-o /dev/stdout` renamed the temporary file over the /dev/stdout link and
// printed nothing. Through a link of the test's own (so that a regression cannot break the
// machine's /dev/stdout): the solution reaches stdout and the link is still there.
TEST(CliOutput, ALinkToStdoutIsWrittenThrough) {
  TempDir dir;
  dir.write("s.json", kScenario);
  fs::create_symlink("/dev/stdout", dir / "out");
  const auto r = garst("solve s.json -o out --solver greedy -q", dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["solver"], "greedy");
  EXPECT_TRUE(fs::is_symlink(dir / "out"));
}

// Each bad output: exit 2 with one line naming it, before any work. "Before": the scenario does
// not exist, so a command that read its input first would report that instead.
TEST(CliOutput, BadOutputsExitTwoBeforeAnyWork) {
  TempDir dir;
  const std::string scenario = dir.write("s.json", kScenario);
  fs::create_directory(dir / "folder");
  const std::string too_long(300, 'x');
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {"missing.json -o folder", "error: cannot write folder: is a directory\n"},
      {"missing.json -o none/s.json",
       "error: cannot write none/s.json: folder none does not exist\n"},
      {"missing.json -o " + too_long, "error: cannot write " + too_long + ": File name too long\n"},
      {"missing.json -o ok.json --svg folder", "error: cannot write folder: is a directory\n"},
      {"s.json -o s.json",
       "error: cannot write s.json: it is also an input (s.json); write to another file\n"},
      {"s.json -o ok.json --initial ok.json",
       "error: cannot write ok.json: it is also an input (ok.json); write to another file\n"},
  };
  for (const Case& c : cases) {
    const auto r = garst("solve " + c.args + " --solver greedy", dir);
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_EQ(r.err, c.message) << c.args;
    EXPECT_EQ(r.out, "") << c.args;
    EXPECT_FALSE(fs::exists(dir / "ok.json")) << c.args;
  }
  EXPECT_EQ(test::read_text(scenario), kScenario);  // the input is untouched
  // The other commands use the same check.
  for (const std::string& args :
       {std::string("generate --fires 2 --uavs 1 -o folder"),
        std::string("plot s.json s.json -o s.json"),
        std::string("compare --fires 2 --uavs 1 --instances 1 --json ok.json --csv folder"),
        std::string("montecarlo --fires 2 --uavs 1 --runs 1 --csv none/x.csv")}) {
    const auto r = garst(args, dir);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("error: cannot write ", 0), 0u) << args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(dir / "ok.json")) << args;
  }
}

TEST(CliOutput, AReadOnlyFolderExitsTwo) {
  TempDir dir;
  fs::permissions(dir.path(), fs::perms(0755));  // an unprivileged user may look in
  dir.write("s.json", kScenario);
  fs::permissions(dir / "s.json", fs::perms(0644));
  fs::create_directory(dir / "ro");
  fs::permissions(dir / "ro", fs::perms(0555));
  // Root writes into any folder: run garst as nobody to see the refusal it is meant to give.
  std::string prefix;
  if (::geteuid() == 0) {
    if (!test::on_path("setpriv")) GTEST_SKIP() << "running as root without setpriv (util-linux)";
    prefix = "setpriv --reuid=65534 --regid=65534 --clear-groups ";
  }
  const auto r = test::run(prefix + test::shell_quoted(GARST_BINARY) +
                               " solve s.json -o ro/s.json --solver greedy",
                           dir);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err,
            "error: cannot write ro/s.json: folder ro is not writable (Permission denied)\n");
  fs::permissions(dir / "ro", fs::perms(0755));
}

TEST(CliOutput, ALegal254ByteNameWorks) {
  TempDir dir;
  dir.write("s.json", kScenario);
  const long limit = ::pathconf(dir.path().c_str(), _PC_NAME_MAX);
  const std::string name(static_cast<std::size_t>(limit) - 1, 'n');
  const auto r = garst("solve s.json -q --solver greedy -o " + name, dir);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(json::parse(test::read_text(dir / name))["solver"], "greedy");
}

TEST(CliOutput, WhenTheSecondOutputFailsTheFirstIsNotLeft) {
  TempDir dir;
  dir.write("s.json", kScenario);
  // Found up front: exit 2.
  const auto early = garst("solve s.json --solver greedy -q -o out.json --svg none/map.svg", dir);
  EXPECT_EQ(early.status, 2) << early.err;
  EXPECT_FALSE(fs::exists(dir / "out.json"));
  // Found while writing (a full device takes no byte): exit 1, the system's reason, and still
  // no first output.
  fs::create_symlink("/dev/full", dir / "full.svg");
  const auto late = garst("solve s.json --solver greedy -q -o out.json --svg full.svg", dir);
  EXPECT_EQ(late.status, 1) << late.err;
  EXPECT_EQ(late.err, std::string("error: cannot write full.svg: ") + std::strerror(ENOSPC) + "\n");
  EXPECT_FALSE(fs::exists(dir / "out.json"));
}

TEST(CliKml, OgrinfoReadsNamedPlacemarksForFiresAndRoutes) {
  if (!test::on_path("ogrinfo")) GTEST_SKIP() << "ogrinfo (gdal-bin) is not installed";
  TempDir dir;
  dir.write("g.geojson", kGeoScenario);
  const auto solved = garst("solve g.geojson --solver greedy -q -o s.json --kml plan.kml", dir);
  ASSERT_EQ(solved.status, 0) << solved.err;
  const auto summary = test::run("ogrinfo -ro -so plan.kml", dir);
  ASSERT_EQ(summary.status, 0) << summary.err;
  for (const char* layer : {"routes", "fires", "mission"})
    EXPECT_NE(summary.out.find(layer), std::string::npos) << layer << "\n" << summary.out;
  const auto fires = test::run("ogrinfo -ro -al -q plan.kml fires", dir);
  ASSERT_EQ(fires.status, 0) << fires.err;
  for (const char* name : {"Name (String) = glass", "Name (String) = oak", "status (String) = "})
    EXPECT_NE(fires.out.find(name), std::string::npos) << name << "\n" << fires.out;
  EXPECT_NE(fires.out.find("POINT (-122.46 38.52"), std::string::npos) << fires.out;
  const auto routes = test::run("ogrinfo -ro -al -q plan.kml routes", dir);
  EXPECT_NE(routes.out.find("Name (String) = base"), std::string::npos) << routes.out;
  EXPECT_NE(routes.out.find("uav (String) = base"), std::string::npos) << routes.out;
}

}  // namespace
}  // namespace garst
