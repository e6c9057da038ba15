#include "garst/io/solution_io.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

#include "garst/io/json_fields.hpp"
#include "garst/schedule/crews.hpp"
#include "garst/util/error.hpp"

namespace garst::io {

using nlohmann::json;

namespace {

// A stop written {"stop": "ID"} (docs/formats.md#stops): the item of the refill point it names.
int parse_stop(const json& j, const std::string& file, const std::string& where,
               const Scenario& scenario) {
  const Fields f(j, file, where);
  f.allow_only({"stop"});
  const std::optional<std::string> id = f.optional_id("stop");
  if (!id) f.fail("stop", "is missing (a stop is {\"stop\": \"ID\"})");
  const int point = scenario.point_index(*id);
  if (point < 0) f.fail("stop", "names no base or water point (got " + show(json(*id)) + ")");
  return stop_item(point);
}

}  // namespace

json route_item_to_json(const Scenario& scenario, int item) {
  if (is_stop(item)) return {{"stop", scenario.point(stop_point(item)).id}};
  return item;
}

json routes_to_json(const Scenario& scenario, const Routes& routes) {
  json out = json::array();
  for (const Route& route : routes) {
    json items = json::array();
    for (const int item : route) items.push_back(route_item_to_json(scenario, item));
    out.push_back(std::move(items));
  }
  return out;
}

json stops_to_json(const Scenario& scenario, const std::vector<StopVisit>& stops) {
  json out = json::array();
  for (const StopVisit& v : stops) {
    json j = {{"uav", v.uav},
              {"uav_id", scenario.spec().uavs[v.uav].id},
              {"stop", scenario.point(v.point).id},
              {"arrive_s", v.arrive_s}};
    if (v.home) j["home"] = true;
    // A plan's flight home has no refill; a mission's UAV refills where it lands.
    if (!v.home || v.end_s > v.arrive_s) j["refill_end_s"] = v.end_s;
    out.push_back(std::move(j));
  }
  return out;
}

json levels_to_json(const Scenario& scenario, const std::vector<LevelPoint>& levels) {
  json out = json::array();
  for (const LevelPoint& p : levels) {
    json j = {{"uav", p.uav}, {"uav_id", scenario.spec().uavs[p.uav].id}, {"t_s", p.t_s}};
    if (std::isfinite(p.tank_s)) j["tank_s"] = p.tank_s;
    if (std::isfinite(p.battery_s)) j["battery_s"] = p.battery_s;
    out.push_back(std::move(j));
  }
  return out;
}

Routes parse_routes(const json& doc, const std::string& file, const Scenario& scenario) {
  const Fields top(doc, file, "");
  const json& routes_json = top.array("routes", kMaxRoutes);
  Routes routes;
  for (std::size_t i = 0; i < routes_json.size(); ++i) {
    const json& r = routes_json[i];
    const std::string where = "routes[" + std::to_string(i) + "]";
    if (!r.is_array())
      throw InputError(file + ": " + where + " must be a list (got " + show(r) + ")");
    Route route;
    for (std::size_t k = 0; k < r.size(); ++k) {
      const json& f = r[k];
      if (f.is_object() && scenario.num_points() > 0) {
        route.push_back(parse_stop(f, file, where + "[" + std::to_string(k) + "]", scenario));
        continue;
      }
      // A number with a fraction or an exponent (1.0, 1e0) is not an index, even when whole.
      const std::string not_integer = f.is_number() && !f.is_number_integer() ? "an integer, " : "";
      if (!f.is_number_integer() || f.get<double>() < 0 || f.get<double>() >= scenario.num_fires())
        throw InputError(file + ": " + where + "[" + std::to_string(k) + "] must be " +
                         not_integer + "a fire index in [0, " +
                         std::to_string(scenario.num_fires()) + ") (got " + show(f) + ")");
      route.push_back(f.get<int>());
    }
    routes.push_back(std::move(route));
  }
  if (auto problem = validate_routes(scenario, routes)) throw InputError(file + ": " + *problem);
  if (auto loop = crew_deadlock(scenario, routes)) throw InputError(file + ": routes: " + *loop);
  return routes;
}

Routes read_routes_file(const std::string& path, const Scenario& scenario) {
  return parse_routes(read_json_file(path), input_label(path), scenario);
}

json seed_to_json(std::uint64_t seed) {
  if (seed <= kMaxExactSeed) return seed;
  return std::to_string(seed);
}

std::uint64_t parse_seed(const json& value, const std::string& file, const std::string& field) {
  std::uint64_t seed = 0;
  if (value.is_number_unsigned()) return value.get<std::uint64_t>();
  if (value.is_string()) {
    const std::string& text = value.get_ref<const std::string&>();
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), seed);
    if (ec == std::errc() && end == text.data() + text.size() && !text.empty()) return seed;
  }
  throw InputError(file + ": " + field +
                   " must be a whole number in [0, 2^64) or its decimal text (got " + show(value) +
                   ")");
}

