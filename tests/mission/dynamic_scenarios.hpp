// Random dynamic scenarios for the mission tests: the paper's generator, then some fires reported
// later, some UAVs released late and, now and then, one UAV lost during the mission.
#pragma once

#include <cstdint>

#include "garst/model/generator.hpp"
#include "garst/model/scenario.hpp"
#include "garst/util/random.hpp"

namespace garst::test {

struct DynamicOptions {
  GeneratorOptions base;
  double late_share = 0.4;      // chance per fire that it appears after t = 0 ...
  double appear_until = 900;    // ... at a time uniform in [0, appear_until)
  double late_uav_share = 0;    // chance per UAV of an available_s uniform in [0, 120)
  double loss_probability = 0;  // chance that one UAV is lost ...
  double loss_until = 900;      // ... between 1 s after its release and this much later
};

inline ScenarioSpec dynamic_scenario(const DynamicOptions& o, std::uint64_t seed) {
  Rng rng(seed);
  ScenarioSpec s = generate_scenario(o.base, rng);
  for (FireSpec& f : s.fires)
    if (rng.bernoulli(o.late_share)) f.appears_s = rng.uniform(0, o.appear_until);
  for (UavSpec& u : s.uavs)
    if (rng.bernoulli(o.late_uav_share)) u.available_s = rng.uniform(0, 120);
  if (rng.bernoulli(o.loss_probability)) {
    UavSpec& u = s.uavs[rng.below(s.uavs.size())];
    u.lost_s = u.available_s + rng.uniform(1, o.loss_until);
  }
  return s;
}

}  // namespace garst::test
