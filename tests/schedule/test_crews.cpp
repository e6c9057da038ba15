// Crews (docs/model.md#crews), checked against derivations made here: an RK4 integration of
// dA/dt = c·sqrt(A) − Σ φq of the members present, the closed form written out again, and the
// per-route evaluator on plans without crews, which the crew simulation must reproduce.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <span>
#include <vector>

#include "garst/model/generator.hpp"
#include "garst/schedule/crews.hpp"
#include "garst/schedule/evaluator.hpp"
#include "garst/util/error.hpp"

namespace garst::crews_test {  // named: the unity build puts it beside test_evaluator.cpp
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kSpeed = 10, kQuench = 20, kSpread = 0.07;
const double kC = 2 * std::sqrt(kPi) * kSpread;  // K·φs

// UAVs at the given x (y = 0) and fires of the given radius at (x, 0), the paper's rates.
Scenario line(const std::vector<double>& uav_x,
              const std::vector<std::pair<double, double>>& fires) {
  ScenarioSpec s;
  s.speed = kSpeed;
  s.quench_rate = kQuench;
  s.spread_rate = kSpread;
  for (const double x : uav_x) s.uavs.push_back({x, 0, {}, {}});
  for (const auto& [x, r] : fires) s.fires.push_back({x, 0, kPi * r * r, r, {}});
  return Scenario(s);
}

// The out time of a fire of radius r0 at t = 0 sprayed by members arriving at `arrivals` (each
// at rate kQuench), by RK4 on the ODE in steps of h; +inf if it is not out by `until`.
double rk4_out_time(double r0, const std::vector<double>& arrivals, double until) {
  const double h = 1e-3;
  double area = kPi * r0 * r0, t = 0;
  auto rate = [&](double a, double at) {
    double spray = 0;
    for (const double arrive : arrivals) spray += at >= arrive ? kQuench : 0.0;
    return kC * std::sqrt(std::max(a, 0.0)) - spray;
  };
  while (t < until) {
    const double k1 = rate(area, t), k2 = rate(area + h / 2 * k1, t + h / 2),
                 k3 = rate(area + h / 2 * k2, t + h / 2), k4 = rate(area + h * k3, t + h);
    const double next = area + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    if (next <= 0) return t + h * area / (area - next);  // linear within the last step
    area = next;
    t += h;
  }
  return INFINITY;
}

// The closed form of docs/model.md#quench-time at a total rate.
double hand_quench(double area, double rate) {
  return 2 * rate / (kC * kC) * std::log(rate / (rate - kC * std::sqrt(area))) -
         2 * std::sqrt(area) / kC;
}

TEST(Crews, TwoUavsArrivingTogetherQuenchAtTheirSummedRate) {
  // Radius 60 m: past one UAV's critical radius φq/(2π·φs) = 45.5 m, within two UAVs' 90.9 m.
  const Scenario s = line({0, 0}, {{200, 60}});
  EXPECT_TRUE(evaluate(s, {{0}, {}}).metrics.infeasible == 1);  // alone: too large
  const Evaluation e = evaluate(s, {{0}, {0}});
  ASSERT_TRUE(e.crews);
  EXPECT_EQ(e.metrics.infeasible, 0);
  const double area = kPi * std::pow(60 + kSpread * 20, 2);  // both arrive at 20 s
  const double q = hand_quench(area, 2 * kQuench);
  EXPECT_NEAR(e.metrics.total_quench_time_s, q, 1e-6 * q);
  EXPECT_NEAR(e.fires[0].out_s, 20 + q, 1e-6 * q);
  EXPECT_NEAR(rk4_out_time(60, {20, 20}, 1e5), 20 + q, 0.01);
  EXPECT_EQ(e.fires[0].crew, (std::vector<int>{0, 1}));
  ASSERT_EQ(e.schedule.size(), 2u);
  for (const Task& t : e.schedule) {
    EXPECT_TRUE(t.feasible);
    EXPECT_DOUBLE_EQ(t.start_s, 20);
    EXPECT_NEAR(t.end_s, 20 + q, 1e-6 * q);
  }
  EXPECT_EQ(e.legs.size(), 2u);
}

TEST(Crews, AFirstMemberWaitsSprayingUntilTheSecondComes) {
  // UAV 0 arrives at 20 s and cannot shrink the fire alone; it sprays (slowing the growth)
  // until UAV 1 arrives at 80 s; then the two put it out. The ODE integration is the oracle.
  const Scenario s = line({0, -600}, {{200, 60}});
  const Evaluation e = evaluate(s, {{0}, {0}});
  EXPECT_EQ(e.metrics.infeasible, 0);
  const double expected = rk4_out_time(60, {20, 80}, 1e5);
  ASSERT_TRUE(std::isfinite(expected));
  EXPECT_NEAR(e.fires[0].out_s, expected, 0.01);
  EXPECT_NEAR(e.metrics.total_quench_time_s, expected - 20, 0.01);  // from its first spray
  EXPECT_NEAR(e.schedule[0].start_s, 20, 1e-9);
  EXPECT_NEAR(e.schedule[1].start_s, 80, 1e-9);
  // UAV 1 meets the fire at the area the weak spray left: more than at 20 s, less than free.
  EXPECT_GT(e.schedule[1].start_area_m2, e.schedule[0].start_area_m2);
  EXPECT_LT(e.schedule[1].start_area_m2, kPi * std::pow(60 + kSpread * 80, 2));
}

TEST(Crews, ASecondMemberShortensAQuenchUnderWay) {
  // Radius 30 m: UAV 0 alone could do it (about 210 s); UAV 1 joins at 80 s.
  const Scenario s = line({0, -600}, {{200, 30}});
  const Evaluation e = evaluate(s, {{0}, {0}});
  const double expected = rk4_out_time(30, {20, 80}, 1e5);
  EXPECT_NEAR(e.fires[0].out_s, expected, 0.01);
  EXPECT_LT(e.fires[0].out_s, evaluate(s, {{0}, {}}).schedule[0].end_s);
}

TEST(Crews, AMemberArrivingAfterTheFireIsOutDoesNotGo) {
  // Fire 0 (r = 10 m) is out long before UAV 1 (5 km away) would arrive; UAV 1's route goes on
  // to fire 1 from its start, at the same time, as the skip policy does.
  const Scenario s = line({0, -5000}, {{100, 10}, {-4900, 10}});
  const Evaluation e = evaluate(s, {{0}, {0, 1}});
  EXPECT_EQ(e.metrics.infeasible, 0);
  EXPECT_EQ(e.fires[0].crew, (std::vector<int>{0}));
  ASSERT_EQ(e.schedule.size(), 3u);
  EXPECT_FALSE(e.schedule[1].feasible);          // UAV 1 on fire 0
  EXPECT_NEAR(e.schedule[2].start_s, 10, 1e-9);  // 100 m from its start at 10 m/s
  EXPECT_EQ(e.legs.size(), 2u);                  // UAV 0 to fire 0, UAV 1 to fire 1
  // Under visit it flies there, late, and goes on from fire 0.
  const Evaluation visit = evaluate(s, {{0}, {0, 1}}, {InfeasiblePolicy::visit});
  EXPECT_EQ(visit.legs.size(), 3u);
  EXPECT_NEAR(visit.schedule[2].start_s, 510 + 500, 1e-9);  // from fire 0, 5 km
}

TEST(Crews, ACrewThatCannotTakeTheFireLeavesWhenItsLastMemberDoesNotGo) {
  // r = 80 m: too large for UAV 0 (there at 20 s), whose spray slows the growth to
  // dr/dt = φs − φq/(2π·r) ≈ 0.03 m/s; by 500 s, when UAV 1 arrives, it is past two UAVs'
  // 90.9 m. UAV 1 does not go, and UAV 0 leaves then. Unserved, and out of reach: no team
  // assembled at its members' earliest arrivals (20 s and 500 s) could take it.
  const Scenario s = line({0, -4800}, {{200, 80}});
  const Evaluation e = evaluate(s, {{0}, {0}});
  EXPECT_EQ(e.metrics.infeasible, 1);
  EXPECT_EQ(e.fires[0].reason, UnservedReason::out_of_reach);
  EXPECT_FALSE(e.schedule[0].feasible);
  EXPECT_NEAR(e.schedule[0].end_s, 500, 1e-9);
  EXPECT_FALSE(e.schedule[1].feasible);
  EXPECT_EQ(e.legs.size(), 1u);
}

TEST(Crews, MembersWaitingOnEachOtherAreADeadlock) {
  // Two fires each too large for one UAV; UAV 0 takes a then b, UAV 1 takes b then a: each waits
  // at its first fire for the other, for ever.
  ScenarioSpec spec;
  spec.uavs = {{0, 0, {}, {}, "north"}, {1000, 0, {}, {}, "south"}};
  spec.fires = {{0, 100, kPi * 2500, 50, {}, {}, {}, "a"},
                {1000, 100, kPi * 2500, 50, {}, {}, {}, "b"}};
  const Scenario s(spec);
  const Routes loop{{0, 1}, {1, 0}};
  const auto text = crew_deadlock(s, loop);
  ASSERT_TRUE(text);
  EXPECT_EQ(*text,
            "the crews wait on each other: south waits at b for north, which waits at a for south "
            "(each fire too large for the part of its crew there)");
  EXPECT_THROW(evaluate(s, loop), InputError);
  EXPECT_EQ(evaluate_objective(s, loop).infeasible, s.num_fires() + 1);
  // Fires of r = 100 m need three UAVs: with a third spraying a beside north, the loop still
  // names the UAV to come, not the one beside it.
  ScenarioSpec three = spec;
  for (FireSpec& f : three.fires) f.initial_area = kPi * 100 * 100, f.radius = 100;
  three.uavs.push_back({0, 50, {}, {}, "third"});
  const auto text3 = crew_deadlock(Scenario(three), {{0, 1}, {1, 0}, {0}});
  ASSERT_TRUE(text3);
  EXPECT_EQ(*text3,
            "the crews wait on each other: south waits at b for north, which waits at a for south "
            "(each fire too large for the part of its crew there)");
  // The same crews in the same order are no loop.
  EXPECT_FALSE(crew_deadlock(s, {{0, 1}, {0, 1}}));
  EXPECT_EQ(evaluate(s, {{0, 1}, {0, 1}}).metrics.infeasible, 0);
}

TEST(Crews, AFireTwiceInOneRouteIsRefusedAndInTwoRoutesIsACrew) {
  const Scenario s = line({0, 0}, {{100, 10}, {200, 10}});
  EXPECT_EQ(*validate_routes(s, {{0, 1, 0}, {}}), "routes[0][2] names fire 0 twice in one route");
  EXPECT_FALSE(validate_routes(s, {{0, 1}, {1, 0}}));
  EXPECT_FALSE(has_crews(s, {{0}, {1}}));
  EXPECT_TRUE(has_crews(s, {{0, 1}, {1}}));
}

TEST(Crews, SmallestTeamAndReasonsByHand) {
  // Three UAVs at the origin, 200 m from the fires (arrival 20 s). Radii at 20 s: 10 m (one
  // UAV), 61.4 m (two: critical radii 45.5, 90.9, 136.4 m), 101.4 m (three), 150 m (none).
  const Scenario s = line({0, 0, 0}, {{200, 10}, {200, 60}, {200, 100}, {200, 148.6}});
  EXPECT_EQ(s.smallest_team(0), 1);
  EXPECT_EQ(s.smallest_team(1), 2);
  EXPECT_EQ(s.smallest_team(2), 3);
  EXPECT_EQ(s.smallest_team(3), 0);
  const Evaluation e = evaluate(s, {{0, 1}, {}, {}});
  EXPECT_TRUE(e.fires[0].served);
  EXPECT_EQ(e.fires[1].reason, UnservedReason::too_large);
  EXPECT_EQ(e.fires[2].reason, UnservedReason::not_sent);
  EXPECT_EQ(e.fires[3].reason, UnservedReason::out_of_reach);
  EXPECT_EQ(e.fires[2].smallest_team, 3);
}

// The smallest team against brute force over every subset of a mixed fleet (speeds, quench
// rates, release and loss times): a subset is assembled at the latest of its members' earliest
// starts, each flying straight from its start, and can take the fire iff the area then is below
// the critical area of its summed rate.
TEST(Crews, SmallestTeamIsTheBruteForceOne) {
  Rng rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    GeneratorOptions g;
    g.fires = 6;
    g.uavs = rng.uniform_int(1, 6);
    g.radius_max = 120;
    ScenarioSpec spec = generate_scenario(g, rng);
    for (UavSpec& u : spec.uavs) {
      u.speed = rng.uniform(5, 40);
      u.quench_rate = rng.uniform(5, 60);
      u.available_s = rng.bernoulli(0.3) ? rng.uniform(0, 100) : 0.0;
      if (rng.bernoulli(0.2)) u.lost_s = u.available_s + rng.uniform(1, 200);
    }
    const Scenario s(spec);
    for (int j = 0; j < s.num_fires(); ++j) {
      int fewest = 0;
      for (unsigned set = 1; set < (1u << s.num_uavs()); ++set) {
        double start = 0, rate = 0;
        bool there = true;
        for (int u = 0; u < s.num_uavs(); ++u) {
          if (!(set >> u & 1u)) continue;
          const double earliest =
              std::max(s.available(u) + s.flight_time_from_start(u, j), s.appears(j));
          there = there && earliest < s.lost(u);
          start = std::max(start, earliest);
          rate += s.quench_rate(u);
        }
        const int size = std::popcount(set);
        if (there && s.area_at(j, start) < s.fire_model(j).critical_area(rate) &&
            (fewest == 0 || size < fewest))
          fewest = size;
      }
      EXPECT_EQ(s.smallest_team(j), fewest) << "trial " << trial << " fire " << j;
    }
  }
}

