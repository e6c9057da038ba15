// Water and batteries (docs/model.md#water-and-batteries), checked against independent
// derivations: a dry visit, a refill and the fire finished against an RK4 integration of the fire
// through each change; battery excesses by hand; and, with refill points listed but no tank,
// battery or stop, the evaluation of the model without supplies to the bit.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "garst/io/scenario_io.hpp"
#include "garst/io/solution_io.hpp"
#include "garst/schedule/evaluator.hpp"
#include "garst/schedule/supplies.hpp"
#include "garst/search/stop_moves.hpp"
#include "garst/util/error.hpp"
#include "solvers/random_instance.hpp"
#include "support/ode.hpp"

namespace garst::supplies_test {  // named: the unity build batches schedule tests together
namespace {

constexpr double kPi = std::numbers::pi;

// One UAV at base "home" (0, 0), refilling in `refill_s`; a water point "lake" at (0, 400);
// fires of radius 8 m at (200, 0) and (−200, 0); the paper's rates.
ScenarioSpec base_and_lake(std::optional<double> tank, std::optional<double> endurance,
                           double refill_s = 30) {
  ScenarioSpec spec;
  spec.bases = {{"home", 0, 0, refill_s}};
  spec.water_points = {{"lake", 0, 400, 10}};
  UavSpec u;
  u.base = "home";
  u.tank_s = tank;
  u.endurance_s = endurance;
  spec.uavs = {u};
  for (const double x : {200.0, -200.0}) {
    FireSpec f;
    f.x = x;
    f.radius = 8;
    f.initial_area = kPi * 64;
    spec.fires.push_back(f);
  }
  return spec;
}

// Fire `fire` of the scenario's area at time `t` if free from the start, by RK4.
double free_area(const Scenario& s, int fire, double t) {
  return test::rk4_area_after(s.initial_area(fire), 0, 0.07, t, 2000);
}

TEST(Supplies, ADryVisitThenARefillThenTheFireOutMatchRK4) {
  // The quench time on arrival at 10 s without a tank limit sizes the tank: 80 % of it.
  const double need =
      Scenario(base_and_lake(std::nullopt, std::nullopt)).quench_time_from(0, 0, 10);
  const double tank = 0.8 * need;
  const Scenario s(base_and_lake(tank, std::nullopt, 10));
  const Evaluation e = evaluate(s, {{0, stop_item(0), 0}});
  ASSERT_EQ(e.schedule.size(), 2u);
  const Task& dry = e.schedule[0];
  EXPECT_TRUE(dry.feasible);
  EXPECT_TRUE(dry.tank_empty);
  EXPECT_DOUBLE_EQ(dry.start_s, 10);  // 200 m at 20 m/s
  EXPECT_DOUBLE_EQ(dry.quench_s, tank);
  // By hand: it flies home (10 s), refills (10 s) and flies back (10 s).
  ASSERT_EQ(e.stops.size(), 1u);
  EXPECT_DOUBLE_EQ(e.stops[0].arrive_s, 10 + tank + 10);
  EXPECT_DOUBLE_EQ(e.stops[0].end_s, 10 + tank + 20);
  const Task& back = e.schedule[1];
  EXPECT_DOUBLE_EQ(back.start_s, 10 + tank + 30);
  EXPECT_FALSE(back.tank_empty);

  // RK4: free growth to 10 s, the spray for `tank` s, free growth for 30 s, then the spray until
  // the fire is out (in 1 ms steps).
  double a = free_area(s, 0, 10);
  EXPECT_NEAR(dry.start_area_m2, a, 1e-6 * a);
  a = test::rk4_area_after(a, 20, 0.07, tank, 4000);
  a = test::rk4_area_after(a, 0, 0.07, 30, 4000);
  EXPECT_NEAR(back.start_area_m2, a, 1e-6 * a);
  double t = 10 + tank + 30;
  while (a > 0) {
    const double next = test::rk4_area_after(a, 20, 0.07, 1e-3, 1);
    if (next <= 0) {
      t += 1e-3 * a / (a - next);
      break;
    }
    a = next, t += 1e-3;
  }
  ASSERT_TRUE(e.fires[0].served);
  EXPECT_NEAR(e.fires[0].out_s, t, 0.01);
  // Its quench time runs from the first spray to the out time, the refill included.
  EXPECT_NEAR(e.metrics.total_quench_time_s, t - 10, 0.01);
  EXPECT_EQ(e.metrics.infeasible, 1);  // fire 1 is in no route
  // The evaluator records the fire's area through each change, for the pictures.
  ASSERT_EQ(e.fires[0].spray_changes.size(), 4u);
  EXPECT_DOUBLE_EQ(e.fires[0].spray_changes[1].rate, 0);
}

TEST(Supplies, WithoutARefillTheDryFireIsUnservedOutOfWater) {
  const double need =
      Scenario(base_and_lake(std::nullopt, std::nullopt)).quench_time_from(0, 0, 10);
  const Scenario s(base_and_lake(need / 2, std::nullopt));
  const Evaluation e = evaluate(s, {{0}});
  EXPECT_FALSE(e.fires[0].served);
  EXPECT_EQ(e.fires[0].reason, UnservedReason::out_of_water);
  EXPECT_EQ(e.metrics.infeasible, 2);
  EXPECT_EQ(e.metrics.total_quench_time_s, 0);
}

TEST(Supplies, ATankLeftOverCarriesToTheNextFire) {
  // Enough for both fires together only with a refill between: the second runs dry without it.
  const Scenario plain(base_and_lake(std::nullopt, std::nullopt));
  const Evaluation free_run = evaluate(plain, {{0, 1}});
  const double both = free_run.schedule[0].quench_s + free_run.schedule[1].quench_s;
  const Scenario s(base_and_lake(both - 1, std::nullopt));
  const Evaluation e = evaluate(s, {{0, 1}});
  EXPECT_TRUE(e.fires[0].served);
  EXPECT_FALSE(e.fires[1].served);
  EXPECT_TRUE(e.schedule[1].tank_empty);
  EXPECT_NEAR(e.schedule[1].quench_s, free_run.schedule[1].quench_s - 1, 1e-9);
  // The refill rule stops on the way, at the base between them (the nearest point to fire 0).
  const Routes ruled = with_refill_rule(s, {{0, 1}});
  EXPECT_EQ(ruled, (Routes{{0, stop_item(0), 1}}));
  const Evaluation r = evaluate(s, ruled);
  EXPECT_TRUE(r.fires[1].served);
}

TEST(Supplies, TheBatteryExcessIsTheSortiePastTheEndurance) {
  // Fire 0: 10 s out, its quench, 10 s home to the base. With an endurance of 15 s the excess is
  // 10 + Q + 10 − 15.
  const Scenario s(base_and_lake(std::nullopt, 15));
  const Evaluation e = evaluate(s, {{0}});
  const double q = e.schedule[0].quench_s;
  ASSERT_TRUE(e.metrics.battery_excess_s);
  EXPECT_NEAR(*e.metrics.battery_excess_s, 20 + q - 15, 1e-9);
  EXPECT_FALSE(e.metrics.success);
  ASSERT_EQ(e.stops.size(), 1u);
  EXPECT_TRUE(e.stops[0].home);
  EXPECT_DOUBLE_EQ(e.stops[0].arrive_s, 20 + q);
  // The excess comes before everything in the objective: serving nothing beats it.
  EXPECT_LT(evaluate_objective(s, {{}}), evaluate_objective(s, {{0}}));
}

TEST(Supplies, ABaseSwapsTheBatteryAndAWaterPointDoesNot) {
  // With a stop at the base between the fires each sortie is 10 s out, Q, 10 s back; an
  // endurance of 20 s + the longer Q + 1 s takes either, not both in one.
  const Scenario plain(base_and_lake(std::nullopt, std::nullopt));
  const Evaluation via_base = evaluate(plain, {{0, stop_item(0), 1}});
  const double q = std::max(via_base.schedule[0].quench_s, via_base.schedule[1].quench_s);
  const Scenario s(base_and_lake(std::nullopt, 20 + q + 1));
  EXPECT_EQ(evaluate_objective(s, {{0, stop_item(0), 1}}).battery_excess, 0);
  const Objective straight = evaluate_objective(s, {{0, 1}});
  EXPECT_GT(straight.battery_excess, 0);
  // Through the lake (a water point): the battery is not swapped, and the flight is longer.
  EXPECT_GT(evaluate_objective(s, {{0, stop_item(1), 1}}).battery_excess, straight.battery_excess);
}

// Levels (docs/model.md#tank-and-battery-levels) by hand: every point of the trace.
void expect_levels(const Evaluation& e, const std::vector<std::array<double, 3>>& expected) {
  ASSERT_EQ(e.levels.size(), expected.size());
  const auto near = [](double got, double want) {  // an unlimited level is INFINITY exactly
    return std::isinf(want) ? got == want : std::abs(got - want) < 1e-9;
  };
  for (std::size_t k = 0; k < expected.size(); ++k) {
    const LevelPoint& p = e.levels[k];
    EXPECT_TRUE(near(p.t_s, expected[k][0]) && near(p.tank_s, expected[k][1]) &&
                near(p.battery_s, expected[k][2]))
        << "point " << k << ": (" << p.t_s << ", " << p.tank_s << ", " << p.battery_s << ")";
  }
}

TEST(Supplies, TheLevelsDropWithEachSprayAndFlightAndRiseAtTheBase) {
  // Fire 0 (10 s out), the base (10 s back, 30 s refill), fire 1 (10 s out), home (10 s).
  const Scenario s(base_and_lake(1000, 1000));
  const Evaluation e = evaluate(s, {{0, stop_item(0), 1}});
  ASSERT_EQ(e.schedule.size(), 2u);
  const double q0 = e.schedule[0].quench_s, q1 = e.schedule[1].quench_s;
  expect_levels(e, {{0, 1000, 1000},
                    {10, 1000, 990},  // at fire 0: 10 s of flight
                    {10 + q0, 1000 - q0, 990 - q0},
                    {20 + q0, 1000 - q0, 980 - q0},  // at the base ...
                    {20 + q0, 1000 - q0, 1000},      // ... a fresh battery at once
                    {50 + q0, 1000 - q0, 1000},      // the refill on the ground costs none
                    {50 + q0, 1000, 1000},           // the tank full at its end
                    {60 + q0, 1000, 990},
                    {60 + q0 + q1, 1000 - q1, 990 - q1},
                    {70 + q0 + q1, 1000 - q1, 980 - q1}});  // the flight home
  // A UAV without a tank or a battery limit has no levels, nor a scenario without supplies.
  EXPECT_TRUE(evaluate(Scenario(base_and_lake(std::nullopt, std::nullopt)), {{0}}).levels.empty());
}

TEST(Supplies, OnTheGroundAUavWaitsForAReportWithoutDrainingItsBattery) {
  ScenarioSpec spec = base_and_lake(std::nullopt, 1000);
  spec.fires[0].appears_s = 100;
  const Scenario s(spec);
  const Evaluation e = evaluate(s, {{0}});
  const double q = e.schedule[0].quench_s;
  // It takes off at 90 s to arrive at the report; no tank: no tank level.
  expect_levels(e, {{0, INFINITY, 1000},
                    {90, INFINITY, 1000},
                    {100, INFINITY, 990},
                    {100 + q, INFINITY, 990 - q},
                    {110 + q, INFINITY, 980 - q}});
}

// A UAV already at work (docs/model.md#levels-at-the-start): what its tank holds is all it
// sprays before a refill, and its battery drains from its start, in the air, waiting or not.
TEST(Supplies, AUavStartsWithTheLevelsItIsGiven) {
  const double q0 =
      evaluate(Scenario(base_and_lake(std::nullopt, std::nullopt)), {{0}}).schedule[0].quench_s;
  ScenarioSpec spec = base_and_lake(2 * q0, std::nullopt);
  spec.uavs[0].tank_left_s = q0 / 2;
  const Evaluation half = evaluate(Scenario(spec), {{0}});
  EXPECT_TRUE(half.schedule[0].tank_empty);
  EXPECT_DOUBLE_EQ(half.schedule[0].quench_s, q0 / 2);
  EXPECT_EQ(half.levels.front().tank_s, q0 / 2);
  EXPECT_EQ(half.metrics.infeasible, 2);  // fire 0 dry before it was out, fire 1 in no route
  // In the air 100 m from the base with 15 s of battery left, fire 0 reported at 100 s: the UAV
  // waits there in the air, so the sortie is all its flying and waiting until it is home.
  spec = base_and_lake(std::nullopt, 1000);
  spec.uavs[0].base.reset();
  spec.uavs[0].y = 100;
  spec.fires[0].appears_s = 100;
  spec.uavs[0].battery_left_s = 15;
  const Evaluation in_air = evaluate(Scenario(spec), {{0}});
  ASSERT_EQ(in_air.stops.size(), 1u);
  EXPECT_NEAR(*in_air.metrics.battery_excess_s, in_air.stops[0].arrive_s - 15, 1e-9);
  EXPECT_EQ(in_air.levels.front().battery_s, 15);
  // On the ground at the same point it takes off to arrive at the report: one sortie of flight
  // and quench, well within 1000 s.
  spec.uavs[0].battery_left_s.reset();
  EXPECT_EQ(*evaluate(Scenario(spec), {{0}}).metrics.battery_excess_s, 0);
  // With nothing to do, in the air, it still flies home: 5 s on 3 s of battery is 2 s past.
  spec.uavs[0].battery_left_s = 3;
  const Evaluation idle = evaluate(Scenario(spec), {{}});
  ASSERT_EQ(idle.stops.size(), 1u);
  EXPECT_TRUE(idle.stops[0].home);
  EXPECT_NEAR(*idle.metrics.battery_excess_s, 2, 1e-9);
}

TEST(Supplies, AFireAlreadyOutIsNotVisitedAgain) {
  const Scenario s(base_and_lake(1000, std::nullopt));
  const Evaluation e = evaluate(s, {{0, stop_item(1), 0}});
  ASSERT_EQ(e.schedule.size(), 2u);
  EXPECT_FALSE(e.schedule[1].feasible);
  EXPECT_EQ(e.legs.size(),
            2u);  // to fire 0 and to the lake; no flight home without a battery limit
  EXPECT_EQ(e.metrics.infeasible, 1);
}

// With refill points listed but no tank, no battery and no stop, every plan is evaluated as
// the model without supplies evaluates it, to the bit: two implementations agreeing.
TEST(Supplies, RefillPointsAloneChangeNoPlan) {
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const Scenario plain = testing::random_small_instance(seed, 8, 3, seed % 2 == 0, seed % 3 == 0);
    ScenarioSpec spec = plain.spec();
    spec.bases = {{"b", 500, 500, 60}};
    spec.water_points = {{"w", 100, 900, 20}};
    const Scenario listed(spec);
    ASSERT_TRUE(listed.has_supplies());
    Rng rng(seed);
    Routes routes(plain.num_uavs());
    for (int j = 0; j < plain.num_fires(); ++j)
      if (rng.bernoulli(0.85)) routes[rng.uniform_int(0, plain.num_uavs() - 1)].push_back(j);
    for (Route& r : routes) rng.shuffle(std::span<int>(r));
    for (const InfeasiblePolicy policy : {InfeasiblePolicy::skip, InfeasiblePolicy::visit}) {
      const Evaluation a = evaluate(plain, routes, {policy});
      const Evaluation b = evaluate(listed, routes, {policy});
      ASSERT_EQ(a.metrics.total_quench_time_s, b.metrics.total_quench_time_s) << seed;
      ASSERT_EQ(a.metrics.infeasible, b.metrics.infeasible) << seed;
      ASSERT_EQ(a.metrics.completion_time_s, b.metrics.completion_time_s) << seed;
      ASSERT_EQ(a.metrics.mean_fer, b.metrics.mean_fer) << seed;
      ASSERT_EQ(a.schedule.size(), b.schedule.size());
      for (std::size_t k = 0; k < a.schedule.size(); ++k) {
        ASSERT_EQ(a.schedule[k].start_s, b.schedule[k].start_s);
        ASSERT_EQ(a.schedule[k].quench_s, b.schedule[k].quench_s);
        ASSERT_EQ(a.schedule[k].feasible, b.schedule[k].feasible);
      }
      ASSERT_EQ(a.legs.size(), b.legs.size());
      ASSERT_EQ(evaluate_objective(plain, routes, policy).total_quench,
                evaluate_objective(listed, routes, policy).total_quench);
      EXPECT_FALSE(a.metrics.battery_excess_s);
      EXPECT_EQ(b.metrics.battery_excess_s, 0.0);
    }
  }
}

// A route naming more fires than a scan finds quickly (RouteRun indexes them past 32): with a
// water point but no limit its fires cost what the model without supplies says, and a second
// pass over them after a stop finds every one out already and changes nothing.
TEST(Supplies, ALongRouteVisitingItsFiresAgainCountsEachOnce) {
  ScenarioSpec spec;
  spec.uavs = {UavSpec{}};
  for (int j = 0; j < 40; ++j) {
    FireSpec f;
    f.x = 20.0 * j;
    f.y = 10;
    f.initial_area = 3;
    spec.fires.push_back(f);
  }
  const Scenario plain(spec);
  spec.water_points = {{"w", 0, 0, 5}};
  const Scenario listed(spec);
  Route once, twice;
  for (int j = 0; j < 40; ++j) once.push_back(j);
  twice = once;
  twice.push_back(stop_item(0));
  twice.insert(twice.end(), once.begin(), once.end());
  const Objective a = evaluate_objective(plain, {once});
  const Objective b = evaluate_objective(listed, {twice});
  EXPECT_EQ(a.infeasible, b.infeasible);
  EXPECT_EQ(a.total_quench, b.total_quench);
  EXPECT_EQ(evaluate(listed, {twice}).metrics.infeasible, a.infeasible);
}

TEST(Supplies, StopMovesAreNeverWorseThanTheRule) {
  int improved = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const Scenario plain = testing::random_small_instance(seed, 10, 3, false);
    ScenarioSpec spec = plain.spec();
    spec.bases = {{"b", 500, 500, 30}};
    spec.water_points = {{"w", 200, 800, 10}};
    for (UavSpec& u : spec.uavs) u.tank_s = 25;
    const Scenario s(spec);
    Routes routes(s.num_uavs());
    for (int j = 0; j < s.num_fires(); ++j) routes[j % s.num_uavs()].push_back(j);
    Routes ruled = with_refill_rule(s, routes);
    ASSERT_FALSE(validate_routes(s, ruled));
    const Objective before = evaluate_objective(s, ruled);
    search::improve_stops(
        s, ruled, InfeasiblePolicy::skip, [] { return false; }, 100'000);
    ASSERT_FALSE(validate_routes(s, ruled)) << seed;
    const Objective after = evaluate_objective(s, ruled);
    EXPECT_FALSE(before < after) << seed;
    improved += after < before;
  }
  EXPECT_GT(improved, 10);  // the moves do something
}

// Bad input: one line naming the file, the field and the value.
std::string error_of(const std::string& text) {
  try {
    io::parse_scenario(nlohmann::json::parse(text), "s.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Supplies, BadInputIsRefusedNamingTheField) {
  const std::string fires = R"("fires": [{"x": 100, "y": 0, "radius": 5}])";
  const std::string head = R"({"speed": 20, "quench_rate": 20, "spread_rate": 0.07, )";
  auto with = [&](const std::string& rest) { return error_of(head + rest + ", " + fires + "}"); };
  EXPECT_EQ(
      with(R"("bases": [{"id": "b", "x": 0, "y": 0}], "uavs": [{"base": "b", "tank_s": -1}])"),
      "s.json: uavs[0].tank_s must be > 0 (got -1)");
  EXPECT_NE(
      with(R"("bases": [{"id": "b", "x": 0, "y": 0, "refill_s": -5}], "uavs": [{"x": 0, "y": 0}])")
          .find("bases[0].refill_s"),
      std::string::npos);
  EXPECT_EQ(with(R"("water_points": [{"id": "w", "x": 0, "y": 0}], "uavs": [{"base": "w"}])"),
            "s.json: uavs[0].base names no base (got \"w\")");
  EXPECT_NE(
      with(
          R"("bases": [{"id": "b", "x": 5000, "y": 0}], "uavs": [{"x": 0, "y": 0, "endurance_s": 100}])")
          .find("uavs[0].endurance_s reaches no base"),
      std::string::npos);
  EXPECT_NE(with(R"("uavs": [{"x": 0, "y": 0, "tank_s": 100}])").find("uavs[0].tank_s"),
            std::string::npos);
  EXPECT_NE(
      with(
          R"("bases": [{"id": "b", "x": 0, "y": 0}], "water_points": [{"id": "b", "x": 1, "y": 0}], "uavs": [{"x": 0, "y": 0}])")
          .find("water_points[0] id \"b\" is already the id of bases[0]"),
      std::string::npos);
  EXPECT_NE(with(R"("bases": [{"id": "b", "x": 0, "y": 0}], "uavs": [{"base": "b", "x": 3}])")
                .find("uavs[0].x is not the position of base \"b\""),
            std::string::npos);
  // Levels at the start (docs/model.md#levels-at-the-start).
  const std::string base = R"("bases": [{"id": "b", "x": 0, "y": 0}], )";
  EXPECT_EQ(with(base + R"("uavs": [{"base": "b", "tank_s": 60, "tank_left_s": 61}])"),
            "s.json: uavs[0].tank_left_s must be at most the UAV's tank_s (got 61, tank_s 60)");
  EXPECT_EQ(with(base + R"("uavs": [{"base": "b", "tank_left_s": 10}])"),
            "s.json: uavs[0].tank_left_s is given but the UAV has no tank_s");
  EXPECT_EQ(with(base + R"("uavs": [{"base": "b", "endurance_s": 600, "battery_left_s": -1}])"),
            "s.json: uavs[0].battery_left_s must be in [0, 1e+09] s (got -1)");
  EXPECT_EQ(with(base + R"("uavs": [{"base": "b", "battery_left_s": 10}])"),
            "s.json: uavs[0].battery_left_s is given but the UAV has no endurance_s");
}

TEST(Supplies, BadRoutesAreRefusedNamingTheItem) {
  const Scenario s(base_and_lake(50, std::nullopt));
  auto routes_error = [&](const std::string& text) {
    try {
      io::parse_routes(nlohmann::json::parse(text), "p.json", s);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(routes_error(R"({"routes": [[0, {"stop": "sea"}]]})"),
            "p.json: routes[0][1].stop names no base or water point (got \"sea\")");
  EXPECT_EQ(routes_error(R"({"routes": [[0, 1, 0]]})"),
            "p.json: routes[0][2] names fire 0 twice in one route with no refill stop between");
  EXPECT_EQ(routes_error(R"({"routes": [[0, {"stop": "lake"}, 0]]})"), "");
  const Routes back = io::parse_routes(
      nlohmann::json::parse(R"({"routes": [[0, {"stop": "lake"}, 1, {"stop": "home"}]]})"),
      "p.json", s);
  EXPECT_EQ(back, (Routes{{0, stop_item(1), 1, stop_item(0)}}));
  EXPECT_EQ(io::routes_to_json(s, back).dump(), R"([[0,{"stop":"lake"},1,{"stop":"home"}]])");
}

TEST(Supplies, CrewsAreRefusedWithSupplies) {
  ScenarioSpec spec = base_and_lake(50, std::nullopt);
  spec.uavs.push_back(spec.uavs[0]);
  const Scenario s(spec);
  const auto problem = validate_routes(s, {{0}, {0}});
  ASSERT_TRUE(problem);
  EXPECT_NE(problem->find("crews are not modelled with tanks"), std::string::npos);
}

}  // namespace
}  // namespace garst::supplies_test
