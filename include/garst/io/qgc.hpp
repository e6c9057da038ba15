// Missions a flight stack loads (docs/qgc.md): each UAV's timeline as a QGroundControl `.plan`
// file (JSON, https://docs.qgroundcontrol.com/master/en/qgc-dev-guide/file_formats/plan.html) and
// as MAVLink's plain-text waypoint list (`QGC WPL 110`, https://mavlink.io/en/file_formats/):
// a waypoint to each fire, a timed loiter for each quench, return to launch at the end.
#pragma once

#include <string>
#include <vector>

#include "garst/io/projection.hpp"
#include "garst/io/timeline.hpp"
#include "garst/model/scenario.hpp"

namespace garst::io {

// The height the UAVs fly at, m above their home (MAV_FRAME_GLOBAL_RELATIVE_ALT): the planner
// flies in a plane and knows no terrain, so one height for every item.
inline constexpr double kDefaultQgcAltitude = 30;
inline constexpr double kMinQgcAltitude = 1, kMaxQgcAltitude = 1000;

// MAVLink's numbers (common.xml, https://mavlink.io/en/messages/common.html).
inline constexpr int kMavCmdNavWaypoint = 16, kMavCmdNavLoiterTime = 19,
                     kMavCmdNavReturnToLaunch = 20;
inline constexpr int kMavFrameGlobal = 0, kMavFrameMission = 2, kMavFrameGlobalRelativeAlt = 3;

struct QgcOptions {
  double altitude_m = kDefaultQgcAltitude;  // in [kMinQgcAltitude, kMaxQgcAltitude]
};

// One UAV's files.
struct QgcMission {
  int uav = 0;
  std::string stem;  // the file name without extension: the UAV's id made safe (qgc_file_stems)
  std::string plan;  // the .plan JSON text
  std::string wpl;   // the QGC WPL 110 text
};

// The missions of `timelines` (one per UAV; ids and speeds from `s`), positions put back on the
// map with `projection`. Times are read from the timelines (the schedule's), never recomputed.
// std::invalid_argument for an altitude out of range.
std::vector<QgcMission> qgc_missions(const Scenario& s, const LocalProjection& projection,
                                     const std::vector<UavTimeline>& timelines,
                                     const QgcOptions& options = {});

// File names for UAV ids: letters, digits, '-', '_' and '.' kept, anything else '_', no leading
// '.', at most 64 characters, "uav" for an id left empty; a name another UAV already has (letter
// case ignored, as some file systems do) gets "-<index>" added.
std::vector<std::string> qgc_file_stems(const std::vector<std::string>& uav_ids);

}  // namespace garst::io
