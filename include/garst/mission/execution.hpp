// A plan carried out through time (docs/dynamic.md#executing-a-plan): the part of a mission that
// both `garst simulate` and `garst serve` run. Between two events nothing happens that the planner
// does not know, so the plan's future is the evaluator's schedule of the re-plan problem
// (state.hpp), cut at the next event; this class keeps the state, the plan's remainder and the
// record of what was flown, and applies the events that change them.
#pragma once

#include <optional>
#include <vector>

#include "garst/mission/simulator.hpp"
#include "garst/mission/state.hpp"

namespace garst::mission {

class Execution {
 public:
  // Every UAV idle at its start and every fire unknown, at t = 0; fires are reported with
  // fire_appears(). `crews`: the mission plans crews (MissionState::crews).
  explicit Execution(const ScenarioSpec& mission, bool crews = false);
  // From a state kept elsewhere (a service's snapshot), with the plan then in force and the
  // quenches under way (one per quenching UAV: its start, from which a loss makes it regrow).
  Execution(MissionState state, Routes plan, const std::vector<ExecutedTask>& open_quenches);

  const MissionState& state() const { return state_; }
  const Routes& plan() const { return plan_; }  // mission indices: fires not started on
  const std::vector<ExecutedTask>& tasks() const { return tasks_; }
  const std::vector<Flight>& flights() const { return flights_; }
  const std::vector<StopVisit>& stops() const { return stops_; }
  // With supplies: the earliest end of a spray under way that will leave its fire burning (the
  // UAV's tank runs dry), INFINITY if none. The fire is not in a re-plan until then, so a plan
  // made meanwhile cannot send the UAV back: the mission re-plans at that time.
  double next_dry_end() const;
  // Whether UAV `uav` is quenching a fire it will leave burning, its tank dry.
  bool sprays_dry(int uav) const;
  // The quenches under way, one per quenching UAV.
  std::vector<ExecutedTask> open_quenches() const;

  // Carries out the plan from the state's time to `t` (INFINITY: to its end). `world` gives the
  // fires' growth; `online` is what the planner knows (the re-plan problems are made from it).
  void execute_until(const Scenario& world, const ScenarioSpec& online, double t);
  // A new plan (mission indices) from the state's time on. `problem`, when given, is the re-plan
  // problem of the current state, kept so the next execution need not build it again.
  void set_plan(Routes plan, std::optional<ReplanProblem> problem = std::nullopt);

  // Events at the state's time.
  void fire_appears(int fire, double area_m2);  // fire (index) is reported burning
  void add_fire();  // the mission gained a fire (unknown until it appears)
  void uav_lost(const Scenario& world, int uav);
  // A fire confirmed out: a UAV quenching it is done (its quench ends now) and idle at the fire.
  void fire_out(int fire);
  // A UAV that is idle or flying reports where it is (a flight keeps its target).
  void uav_position(int uav, double x, double y);
  // A burning fire past the critical area of every UAV still flying can no longer be put out.
  void mark_escaped(const Scenario& world);

 private:
  void execute_uav(const ReplanProblem& p, int k, const Evaluation& e, std::size_t begin,
                   std::size_t end, double te, Route& remaining);
  // With supplies (docs/dynamic.md#tank-and-battery-levels): `route` is the problem's route k,
  // walked item by item, stops included; `regrown` collects, per fire a dry spray left burning
  // by te, when it left and the area it left.
  struct Regrowth {
    double from_s = 0, area_m2 = 0;
  };
  void execute_supplied_uav(const Scenario& world, const ReplanProblem& p, int k,
                            const Route& route, const Evaluation& e, std::size_t first_task,
                            std::size_t first_stop, double te, Route& remaining,
                            std::vector<std::optional<Regrowth>>& regrown);
  bool end_commitment(const Scenario& world, int u, double te,
                      std::vector<std::optional<Regrowth>>& regrown);
  void record_task(int u, int fire, const Task& t, bool continued);
  void settle_crew_fires(const ReplanProblem& p, const Evaluation& e, double te);
  void close_flight(int uav, const Point& to, double t, bool diverted, bool lost);

  MissionState state_;
  Routes plan_;
  std::optional<ReplanProblem> planned_;  // the re-plan problem of state_, while it is current
  std::vector<std::optional<Flight>> open_flight_;  // per UAV: the leg under way
  std::vector<int> open_task_;  // per UAV: its quench under way (index in tasks_), or -1
  std::vector<ExecutedTask> tasks_;
  std::vector<Flight> flights_;
  std::vector<StopVisit> stops_;
};

// The mission's plans are scored as its execution runs: a UAV skips a task it reaches too late.
EvaluationOptions mission_evaluation(double kappa);

}  // namespace garst::mission
