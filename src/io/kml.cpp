#include "garst/io/kml.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "garst/util/xml.hpp"

namespace garst::io {

using nlohmann::json;

namespace {

// A property as KML text: strings as they are, numbers in the shortest form that reads back to
// the same double (as in the JSON files), lists of ids joined.
std::string text_of(const json& value) {
  if (value.is_string()) return value.get<std::string>();
  if (value.is_array()) {
    std::string out;
    for (const json& item : value) out += (out.empty() ? "" : ", ") + text_of(item);
    return out;
  }
  return value.dump();
}

std::string coordinates_of(const json& geometry) {
  auto position = [](const json& p) { return p[0].dump() + "," + p[1].dump(); };
  if (geometry["type"] == "Point") return position(geometry["coordinates"]);
  std::string out;
  for (const json& p : geometry["coordinates"]) out += (out.empty() ? "" : " ") + position(p);
  return out;
}

std::string geometry_kml(const json& geometry) {
  if (geometry.is_null()) return "";
  const std::string tag = geometry["type"] == "Point" ? "Point" : "LineString";
  std::string out = "<" + tag + ">";
  if (tag == "LineString") out += "<tessellate>1</tessellate>";
  return out + "<coordinates>" + coordinates_of(geometry) + "</coordinates></" + tag + ">";
}

std::string extended_data(const json& properties) {
  std::string out = "<ExtendedData>";
  for (const auto& [key, value] : properties.items()) {
    if (value.is_null()) continue;
    out += "<Data name=\"" + xml_escape(key) + "\"><value>" + xml_escape(text_of(value)) +
           "</value></Data>";
  }
  return out + "</ExtendedData>";
}

// Placemark names: a route by its UAV's id, a fire by its id, the mission by the scenario name.
std::string name_of(const json& p) {
  const std::string role = p.value("role", "");
  if (role == "route") return text_of(p["uav"]);
  if (role == "fire") return text_of(p["id"]);
  return p.value("name", "mission");
}

// The colours of the UAVs, cycled (Tableau 10), as KML's aabbggrr.
constexpr std::array<const char*, 10> kUavColours = {"ffb4771f", "ff0e7fff", "ff2ca02c", "ff2827d6",
                                                     "ffbd6794", "ff4b568c", "ffc277e3", "ff7f7f7f",
                                                     "ff22bdbc", "ffcfbe17"};

std::string uav_style(int uav) { return "#uav-" + std::to_string(uav % kUavColours.size()); }

std::string style_of(const json& p) {
  const std::string role = p.value("role", "");
  if (role == "route") return uav_style(p.value("uav_index", 0));
  if (role == "fire") return "#fire-" + p.value("status", "unassigned");
  return "";
}

std::string placemark(const json& feature) {
  const json& p = feature["properties"];
  std::string out = "<Placemark><name>" + xml_escape(name_of(p)) + "</name>";
  if (const std::string style = style_of(p); !style.empty())
    out += "<styleUrl>" + style + "</styleUrl>";
  return out + extended_data(p) + geometry_kml(feature["geometry"]) + "</Placemark>\n";
}

// KML colours are aabbggrr.
const char* const kStatusStyles =
    "<Style id=\"fire-served\"><IconStyle><color>ff3ca02c</color></IconStyle></Style>\n"
    "<Style id=\"fire-too_late\"><IconStyle><color>ff0e7fff</color></IconStyle></Style>\n"
    "<Style id=\"fire-unassigned\"><IconStyle><color>ff2827d6</color></IconStyle></Style>\n";

std::string styles() {
  std::string out;
  for (std::size_t k = 0; k < kUavColours.size(); ++k)
    out += "<Style id=\"uav-" + std::to_string(k) + "\"><LineStyle><color>" + kUavColours[k] +
           "</color><width>3</width></LineStyle><IconStyle><color>" + kUavColours[k] +
           "</color></IconStyle></Style>\n";
  return out + kStatusStyles;
}

// The folders of a schedule: a Placemark per flight and per quench, each with its TimeSpan.
struct ScheduleFolders {
  std::string flights, quenches;
};

std::string time_span(const std::string& t0_utc, double begin_s, double end_s) {
  return "<TimeSpan><begin>" + utc_time(t0_utc, begin_s) + "</begin><end>" +
         utc_time(t0_utc, end_s) + "</end></TimeSpan>";
}

ScheduleFolders schedule_folders(const KmlSchedule& schedule) {
  const LocalProjection& projection = *schedule.geo.projection;
  auto position = [&projection](const PlanePoint& p) { return map_position(projection, p); };
  const ScenarioSpec& spec = schedule.scenario.spec();
  ScheduleFolders out;
  for (const UavTimeline& timeline : schedule.timelines) {
    const std::string uav = spec.uavs[timeline.uav].id, style = uav_style(timeline.uav);
    for (const TimelineStep& step : timeline.steps) {
      const std::string fire = step.fire >= 0 ? spec.fires[step.fire].id : "";
      const std::string to = step.lost ? "lost"
                             : step.point >= 0
                                 ? "refill at " + schedule.scenario.point(step.point).id
                             : step.fire < 0 ? "turned away"
                                             : fire;
      const json flight = {{"uav", uav},
                           {"fire", step.fire >= 0 ? json(fire) : json(nullptr)},
                           {"depart_s", step.depart_s},
                           {"arrive_s", step.arrive_s}};
      const json line = {{"type", "LineString"},
                         {"coordinates", {position(step.from), position(step.to)}}};
      out.flights += "<Placemark><name>" + xml_escape(uav + " to " + to) + "</name>" +
                     time_span(schedule.geo.t0_utc, step.depart_s, step.arrive_s) + "<styleUrl>" +
                     style + "</styleUrl>" + extended_data(flight) + geometry_kml(line) +
                     "</Placemark>\n";
      if (!step.quench) continue;
      const double end_s = step.start_s + step.quench_s;
      const json quench = {{"uav", uav},
                           {"fire", fire},
                           {"start_s", step.start_s},
                           {"quench_s", step.quench_s},
                           {"end_s", end_s}};
      const json point = {{"type", "Point"}, {"coordinates", position(step.to)}};
      out.quenches += "<Placemark><name>" + xml_escape(uav + " quenches " + fire) + "</name>" +
                      time_span(schedule.geo.t0_utc, step.start_s, end_s) + "<styleUrl>" + style +
                      "</styleUrl>" + extended_data(quench) + geometry_kml(point) +
                      "</Placemark>\n";
    }
  }
  return out;
}

}  // namespace

std::string plan_geojson_to_kml(const json& plan, const KmlSchedule* schedule) {
  std::map<std::string, std::string> folders;  // role → its placemarks
  std::string name = "garst plan";
  for (const json& feature : plan["features"]) {
    const std::string role = feature["properties"].value("role", "mission");
    folders[role] += placemark(feature);
    if (role == "mission") name = feature["properties"].value("name", name);
  }
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<kml xmlns=\"http://www.opengis.net/kml/2.2\">\n<Document>\n<name>" +
      xml_escape(name) + "</name>\n" + styles();
  auto folder = [&out](const std::string& folder_name, const std::string& placemarks) {
    out += "<Folder><name>" + folder_name + "</name>\n" + placemarks + "</Folder>\n";
  };
  folder("routes", folders["route"]);
  if (schedule) {
    const ScheduleFolders timed = schedule_folders(*schedule);
    folder("flights", timed.flights);
    folder("quenches", timed.quenches);
  }
  folder("fires", folders["fire"]);
  folder("mission", folders["mission"]);
  return out + "</Document>\n</kml>\n";
}

std::string utc_time(const std::string& t0_utc, double t_s) {
  using namespace std::chrono;
  std::int64_t origin_ms = 0;
  if (!t0_utc.empty()) {
    int y = 0, mo = 0, d = 0, h = 0, mi = 0;
    char z = 0;
    if (t0_utc.size() != 17 ||
        std::sscanf(t0_utc.c_str(), "%4d-%2d-%2dT%2d:%2d%c", &y, &mo, &d, &h, &mi, &z) != 6 ||
        z != 'Z')
      throw std::invalid_argument("t0_utc must be YYYY-MM-DDThh:mmZ (got \"" + t0_utc + "\")");
    const year_month_day day{year(y), month(static_cast<unsigned>(mo)),
                             std::chrono::day(static_cast<unsigned>(d))};
    origin_ms =
        (sys_days(day).time_since_epoch().count() * 86400LL + h * 3600LL + mi * 60LL) * 1000LL;
  }
  const std::int64_t ms = origin_ms + std::llround(t_s * 1000);
  const std::int64_t day_count = ms >= 0 ? ms / 86400000 : (ms - 86399999) / 86400000;
  const std::int64_t in_day = ms - day_count * 86400000;
  const year_month_day date{sys_days(days(day_count))};
  char text[40];
  std::snprintf(text, sizeof text, "%04d-%02u-%02uT%02d:%02d:%02d.%03dZ",
                static_cast<int>(date.year()), static_cast<unsigned>(date.month()),
                static_cast<unsigned>(date.day()), static_cast<int>(in_day / 3600000),
                static_cast<int>(in_day / 60000 % 60), static_cast<int>(in_day / 1000 % 60),
                static_cast<int>(in_day % 1000));
  return text;
}

}  // namespace garst::io
