// Ids of UAVs and fires: labels for people and GIS tools, carried from the scenario file to the
// solution, the schedule and the plan, so that a plan can be read without the scenario open.
// garst itself refers to UAVs and fires by position (their index in ScenarioSpec::uavs / fires).
//
// A UAV or fire whose file gives no id has the id of its position: "uav-<k>" / "fire-<k>", k
// counted from 0 within its list. The readers check that ids are unique (docs/limits.md).
#pragma once

#include <cstddef>
#include <string>

#include "garst/model/scenario.hpp"

namespace garst {

inline std::string default_uav_id(std::size_t k) { return "uav-" + std::to_string(k); }
inline std::string default_fire_id(std::size_t k) { return "fire-" + std::to_string(k); }

// Every UAV and fire without an id gets the id of its position.
inline void fill_default_ids(ScenarioSpec& spec) {
  for (std::size_t k = 0; k < spec.uavs.size(); ++k)
    if (spec.uavs[k].id.empty()) spec.uavs[k].id = default_uav_id(k);
  for (std::size_t k = 0; k < spec.fires.size(); ++k)
    if (spec.fires[k].id.empty()) spec.fires[k].id = default_fire_id(k);
}

}  // namespace garst
