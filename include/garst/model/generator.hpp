// The paper's random scenarios (Section V): a width × height area (1 km × 1 km), fire centres
// uniform in it, initial radii uniform in [radius_min, radius_max] (5–15 m), UAV starts uniform,
// v = 20 m/s, φq = 20 m²/s, φs = 0.07 m/s: the mission defaults of scenario.hpp.
#pragma once

#include "garst/model/scenario.hpp"
#include "garst/util/random.hpp"

namespace garst {

struct GeneratorOptions {
  int fires = 15, uavs = 5;
  double width = 1000, height = 1000;
  double radius_min = 5, radius_max = 15;
  double speed = kDefaultSpeed, quench_rate = kDefaultQuenchRate, spread_rate = kDefaultSpreadRate;
};

// Draw order (part of the format's meaning, keep it): all fires (x, y, radius), then all UAVs (x,
// y).
ScenarioSpec generate_scenario(const GeneratorOptions& options, Rng& rng);

// The paper's Monte-Carlo protocol (Section V): the fire locations of `base` kept, new initial
// radii and new UAV starts drawn (order: all radii, then all UAVs (x, y)).
ScenarioSpec redraw_radii_and_uavs(const ScenarioSpec& base, const GeneratorOptions& options,
                                   Rng& rng);

}  // namespace garst
