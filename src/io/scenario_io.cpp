#include "garst/io/scenario_io.hpp"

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

UavSpec parse_uav(const json& j, const std::string& file, std::size_t k) {
  const Fields f(j, file, item("uavs", k));
  f.allow_only({"x", "y", "speed", "quench_rate", "id", "available_s", "lost_s"});
  return {f.coordinate("x"),
          f.coordinate("y"),
          f.optional_positive("speed"),
          f.optional_positive("quench_rate"),
          f.optional_id("id").value_or(""),
          f.time_or_zero("available_s"),
          f.optional_loss_time("lost_s", "available_s")};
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
  top.allow_only({"name", "area", "speed", "quench_rate", "spread_rate", "uavs", "fires"});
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

  const json& uavs = top.array("uavs", kMaxUavs);
  if (uavs.empty()) top.fail("uavs", "must not be empty");
  for (std::size_t k = 0; k < uavs.size(); ++k) spec.uavs.push_back(parse_uav(uavs[k], file, k));
  settle_list_ids(spec.uavs, file, "uavs", default_uav_id);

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
  return doc;
}

}  // namespace garst::io
