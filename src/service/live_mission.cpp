#include "garst/service/live_mission.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>

#include "garst/io/json_fields.hpp"
#include "garst/io/mission_io.hpp"
#include "garst/io/scenario_io.hpp"
#include "garst/io/solution_io.hpp"
#include "garst/mission/insertion.hpp"
#include "garst/solvers/solver.hpp"
#include "garst/util/error.hpp"

namespace garst::service {

using nlohmann::json;

namespace {

constexpr const char* kEvent = "event";

// A mission's scenario says what is known at t = 0; what happens later comes as events.
void check_static(const ScenarioSpec& s) {
  mission::refuse_supplies(s);
  for (std::size_t j = 0; j < s.fires.size(); ++j)
    if (s.fires[j].appears_s > 0)
      throw InputError("scenario: fires[" + std::to_string(j) +
                       "].appears_s must be 0 in a service mission (got " +
                       show_json(s.fires[j].appears_s) +
                       "): report a later fire with a fires_reported event");
  for (std::size_t i = 0; i < s.uavs.size(); ++i)
    if (s.uavs[i].lost_s)
      throw InputError("scenario: uavs[" + std::to_string(i) +
                       "].lost_s is not allowed in a service mission: post a uav_lost event");
}

}  // namespace

mission::SimulateOptions MissionOptions::simulate_options() const {
  mission::SimulateOptions o;
  o.solver = solver;
  o.replan = mission::ReplanPolicy::reoptimise;
  o.plan.time_limit_s = replan_time_limit_s;
  o.plan.evaluation_limit = replan_evaluations;
  o.plan.evaluation.kappa = kappa;
  if (crews) o.solver_options["crews"] = true;
  o.clairvoyant = false;
  return o;
}

json options_to_json(const MissionOptions& o) {
  json out = {{"solver", o.solver},
              {"replan_time_limit_s", o.replan_time_limit_s},
              {"replan_evaluations", o.replan_evaluations},
              {"seed", io::seed_to_json(o.seed)},
              {"kappa", o.kappa}};
  if (o.crews) out["crews"] = true;  // absent: a mission without crews, as stored before them
  if (o.map_centre) out["map_centre"] = *o.map_centre;
  return out;
}

MissionOptions parse_options(const json& doc, const std::string& label, bool stored) {
  const io::Fields f(doc, label, "");
  if (stored)
    f.allow_only({"solver", "replan_time_limit_s", "replan_evaluations", "seed", "kappa", "crews",
                  "map_centre"});
  else
    f.allow_only({"solver", "replan_time_limit_s", "replan_evaluations", "seed", "kappa", "crews"});
  MissionOptions o;
  if (const auto solver = f.optional_string("solver")) o.solver = *solver;
  if (const auto t = f.optional_in_range("replan_time_limit_s", 0.001, 3600, "s"))
    o.replan_time_limit_s = *t;
  if (const auto e = f.optional_in_range("replan_evaluations", 0, 1e12, ""))
    o.replan_evaluations = static_cast<std::int64_t>(*e);
  if (f.has("seed")) o.seed = io::parse_seed(doc.at("seed"), label, "seed");
  if (const auto k = f.optional_in_range("kappa", 0, 1e12, "s")) o.kappa = *k;
  o.crews = f.has("crews") && f.boolean("crews");
  if (stored && f.has("map_centre"))
    o.map_centre = doc.at("map_centre").get<std::array<double, 2>>();
  const auto names = solver_names();
  if (std::find(names.begin(), names.end(), o.solver) == names.end())
    f.fail("solver", "is not a solver (got " + show_json(o.solver) + ")");
  if (o.crews) {  // refused now, not by the background planner later
    try {
      make_solver(o.solver, {{"crews", true}});
    } catch (const InputError&) {
      f.fail("crews", "is true, but solver " + o.solver +
                          " plans one UAV per fire (garst solvers: those with option crews)");
    }
  }
  return o;
}

LiveMission::LiveMission(ScenarioSpec scenario, MissionOptions options)
    : scenario_(std::move(scenario)),
      options_(std::move(options)),
      run_(scenario_, options_.crews) {
  check_static(scenario_);
  rebuild_world();
  for (int j = 0; j < world_->num_fires(); ++j) run_.fire_appears(j, world_->initial_area(j));
  run_.mark_escaped(*world_);
}

LiveMission::LiveMission(const json& snapshot, MissionOptions options)
    : options_(std::move(options)), run_(scenario_) {
  io::StateFile file = io::parse_state(snapshot.at("state"), "snapshot");
  scenario_ = std::move(file.scenario);
  std::vector<mission::ExecutedTask> quenches;
  for (const json& q : snapshot.at("quenches"))
    quenches.push_back({q.at("uav").get<int>(), q.at("fire").get<int>(),
                        q.at("start_s").get<double>(), q.at("start_area_m2").get<double>(), 0, 0,
                        true});
  run_ = mission::Execution(std::move(file.state), snapshot.at("plan").get<Routes>(), quenches);
  seq_ = snapshot.at("seq").get<std::int64_t>();
  rebuild_world();
}

json LiveMission::snapshot() const {
  json quenches = json::array();
  for (const mission::ExecutedTask& t : run_.open_quenches())
    quenches.push_back({{"uav", t.uav},
                        {"fire", t.fire},
                        {"start_s", t.start_s},
                        {"start_area_m2", t.start_area_m2}});
  return {{"seq", seq_},
          {"state", io::state_to_json(scenario_, run_.state())},
          {"plan", run_.plan()},
          {"quenches", quenches}};
}

void LiveMission::rebuild_world() { world_ = std::make_shared<const Scenario>(scenario_); }

namespace {

// The index of the UAV or fire that event[key] names by its id.
template <class Specs>
int index_by_id(const json& event, const char* key, const Specs& specs, const char* what) {
  const io::Fields f(event, kEvent, "");
  const auto id = f.optional_id(key);
  if (!id) f.fail(key, "is missing");
  for (std::size_t k = 0; k < specs.size(); ++k)
    if (specs[k].id == *id) return static_cast<int>(k);
  f.fail(key, std::string("is not a ") + what + " of the mission (got " + show_json(*id) + ")");
}

}  // namespace

int LiveMission::uav_index(const json& event) const {
  return index_by_id(event, "uav", scenario_.uavs, "UAV");
}

int LiveMission::fire_index(const json& event) const {
  return index_by_id(event, "fire", scenario_.fires, "fire");
}

// A satellite pass: fires new to the mission, each with an id, read as a scenario's fires are
// (errors name event.fires[k]); they are reported now, at their given size.
void LiveMission::apply_fires(const json& event, double t) {
  const io::Fields f(event, kEvent, "");
  const json& fires = f.array("fires", io::kMaxFires);
  if (fires.empty()) f.fail("fires", "must list at least one fire");
  if (scenario_.fires.size() + fires.size() > io::kMaxFires)
    f.fail("fires", "would make the mission more than " + std::to_string(io::kMaxFires) + " fires");
  json doc = io::scenario_to_json(scenario_);
  doc["fires"] = fires;
  const ScenarioSpec reported = io::parse_scenario(doc, kEvent);
  for (std::size_t k = 0; k < fires.size(); ++k) {
    const io::Fields fire(fires[k], kEvent, "fires[" + std::to_string(k) + "]");
    if (!fire.has("id")) fire.fail("id", "is missing: a reported fire needs an id");
    if (fire.has("appears_s"))
      fire.fail("appears_s", "is not allowed: a reported fire appears at the event's t_s");
    for (const FireSpec& known : scenario_.fires)
      if (known.id == reported.fires[k].id)
        fire.fail("id", "is already a fire of the mission (got " + show_json(known.id) + ")");
  }
  for (FireSpec spec : reported.fires) {
    spec.appears_s = t;
    scenario_.fires.push_back(std::move(spec));
    run_.add_fire();
  }
  rebuild_world();
  for (std::size_t j = scenario_.fires.size() - fires.size(); j < scenario_.fires.size(); ++j)
    run_.fire_appears(static_cast<int>(j), world_->initial_area(static_cast<int>(j)));
}

LiveMission LiveMission::applied(const json& event) const {
  if (!event.is_object()) throw InputError(std::string(kEvent) + ": must be a JSON object");
  const io::Fields f(event, kEvent, "");
  const auto type = f.optional_string("type");
  if (!type) f.fail("type", "is missing");
  static constexpr std::array<std::string_view, 4> kTypes{"fires_reported", "uav_position",
                                                          "uav_lost", "fire_out"};
  if (std::find(kTypes.begin(), kTypes.end(), *type) == kTypes.end())
    f.fail("type", "must be fires_reported, uav_position, uav_lost or fire_out (got " +
                       show_json(*type) + ")");
  if (!f.has("t_s")) f.fail("t_s", "is missing");
  const double t = f.time_or_zero("t_s");
  if (t < run_.state().t_s)
    f.fail("t_s", "must not be before the mission's time " + show_json(run_.state().t_s) +
                      " s (got " + show_json(event.at("t_s")) + ")");
  LiveMission next = *this;
  Route pool_gains;  // fires the event adds to those to put out: they go into the plan
  if (*type == "fires_reported") {
    f.allow_only({"type", "t_s", "fires"});
    next.run_.execute_until(*next.world_, next.scenario_, t);
    next.apply_fires(event, t);
    for (std::size_t j = scenario_.fires.size(); j < next.scenario_.fires.size(); ++j)
      pool_gains.push_back(static_cast<int>(j));
  } else if (*type == "uav_position") {
    f.allow_only({"type", "t_s", "uav", "x", "y"});
    const int uav = uav_index(event);
    const double x = f.coordinate("x"), y = f.coordinate("y");
    next.run_.execute_until(*next.world_, next.scenario_, t);
    const mission::UavState& u = next.run_.state().uavs[uav];
    if (u.activity == mission::UavActivity::lost) f.fail("uav", "is lost");
    // A quenching UAV is at its fire until the quench ends: a re-plan never interrupts a quench,
    // so its report is logged and changes nothing (telemetry streams report every UAV).
    if (u.activity != mission::UavActivity::quenching) next.run_.uav_position(uav, x, y);
  } else if (*type == "uav_lost") {
    f.allow_only({"type", "t_s", "uav"});
    const int uav = uav_index(event);
    next.run_.execute_until(*next.world_, next.scenario_, t);
    const mission::UavState& u = next.run_.state().uavs[uav];
    if (u.activity == mission::UavActivity::lost) f.fail("uav", "is already lost");
    pool_gains = next.run_.plan()[uav];  // its route, and the fire it was quenching
    if (u.activity == mission::UavActivity::quenching) pool_gains.push_back(u.fire);
    next.run_.uav_lost(*next.world_, uav);
  } else {  // fire_out
    f.allow_only({"type", "t_s", "fire"});
    const int fire = fire_index(event);
    next.run_.execute_until(*next.world_, next.scenario_, t);
    if (next.run_.state().fires[fire].status == mission::FireStatus::out)
      f.fail("fire", "is already out");
    next.run_.fire_out(fire);
  }
  next.run_.mark_escaped(*next.world_);
  next.insert_into_plan(std::move(pool_gains));
  ++next.seq_;
  return next;
}

// The fires an event adds to the pool go to their cheapest place in the plan in force, in
// index order, as a re-plan's warm start puts them (mission::warm_start); one that no place
// serves waits for the next re-plan. Fires that no place served before are not tried again at
// every event: a position report would otherwise cost an insertion attempt per unserved fire.
void LiveMission::insert_into_plan(Route fires) {
  std::sort(fires.begin(), fires.end());
  std::erase_if(
      fires, [&](int j) { return run_.state().fires[j].status != mission::FireStatus::burning; });
  if (fires.empty()) return;
  mission::ReplanProblem p = mission::make_replan_problem(scenario_, run_.state(), world_.get());
  Routes routes = p.from_mission(run_.plan());
  std::size_t k = 0;
  for (std::size_t f = 0; f < p.mission_fire.size() && k < fires.size(); ++f) {
    if (p.mission_fire[f] != fires[k]) continue;
    mission::insert_cheapest(p.scenario, routes, static_cast<int>(f));
    ++k;
  }
  Routes in_mission = p.to_mission(routes, static_cast<int>(scenario_.uavs.size()));
  run_.set_plan(std::move(in_mission), std::move(p));
}

// `problem_routes` (the problem's indices) on `problem`, as the evaluator schedules them.
mission::ReplanResult LiveMission::scheduled(mission::ReplanProblem problem,
                                             const Routes& problem_routes) const {
  Evaluation evaluation =
      evaluate(problem.scenario, problem_routes, mission::mission_evaluation(options_.kappa));
  Routes in_mission = problem.to_mission(problem_routes, static_cast<int>(scenario_.uavs.size()));
  return {std::move(in_mission), std::move(evaluation), std::move(problem), false, 0};
}

mission::ReplanResult LiveMission::plan_in_force() const {
  mission::ReplanProblem problem =
      mission::make_replan_problem(scenario_, run_.state(), world_.get());
  const Routes mine = problem.from_mission(run_.plan());
  return scheduled(std::move(problem), mine);
}

json LiveMission::adopt(const Routes& routes, bool budget_cut) {
  mission::ReplanProblem problem =
      mission::make_replan_problem(scenario_, run_.state(), world_.get());
  const Routes mine = mission::warm_start(problem, routes, mission::ReplanPolicy::insert);
  mission::ReplanResult r = scheduled(std::move(problem), mine);
  r.budget_cut = budget_cut;
  json doc = io::replan_to_json(scenario_, r, options_.solver, options_.seed);
  doc["t_s"] = run_.state().t_s;
  run_.set_plan(std::move(r.routes), std::move(r.problem));  // the problem built once, kept
  return doc;
}

namespace {

// {lon, lat} of `object` as {x, y}, in place.
void to_plane(json& object, const std::string& where, const io::LocalProjection* projection) {
  if (!object.is_object() || !(object.contains("lon") || object.contains("lat"))) return;
  const io::Fields f(object, kEvent, where);
  if (!projection)
    f.fail("lon", "needs a mission made from a GeoJSON scenario (this one has no map): give x, y");
  if (f.has("x") || f.has("y")) f.fail("lon", "and x, y are both given: give one");
  if (!f.has("lon") || !f.has("lat")) f.fail(f.has("lon") ? "lat" : "lon", "is missing");
  const double lon = f.number("lon"), lat = f.number("lat");
  if (!(lon >= -180 && lon <= 180) || !(lat >= -90 && lat <= 90))
    f.fail("lon", "and lat must be degrees in [-180, 180] and [-90, 90]");
  const io::PlanePoint p = projection->forward({lon, lat});
  object.erase("lon");
  object.erase("lat");
  object["x"] = p.x;
  object["y"] = p.y;
}

}  // namespace

json event_in_plane(const json& event, const io::LocalProjection* projection) {
  json out = event;
  to_plane(out, "", projection);
  if (out.is_object() && out.contains("fires") && out["fires"].is_array())
    for (std::size_t k = 0; k < out["fires"].size(); ++k)
      to_plane(out["fires"][k], "fires[" + std::to_string(k) + "]", projection);
  return out;
}

mission::ReplanResult plan_mission(const PlanningInput& input, const MissionOptions& options,
                                   std::int64_t version, const std::atomic<bool>* interrupt) {
  mission::SimulateOptions o = options.simulate_options();
  o.plan.interrupt = interrupt;
  const bool first = version == 1;
  if (first) o.solver = "greedy";
  // One generator per plan, from the mission's seed and the plan's version: a plan made again
  // from the same state with an evaluation budget is the same plan.
  Rng rng(options.seed + static_cast<std::uint64_t>(version) * 0x9E3779B97F4A7C15ULL);
  return mission::replan(input.scenario, input.state, rng, o, first ? Routes{} : input.plan);
}

}  // namespace garst::service