json metrics_to_json(const Metrics& m) {
  json j = {{"success", m.success}, {"infeasible", m.infeasible}};
  // Only where it is not the count: some unserved fire has a priority other than 1
  // (docs/formats.md#metrics). Absent, it is `infeasible`; files without priorities are as
  // they were.
  if (m.unserved_weight != m.infeasible * kPriorityUnit)
    j["unserved_priority"] = weight_as_priority(m.unserved_weight);
  j["total_quench_time_s"] = m.total_quench_time_s;
  j["completion_time_s"] = m.completion_time_s;
  j["mean_fer"] = m.mean_fer;
  j["J"] = m.J;
  if (m.battery_excess_s) j["battery_excess_s"] = *m.battery_excess_s;
  return j;
}

json schedule_to_json(const Scenario& scenario, const std::vector<Task>& schedule) {
  json out = json::array();
  for (const Task& t : schedule)
    out.push_back({{"uav", t.uav},
                   {"uav_id", scenario.spec().uavs[t.uav].id},
                   {"fire", t.fire},
                   {"fire_id", scenario.spec().fires[t.fire].id},
                   {"start_s", t.start_s},
                   {"start_area_m2", t.start_area_m2},
                   {"quench_s", t.quench_s},
                   {"end_s", t.end_s},
                   {"deadline_s", scenario.deadline(t.uav, t.fire)},
                   {"feasible", t.feasible}});
  return out;
}

json schedule_to_json(const Scenario& scenario, const Evaluation& e) {
  json out = schedule_to_json(scenario, e.schedule);
  if (e.crews || scenario.has_supplies())
    for (std::size_t k = 0; k < e.schedule.size(); ++k) out[k]["arrive_s"] = e.schedule[k].arrive_s;
  if (scenario.has_supplies())
    for (std::size_t k = 0; k < e.schedule.size(); ++k)
      if (e.schedule[k].tank_empty) out[k]["tank_empty"] = true;
  return out;
}

json fires_to_json(const Scenario& scenario, const std::vector<FireOutcome>& fires) {
  json out = json::array();
  for (std::size_t j = 0; j < fires.size(); ++j) {
    const FireOutcome& f = fires[j];
    json record = {{"fire", j}, {"fire_id", scenario.spec().fires[j].id}, {"served", f.served}};
    json crew = json::array(), crew_ids = json::array();
    for (const int u : f.crew) {
      crew.push_back(u);
      crew_ids.push_back(scenario.spec().uavs[u].id);
    }
    record["crew"] = std::move(crew);
    record["crew_ids"] = std::move(crew_ids);
    if (f.served) {
      record["first_spray_s"] = f.first_spray_s;
      record["out_s"] = f.out_s;
      record["quench_s"] = f.out_s - f.first_spray_s;
    } else {
      record["reason"] = std::string(name_of(kUnservedReasons, f.reason));
    }
    record["smallest_team"] = f.smallest_team;
    out.push_back(std::move(record));
  }
  return out;
}

