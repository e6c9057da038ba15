// Random small instances for the bound tests (tests/solvers/test_bound.cpp, test_route_bound.cpp):
// 1..max_fires fires and 1..max_uavs UAVs of the paper's generator; `tight` draws the spread rate
// from 0.08–0.12 m/s (issue 11's hard set); `heterogeneous` draws each UAV's speed, quench rate
// and release time and each fire's spread rate and report time; `priorities` (drawn last, so
// the rest is the same instance) gives half the fires a priority in 0.2–4.
#pragma once

#include <cstdint>
#include <utility>

#include "garst/model/generator.hpp"
#include "garst/model/scenario.hpp"

namespace garst::testing {

inline Scenario random_small_instance(std::uint64_t seed, int max_fires, int max_uavs, bool tight,
                                      bool heterogeneous = false, bool priorities = false) {
  Rng rng(seed);
  GeneratorOptions o;
  o.fires = rng.uniform_int(1, max_fires);
  o.uavs = rng.uniform_int(1, max_uavs);
  o.spread_rate = tight ? rng.uniform(0.08, 0.12) : 0.07;
  ScenarioSpec spec = generate_scenario(o, rng);
  if (heterogeneous) {
    for (auto& u : spec.uavs) {
      u.speed = rng.uniform(8, 30);
      u.quench_rate = rng.uniform(12, 28);
      u.available_s = rng.bernoulli(0.3) ? rng.uniform(0, 200) : 0.0;
    }
    for (auto& f : spec.fires) {
      f.spread_rate = o.spread_rate * rng.uniform(0.6, 1.6);
      f.appears_s = rng.bernoulli(0.3) ? rng.uniform(0, 300) : 0.0;
    }
  }
  if (priorities)
    for (auto& f : spec.fires) f.priority = rng.bernoulli(0.5) ? 1.0 : rng.uniform(0.2, 4.0);
  return Scenario(std::move(spec));
}

// A random small instance with supplies (the supply tests: test_memetic_supplies.cpp,
// test_exact_supplies.cpp): a base at the centre (refill 20–120 s), a water point anywhere
// (5–40 s), tanks of 8–40 s (a few fires' worth at these sizes), and half the UAVs with a
// battery of 200–1200 s.
inline Scenario random_supplied_instance(std::uint64_t seed, int max_fires, int max_uavs) {
  const Scenario plain = random_small_instance(seed, max_fires, max_uavs, seed % 2 == 0);
  ScenarioSpec spec = plain.spec();
  Rng rng(seed * 7919);
  spec.bases = {{"base", 500, 500, rng.uniform(20, 120)}};
  spec.water_points = {{"lake", rng.uniform(0, 1000), rng.uniform(0, 1000), rng.uniform(5, 40)}};
  for (UavSpec& u : spec.uavs) {
    u.tank_s = rng.uniform(8, 40);
    if (rng.bernoulli(0.5)) u.endurance_s = rng.uniform(200, 1200);
  }
  return Scenario(spec);
}

}  // namespace garst::testing
