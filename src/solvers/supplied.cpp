#include "supplied.hpp"

#include <algorithm>
#include <cmath>

#include "garst/schedule/crews.hpp"
#include "garst/schedule/supplies.hpp"
#include "garst/search/stop_moves.hpp"
#include "garst/solvers/budget.hpp"
#include "garst/util/error.hpp"

namespace garst {
namespace {

// A plan's fires in the order of their first visits, each once, without stops: what a solver
// that plans no stops can take as its warm start.
Routes fires_only(const Scenario& s, const Routes& routes) {
  Routes out;
  std::vector<char> seen(s.num_fires(), 0);
  for (const Route& route : routes) {
    Route fires;
    for (const int item : route)
      if (!is_stop(item) && !seen[item]) {
        seen[item] = 1;
        fires.push_back(item);
      }
    out.push_back(std::move(fires));
  }
  return out;
}

// Stop moves get at most this many route evaluations from each of their two starts; a pass over
// a 25-fire plan of 5 UAVs at 3 refill points scores about 2 000.
constexpr std::int64_t kMaxStopEvaluations = 400'000;

// Under a time limit the search of the fires takes this share and the stop moves the rest
// (docs/memetic.md#refill-stops), as the crew moves do (solvers/memetic.cpp).
constexpr double kFireSearchShare = 0.8;

class SuppliedSolver final : public Solver {
 public:
  SuppliedSolver(std::unique_ptr<Solver> inner, bool searches_stops, bool plans_stops, bool crews)
      : inner_(std::move(inner)),
        searches_stops_(searches_stops),
        plans_stops_(plans_stops),
        crews_(crews),
        is_greedy_(inner_->name() == "greedy") {}

  std::string name() const override { return inner_->name(); }
  bool takes_default_budget() const override { return inner_->takes_default_budget(); }

  SolveResult solve(const Scenario& scenario, Rng& rng,
                    const SolveOptions& options) const override {
    // exact plans the stops itself (docs/exact.md#tanks-batteries-and-stops).
    if (!scenario.has_supplies() || plans_stops_) return inner_->solve(scenario, rng, options);
    refuse_what_is_not_modelled();
    SolveBudget budget(options);
    const InfeasiblePolicy policy = options.evaluation.policy;
    // greedy's rule is a construction of its own (docs/model.md#the-refill-rule): greedy's
    // plan, and the floor of memetic's; the other solvers plan the fires, then take the rule.
    SolveResult result;
    if (is_greedy_)
      result.routes = greedy_supplied_routes(scenario);
    else
      result = fires_then_rule(scenario, rng, options);
    if (searches_stops_) {
      // Both starts improved, the better kept: never worse than greedy's rule
      // (docs/memetic.md#refill-stops). greedy's sees the tanks when it picks its fires, the
      // search's plan of the fires does not.
      Routes greedy = greedy_supplied_routes(scenario);
      const auto improve = [&](Routes& routes) {
        return search::improve_stops(
            scenario, routes, policy, [&] { return budget.out_of_time(); }, kMaxStopEvaluations);
      };
      const search::StopSearchStats stats = improve(result.routes);
      const search::StopSearchStats from_greedy = improve(greedy);
      if (evaluate_objective(scenario, greedy, policy) <
          evaluate_objective(scenario, result.routes, policy))
        result.routes = greedy;
      result.report.extra["stop_moves"] = stats.moves + from_greedy.moves;
      result.report.extra["stop_evaluations"] = stats.evaluations + from_greedy.evaluations;
    }
    drop_wasted_items(scenario, result.routes, policy);
    if (options.initial_routes && evaluate_objective(scenario, *options.initial_routes, policy) <
                                      evaluate_objective(scenario, result.routes, policy))
      result.routes = *options.initial_routes;
    result.report.extra["refills"] = searches_stops_ ? "rule, then stop moves"
                                     : is_greedy_    ? "greedy's rule"
                                                     : "rule";
    return result;
  }

 private:
  // The inner solver's plan of the fires, made on the scenario without supplies (a warm start
  // enters as its fires), with the refill rule's stops.
  SolveResult fires_then_rule(const Scenario& scenario, Rng& rng,
                              const SolveOptions& options) const {
    const Scenario plain(without_supplies(scenario.spec()));
    SolveOptions plain_options = options;
    plain_options.bound = nullptr;  // the bound is the real scenario's
    if (searches_stops_ && std::isfinite(options.time_limit_s))
      plain_options.time_limit_s = kFireSearchShare * options.time_limit_s;
    if (options.initial_routes)
      plain_options.initial_routes = fires_only(scenario, *options.initial_routes);
    SolveResult result = inner_->solve(plain, rng, plain_options);
    if (has_crews(plain, result.routes))
      throw RefusedError("crews are not modelled with tanks, batteries or stops yet");
    result.routes = with_refill_rule(scenario, result.routes);
    return result;
  }

  void refuse_what_is_not_modelled() const {
    if (crews_) throw RefusedError("crews are not modelled with tanks, batteries or stops yet");
  }

  std::unique_ptr<Solver> inner_;
  bool searches_stops_, plans_stops_, crews_, is_greedy_;
};

}  // namespace

ScenarioSpec without_supplies(ScenarioSpec spec) {
  spec.bases.clear();
  spec.water_points.clear();
  for (UavSpec& u : spec.uavs) {
    u.tank_s.reset();
    u.endurance_s.reset();
    u.base.reset();
    u.tank_left_s.reset();
    u.battery_left_s.reset();
  }
  return spec;
}

// Why (docs/memetic.md#refill-stops): such a visit or stop spends water, battery and time that a
// mission takes from the fires reported later, for nothing the objective counts.
void drop_wasted_items(const Scenario& s, Routes& routes, InfeasiblePolicy policy) {
  const Evaluation e = evaluate(s, routes, {policy, 0.0});
  Objective best = e.objective();
  const auto wasted = [&](int item, bool stops) {
    return stops ? is_stop(item) : !is_stop(item) && !e.fires[item].served;
  };
  for (const bool stops : {false, true})
    for (Route& route : routes)
      for (std::size_t i = 0; i < route.size();) {
        const int item = route[i];
        if (!wasted(item, stops)) {
          ++i;
          continue;
        }
        route.erase(route.begin() + static_cast<std::ptrdiff_t>(i));
        // A stop between two visits of one fire stays: a route may not name it twice without.
        const bool valid = !stops || !supplied_routes_problem(s, routes);
        const Objective without = valid ? evaluate_objective(s, routes, policy) : best;
        if (valid && !(best < without)) {
          best = without;
          continue;
        }
        route.insert(route.begin() + static_cast<std::ptrdiff_t>(i), item);
        ++i;
      }
}

std::unique_ptr<Solver> with_supplies(std::unique_ptr<Solver> solver, bool searches_stops,
                                      bool plans_stops, bool crews) {
  return std::make_unique<SuppliedSolver>(std::move(solver), searches_stops, plans_stops, crews);
}

}  // namespace garst
