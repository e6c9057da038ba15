#include "garst/io/mission_io.hpp"

#include <map>
#include <utility>

#include "garst/io/json_fields.hpp"
#include "garst/io/output.hpp"
#include "garst/io/scenario_io.hpp"
#include "garst/io/solution_io.hpp"
#include "garst/util/error.hpp"

namespace garst::io {

using nlohmann::json;
using namespace garst::mission;

namespace {

json point(const Point& p) { return json::array({p[0], p[1]}); }

json tasks_to_json(const Scenario& s, const std::vector<ExecutedTask>& tasks) {
  json out = json::array();
  for (const ExecutedTask& t : tasks)
    out.push_back({{"uav", t.uav},
                   {"uav_id", s.spec().uavs[t.uav].id},
                   {"fire", t.fire},
                   {"fire_id", s.spec().fires[t.fire].id},
                   {"start_s", t.start_s},
                   {"start_area_m2", t.start_area_m2},
                   {"quench_s", t.quench_s},
                   {"end_s", t.end_s},
                   {"completed", t.completed}});
  if (s.has_supplies())  // a dry spray left its fire burning (docs/dynamic.md#metrics)
    for (std::size_t k = 0; k < tasks.size(); ++k) out[k]["tank_empty"] = tasks[k].tank_empty;
  return out;
}

// A flight's target: its fire, or with supplies the refill point it flies to (`stop`).
json flights_to_json(const Scenario& s, const std::vector<Flight>& flights) {
  json out = json::array();
  for (const Flight& f : flights) {
    json j = {{"uav", f.uav}};
    if (f.point >= 0)
      j["stop"] = s.point(f.point).id;
    else
      j["fire"] = f.fire;
    j.update({{"depart_s", f.depart_s},
              {"from", point(f.from)},
              {"to", point(f.to)},
              {"arrive_s", f.arrive_s},
              {"diverted", f.diverted},
              {"lost", f.lost}});
    out.push_back(std::move(j));
  }
  return out;
}

json replans_to_json(const std::vector<Replan>& replans) {
  json out = json::array();
  for (const Replan& r : replans)
    out.push_back({{"t_s", r.t_s},
                   {"trigger", r.trigger},
                   {"known_fires", r.known_fires},
                   {"planned_fires", r.planned_fires},
                   {"cpu_s", r.cpu_s},
                   {"budget_cut", r.budget_cut}});
  return out;
}

const std::map<std::string, UavActivity>& activities() {
  static const std::map<std::string, UavActivity> m = {{"idle", UavActivity::idle},
                                                       {"flying", UavActivity::flying},
                                                       {"quenching", UavActivity::quenching},
                                                       {"refilling", UavActivity::refilling},
                                                       {"lost", UavActivity::lost}};
  return m;
}

const std::map<std::string, FireStatus>& statuses() {
  static const std::map<std::string, FireStatus> m = {{"unknown", FireStatus::unknown},
                                                      {"burning", FireStatus::burning},
                                                      {"quenching", FireStatus::quenching},
                                                      {"out", FireStatus::out},
                                                      {"escaped", FireStatus::escaped}};
  return m;
}

template <class Enum>
Enum one_of(const Fields& f, const char* key, const std::map<std::string, Enum>& names) {
  const std::optional<std::string> text = f.optional_string(key);
  if (!text) f.fail(key, "is missing");
  const auto it = names.find(*text);
  if (it == names.end()) {
    std::string known;
    for (const auto& [name, value] : names) known += (known.empty() ? "" : ", ") + name;
    f.fail(key, "must be one of " + known + " (got " + show(json(*text)) + ")");
  }
  return it->second;
}

int fire_index(const Fields& f, const json& object, std::size_t fires) {
  const json* v = object.contains("fire") ? &object.at("fire") : nullptr;
  if (!v) f.fail("fire", "is missing");
  if (!v->is_number_integer() || v->get<std::int64_t>() < 0 ||
      v->get<std::int64_t>() >= static_cast<std::int64_t>(fires))
    f.fail("fire",
           "must be a fire index in [0, " + std::to_string(fires) + ") (got " + show(*v) + ")");
  return v->get<int>();
}

// The refill point a state's UAV names by id (`stop`), as Scenario::point indexes them.
int stop_index(const Fields& f, const ScenarioSpec& scenario) {
  const std::optional<std::string> id = f.optional_string("stop");
  if (!id) f.fail("stop", "is missing");
  const int k = refill_point_index(scenario, *id);
  if (k < 0)
    f.fail("stop", "must name a base or water point of the scenario (got " + show(json(*id)) + ")");
  return k;
}

UavState parse_uav_state(const json& j, const std::string& file, std::size_t k,
                         const ScenarioSpec& scenario) {
  const Fields f(j, file, "uavs[" + std::to_string(k) + "]");
  f.allow_only({"status", "x", "y", "fire", "stop", "until_s", "tank_s", "battery_s"});
  UavState u;
  u.activity = one_of(f, "status", activities());
  if (u.activity == UavActivity::idle || u.activity == UavActivity::flying) {
    u.x = f.coordinate("x");
    u.y = f.coordinate("y");
  }
  // A flight goes to a fire or to a refill point (`stop`); a refill is at a point.
  const bool to_point = f.has("stop");
  if (to_point && f.has("fire"))
    f.fail("stop", "and fire are both given: a UAV flies to a fire or to a refill point");
  if (to_point || u.activity == UavActivity::refilling) u.point = stop_index(f, scenario);
  if ((u.activity == UavActivity::flying && !to_point) || u.activity == UavActivity::quenching)
    u.fire = fire_index(f, j, scenario.fires.size());
  if (u.activity == UavActivity::quenching || u.activity == UavActivity::refilling) {
    if (!f.has("until_s")) f.fail("until_s", "is missing");
    u.until_s = f.time_or_zero("until_s");
  }
  // Levels (docs/dynamic.md#tank-and-battery-levels); state_problem() checks them against the
  // scenario's UAV.
  u.tank_s = f.optional_in_range("tank_s", 0, Fields::kMaxTime, "s");
  u.battery_s = f.optional_in_range("battery_s", 0, Fields::kMaxTime, "s");
  return u;
}

// `crews`: the state of a mission with crews, whose quenching fires keep their area too.
FireState parse_fire_state(const json& j, const std::string& file, std::size_t k, bool crews) {
  const Fields f(j, file, "fires[" + std::to_string(k) + "]");
  f.allow_only({"status", "area_m2"});
  FireState s;
  s.status = one_of(f, "status", statuses());
  if (s.status == FireStatus::burning || (crews && s.status == FireStatus::quenching))
    s.area_m2 = f.positive("area_m2");
  return s;
}

// The scenario inside a state file. Its errors name the field from the top of the file
// ("scenario.uavs[3].lost_s"): the state has `uavs` and `fires` of its own, which a bare
// "uavs[3].lost_s" would point to instead.
ScenarioSpec parse_inline_scenario(const json& doc, const std::string& file) {
  try {
    return parse_scenario(doc, file);
  } catch (const InputError& e) {
    std::string what = e.what();
    const std::string prefix = file + ": ";
    if (what.starts_with(prefix)) what.insert(prefix.size(), "scenario.");
    throw InputError(what);
  }
}

}  // namespace

json mission_to_json(const MissionRecord& r) {
  const Scenario& s = *r.scenario;
  const MissionResult& m = *r.result;
  json status = json::array();
  for (const FireStatus f : m.final_status) status.push_back(status_name(f));
  json doc = {{"solver", r.solver},
              {"replan", r.replan},
              {"routes", routes_to_json(s, m.executed_routes(s.num_uavs()))},
              {"seed", seed_to_json(r.seed)},
              {"tasks", tasks_to_json(s, m.tasks)},
              {"flights", flights_to_json(s, m.flights)},
              {"replans", replans_to_json(m.replans)},
              {"fire_status", status},
              {"metrics", metrics_to_json(m.metrics)}};
  doc["clairvoyant"] = m.clairvoyant ? metrics_to_json(*m.clairvoyant) : json(nullptr);
  if (s.has_supplies()) doc["stops"] = stops_to_json(s, m.stops);
  return doc;
}

StateFile parse_state(const json& doc, const std::string& file) {
  const Fields top(doc, file, "");
  top.allow_only({"scenario", "t_s", "uavs", "fires", "crews"});
  StateFile out{parse_inline_scenario(top.object("scenario"), file), {}};
  if (!top.has("t_s")) top.fail("t_s", "is missing");
  out.state.t_s = top.time_or_zero("t_s");
  out.state.crews = top.has("crews") && top.boolean("crews");
  const std::size_t m = out.scenario.uavs.size(), n = out.scenario.fires.size();
  const json& uavs = top.array("uavs", m);
  for (std::size_t k = 0; k < uavs.size(); ++k)
    out.state.uavs.push_back(parse_uav_state(uavs[k], file, k, out.scenario));
  const json& fires = top.array("fires", n);
  for (std::size_t k = 0; k < fires.size(); ++k)
    out.state.fires.push_back(parse_fire_state(fires[k], file, k, out.state.crews));
  if (const auto why = state_problem(out.scenario, out.state)) throw InputError(file + ": " + *why);
  return out;
}

StateFile read_state_file(const std::string& path) {
  return parse_state(read_json_file(path), input_label(path));
}

json state_to_json(const ScenarioSpec& scenario, const MissionState& state) {
  json uavs = json::array(), fires = json::array();
  for (const UavState& u : state.uavs) {
    json j = {{"status", activity_name(u.activity)}};
    if (u.activity == UavActivity::idle || u.activity == UavActivity::flying) {
      j["x"] = u.x;
      j["y"] = u.y;
    }
    if (u.fire >= 0) j["fire"] = u.fire;
    if (u.point >= 0) j["stop"] = refill_point(scenario, u.point).id;
    if (u.activity == UavActivity::quenching || u.activity == UavActivity::refilling)
      j["until_s"] = u.until_s;
    if (u.tank_s) j["tank_s"] = *u.tank_s;
    if (u.battery_s) j["battery_s"] = *u.battery_s;
    uavs.push_back(j);
  }
  for (const FireState& f : state.fires) {
    json j = {{"status", status_name(f.status)}};
    if (f.status == FireStatus::burning || (state.crews && f.status == FireStatus::quenching))
      j["area_m2"] = f.area_m2;
    fires.push_back(j);
  }
  json doc = {{"scenario", scenario_to_json(scenario)},
              {"t_s", state.t_s},
              {"uavs", uavs},
              {"fires", fires}};
  if (state.crews) doc["crews"] = true;  // absent: the state of a mission without crews
  return doc;
}

std::optional<StateFile> snapshot_state(const Scenario& mission, const MissionResult& result) {
  if (!result.snapshot) return std::nullopt;
  ScenarioSpec known = mission.spec();
  for (UavSpec& u : known.uavs) u.lost_s.reset();
  return StateFile{std::move(known), *result.snapshot};
}

json replan_to_json(const ScenarioSpec& scenario, const ReplanResult& plan,
                    const std::string& solver, std::uint64_t seed) {
  const ReplanProblem& p = plan.problem;
  // With supplies the schedule has its arrivals and dry visits, and the plan its stops and
  // levels, as a solution's (docs/formats.md#stops); the refill points are the mission's.
  const bool supplies = p.scenario.has_supplies();
  json schedule = supplies ? schedule_to_json(p.scenario, plan.evaluation)
                           : schedule_to_json(p.scenario, plan.evaluation.schedule);
  for (json& task : schedule) {  // the problem's indices become the mission's
    task["uav"] = p.mission_uav[task["uav"].get<int>()];
    task["fire"] = p.mission_fire[task["fire"].get<int>()];
  }
  json ids = json::array(), fire_ids = json::array();
  for (std::size_t i = 0; i < plan.routes.size(); ++i) {
    ids.push_back(scenario.uavs[i].id);
    json route = json::array();
    for (const int f : plan.routes[i])
      route.push_back(is_stop(f) ? route_item_to_json(p.scenario, f) : json(scenario.fires[f].id));
    fire_ids.push_back(route);
  }
  json doc = {{"solver", solver},
              {"seed", seed_to_json(seed)},
              {"routes", routes_to_json(p.scenario, plan.routes)},
              {"uav_ids", ids},
              {"route_fire_ids", fire_ids},
              {"budget_cut", plan.budget_cut},
              {"metrics", metrics_to_json(plan.evaluation.metrics)},
              {"schedule", schedule}};
  if (supplies) {
    doc["stops"] = stops_to_json(p.scenario, plan.evaluation.stops);
    doc["levels"] = levels_to_json(p.scenario, plan.evaluation.levels);
    for (const char* list : {"stops", "levels"})
      for (json& entry : doc[list]) {
        const int k = entry["uav"].get<int>();
        entry["uav"] = p.mission_uav[k];
        entry["uav_id"] = scenario.uavs[p.mission_uav[k]].id;
      }
  }
  return doc;
}

}  // namespace garst::io
