#include "garst/io/scenario_io.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "garst/io/json_fields.hpp"
#include "garst/io/output.hpp"
#include "garst/model/ids.hpp"
#include "garst/util/error.hpp"

namespace garst::io {

using nlohmann::json;

namespace {

std::string item(const char* list, std::size_t k) {
  return std::string(list) + "[" + std::to_string(k) + "]";
}

// A UAV that starts at a base takes the base's position; it may repeat it, not contradict it.
void place_at_base(const Fields& f, UavSpec& uav, const std::vector<RefillPointSpec>& bases) {
  const auto base = std::find_if(bases.begin(), bases.end(),
                                 [&](const RefillPointSpec& b) { return b.id == *uav.base; });
  if (base == bases.end()) f.fail("base", "names no base (got " + show(json(*uav.base)) + ")");
  for (const char* axis : {"x", "y"}) {
    const double at = axis[0] == 'x' ? base->x : base->y;
    if (f.has(axis) && f.coordinate(axis) != at)
      f.fail(axis, "is not the position of base " + show(json(base->id)) + " (got " +
                       show(json(f.coordinate(axis))) + ", the base's is " + show(json(at)) + ")");
  }
  uav.x = base->x;
  uav.y = base->y;
}

}  // namespace

// A UAV's levels at its start (docs/model.md#levels-at-the-start): each within its full level,
// and only for a UAV that carries that tank or battery.
void read_levels_at_start(const Fields& f, UavSpec& uav) {
  const auto level = [&](const char* key, const std::optional<double>& full, const char* full_key) {
    const std::optional<double> left = f.optional_in_range(key, 0, Fields::kMaxTime, "s");
    if (const auto why = level_problem(left, full, full_key)) f.fail(key, *why);
    return left;
  };
  uav.tank_left_s = level("tank_left_s", uav.tank_s, "tank_s");
  uav.battery_left_s = level("battery_left_s", uav.endurance_s, "endurance_s");
}

namespace {

UavSpec parse_uav(const json& j, const std::string& file, std::size_t k,
                  const std::vector<RefillPointSpec>& bases) {
  const Fields f(j, file, item("uavs", k));
  f.allow_only({"x", "y", "speed", "quench_rate", "id", "available_s", "lost_s", "tank_s",
                "endurance_s", "base", "tank_left_s", "battery_left_s"});
  UavSpec uav;
  uav.base = f.optional_id("base");
  if (!uav.base) {  // the same order of checks as before bases were modelled
    uav.x = f.coordinate("x");
    uav.y = f.coordinate("y");
  }
  uav.speed = f.optional_positive("speed");
  uav.quench_rate = f.optional_positive("quench_rate");
  uav.id = f.optional_id("id").value_or("");
  uav.available_s = f.time_or_zero("available_s");
  uav.lost_s = f.optional_loss_time("lost_s", "available_s");
  uav.tank_s = f.optional_positive("tank_s");
  uav.endurance_s = f.optional_positive("endurance_s");
  read_levels_at_start(f, uav);
  if (uav.base) place_at_base(f, uav, bases);
  return uav;
}

RefillPointSpec parse_point(const json& j, const std::string& file, const std::string& where) {
  const Fields f(j, file, where);
  f.allow_only({"id", "x", "y", "refill_s"});
  return {f.optional_id("id").value_or(""), f.coordinate("x"), f.coordinate("y"),
          f.time_or_zero("refill_s")};
}

std::vector<RefillPointSpec> parse_points(const Fields& top, const std::string& file,
                                          const char* name) {
  std::vector<RefillPointSpec> points;
  if (!top.has(name)) return points;
  const json& list = top.array(name, kMaxFires);
  for (std::size_t k = 0; k < list.size(); ++k)
    points.push_back(parse_point(list[k], file, item(name, k)));
  return points;
}

// Bases and water points share one list of ids: a route's stop names either.
void settle_point_ids(ScenarioSpec& spec, const std::string& file) {
  std::vector<IdSlot> slots;
  for (std::size_t k = 0; k < spec.bases.size(); ++k)
    slots.push_back({item("bases", k), &spec.bases[k].id, "base-" + std::to_string(k)});
  for (std::size_t k = 0; k < spec.water_points.size(); ++k)
    slots.push_back(
        {item("water_points", k), &spec.water_points[k].id, "water-" + std::to_string(k)});
  settle_ids(slots, file);
}

FireSpec parse_fire(const json& j, const std::string& file, std::size_t k) {
  const Fields f(j, file, item("fires", k));
  f.allow_only({"x", "y", "radius", "area", "spread_rate", "wind_speed", "wind_from_deg", "id",
                "appears_s", "priority"});
  FireSpec fire = parse_fire_size(f);
  fire.x = f.coordinate("x");
  fire.y = f.coordinate("y");
  fire.id = f.optional_id("id").value_or("");
  fire.appears_s = f.time_or_zero("appears_s");
  return fire;
}

// Ids are unique within their list (a UAV and a fire may share one: a plan names them in
// different fields).
template <class Item>
void settle_list_ids(std::vector<Item>& list, const std::string& file, const char* name,
                     std::string (*fallback)(std::size_t)) {
  std::vector<IdSlot> slots;
  for (std::size_t k = 0; k < list.size(); ++k)
    slots.push_back({item(name, k), &list[k].id, fallback(k)});
  settle_ids(slots, file);
}

}  // namespace

// A UAV with a battery must reach a base on it from its start; one with a tank must have some
// refill point (docs/model.md#water-and-batteries).
void check_refills_reachable(const ScenarioSpec& spec, const std::string& file) {
  const json none = json::object();  // Fields keeps a reference: not a temporary
  for (std::size_t k = 0; k < spec.uavs.size(); ++k) {
    const UavSpec& u = spec.uavs[k];
    const Fields f(none, file, item("uavs", k));
    if (u.endurance_s) {
      const double reach = *u.endurance_s * u.speed.value_or(spec.speed);
      const bool reachable = std::any_of(spec.bases.begin(), spec.bases.end(), [&](const auto& b) {
        return std::hypot(b.x - u.x, b.y - u.y) <= reach;
      });
      if (!reachable)
        f.fail("endurance_s", "reaches no base from the UAV's start (got " +
                                  show(json(*u.endurance_s)) + " s, " + show(json(reach)) +
                                  " m of flight)");
    }
    if (u.tank_s && spec.bases.empty() && spec.water_points.empty())
      f.fail("tank_s", "is given but the scenario lists no bases or water_points to refill at");
  }
}

void settle_ids(const std::vector<IdSlot>& slots, const std::string& file) {
  std::map<std::string, const IdSlot*> owner;
  auto claim = [&](const IdSlot& slot, const std::string& how) {
    const auto [it, inserted] = owner.emplace(*slot.id, &slot);
    if (!inserted)
      throw InputError(file + ": " + slot.where + how + show(*slot.id) + " is already the id of " +
                       it->second->where);
  };
  std::vector<const IdSlot*> defaulted;
  for (const IdSlot& slot : slots) {
    if (slot.id->empty())
      defaulted.push_back(&slot);
    else
      claim(slot, " id ");
  }
  // A default never collides with an id the file gives: the next free "<default>-2", "-3", ...
  // is taken instead (docs/formats.md, "Ids"). Defaults ("fire-<k>") never look like these.
  for (const IdSlot* slot : defaulted) {
    *slot->id = slot->fallback;
    for (int m = 2; owner.contains(*slot->id); ++m)
      *slot->id = slot->fallback + "-" + std::to_string(m);
    claim(*slot, " has no id and its default id ");
  }
}

FireSpec parse_fire_size(const Fields& f) {
  FireSpec fire;
  if (f.has("radius") && f.has("area")) f.fail("radius", "and area are both given: give one");
  if (!f.has("radius") && !f.has("area")) f.fail("radius", "is missing (give radius or area)");
  if (f.has("radius")) {
    fire.radius = f.positive("radius");
    fire.initial_area = std::numbers::pi * *fire.radius * *fire.radius;
  } else {
    fire.initial_area = f.positive("area");
  }
  fire.spread_rate = f.optional_positive("spread_rate");
  // docs/model.md#wind-driven-fires; the ranges are docs/limits.md's.
  fire.wind_speed = f.optional_in_range("wind_speed", 0, kMaxWindSpeed, "m/s");
  fire.wind_from_deg = f.optional_in_range("wind_from_deg", 0, 360, "degrees");
  fire.priority = parse_priority(f);
  return fire;
}

std::optional<double> parse_priority(const Fields& f) {
  if (!f.has("priority")) return std::nullopt;
  // docs/model.md#priorities: a positive weight, kept in whole millionths.
  const double p = f.number("priority");
  if (!(p >= kMinPriority && p <= kMaxPriority))
    f.fail("priority", std::string(p > 0 ? "must be in [1e-6, 1e6]" : "must be positive") +
                           " (got " + show(nlohmann::json(p)) + ")");
  return p;
}

ScenarioSpec parse_scenario(const json& doc, const std::string& file) {
  const Fields top(doc, file, "");
  top.allow_only({"name", "area", "speed", "quench_rate", "spread_rate", "uavs", "fires", "bases",
                  "water_points"});
  ScenarioSpec spec;
  spec.name = top.optional_string("name").value_or("");
  if (top.has("area")) {
    const Fields area(top.object("area"), file, "area");
    area.allow_only({"width", "height"});
    spec.area = AreaSpec{area.positive("width"), area.positive("height")};
  }
  spec.speed = top.positive("speed");
  spec.quench_rate = top.positive("quench_rate");
  spec.spread_rate = top.positive("spread_rate");

  spec.bases = parse_points(top, file, "bases");
  spec.water_points = parse_points(top, file, "water_points");
  settle_point_ids(spec, file);

  const json& uavs = top.array("uavs", kMaxUavs);
  if (uavs.empty()) top.fail("uavs", "must not be empty");
  for (std::size_t k = 0; k < uavs.size(); ++k)
    spec.uavs.push_back(parse_uav(uavs[k], file, k, spec.bases));
  settle_list_ids(spec.uavs, file, "uavs", default_uav_id);
  check_refills_reachable(spec, file);

  const json& fires = top.array("fires", kMaxFires);
  if (fires.empty()) top.fail("fires", "must not be empty");
  for (std::size_t k = 0; k < fires.size(); ++k)
    spec.fires.push_back(parse_fire(fires[k], file, k));
  settle_list_ids(spec.fires, file, "fires", default_fire_id);
  return spec;
}

ScenarioSpec read_scenario_file(const std::string& path) {
  return parse_scenario(read_json_file(path), input_label(path));
}

json scenario_to_json(const ScenarioSpec& spec) {
  json doc = json::object();
  if (!spec.name.empty()) doc["name"] = spec.name;
  if (spec.area) doc["area"] = {{"width", spec.area->width}, {"height", spec.area->height}};
  doc["speed"] = spec.speed;
  doc["quench_rate"] = spec.quench_rate;
  doc["spread_rate"] = spec.spread_rate;
  doc["uavs"] = json::array();
  for (const auto& u : spec.uavs) {
    json j = {{"x", u.x}, {"y", u.y}};
    if (u.speed) j["speed"] = *u.speed;
    if (u.quench_rate) j["quench_rate"] = *u.quench_rate;
    if (!u.id.empty() && u.id != default_uav_id(doc["uavs"].size())) j["id"] = u.id;
    if (u.available_s != 0) j["available_s"] = u.available_s;
    if (u.lost_s) j["lost_s"] = *u.lost_s;
    if (u.tank_s) j["tank_s"] = *u.tank_s;
    if (u.endurance_s) j["endurance_s"] = *u.endurance_s;
    if (u.base) j["base"] = *u.base;
    if (u.tank_left_s) j["tank_left_s"] = *u.tank_left_s;
    if (u.battery_left_s) j["battery_left_s"] = *u.battery_left_s;
    doc["uavs"].push_back(j);
  }
  doc["fires"] = json::array();
  for (const auto& f : spec.fires) {
    json j = {{"x", f.x}, {"y", f.y}};
    if (f.radius)
      j["radius"] = *f.radius;
    else
      j["area"] = f.initial_area;
    if (f.spread_rate) j["spread_rate"] = *f.spread_rate;
    if (f.wind_speed) j["wind_speed"] = *f.wind_speed;
    if (f.wind_from_deg) j["wind_from_deg"] = *f.wind_from_deg;
    if (!f.id.empty() && f.id != default_fire_id(doc["fires"].size())) j["id"] = f.id;
    if (f.appears_s != 0) j["appears_s"] = f.appears_s;
    if (f.priority) j["priority"] = *f.priority;
    doc["fires"].push_back(j);
  }
  for (const auto& [name, points] :
       {std::pair{"bases", &spec.bases}, {"water_points", &spec.water_points}}) {
    if (points->empty()) continue;
    json& list = doc[name] = json::array();
    for (const RefillPointSpec& p : *points) {
      json j = {{"id", p.id}, {"x", p.x}, {"y", p.y}};
      if (p.refill_s != 0) j["refill_s"] = p.refill_s;
      list.push_back(j);
    }
  }
  return doc;
}

}  // namespace garst::io
