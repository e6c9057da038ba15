// Reading a mission file (the executed mission `garst simulate` writes, mission_io.cpp) back, so
// that `garst plot` can draw it. Only the scenario the mission was run on can explain its indices,
// so every index is checked against it and every id compared with its ids: a mission of another
// scenario is refused with the first record that does not fit.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "garst/io/json_fields.hpp"
#include "garst/io/mission_io.hpp"
#include "garst/io/output.hpp"
#include "garst/io/solution_io.hpp"
#include "garst/util/error.hpp"

namespace garst::io {

using nlohmann::json;
using namespace garst::mission;

namespace {

std::string entry(const char* list, std::size_t k) {
  return std::string(list) + "[" + std::to_string(k) + "]";
}

// A time that must be given (Fields::time_or_zero reads an absent one as 0).
double required_time(const Fields& f, const char* key) {
  if (!f.has(key)) f.fail(key, "is missing");
  return f.time_or_zero(key);
}

// An optional id beside an index ("uav_id" beside "uav") must be the scenario's id of that index.
void check_id(const Fields& f, const char* key, const std::string& expected) {
  const std::optional<std::string> id = f.optional_id(key);
  if (id && *id != expected)
    f.fail(key, "must be " + show(json(expected)) + ", the scenario's id at that index (got " +
                    show(json(*id)) + "): is this mission of another scenario?");
}

int uav_index(const Fields& f, const Scenario& s) {
  const int uav = f.index("uav", static_cast<std::size_t>(s.num_uavs()), "UAV");
  check_id(f, "uav_id", s.spec().uavs[uav].id);
  return uav;
}

int fire_index(const Fields& f, const Scenario& s) {
  const int fire = f.index("fire", static_cast<std::size_t>(s.num_fires()), "fire");
  check_id(f, "fire_id", s.spec().fires[fire].id);
  return fire;
}

// An end that must not come before its start.
double end_time(const Fields& f, const json& object, const char* key, const char* start_key,
                double start) {
  const double end = required_time(f, key);
  if (end < start)
    f.fail(key, "must not be before " + std::string(start_key) + " = " +
                    show(object.at(start_key)) + " (got " + show(object.at(key)) + ")");
  return end;
}

Point point(const Fields& f, const json& object, const char* key) {
  if (!f.has(key)) f.fail(key, "is missing");
  const json& v = object.at(key);
  if (!v.is_array() || v.size() != 2) f.fail(key, "must be a point [x, y] (got " + show(v) + ")");
  Point p{};
  for (int i = 0; i < 2; ++i) {
    const json& c = v[static_cast<std::size_t>(i)];
    if (!c.is_number() || !(std::abs(c.get<double>()) <= Fields::kMaxCoordinate))
      f.fail(key, "must be a point [x, y] within ±1e8 m (got " + show(v) + ")");
    p[static_cast<std::size_t>(i)] = c.get<double>();
  }
  return p;
}

ExecutedTask parse_task(const json& j, const std::string& file, std::size_t k, const Scenario& s) {
  const Fields f(j, file, entry("tasks", k));
  f.allow_only({"uav", "uav_id", "fire", "fire_id", "start_s", "start_area_m2", "quench_s", "end_s",
                "completed", "tank_empty"});
  ExecutedTask t;
  t.uav = uav_index(f, s);
  t.fire = fire_index(f, s);
  t.start_s = required_time(f, "start_s");
  t.start_area_m2 = f.positive("start_area_m2");
  t.quench_s = required_time(f, "quench_s");
  t.end_s = end_time(f, j, "end_s", "start_s", t.start_s);
  t.completed = f.boolean("completed");
  t.tank_empty = f.has("tank_empty") && f.boolean("tank_empty");
  return t;
}

Flight parse_flight(const json& j, const std::string& file, std::size_t k, const Scenario& s) {
  const Fields f(j, file, entry("flights", k));
  f.allow_only({"uav", "fire", "stop", "depart_s", "from", "to", "arrive_s", "diverted", "lost"});
  Flight fl;
  fl.uav = f.index("uav", static_cast<std::size_t>(s.num_uavs()), "UAV");
  // A flight to a refill point names it (`stop`) instead of a fire.
  const std::optional<std::string> stop = f.optional_string("stop");
  if (stop) {
    fl.point = s.point_index(*stop);
    if (fl.point < 0)
      f.fail("stop",
             "must name a base or water point of the scenario (got " + show(json(*stop)) + ")");
    fl.fire = -1;
  } else {
    fl.fire = f.index("fire", static_cast<std::size_t>(s.num_fires()), "fire");
  }
  fl.depart_s = required_time(f, "depart_s");
  fl.arrive_s = end_time(f, j, "arrive_s", "depart_s", fl.depart_s);
  fl.from = point(f, j, "from");
  fl.to = point(f, j, "to");
  fl.diverted = f.boolean("diverted");
  fl.lost = f.boolean("lost");
  // A flight that got there ends on its fire: a mission of another scenario with as many fires
  // and the same default ids would pass every other check (issue 24: plot drew one).
  const std::string target = fl.point >= 0 ? s.point(fl.point).id : s.spec().fires[fl.fire].id;
  const double x = fl.point >= 0 ? s.point(fl.point).x : s.spec().fires[fl.fire].x;
  const double y = fl.point >= 0 ? s.point(fl.point).y : s.spec().fires[fl.fire].y;
  const double tolerance = 1e-6 * std::max({1.0, std::abs(x), std::abs(y)});
  if (!fl.diverted && !fl.lost && !(std::hypot(fl.to[0] - x, fl.to[1] - y) <= tolerance))
    f.fail("to", std::string(fl.point >= 0 ? "must be refill point " : "must be fire ") +
                     show(json(target)) + "'s position [" + show(json(x)) + ", " + show(json(y)) +
                     "] in the scenario (got " + show(j.at("to")) +
                     "): is this mission of another scenario?");
  return fl;
}

// A stop the mission made (stops_to_json): a flight home has no refill end.
StopVisit parse_stop_visit(const json& j, const std::string& file, std::size_t k,
                           const Scenario& s) {
  const Fields f(j, file, entry("stops", k));
  f.allow_only({"uav", "uav_id", "stop", "arrive_s", "refill_end_s", "home"});
  StopVisit v;
  v.uav = uav_index(f, s);
  const std::optional<std::string> id = f.optional_string("stop");
  v.point = id ? s.point_index(*id) : -1;
  if (v.point < 0)
    f.fail("stop", "must name a base or water point of the scenario (got " +
                       (id ? show(json(*id)) : std::string("nothing")) + ")");
  v.arrive_s = required_time(f, "arrive_s");
  v.home = f.has("home") && f.boolean("home");
  v.end_s = v.home && !f.has("refill_end_s")
                ? v.arrive_s
                : end_time(f, j, "refill_end_s", "arrive_s", v.arrive_s);
  return v;
}

// A number of fires: a whole number up to the scenario's.
int fire_count(const Fields& f, const char* key, const Scenario& s) {
  const int n = f.whole_number(key);
  if (n > s.num_fires())
    f.fail(key, "must be at most the scenario's " + std::to_string(s.num_fires()) + " fires (got " +
                    std::to_string(n) + ")");
  return n;
}

Replan parse_replan(const json& j, const std::string& file, std::size_t k, const Scenario& s) {
  const Fields f(j, file, entry("replans", k));
  f.allow_only({"t_s", "trigger", "known_fires", "planned_fires", "cpu_s", "budget_cut"});
  Replan r;
  r.t_s = required_time(f, "t_s");
  const std::optional<std::string> trigger = f.optional_string("trigger");
  if (!trigger) f.fail("trigger", "is missing");
  r.trigger = *trigger;
  r.known_fires = fire_count(f, "known_fires", s);
  r.planned_fires = fire_count(f, "planned_fires", s);
  r.cpu_s = required_time(f, "cpu_s");
  r.budget_cut = f.boolean("budget_cut");
  return r;
}

FireStatus parse_status(const json& v, const Fields& top, std::size_t k) {
  constexpr FireStatus kAll[] = {FireStatus::unknown, FireStatus::burning, FireStatus::quenching,
                                 FireStatus::out, FireStatus::escaped};
  std::string known;
  for (const FireStatus s : kAll) {
    if (v.is_string() && v.get<std::string>() == status_name(s)) return s;
    known += (known.empty() ? "" : ", ") + std::string(status_name(s));
  }
  top.fail(entry("fire_status", k), "must be one of " + known + " (got " + show(v) + ")");
}

Metrics parse_metrics(const json& j, const std::string& file, const std::string& where,
                      const Scenario& s) {
  const Fields f(j, file, where);
  Metrics m;
  m.success = f.boolean("success");
  m.infeasible = fire_count(f, "infeasible", s);
  m.unserved_weight = m.infeasible * kPriorityUnit;  // absent: the count (metrics_to_json)
  if (const auto p =
          f.optional_in_range("unserved_priority", 0, weight_as_priority(s.total_weight()), ""))
    m.unserved_weight = priority_weight(*p);
  m.total_quench_time_s = required_time(f, "total_quench_time_s");
  m.completion_time_s = required_time(f, "completion_time_s");
  m.mean_fer = f.number("mean_fer");
  if (f.has("J")) m.J = f.number("J");
  return m;
}

template <class Record, class Parse>
std::vector<Record> parse_list(const Fields& top, const char* key, const Parse& parse) {
  const json& list = top.array(key, kMaxJsonValues);
  std::vector<Record> out;
  out.reserve(list.size());
  for (std::size_t k = 0; k < list.size(); ++k) out.push_back(parse(list[k], k));
  return out;
}

}  // namespace

MissionResult parse_mission(const json& doc, const std::string& file, const Scenario& scenario) {
  const Fields top(doc, file, "");
  // The routes (what each UAV put out) are checked like a solution's: one list per UAV of this
  // scenario, known fires, none twice.
  parse_routes(doc, file, scenario);
  MissionResult m;
  m.tasks = parse_list<ExecutedTask>(
      top, "tasks", [&](const json& j, std::size_t k) { return parse_task(j, file, k, scenario); });
  m.flights = parse_list<Flight>(top, "flights", [&](const json& j, std::size_t k) {
    return parse_flight(j, file, k, scenario);
  });
  m.replans = parse_list<Replan>(top, "replans", [&](const json& j, std::size_t k) {
    return parse_replan(j, file, k, scenario);
  });
  if (top.has("stops"))
    m.stops = parse_list<StopVisit>(top, "stops", [&](const json& j, std::size_t k) {
      return parse_stop_visit(j, file, k, scenario);
    });
  const json& status = top.array("fire_status", kMaxJsonValues);
  if (status.size() != static_cast<std::size_t>(scenario.num_fires()))
    top.fail("fire_status", "must have one entry per fire of the scenario, " +
                                std::to_string(scenario.num_fires()) + " (got " +
                                std::to_string(status.size()) + ")");
  for (std::size_t k = 0; k < status.size(); ++k)
    m.final_status.push_back(parse_status(status[k], top, k));
  m.metrics = parse_metrics(top.object("metrics"), file, "metrics", scenario);
  if (top.has("clairvoyant") && !doc.at("clairvoyant").is_null())
    m.clairvoyant = parse_metrics(top.object("clairvoyant"), file, "clairvoyant", scenario);
  return m;
}

MissionResult read_mission_file(const std::string& path, const Scenario& scenario) {
  return parse_mission(read_json_file(path), input_label(path), scenario);
}

}  // namespace garst::io