// With every fire in one route the crew simulation is the per-route evaluation: on random
// scenarios with late fires, losses and mixed speeds, both policies, plans that leave fires out.
TEST(Crews, WithoutCrewsTheSimulationIsThePerRouteEvaluation) {
  Rng rng(2026);
  for (int trial = 0; trial < 300; ++trial) {
    GeneratorOptions g;
    g.fires = rng.uniform_int(1, 12);
    g.uavs = rng.uniform_int(1, 4);
    g.radius_max = 40;
    DynamicOptions d;
    d.late_fires = rng.uniform_int(0, 3);
    d.uav_losses = rng.uniform_int(0, g.uavs);
    ScenarioSpec spec = generate_dynamic_scenario(g, d, rng);
    for (UavSpec& u : spec.uavs) u.speed = rng.uniform(5, 30);
    const Scenario s(spec);
    Routes routes(s.num_uavs());
    for (int j = 0; j < s.num_fires(); ++j)
      if (rng.bernoulli(0.85)) {
        Route& r = routes[rng.uniform_int(0, s.num_uavs() - 1)];
        r.insert(r.begin() + rng.uniform_int(0, static_cast<int>(r.size())), j);
      }
    for (const InfeasiblePolicy policy : {InfeasiblePolicy::skip, InfeasiblePolicy::visit}) {
      const Evaluation fast = evaluate(s, routes, {policy});
      const Evaluation crew = evaluate_crews(s, routes, {policy});
      ASSERT_EQ(crew.metrics.infeasible, fast.metrics.infeasible) << "trial " << trial;
      EXPECT_NEAR(crew.metrics.total_quench_time_s, fast.metrics.total_quench_time_s,
                  1e-9 * (1 + fast.metrics.total_quench_time_s));
      EXPECT_NEAR(crew.metrics.completion_time_s, fast.metrics.completion_time_s,
                  1e-9 * (1 + fast.metrics.completion_time_s));
      EXPECT_NEAR(crew.metrics.mean_fer, fast.metrics.mean_fer, 1e-9);
      ASSERT_EQ(crew.schedule.size(), fast.schedule.size());
      for (std::size_t k = 0; k < fast.schedule.size(); ++k) {
        const Task &a = crew.schedule[k], &b = fast.schedule[k];
        EXPECT_EQ(a.feasible, b.feasible) << "trial " << trial << " task " << k;
        EXPECT_NEAR(a.start_s, b.start_s, 1e-9 * (1 + b.start_s));
        EXPECT_NEAR(a.end_s, b.end_s, 1e-9 * (1 + b.end_s));
        EXPECT_NEAR(a.arrive_s, b.arrive_s, 1e-9 * (1 + b.arrive_s));
      }
      ASSERT_EQ(crew.legs.size(), fast.legs.size());
      for (std::size_t k = 0; k < fast.legs.size(); ++k) {
        EXPECT_EQ(crew.legs[k].task, fast.legs[k].task);
        EXPECT_NEAR(crew.legs[k].depart_s, fast.legs[k].depart_s,
                    1e-9 * (1 + fast.legs[k].depart_s));
      }
      for (int j = 0; j < s.num_fires(); ++j) {
        EXPECT_EQ(crew.fires[j].served, fast.fires[j].served);
        EXPECT_EQ(crew.fires[j].reason, fast.fires[j].reason);
      }
      const Objective o = crew_objective(s, routes, policy);
      EXPECT_EQ(o.infeasible, fast.metrics.infeasible);
    }
  }
}

