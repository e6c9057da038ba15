// A small executed mission written by hand (not by the simulator), with every kind of record the
// mission views and the mission reader must handle: a diverted leg, a UAV lost in flight, a UAV
// lost while quenching (an unfinished quench: 7.64 s of the ~20 s its fire needed), a fire
// reported later whose id needs escaping, a fire never put out. Area 1000 × 500 m.
#pragma once

#include <numbers>

#include "garst/mission/simulator.hpp"

namespace garst::test {

inline ScenarioSpec sample_mission_spec() {
  ScenarioSpec spec;
  spec.name = "sample";
  spec.area = AreaSpec{1000, 500};
  spec.uavs = {{0, 0, {}, {}}, {0, 500, {}, {}}, {1000, 0, {}, {}}};
  spec.uavs[1].lost_s = 300;
  spec.uavs[2].lost_s = 90;
  for (auto [x, y] : {std::pair{100.0, 100.0}, {200.0, 100.0}, {100.0, 400.0}}) {
    FireSpec f;
    f.x = x, f.y = y, f.initial_area = std::numbers::pi * 100;  // radius 10 m
    spec.fires.push_back(f);
  }
  spec.fires[2].appears_s = 120;
  spec.fires[2].id = "<&>x";
  return spec;
}

inline mission::MissionResult sample_mission() {
  using mission::FireStatus;
  mission::MissionResult m;
  // uav, fire, depart, arrive, from, to, diverted, lost
  m.flights = {{0, 0, 0, 7.0710678118654755, {0, 0}, {100, 100}, false, false},
               {0, 1, 60, 62.5, {100, 100}, {150, 100}, true, false},
               {0, 2, 120, 135.2, {150, 100}, {100, 400}, false, false},
               {1, 1, 270, 292.36, {0, 500}, {200, 100}, false, false},
               {2, 1, 0, 90, {1000, 0}, {640, 0}, false, true}};
  // uav, fire, start, start area, quench, end, completed
  m.tasks = {{0, 0, 7.0710678118654755, 320.5, 49.9, 57.0, true},
             {0, 2, 135.2, 401.25, 100, 235.2, true},
             {1, 1, 292.36, 330, 7.64, 300, false}};
  m.replans = {{0, "start", 2, 2, 0.01, false},
               {90, "uav uav-2 lost", 2, 1, 0.002, false},
               {120, "fire <&>x appears", 3, 1, 0.003, true}};
  m.final_status = {FireStatus::out, FireStatus::escaped, FireStatus::out};
  m.metrics = {false, 1, kPriorityUnit, 427.54, 300, 0.5, 1e6 + 427.54};
  m.clairvoyant = Metrics{true, 0, 0, 400.5, 280, 0.25, 400.5};
  return m;
}

}  // namespace garst::test
