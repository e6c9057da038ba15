// Crews from the command line (docs/model.md#crews): a solution with a fire in two routes is
// evaluated as a crew, a loop of crews is one line and exit 2, and memetic plans crews only when
// asked, leaving the files of plans without crews as they were.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include <nlohmann/json.hpp>

#include "support/run.hpp"

namespace garst::test::crews {  // named: the unity build batches CLI tests together
namespace {

using nlohmann::json;

// Two UAVs 600 m apart; fires "big" (r = 60 m: too large for one UAV, not for two) and "small".
const char* kScenario = R"({
  "speed": 10, "quench_rate": 20, "spread_rate": 0.07,
  "uavs": [{"x": 0, "y": 0, "id": "north"}, {"x": -600, "y": 0, "id": "south"}],
  "fires": [{"x": 200, "y": 0, "radius": 60, "id": "big"},
            {"x": 0, "y": 300, "radius": 5, "id": "small"}]
})";

TEST(CliCrews, EvaluateScoresACrewAndSaysWhoPutEachFireOut) {
  const TempDir dir;
  write_text(dir.path() / "s.json", kScenario);
  write_text(dir.path() / "alone.json", R"({"routes": [[0, 1], []]})");
  write_text(dir.path() / "crew.json", R"({"routes": [[1, 0], [0]]})");
  const CliRun alone = garst("evaluate s.json alone.json --fires", dir.path());
  ASSERT_EQ(alone.status, 0) << alone.err;
  const json a = json::parse(alone.out);
  EXPECT_EQ(a["metrics"]["infeasible"], 1);
  EXPECT_EQ(a["fires"][0]["reason"], "too_large");
  EXPECT_EQ(a["fires"][0]["smallest_team"], 2);

  const CliRun crew = garst("evaluate s.json crew.json --fires --schedule", dir.path());
  ASSERT_EQ(crew.status, 0) << crew.err;
  const json c = json::parse(crew.out);
  EXPECT_EQ(c["metrics"]["infeasible"], 0);
  EXPECT_EQ(c["fires"][0]["crew_ids"], json({"north", "south"}));
  EXPECT_TRUE(c["fires"][0]["served"]);
  // UAV "south" flies 800 m at 10 m/s: it arrives at 80 s and sprays from then.
  EXPECT_NEAR(c["schedule"][2]["arrive_s"].get<double>(), 80, 1e-9);
  EXPECT_NEAR(c["schedule"][2]["start_s"].get<double>(), 80, 1e-9);
  EXPECT_EQ(c["schedule"][2]["end_s"], c["fires"][0]["out_s"]);
}

TEST(CliCrews, CrewsWaitingOnEachOtherAreOneLineAndExitTwo) {
  const TempDir dir;
  write_text(dir.path() / "s.json", R"({
    "speed": 20, "quench_rate": 20, "spread_rate": 0.07,
    "uavs": [{"x": 0, "y": 0}, {"x": 1000, "y": 0}],
    "fires": [{"x": 0, "y": 100, "radius": 50}, {"x": 1000, "y": 100, "radius": 50}]})");
  write_text(dir.path() / "loop.json", R"({"routes": [[0, 1], [1, 0]]})");
  const CliRun r = garst("evaluate s.json loop.json", dir.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err,
            "error: loop.json: routes: the crews wait on each other: uav-1 waits at fire-1 for "
            "uav-0, which waits at fire-0 for uav-1 (each fire too large for the part of its crew "
            "there)\n");
}

TEST(CliCrews, MemeticPlansCrewsWhenAskedAndNeverWorse) {
  const TempDir dir;
  write_text(dir.path() / "s.json", kScenario);
  const CliRun off = garst("solve s.json --solver memetic --seed 3 -o off.json", dir.path());
  const CliRun on =
      garst("solve s.json --solver memetic --seed 3 --option crews=true -o on.json", dir.path());
  ASSERT_EQ(off.status, 0) << off.err;
  ASSERT_EQ(on.status, 0) << on.err;
  const json a = json::parse(read_text(dir.path() / "off.json"));
  const json b = json::parse(read_text(dir.path() / "on.json"));
  EXPECT_EQ(a["metrics"]["infeasible"], 1);  // one UAV per fire cannot take "big"
  EXPECT_FALSE(a.contains("fires"));         // a plan without crews: the file of before
  EXPECT_FALSE(a["schedule"][0].contains("arrive_s"));
  EXPECT_EQ(b["metrics"]["infeasible"], 0);
  EXPECT_EQ(b["fires"][0]["crew"].size(), 2u);
  // The summary names the fire and its crew by the scenario's ids: "big" by "north" and "south".
  const std::size_t crews = on.out.find("crews: big by ");
  ASSERT_NE(crews, std::string::npos) << on.out;
  const std::string line = on.out.substr(crews, on.out.find('\n', crews) - crews);
  EXPECT_TRUE(line == "crews: big by north, south" || line == "crews: big by south, north") << line;
  EXPECT_NE(off.out.find("unserved: 0 out of reach, "), std::string::npos) << off.out;
}

TEST(CliCrews, AMissionPlansCrewsWhenAsked) {
  // The scenario above as a mission: without crews "big" escapes; with them both UAVs spray it,
  // each task its own record, and the state mid-crew says so.
  const TempDir dir;
  write_text(dir.path() / "s.json", kScenario);
  const CliRun off = garst("simulate s.json --solver memetic --seed 3 -o off.json", dir.path());
  const CliRun on = garst(
      "simulate s.json --solver memetic --seed 3 --option crews=true -o on.json "
      "--state-at 100 --state state.json",
      dir.path());
  ASSERT_EQ(off.status, 0) << off.err;
  ASSERT_EQ(on.status, 0) << on.err;
  const json a = json::parse(read_text(dir.path() / "off.json"));
  const json b = json::parse(read_text(dir.path() / "on.json"));
  EXPECT_EQ(a["metrics"]["infeasible"], 1);
  EXPECT_EQ(b["metrics"]["infeasible"], 0);
  int on_big = 0;
  for (const json& t : b["tasks"]) on_big += t["fire"] == 0;
  EXPECT_EQ(on_big, 2);
  const json state = json::parse(read_text(dir.path() / "state.json"));
  EXPECT_EQ(state["crews"], true);
  EXPECT_EQ(state["fires"][0]["status"], "quenching");
  EXPECT_TRUE(state["fires"][0].contains("area_m2"));
  // A state without crews still reads as before: the field is absent.
  const CliRun plain = garst(
      "simulate s.json --solver memetic --seed 3 -o off2.json --state-at 100 "
      "--state plain.json",
      dir.path());
  ASSERT_EQ(plain.status, 0) << plain.err;
  EXPECT_FALSE(json::parse(read_text(dir.path() / "plain.json")).contains("crews"));
}

}  // namespace
}  // namespace garst::test::crews
