// Mission files read back: what mission_to_json writes, parse_mission returns record for record
// (a hand-written mission with every kind of record, and one the simulator ran); bad records and
// missions of another scenario are refused with one line naming the file, the field and the value.
#include <gtest/gtest.h>

#include <string>
#include <tuple>
#include <vector>

#include "garst/io/mission_io.hpp"
#include "garst/util/error.hpp"
#include "support/sample_mission.hpp"

namespace garst::io {
namespace {

using nlohmann::json;
using namespace garst::mission;

// Every field of a record, to compare records whole (gtest prints both on a difference).
auto fields(const ExecutedTask& t) {
  return std::tuple(t.uav, t.fire, t.start_s, t.start_area_m2, t.quench_s, t.end_s, t.completed);
}
auto fields(const Flight& f) {
  return std::tuple(f.uav, f.fire, f.depart_s, f.arrive_s, f.from, f.to, f.diverted, f.lost);
}
auto fields(const Replan& r) {
  return std::tuple(r.t_s, r.trigger, r.known_fires, r.planned_fires, r.cpu_s, r.budget_cut);
}
auto fields(const Metrics& m) {
  return std::tuple(m.success, m.infeasible, m.total_quench_time_s, m.completion_time_s, m.mean_fer,
                    m.J);
}

template <class Record>
void expect_same(const std::vector<Record>& a, const std::vector<Record>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(fields(a[k]), fields(b[k])) << k;
}

void expect_same(const MissionResult& a, const MissionResult& b) {
  expect_same(a.tasks, b.tasks);
  expect_same(a.flights, b.flights);
  expect_same(a.replans, b.replans);
  EXPECT_EQ(a.final_status, b.final_status);
  EXPECT_EQ(fields(a.metrics), fields(b.metrics));
  ASSERT_EQ(a.clairvoyant.has_value(), b.clairvoyant.has_value());
  if (a.clairvoyant) {
    EXPECT_EQ(fields(*a.clairvoyant), fields(*b.clairvoyant));
  }
}

json write(const Scenario& s, const MissionResult& m) {
  return mission_to_json({"memetic", "reoptimise", 7, &s, &m});
}

// The error parse_mission gives for `doc`, or "no error".
std::string message(const json& doc, const Scenario& s) {
  try {
    parse_mission(doc, "m.json", s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(MissionRead, RoundTripsAHandWrittenMission) {
  const Scenario s(test::sample_mission_spec());
  const MissionResult m = test::sample_mission();
  const json doc = write(s, m);
  expect_same(parse_mission(doc, "m.json", s), m);
  // Through text too, as garst plot reads it.
  expect_same(parse_mission(json::parse(doc.dump(2)), "m.json", s), m);
  MissionResult without = m;
  without.clairvoyant.reset();
  expect_same(parse_mission(write(s, without), "m.json", s), without);
}

TEST(MissionRead, RoundTripsASimulatedMission) {
  ScenarioSpec spec = test::sample_mission_spec();
  spec.fires[2].id = "";
  const Scenario s(spec);
  Rng rng(3);
  SimulateOptions options;
  options.solver = "greedy";
  const MissionResult m = simulate(s, rng, options);
  ASSERT_FALSE(m.tasks.empty());
  ASSERT_GE(m.replans.size(), 2u);  // the start, and fire 2 reported at 120 s
  expect_same(parse_mission(json::parse(write(s, m).dump()), "m.json", s), m);
}

TEST(MissionRead, RefusesBadRecordsWithOneLine) {
  const Scenario s(test::sample_mission_spec());
  const json good = write(s, test::sample_mission());
  auto with = [&](const json::json_pointer& at, const json& value) {
    json doc = good;
    doc[at] = value;
    return message(doc, s);
  };
  EXPECT_EQ(with("/tasks/0/fire"_json_pointer, 7),
            "m.json: tasks[0].fire must be a fire index in [0, 3) (got 7)");
  EXPECT_EQ(with("/flights/1/uav"_json_pointer, -1),
            "m.json: flights[1].uav must be a UAV index in [0, 3) (got -1)");
  EXPECT_EQ(with("/flights/1/diverted"_json_pointer, "yes"),
            "m.json: flights[1].diverted must be true or false (got \"yes\")");
  EXPECT_EQ(with("/flights/0/to"_json_pointer, json::array({1})),
            "m.json: flights[0].to must be a point [x, y] (got [1])");
  EXPECT_EQ(with("/tasks/1/end_s"_json_pointer, 100),
            "m.json: tasks[1].end_s must not be before start_s = 135.2 (got 100)");
  EXPECT_EQ(with("/replans/1/t_s"_json_pointer, -5),
            "m.json: replans[1].t_s must be a time in [0, 1e9] s (got -5)");
  EXPECT_EQ(with("/fire_status/2"_json_pointer, "gone"),
            "m.json: fire_status[2] must be one of unknown, burning, quenching, out, escaped "
            "(got \"gone\")");
  EXPECT_EQ(with("/metrics/infeasible"_json_pointer, 4),
            "m.json: metrics.infeasible must be at most the scenario's 3 fires (got 4)");
  // The unserved priority is at most the scenario's total (3 fires of priority 1).
  EXPECT_EQ(with("/metrics/unserved_priority"_json_pointer, 4),
            "m.json: metrics.unserved_priority must be in [0, 3] (got 4)");
  json doc = good;
  doc["tasks"][0]["colour"] = "red";
  EXPECT_EQ(message(doc, s), "m.json: tasks[0].colour is not a known field");
  doc = good;
  doc.erase("replans");
  EXPECT_EQ(message(doc, s), "m.json: replans is missing");
}

TEST(MissionRead, RefusesAMissionOfAnotherScenario) {
  const Scenario s(test::sample_mission_spec());
  const json doc = write(s, test::sample_mission());
  ScenarioSpec renamed = test::sample_mission_spec();
  renamed.fires[2].id = "other";
  EXPECT_EQ(message(doc, Scenario(renamed)),
            "m.json: tasks[1].fire_id must be \"other\", the scenario's id at that index (got "
            "\"<&>x\"): is this mission of another scenario?");
  ScenarioSpec more = test::sample_mission_spec();
  more.fires.push_back(more.fires[0]);
  more.fires.back().id = "fire-3";
  EXPECT_EQ(message(doc, Scenario(more)),
            "m.json: fire_status must have one entry per fire of the scenario, 4 (got 3)");
  ScenarioSpec fewer = test::sample_mission_spec();
  fewer.uavs.pop_back();
  const std::string err = message(doc, Scenario(fewer));
  EXPECT_EQ(err.rfind("m.json: ", 0), 0u) << err;
  EXPECT_EQ(err.find('\n'), std::string::npos) << err;
}

}  // namespace
}  // namespace garst::io
