#include "garst/io/qgc.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <set>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace garst::io {

using nlohmann::json;

namespace {

// QGroundControl's names (plan file format, docs/qgc.md): altitude mode 1 is "relative to home",
// firmware 0 MAV_AUTOPILOT_GENERIC, vehicle 2 MAV_TYPE_QUADROTOR.
constexpr int kAltitudeModeRelative = 1, kFirmwareGeneric = 0, kVehicleQuadrotor = 2;

// One mission item: a MAVLink command with its seven parameters.
struct Item {
  int command = 0, frame = 0;
  std::array<double, 7> params{};
};

Item at(int command, LonLat p, double altitude, double param1) {
  return {command,
          kMavFrameGlobalRelativeAlt,
          {param1, 0, 0, 0, round_degrees(p.lat), round_degrees(p.lon), altitude}};
}

std::vector<Item> items_of(const LocalProjection& projection, const UavTimeline& timeline,
                           double altitude) {
  std::vector<Item> items;
  for (const TimelineStep& step : timeline.steps) {
    const LonLat p = projection.inverse(step.to);
    // param1 of a waypoint is its hold time: a UAV early at a fire not yet reported waits there.
    const double hold = step.quench ? std::max(0.0, step.start_s - step.arrive_s) : 0.0;
    items.push_back(at(kMavCmdNavWaypoint, p, altitude, hold));
    if (step.quench) items.push_back(at(kMavCmdNavLoiterTime, p, altitude, step.quench_s));
    // A refill: as long as the schedule gives it, over the point (docs/qgc.md#refills).
    if (step.refill_s > 0) items.push_back(at(kMavCmdNavLoiterTime, p, altitude, step.refill_s));
  }
  items.push_back({kMavCmdNavReturnToLaunch, kMavFrameMission, {}});
  return items;
}

std::string number(double v) { return json(v).dump(); }

std::string plan_text(const Scenario& s, const LonLat& home, const UavTimeline& timeline,
                      const std::vector<Item>& items, double altitude) {
  json list = json::array();
  int jump_id = 1;
  for (const Item& item : items) {
    list.push_back({{"type", "SimpleItem"},
                    {"command", item.command},
                    {"frame", item.frame},
                    {"params", item.params},
                    {"autoContinue", true},
                    {"doJumpId", jump_id++},
                    {"AMSLAltAboveTerrain", nullptr},
                    {"Altitude", item.frame == kMavFrameMission ? 0.0 : altitude},
                    {"AltitudeMode", kAltitudeModeRelative}});
  }
  const double speed = s.spec().uavs[timeline.uav].speed.value_or(s.spec().speed);
  const json mission = {
      {"version", 2},
      {"firmwareType", kFirmwareGeneric},
      {"vehicleType", kVehicleQuadrotor},
      {"cruiseSpeed", speed},
      {"hoverSpeed", speed},
      {"globalPlanAltitudeMode", kAltitudeModeRelative},
      {"plannedHomePosition", {round_degrees(home.lat), round_degrees(home.lon), 0.0}},
      {"items", std::move(list)}};
  const json doc = {
      {"fileType", "Plan"},
      {"version", 1},
      {"groundStation", "QGroundControl"},
      {"mission", mission},
      {"geoFence", {{"version", 2}, {"circles", json::array()}, {"polygons", json::array()}}},
      {"rallyPoints", {{"version", 2}, {"points", json::array()}}}};
  return doc.dump(4) + "\n";
}

// QGC WPL 110: index, current, frame, command, param1..4, latitude, longitude, altitude,
// autocontinue, separated by tabs; line 0 is home (current = 1, frame MAV_FRAME_GLOBAL).
std::string wpl_text(const LonLat& home, const std::vector<Item>& items) {
  auto line = [](std::size_t index, int current, const Item& item) {
    std::string out = std::to_string(index) + "\t" + std::to_string(current) + "\t" +
                      std::to_string(item.frame) + "\t" + std::to_string(item.command);
    for (const double p : item.params) out += "\t" + number(p);
    return out + "\t1\n";
  };
  std::string out = "QGC WPL 110\n";
  out += line(0, 1,
              {kMavCmdNavWaypoint,
               kMavFrameGlobal,
               {0, 0, 0, 0, round_degrees(home.lat), round_degrees(home.lon), 0}});
  for (std::size_t i = 0; i < items.size(); ++i) out += line(i + 1, 0, items[i]);
  return out;
}

}  // namespace

std::vector<QgcMission> qgc_missions(const Scenario& s, const LocalProjection& projection,
                                     const std::vector<UavTimeline>& timelines,
                                     const QgcOptions& options) {
  if (!(options.altitude_m >= kMinQgcAltitude && options.altitude_m <= kMaxQgcAltitude))
    throw std::invalid_argument("QGC altitude must be in [" + number(kMinQgcAltitude) + ", " +
                                number(kMaxQgcAltitude) + "] m (got " + number(options.altitude_m) +
                                ")");
  std::vector<std::string> ids;
  for (const UavTimeline& t : timelines) ids.push_back(s.spec().uavs[t.uav].id);
  const std::vector<std::string> stems = qgc_file_stems(ids);
  std::vector<QgcMission> out;
  for (std::size_t k = 0; k < timelines.size(); ++k) {
    const UavTimeline& t = timelines[k];
    const LonLat home = projection.inverse(t.home);
    const std::vector<Item> items = items_of(projection, t, options.altitude_m);
    out.push_back(
        {t.uav, stems[k], plan_text(s, home, t, items, options.altitude_m), wpl_text(home, items)});
  }
  return out;
}

std::vector<std::string> qgc_file_stems(const std::vector<std::string>& uav_ids) {
  constexpr std::size_t kMaxStem = 64;
  std::vector<std::string> out;
  std::set<std::string> taken;  // lower case
  for (std::size_t k = 0; k < uav_ids.size(); ++k) {
    std::string stem;
    for (const char c : uav_ids[k]) {
      const auto u = static_cast<unsigned char>(c);
      stem += std::isalnum(u) || c == '-' || c == '_' || c == '.' ? c : '_';
    }
    stem.erase(0, stem.find_first_not_of('.'));
    if (stem.size() > kMaxStem) stem.resize(kMaxStem);
    if (stem.empty()) stem = "uav";
    auto lower = [](std::string text) {
      for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      return text;
    };
    if (taken.count(lower(stem))) stem += "-" + std::to_string(k);
    taken.insert(lower(stem));
    out.push_back(stem);
  }
  return out;
}

}  // namespace garst::io
