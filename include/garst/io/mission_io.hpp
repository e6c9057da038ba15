// Mission files (docs/dynamic.md#files): the executed mission `garst simulate` writes, and the
// mission state `garst replan` reads.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "garst/mission/simulator.hpp"
#include "garst/mission/state.hpp"

namespace garst::io {

struct MissionRecord {
  std::string solver, replan;
  std::uint64_t seed = 0;
  const Scenario* scenario = nullptr;
  const mission::MissionResult* result = nullptr;
};
nlohmann::json mission_to_json(const MissionRecord& record);

// A mission file read back (for `garst plot`; src/io/mission_read.cpp): every field checked, every
// index against `scenario`, and the ids and the number of fires and UAVs compared with its own,
// so that a mission of another scenario is refused. InputError naming file, field and value.
mission::MissionResult parse_mission(const nlohmann::json& doc, const std::string& file,
                                     const Scenario& scenario);
mission::MissionResult read_mission_file(const std::string& path, const Scenario& scenario);

// A state file: {"scenario": {a scenario}, "t_s": t, "uavs": [...], "fires": [...]}.
struct StateFile {
  ScenarioSpec scenario;
  mission::MissionState state;
};
StateFile parse_state(const nlohmann::json& doc, const std::string& file);
StateFile read_state_file(const std::string& path);
nlohmann::json state_to_json(const ScenarioSpec& scenario, const mission::MissionState& state);
// The state file of a mission's snapshot (SimulateOptions::snapshot_at_s), nullopt without one:
// its scenario is what the planner knows then, the mission without the losses to come.
std::optional<StateFile> snapshot_state(const Scenario& mission,
                                        const mission::MissionResult& result);

// The plan made from a state: routes in the mission's indices and ids, and its schedule.
nlohmann::json replan_to_json(const ScenarioSpec& scenario, const mission::ReplanResult& plan,
                              const std::string& solver, std::uint64_t seed);

}  // namespace garst::io