namespace {

json generation_to_json(const GenerationRecord& g) {
  return {{"generation", g.generation},
          {"best_J", g.best_J},
          {"mean_J", g.mean_J},
          {"feasible", g.feasible},
          {"population", g.population}};
}

}  // namespace

json history_to_json(const std::vector<GenerationRecord>& history) {
  json out = json::array();
  for (const auto& g : history) out.push_back(generation_to_json(g));
  return out;
}

json report_to_json(const SolveReport& report) {
  json info = {{"stopped_by_time_limit", report.stopped_by_time_limit}};
  if (report.stopped_by_evaluation_limit) info["stopped_by_evaluation_limit"] = true;
  if (report.interrupted) info["interrupted"] = true;
  if (report.proven_optimal) info["proven_optimal"] = *report.proven_optimal;
  if (report.iterations) info["iterations"] = *report.iterations;
  if (report.evaluations) info["evaluations"] = *report.evaluations;
  if (report.initial_population) info["initial"] = generation_to_json(*report.initial_population);
  if (report.final_population) info["final"] = generation_to_json(*report.final_population);
  for (const auto& [key, value] : report.extra.items()) info[key] = value;
  return info;
}

json certificate_to_json(const PlanCertificate& c) {
  return {{"unserved_at_least", c.unserved_at_least},
          {"quench_time_s_at_least", c.quench_time_s_at_least},
          {"gap", c.gap},
          {"method", c.method}};
}

json timing_to_json(const SolveTiming& t, double solve_s) {
  json doc = {{"setup_s", t.setup_s}, {"solve_s", solve_s}};
  if (t.time_limit_s) doc["time_limit_s"] = *t.time_limit_s;
  if (t.time_limit_default) doc["time_limit_default"] = true;
  return doc;
}

json solution_to_json(const SolutionRecord& r) {
  json doc = {{"solver", r.solver}, {"seed", seed_to_json(r.seed)}, {"runtime_s", r.runtime_s}};
  doc["routes"] = routes_to_json(*r.scenario, *r.routes);
  doc["uav_ids"] = json::array();
  doc["route_fire_ids"] = json::array();
  for (std::size_t i = 0; i < r.routes->size(); ++i) {
    doc["uav_ids"].push_back(r.scenario->spec().uavs[i].id);
    json fire_ids = json::array();
    for (const int item : (*r.routes)[i])
      fire_ids.push_back(is_stop(item) ? route_item_to_json(*r.scenario, item)
                                       : json(r.scenario->spec().fires[item].id));
    doc["route_fire_ids"].push_back(std::move(fire_ids));
  }
  doc["metrics"] = metrics_to_json(r.evaluation->metrics);
  doc["schedule"] = schedule_to_json(*r.scenario, *r.evaluation);
  const bool supplies = r.scenario->has_supplies();
  if (supplies) {
    doc["stops"] = stops_to_json(*r.scenario, r.evaluation->stops);
    doc["levels"] = levels_to_json(*r.scenario, r.evaluation->levels);
  }
  // Written for plans with crews or supplies only: a plan of single-UAV tasks keeps the file it
  // had before crews (`garst evaluate --fires` gives these records for any plan).
  if (r.evaluation->crews || supplies)
    doc["fires"] = fires_to_json(*r.scenario, r.evaluation->fires);
  if (r.history && !r.history->empty()) doc["history"] = history_to_json(*r.history);
  if (r.report) doc["info"] = report_to_json(*r.report);
  if (r.bound) doc["bound"] = certificate_to_json(*r.bound);
  if (r.timing) doc["timing"] = timing_to_json(*r.timing, r.runtime_s);
  return doc;
}

}  // namespace garst::io
