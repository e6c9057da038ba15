// The scenario the priority tests share (docs/model.md#priorities): one UAV at the origin;
// "town" 1000 m east (r = 35 m), and "a", "b" 20 m apart 1000 m west (r = 20 m). The critical
// radius is φq/(2π·φs) = 20/(2π·0.07) = 45.5 m, so the town's deadline is (45.5 − 35)/0.07 =
// 150 s: reached at 50 s, it is quenched; after a and b (a 2000 m flight, 100 s, on top of
// their quenches) it is long past. Either the town, or a and b
// (tests/schedule/test_priorities.cpp checks this against the evaluator).
#pragma once

#include <numbers>
#include <optional>

#include "garst/model/scenario.hpp"

namespace garst::test {

inline FireSpec round_fire(double x, double y, double radius) {
  FireSpec f;
  f.x = x;
  f.y = y;
  f.radius = radius;
  f.initial_area = std::numbers::pi * radius * radius;
  return f;
}

inline Scenario town_or_two(std::optional<double> town_priority) {
  ScenarioSpec s;
  s.speed = 20;
  s.quench_rate = 20;
  s.spread_rate = 0.07;
  s.uavs.push_back({0, 0, {}, {}});
  FireSpec town = round_fire(1000, 0, 35);
  town.priority = town_priority;
  s.fires = {town, round_fire(-1000, 0, 20), round_fire(-1000, 20, 20)};
  return Scenario(s);
}

}  // namespace garst::test
