// The data the HTML viewer embeds (docs/plots.md#the-html-viewer). Everything the page shows over
// time comes from here: the evaluator's schedule and flight legs with their departure and arrival
// times (or the executed mission's), and each fire's radius sampled from its fire model
// (model/fire_model.hpp). The page interpolates linearly between these values: exactly along a
// leg, and exactly for a free fire too, whose radius grows linearly in time (docs/model.md).
#include <algorithm>
#include <cmath>

#include "garst/plot/html.hpp"
#include "map.hpp"
#include "mission_views.hpp"
#include "plan.hpp"

namespace garst::plot {

namespace {

using Json = nlohmann::json;
using detail::minutes;

constexpr int kQuenchSamples = 32;   // radius samples over one quench (the curve is not linear)
constexpr double kTailFactor = 1.1;  // the slider runs 10 % past the last event
constexpr double kMinEnd_s = 60;

// A position as the page's map takes it: [lat, lng] for a geographic scenario, [y, x] in metres
// on the plain metric map (Leaflet's CRS.Simple puts y up, as the scenario does).
Json map_point(const ViewerOptions& o, double x, double y) {
  if (o.projection) {
    const io::LonLat ll = o.projection->inverse({x, y});
    return Json::array({ll.lat, ll.lon});
  }
  return Json::array({y, x});
}

Json time_or_null(double t) { return std::isfinite(t) ? Json(t) : Json(nullptr); }

std::string min_text(double seconds) { return label_number(minutes(seconds), 4) + " min"; }

using Samples = std::vector<std::pair<double, double>>;  // (t s, radius m)

// Free growth from area a0 at t0 to t1: two samples, exact, as the radius grows linearly.
void add_growth(Samples& out, const Scenario& s, int fire, double t0, double a0, double t1) {
  out.emplace_back(t0, detail::radius_of(a0));
  if (t1 > t0) out.emplace_back(t1, detail::radius_of(s.fire_model(fire).area_after(a0, t1 - t0)));
}

// A quench by `uav` from area a0 at t0 for `span` s; `completed`: the fire is then out. Returns
// the area left.
double add_quench(Samples& out, const Scenario& s, int uav, int fire, double t0, double a0,
                  double span, bool completed) {
  double area = a0;
  for (int k = 0; k <= kQuenchSamples; ++k) {
    const double tau = span * k / kQuenchSamples;
    area = s.fire_model(fire).area_under_mitigation(a0, s.quench_rate(uav), tau);
    if (completed && k == kQuenchSamples) area = 0;
    out.emplace_back(t0 + tau, detail::radius_of(area));
  }
  return area;
}

Json samples_json(const Samples& samples) {
  Json out = Json::array();
  for (const auto& [t, r] : samples) out.push_back(Json::array({t, r}));
  return out;
}

Json uav_json(const Scenario& s, const ViewerOptions& o, int u) {
  const UavSpec& spec = s.spec().uavs[u];
  return {{"index", u},
          {"id", spec.id},
          {"colour", palette(u)},
          {"start", map_point(o, spec.x, spec.y)},
          {"speed_mps", s.speed(u)},
          {"available_s", s.available(u)},
          {"lost_s", time_or_null(s.lost(u))}};
}

Json fire_base_json(const Scenario& s, const ViewerOptions& o, int f) {
  const FireSpec& spec = s.spec().fires[f];
  Json fire = {{"index", f},
               {"id", spec.id},
               {"at", map_point(o, spec.x, spec.y)},
               {"appears_s", s.appears(f)},
               {"initial_area_m2", spec.initial_area}};
  if (spec.priority) fire["priority"] = *spec.priority;  // absent: the default 1, data as before
  return fire;
}

// A wind-driven fire's shape (docs/model.md#wind-driven-fires), for the page to draw the ellipse
// of each sampled radius r (the radius of the disc of the same area): semi-axes r·sqrt(LW) and
// r/sqrt(LW), the centre e·a downwind of the fire's point, the head along `heading` (east,
// north). Windless fires carry none: the page draws their disc, and their data is as before.
void add_shape(Json& fire, const Scenario& s, int f) {
  const FireModel& m = s.fire_model(f);
  if (m.windless()) return;
  const FireSpec& spec = s.spec().fires[f];
  fire["shape"] = {{"wind_speed_mps", spec.wind_speed.value_or(0)},
                   {"wind_from_deg", spec.wind_from_deg.value_or(0)},
                   {"length_to_width", m.length_to_width()},
                   {"eccentricity", m.eccentricity()},
                   {"heading", Json::array({m.heading_x(), m.heading_y()})}};
}

// The deadline shown for a fire: that of the UAV it went to, else the latest over the UAVs (the
// most any UAV has); null with no UAV, and null for a fire already too large when reported (its
// deadline lies before its report, a time nobody can act at: the viewer once showed it
// negative).
Json shown_deadline(const Scenario& s, int fire, int uav) {
  double best = -INFINITY;
  if (uav >= 0)
    best = s.deadline(uav, fire);
  else
    for (int u = 0; u < s.num_uavs(); ++u) best = std::max(best, s.deadline(u, fire));
  if (!(best >= s.appears(fire))) return Json(nullptr);
  return time_or_null(best);
}

// A task as the Gantt chart reads it; `completed`: the fire is out when it ends.
Json task_json(int uav, int fire, double start_s, double start_area_m2, double quench_s,
               double end_s, bool completed) {
  return {{"uav", uav},
          {"fire", fire},
          {"start_s", start_s},
          {"start_area_m2", start_area_m2},
          {"quench_s", quench_s},
          {"end_s", end_s},
          {"completed", completed}};
}

Json header_json(const Scenario& s, const ViewerOptions& o, const std::string& kind, double t_end) {
  return {{"format", "garst-viewer/1"},
          {"kind", kind},
          {"name", s.spec().name},
          {"crs", o.projection ? "lonlat" : "metres"},
          {"t0_utc", o.t0_utc.empty() ? Json(nullptr) : Json(o.t0_utc)},
          {"tiles_url", o.tiles_url.empty() ? Json(nullptr) : Json(o.tiles_url)},
          {"t_end_s", t_end}};
}

double padded_end(double last, const Scenario& s) {
  if (!(last > 0))
    for (int u = 0; u < s.num_uavs(); ++u)
      for (int f = 0; f < s.num_fires(); ++f)
        if (std::isfinite(s.deadline(u, f))) last = std::max(last, s.deadline(u, f));
  for (int f = 0; f < s.num_fires(); ++f) last = std::max(last, s.appears(f));
  return std::max(last * kTailFactor, kMinEnd_s);
}

// ---- a plan ----------------------------------------------------------------------------------

// What a crew could do for a fire one UAV cannot take (docs/model.md#crews).
std::string crew_hint(const Scenario& s, int fire) {
  const int team = s.smallest_team(fire);
  if (team == 0) return " (not even the whole fleet together could)";
  return " (a crew of " + std::to_string(team) + " could: docs/model.md#crews)";
}

std::string plan_why(const Scenario& s, const Task* t, int fire) {
  if (!t) {
    if (shown_deadline(s, fire, -1).is_null() && s.num_uavs() > 0)
      return "in no route: too large when reported for any one UAV" + crew_hint(s, fire);
    return "in no route: no UAV was sent to it";
  }
  const std::string& uav = s.spec().uavs[t->uav].id;
  const double td = s.deadline(t->uav, t->fire);
  if (t->feasible)
    return "served by " + uav + ": reached at " + min_text(t->start_s) + ", before its deadline " +
           min_text(td) + "; out at " + min_text(t->end_s);
  if (!(td >= s.appears(t->fire)))
    return "too large when reported: already past the critical area of " + uav + crew_hint(s, fire);
  if (!(t->start_s < td))
    return "reached too late: " + uav + " could start at " + min_text(t->start_s) +
           ", after the deadline " + min_text(td) +
           " (by then the fire is too large for one UAV to put out)";
  return "reached too late: " + uav + " is lost at " + min_text(s.lost(t->uav)) +
         ", before the quench would end";
}

// A fire of a plan with crews, from the evaluator's record of its crew (docs/model.md#crews): its
// radius over time, status, crew and why.
void add_crew_fire(Json& fire, const Scenario& s, int f, const FireOutcome& outcome, double t_end) {
  Samples samples;
  const detail::CrewFireCurve drawn = detail::crew_fire_curve(s, f, outcome, 1, kQuenchSamples);
  for (const auto& [t, a] : drawn.points) samples.emplace_back(t, detail::radius_of(a));
  if (drawn.points.empty()) add_growth(samples, s, f, s.appears(f), s.initial_area(f), t_end);
  if (drawn.given_up)
    add_growth(samples, s, f, drawn.given_up->first, drawn.given_up->second, t_end);
  std::string crew;
  Json members = Json::array();
  for (const int u : outcome.crew) {
    crew += (crew.empty() ? "" : " and ") + s.spec().uavs[u].id;
    members.push_back(u);
  }
  const bool sent = !outcome.crew.empty() || outcome.reason == UnservedReason::too_large ||
                    outcome.reason == UnservedReason::out_of_water;
  fire["status"] = outcome.served ? "served" : sent ? "too late" : "in no route";
  fire["uav"] = outcome.crew.empty() ? Json(nullptr) : Json(outcome.crew.front());
  fire["crew"] = std::move(members);
  fire["arrive_s"] = outcome.crew.empty() ? Json(nullptr) : Json(outcome.first_spray_s);
  fire["deadline_s"] = shown_deadline(s, f, outcome.crew.empty() ? -1 : outcome.crew.front());
  fire["quench_s"] = outcome.served ? Json(outcome.out_s - outcome.first_spray_s) : Json(nullptr);
  fire["out_s"] = outcome.served ? Json(outcome.out_s) : Json(nullptr);
  const std::string team =
      "the smallest team that could take it: " + std::to_string(outcome.smallest_team) + " UAV(s)";
  if (outcome.served)
    fire["why"] = "served by " + crew + ": first spray at " + min_text(outcome.first_spray_s) +
                  "; out at " + min_text(outcome.out_s);
  else if (outcome.reason == UnservedReason::out_of_reach)
    fire["why"] = "out of reach: no team of the UAVs could take it, even flying straight there";
  else if (outcome.reason == UnservedReason::too_large)
    fire["why"] =
        "too large for the crew sent" + (crew.empty() ? "" : " (" + crew + ")") + "; " + team;
  else if (outcome.reason == UnservedReason::out_of_water)
    fire["why"] =
        "out of water: the UAVs sent ran dry before it was out, and none came back in time";
  else
    fire["why"] = "in no route: no UAV was sent to it; " + team;
  fire["radius"] = samples_json(samples);
}

// Why an unserved fire is: the evaluator's reason (FireOutcome::reason, as `garst solve` writes it
// in the solution's "fires"), for the page to name it. Served fires have none.
void add_reason(Json& fire, const Evaluation& e, int f) {
  if (static_cast<std::size_t>(f) >= e.fires.size() || e.fires[f].served) return;
  fire["reason"] = std::string(name_of(kUnservedReasons, e.fires[f].reason));
}

// A UAV's tank and battery levels as the evaluator records them (Evaluation::levels,
// docs/model.md#tank-and-battery-levels), with its full tank and battery, for the schedule to
// draw; a level it does not carry is null. UAVs without either carry none: the data is as before.
void add_levels(Json& uav, const Scenario& s, const Evaluation& e, int u) {
  Json levels = Json::array();
  for (const LevelPoint& p : e.levels)
    if (p.uav == u)
      levels.push_back({{"t_s", p.t_s},
                        {"tank_s", time_or_null(p.tank_s)},
                        {"battery_s", time_or_null(p.battery_s)}});
  if (levels.empty()) return;
  uav["tank_s"] = time_or_null(s.tank(u));
  uav["endurance_s"] = time_or_null(s.endurance(u));
  uav["levels"] = std::move(levels);
}

}  // namespace

Json plan_view_data(const Scenario& s, const Evaluation& e, const ViewerOptions& o) {
  std::vector<const Task*> task_of(s.num_fires(), nullptr);
  for (const Task& t : e.schedule) task_of[t.fire] = &t;

  double last = e.metrics.completion_time_s;
  for (const Leg& leg : e.legs)
    last = std::max(
        {last, leg.arrive_s, leg.task >= 0 ? e.schedule[leg.task].end_s : e.stops[leg.stop].end_s});
  const double t_end = padded_end(last, s);

  Json doc = header_json(s, o, "plan", t_end);
  Json uavs = Json::array(), fires = Json::array(), tasks = Json::array(),
       legs_json = Json::array();
  for (int u = 0; u < s.num_uavs(); ++u) {
    Json uav = uav_json(s, o, u);
    Json row = Json::array();
    // The evaluator's legs: from the UAV's start when it becomes available, then from each fire
    // it went to when its work there ended (docs/model.md#schedules).
    for (const Leg& leg : e.legs_of(u)) {
      const auto [from_x, from_y] = place_position(s, u, leg.from);
      const auto [to_x, to_y] = place_position(s, u, leg.to);
      row.push_back({{"fire", leg.task >= 0 ? Json(e.schedule[leg.task].fire) : Json(nullptr)},
                     {"depart_s", leg.depart_s},
                     {"arrive_s", leg.arrive_s},
                     {"from", map_point(o, from_x, from_y)},
                     {"to", map_point(o, to_x, to_y)},
                     {"diverted", false},
                     {"lost", false}});
      if (leg.to.is_point()) {  // a stop (docs/model.md#water-and-batteries): drawn apart
        row.back()["stop"] = s.point(leg.to.index).id;
        row.back()["refill_end_s"] = e.stops[leg.stop].end_s;
      }
    }
    legs_json.push_back(std::move(row));
    add_levels(uav, s, e, u);
    uavs.push_back(std::move(uav));
  }
  int too_late = 0, no_route = 0;
  const bool crews = e.crews && e.fires.size() == static_cast<std::size_t>(s.num_fires());
  for (int f = 0; f < s.num_fires(); ++f) {
    const Task* t = task_of[f];
    Json fire = fire_base_json(s, o, f);
    add_shape(fire, s, f);
    if (crews) {
      add_crew_fire(fire, s, f, e.fires[f], t_end);
      add_reason(fire, e, f);
      too_late += fire["status"] == "too late";
      no_route += fire["status"] == "in no route";
      fires.push_back(std::move(fire));
      continue;
    }
    Samples samples;
    const char* status = "in no route";
    if (t && t->feasible) {
      status = "served";
      add_growth(samples, s, f, s.appears(f), s.initial_area(f), t->start_s);
      add_quench(samples, s, t->uav, f, t->start_s, t->start_area_m2, t->quench_s, true);
    } else {
      status = t ? "too late" : "in no route";
      (t ? too_late : no_route) += 1;
      add_growth(samples, s, f, s.appears(f), s.initial_area(f), t_end);
    }
    fire["status"] = status;
    fire["uav"] = t ? Json(t->uav) : Json(nullptr);
    fire["arrive_s"] = t ? Json(t->start_s) : Json(nullptr);
    fire["deadline_s"] = shown_deadline(s, f, t ? t->uav : -1);
    fire["quench_s"] = t && t->feasible ? Json(t->quench_s) : Json(nullptr);
    fire["out_s"] = t && t->feasible ? Json(t->end_s) : Json(nullptr);
    fire["why"] = plan_why(s, t, f);
    add_reason(fire, e, f);
    fire["radius"] = samples_json(samples);
    fires.push_back(std::move(fire));
  }
  for (const Leg& leg : e.legs) {  // the tasks flown to, with their flights
    if (leg.task < 0) continue;    // a stop at a refill point
    const Task& t = e.schedule[leg.task];
    Json task =
        task_json(t.uav, t.fire, t.start_s, t.start_area_m2, t.quench_s, t.end_s, t.feasible);
    task["depart_s"] = leg.depart_s;
    task["arrive_s"] = leg.arrive_s;
    tasks.push_back(std::move(task));
  }
  const Metrics& m = e.metrics;
  doc["totals"] = {{"fires", s.num_fires()},
                   {"uavs", s.num_uavs()},
                   {"served", s.num_fires() - too_late - no_route},
                   {"too_late", too_late},
                   {"in_no_route", no_route},
                   {"total_quench_s", m.total_quench_time_s},
                   {"completion_s", m.completion_time_s},
                   {"mean_fer", m.mean_fer},
                   {"policy", name_of(kInfeasiblePolicies, o.plot.policy)},
                   {"kappa_s", o.plot.kappa},
                   {"J_s", e.objective().J(o.plot.kappa)}};
  doc["uavs"] = std::move(uavs);
  doc["fires"] = std::move(fires);
  doc["tasks"] = std::move(tasks);
  doc["legs"] = std::move(legs_json);
  return doc;
}

// ---- an executed mission ---------------------------------------------------------------------

namespace {

std::string mission_why(const Scenario& s, mission::FireStatus status,
                        const mission::ExecutedTask* last) {
  using mission::FireStatus;
  if (status == FireStatus::out)
    return "put out by " + s.spec().uavs[last->uav].id + " at " + min_text(last->end_s);
  if (status == FireStatus::escaped)
    return "escaped: it grew too large for one UAV before any UAV could start on it";
  if (last)
    return "still burning at the end: the quench by " + s.spec().uavs[last->uav].id +
           " stopped at " + min_text(last->end_s) + " (the UAV was lost)";
  return "still burning at the end: no UAV reached it";
}

// The short form of mission_why for a fire not put out, from the mission's final status.
std::string mission_reason(mission::FireStatus status, const mission::ExecutedTask* last) {
  if (status == mission::FireStatus::escaped) return "escaped";
  return last ? "lost" : "not_reached";
}

// The sprays of fire `f` in a mission, when two of them overlap (a crew, docs/dynamic.md#crews),
// as the changes of the crew present: at each start or end the summed rate from then on and the
// area, the recorded start area where a spray begins, else carried by the spray physics.
// Empty when no two overlap: the single-UAV drawing below is then the one, as before crews.
std::vector<SprayChange> mission_crew_changes(const Scenario& s, int f,
                                              const std::vector<mission::ExecutedTask>& all) {
  std::vector<const mission::ExecutedTask*> tasks;
  for (const auto& t : all)
    if (t.fire == f) tasks.push_back(&t);
  bool overlap = false;
  for (const auto* a : tasks)
    for (const auto* b : tasks) overlap |= a != b && a->start_s < b->end_s && b->start_s < a->end_s;
  if (!overlap) return {};
  struct Step {
    double t, rate;
    const mission::ExecutedTask* starts;  // the spray beginning, or null at an end
  };
  std::vector<Step> steps;
  for (const auto* t : tasks) {
    steps.push_back({t->start_s, s.quench_rate(t->uav), t});
    steps.push_back({t->end_s, -s.quench_rate(t->uav), nullptr});
  }
  std::stable_sort(steps.begin(), steps.end(), [](auto& a, auto& b) { return a.t < b.t; });
  std::vector<SprayChange> changes;
  double rate = 0;
  int present = 0;
  for (const Step& step : steps) {
    double area = 0;
    if (changes.empty())
      area = step.starts->start_area_m2;
    else
      area = s.fire_model(f).area_under_spray(changes.back().area_m2, changes.back().rate,
                                              step.t - changes.back().t_s);
    if (step.starts && step.starts->start_s == step.t) area = step.starts->start_area_m2;
    rate += step.rate;
    present += step.starts ? 1 : -1;
    if (present == 0) rate = 0;
    const bool out = present == 0 && !step.starts &&
                     std::any_of(tasks.begin(), tasks.end(),
                                 [&](auto* t) { return t->completed && t->end_s == step.t; });
    if (out) area = 0;
    if (!changes.empty() && changes.back().t_s == step.t)
      changes.back() = {step.t, area, rate};
    else
      changes.push_back({step.t, area, rate});
  }
  return changes;
}

}  // namespace

Json mission_view_data(const Scenario& s, const mission::MissionResult& m, const ViewerOptions& o) {
  double last = m.metrics.completion_time_s;
  for (const auto& t : m.tasks) last = std::max(last, t.end_s);
  for (const auto& f : m.flights) last = std::max(last, f.arrive_s);
  const double t_end = padded_end(last, s);
  Json doc = header_json(s, o, "mission", t_end);

  Json uavs = Json::array(), legs = Json::array(), fires = Json::array(), tasks = Json::array();
  for (int u = 0; u < s.num_uavs(); ++u) {
    uavs.push_back(uav_json(s, o, u));
    std::vector<const mission::Flight*> row;
    for (const auto& f : m.flights)
      if (f.uav == u) row.push_back(&f);
    std::stable_sort(row.begin(), row.end(),
                     [](auto* a, auto* b) { return a->depart_s < b->depart_s; });
    Json out = Json::array();
    for (const auto* f : row)
      out.push_back({{"fire", f->fire},
                     {"depart_s", f->depart_s},
                     {"arrive_s", f->arrive_s},
                     {"from", map_point(o, f->from[0], f->from[1])},
                     {"to", map_point(o, f->to[0], f->to[1])},
                     {"diverted", f->diverted},
                     {"lost", f->lost}});
    legs.push_back(std::move(out));
  }
  int put_out = 0;
  for (int f = 0; f < s.num_fires(); ++f) {
    // From the report on: free growth to each quench, the quench as far as it went, and growth
    // again from what an unfinished one left, until the fire is out or the slider ends.
    Samples samples;
    double t0 = s.appears(f), a0 = s.initial_area(f);
    const mission::ExecutedTask* latest = nullptr;
    for (const auto& t : m.tasks) {
      if (t.fire != f) continue;
      add_growth(samples, s, f, t0, a0, t.start_s);
      a0 = add_quench(samples, s, t.uav, f, t.start_s, t.start_area_m2, t.end_s - t.start_s,
                      t.completed);
      t0 = t.end_s;
      latest = &t;
    }
    if (a0 > 0) add_growth(samples, s, f, t0, a0, t_end);
    FireOutcome crew;
    crew.spray_changes = mission_crew_changes(s, f, m.tasks);
    if (!crew.spray_changes.empty()) {  // drawn as a plan's crew is, from its changes
      samples.clear();
      const detail::CrewFireCurve drawn = detail::crew_fire_curve(s, f, crew, 1, kQuenchSamples);
      for (const auto& [t, a] : drawn.points) samples.emplace_back(t, detail::radius_of(a));
      if (drawn.given_up)
        add_growth(samples, s, f, drawn.given_up->first, drawn.given_up->second, t_end);
    }
    const auto status = f < static_cast<int>(m.final_status.size()) ? m.final_status[f]
                                                                    : mission::FireStatus::unknown;
    const bool out = status == mission::FireStatus::out && latest;
    put_out += out;
    Json fire = fire_base_json(s, o, f);
    add_shape(fire, s, f);
    fire["status"] = mission::status_name(status);
    fire["uav"] = latest ? Json(latest->uav) : Json(nullptr);
    fire["arrive_s"] = latest ? Json(latest->start_s) : Json(nullptr);
    fire["deadline_s"] = shown_deadline(s, f, latest ? latest->uav : -1);
    fire["quench_s"] = out ? Json(latest->quench_s) : Json(nullptr);
    fire["out_s"] = out ? Json(latest->end_s) : Json(nullptr);
    if (!crew.spray_changes.empty()) {  // a crew: its members, in the order they began
      Json members = Json::array();
      for (const auto& t : m.tasks)
        if (t.fire == f && std::find(members.begin(), members.end(), Json(t.uav)) == members.end())
          members.push_back(t.uav);
      fire["crew"] = std::move(members);
      // Put out by the spell of sprays after the last moment nobody sprayed it.
      const std::vector<SprayChange>& changes = crew.spray_changes;
      double spell = changes.front().t_s;
      for (std::size_t i = 1; i < changes.size(); ++i)
        if (changes[i - 1].rate == 0) spell = changes[i].t_s;
      if (out) {
        fire["out_s"] = changes.back().t_s;
        fire["quench_s"] = changes.back().t_s - spell;
      }
    }
    const bool by_crew = out && fire.contains("crew");
    // A fire the file marks out but whose quench it does not record is told as still burning.
    fire["why"] = mission_why(
        s, out || status != mission::FireStatus::out ? status : mission::FireStatus::burning,
        latest);
    if (by_crew) {
      std::string names;
      for (const Json& u : fire["crew"])
        names += (names.empty() ? "" : " and ") + s.spec().uavs[u.get<int>()].id;
      fire["why"] = "put out by a crew, " + names + ", at " + min_text(fire["out_s"].get<double>());
    }
    if (!out) fire["reason"] = mission_reason(status, latest);
    fire["radius"] = samples_json(samples);
    fires.push_back(std::move(fire));
  }
  for (const auto& t : m.tasks)
    tasks.push_back(
        task_json(t.uav, t.fire, t.start_s, t.start_area_m2, t.quench_s, t.end_s, t.completed));
  int lost = 0;
  for (int u = 0; u < s.num_uavs(); ++u) lost += std::isfinite(s.lost(u));
  Json replans = Json::array();
  for (const auto& r : m.replans) replans.push_back({{"t_s", r.t_s}, {"trigger", r.trigger}});
  doc["totals"] = {{"fires", s.num_fires()},
                   {"uavs", s.num_uavs()},
                   {"put_out", put_out},
                   {"not_out", s.num_fires() - put_out},
                   {"lost_uavs", lost},
                   {"plans", m.replans.size()},
                   {"total_quench_s", m.metrics.total_quench_time_s},
                   {"completion_s", m.metrics.completion_time_s},
                   {"clairvoyant_total_quench_s",
                    m.clairvoyant ? Json(m.clairvoyant->total_quench_time_s) : Json(nullptr)}};
  doc["replans"] = std::move(replans);
  doc["uavs"] = std::move(uavs);
  doc["fires"] = std::move(fires);
  doc["tasks"] = std::move(tasks);
  doc["legs"] = std::move(legs);
  return doc;
}

}  // namespace garst::plot
