// The paper's random scenarios (Section V): a width × height area (1 km × 1 km), fire centres
// uniform in it, initial radii uniform in [radius_min, radius_max] (5–15 m), UAV starts uniform,
// v = 20 m/s, φq = 20 m²/s, φs = 0.07 m/s: the mission defaults of scenario.hpp.
#pragma once

#include <functional>
#include <string>
#include <vector>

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

// A mission that changes while it runs (docs/model.md#dynamic-scenarios): spot fires lit near
// burning ones after t = 0, and UAVs lost during the mission. Every value is checked by the
// caller: counts ≥ 0, windows and the mean distance > 0, uav_losses ≤ the number of UAVs.
struct DynamicOptions {
  int late_fires = 10;         // K spot fires reported after t = 0
  double appear_window = 600;  // s: their report times are K independent uniforms in (0, W]
  double spot_distance = 200;  // m: mean of the exponential distance from the parent fire
  int uav_losses = 0;          // L distinct UAVs leave the mission
  double loss_window = 600;    // s: each lost one leaves at a uniform time in (0, W_loss]
};

// generate_scenario(options, rng) (so the fires at t = 0 and the UAVs are exactly the static
// scenario of the same seed), then, drawn in this order (part of the format's meaning):
//  1. the K report times, sorted ascending: fire n0 + k is the k-th to appear;
//  2. per spot fire, in report order: its parent, uniform among the fires before it in the list
//     (all reported earlier); its distance r = -d·ln(1 - u) (exponential, mean d) and direction
//     θ = 2π·u' from the parent's centre, (r, θ) drawn again while the point falls outside the
//     area (at most 64 draws, the last one clamped into it); its radius, uniform in
//     [radius_min, radius_max). Its id is "spot-<its index>-of-<the parent's index>".
//  3. the lost UAVs: a Fisher–Yates shuffle of the UAV indices (Rng::shuffle), the first L of it
//     lost, then their lost_s in that order.
// The ranges of the dynamic options for `g` (docs/model.md#dynamic-scenarios), with at most
// `max_fires` fires in all: InputError naming the field as `name` shows it ("late_fires" is
// "--late-fires" on the command line, "late_fires" in Python) and the value. The one check of
// `generate --dynamic`, of montecarlo/compare --dynamic and of Python's garst.generate.
void check_dynamic_options(const DynamicOptions& d, const GeneratorOptions& g, int max_fires,
                           const std::function<std::string(const std::string& field)>& name);

ScenarioSpec generate_dynamic_scenario(const GeneratorOptions& options,
                                       const DynamicOptions& dynamic, Rng& rng);

// The paper's Monte-Carlo protocol (Section V): the fire locations of `base` kept, new initial
// radii and new UAV starts drawn (order: all radii, then all UAVs (x, y)).
ScenarioSpec redraw_radii_and_uavs(const ScenarioSpec& base, const GeneratorOptions& options,
                                   Rng& rng);

}  // namespace garst