// crew_objective simulates only where crews couple the routes (src/schedule/crews.cpp,
// CoupledRun); the full pass of evaluate_crews() is its oracle, to the bit, on random plans with
// crews: late fires, UAVs lost (some mid-quench), mixed speeds and quench rates, wind-driven
// fires, fires too large for one UAV, members that do not go, crews waiting on each other, both
// policies. The counts at the end make sure each of those happened.
TEST(Crews, TheCoupledObjectiveIsTheFullPassToTheBit) {
  Rng rng(21);
  int plans = 0, deadlocks = 0, crews_served = 0, crews_unserved = 0, waited = 0, lost_spraying = 0,
      stayed_away = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    GeneratorOptions g;
    g.fires = rng.uniform_int(1, 10);
    g.uavs = rng.uniform_int(1, 5);
    g.radius_max = rng.uniform(10, 90);
    g.width = g.height = rng.uniform(300, 2000);
    DynamicOptions d;
    d.late_fires = rng.uniform_int(0, 3);
    d.uav_losses = rng.uniform_int(0, g.uavs);
    d.loss_window = rng.uniform(50, 800);
    ScenarioSpec spec = generate_dynamic_scenario(g, d, rng);
    for (UavSpec& u : spec.uavs) {
      if (rng.bernoulli(0.5)) u.speed = rng.uniform(5, 40);
      if (rng.bernoulli(0.5)) u.quench_rate = rng.uniform(5, 60);
      if (rng.bernoulli(0.2)) u.available_s = rng.uniform(0, 200);
    }
    for (FireSpec& f : spec.fires)
      if (rng.bernoulli(0.3))
        f.wind_speed = rng.uniform(0, 8), f.wind_from_deg = rng.uniform(0, 360);
    const Scenario s(spec);
    // Each fire in 0 to 3 routes (most often 1 or 2), at random places.
    Routes routes(s.num_uavs());
    for (int j = 0; j < s.num_fires(); ++j) {
      const int copies = std::min(s.num_uavs(), rng.uniform_int(0, 3));
      std::vector<int> uavs(s.num_uavs());
      for (int u = 0; u < s.num_uavs(); ++u) uavs[u] = u;
      rng.shuffle(std::span(uavs));
      for (int k = 0; k < copies; ++k) {
        Route& r = routes[uavs[k]];
        r.insert(r.begin() + rng.uniform_int(0, static_cast<int>(r.size())), j);
      }
    }
    for (const InfeasiblePolicy policy : {InfeasiblePolicy::skip, InfeasiblePolicy::visit}) {
      ++plans;
      const Objective fast = crew_objective(s, routes, policy);
      Evaluation full;
      try {
        full = evaluate_crews(s, routes, {policy});
      } catch (const InputError&) {
        ++deadlocks;
        const Objective locked = deadlocked_objective(s);
        EXPECT_EQ(fast.unserved_weight, locked.unserved_weight) << "trial " << trial;
        EXPECT_EQ(fast.infeasible, locked.infeasible) << "trial " << trial;
        EXPECT_TRUE(crew_deadlock(s, routes, policy).has_value()) << "trial " << trial;
        continue;
      }
      EXPECT_FALSE(crew_deadlock(s, routes, policy).has_value()) << "trial " << trial;
      const Objective oracle = full.objective();
      EXPECT_EQ(fast.unserved_weight, oracle.unserved_weight) << "trial " << trial;
      EXPECT_EQ(fast.infeasible, oracle.infeasible) << "trial " << trial;
      EXPECT_EQ(std::bit_cast<std::uint64_t>(fast.total_quench),
                std::bit_cast<std::uint64_t>(oracle.total_quench))
          << "trial " << trial << ": " << fast.total_quench << " vs " << oracle.total_quench;
      if (has_crews(s, routes)) {
        const Objective dispatched = evaluate_objective(s, routes, policy);
        EXPECT_EQ(std::bit_cast<std::uint64_t>(dispatched.total_quench),
                  std::bit_cast<std::uint64_t>(oracle.total_quench));
      }
      for (const FireOutcome& f : full.fires)
        if (f.crew.size() > 1) ++(f.served ? crews_served : crews_unserved);
      for (const Task& t : full.schedule) {
        if (t.start_s > std::max(t.arrive_s, s.appears(t.fire))) ++waited;
        if (!t.feasible && t.end_s > t.start_s && t.end_s == s.lost(t.uav)) ++lost_spraying;
        if (!t.feasible && t.end_s == t.start_s) ++stayed_away;
      }
    }
  }
  std::printf(
      "%d plans: %d deadlocks, crews %d served, %d unserved; %d waits for the pass, "
      "%d members lost spraying, %d not going\n",
      plans, deadlocks, crews_served, crews_unserved, waited, lost_spraying, stayed_away);
  EXPECT_GT(deadlocks, 20);
  EXPECT_GT(crews_served, 500);
  EXPECT_GT(crews_unserved, 100);
  EXPECT_GT(waited, 20);
  EXPECT_GT(lost_spraying, 20);
  EXPECT_GT(stayed_away, 1000);
}

// The objective of a plan with crews is its evaluation's, and a plan with crews scores its
// crews: evaluate_objective dispatches on has_crews().
TEST(Crews, TheObjectiveIsTheEvaluations) {
  const Scenario s = line({0, -600}, {{200, 60}, {300, 10}});
  const Routes routes{{0, 1}, {0}};
  const Evaluation e = evaluate(s, routes);
  const Objective o = evaluate_objective(s, routes);
  EXPECT_EQ(o.infeasible, e.metrics.infeasible);
  EXPECT_EQ(o.total_quench, e.metrics.total_quench_time_s);
  EXPECT_TRUE(e.fires[0].served);
}

}  // namespace
}  // namespace garst::crews_test
