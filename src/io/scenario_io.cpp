#include "garst/io/scenario_io.hpp"

#include <cmath>
#include <map>
#include <numbers>

#include "garst/io/json_fields.hpp"
#include "garst/util/error.hpp"

namespace garst::io {

using nlohmann::json;

namespace {

std::string item(const char* list, std::size_t k) { return std::string(list) + "[" + std::to_string(k) + "]"; }

UavSpec parse_uav(const json& j, const std::string& file, std::size_t k) {
  const Fields f(j, file, item("uavs", k));
  f.allow_only({"x", "y", "speed", "quench_rate", "id"});
  return {f.coordinate("x"), f.coordinate("y"), f.optional_positive("speed"),
          f.optional_positive("quench_rate")};
}

FireSpec parse_fire(const json& j, const std::string& file, std::size_t k) {
  const Fields f(j, file, item("fires", k));
  f.allow_only({"x", "y", "radius", "area", "spread_rate", "id"});
  FireSpec fire = parse_fire_size(f);
  fire.x = f.coordinate("x");
  fire.y = f.coordinate("y");
  return fire;
}

// The optional "id" of a UAV or fire is a label for people and GIS tools (garst itself refers to
// positions). It must be a string or a whole number, and unique within its list: two fires with
// one id would make a map or a report ambiguous. "7" and 7 are different ids (JSON equality).
void check_ids(const json& list, const std::string& file, const char* name) {
  std::map<std::string, std::size_t> first_position;  // id as JSON text -> first position
  for (std::size_t k = 0; k < list.size(); ++k) {
    const auto it = list[k].find("id");
    if (it == list[k].end()) continue;
    const Fields f(list[k], file, item(name, k));
    if (!it->is_string() && !it->is_number_integer())
      f.fail("id", "must be a string or a whole number (got " + show(*it) + ")");
    const auto [first, inserted] = first_position.emplace(it->dump(), k);
    if (!inserted) f.fail("id", show(*it) + " is already the id of " + item(name, first->second));
  }
}

}  // namespace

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
  return fire;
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
  check_ids(uavs, file, "uavs");

  const json& fires = top.array("fires", kMaxFires);
  if (fires.empty()) top.fail("fires", "must not be empty");
  for (std::size_t k = 0; k < fires.size(); ++k) spec.fires.push_back(parse_fire(fires[k], file, k));
  check_ids(fires, file, "fires");
  return spec;
}

ScenarioSpec read_scenario_file(const std::string& path) { return parse_scenario(read_json_file(path), path); }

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
    doc["fires"].push_back(j);
  }
  return doc;
}

}  // namespace garst::io
