// The plan as KML 2.2 for Google Earth and other KML viewers (docs/geo.md#kml-plans).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "garst/io/geojson.hpp"
#include "garst/io/timeline.hpp"
#include "garst/model/scenario.hpp"

namespace garst::io {

// What the UAVs do and when, for the KML's time slider: the timelines (plan_timelines,
// mission_timelines, replan_timelines) of `scenario` (ids) put on the map with `geo`'s projection;
// t = 0 is `geo.t0_utc` when the scenario gives one, else 1970-01-01T00:00:00Z (docs/geo.md).
struct KmlSchedule {
  const Scenario& scenario;
  const GeoContext& geo;
  const std::vector<UavTimeline>& timelines;
};

// KML of a plan made by plan_to_geojson (the one place of what a plan's map holds): a Document
// named after the scenario with Folders "routes" (a LineString or Point Placemark per UAV, named
// by its id, in its UAV's colour: a fixed palette, cycled), then, given `schedule`, "flights" (a
// LineString per flight) and "quenches" (a Point per quench), each with its TimeSpan, in its
// UAV's colour; then "fires" (a Point Placemark per fire, named by its id, styled by its status)
// and "mission" (one Placemark without geometry). Every property becomes an ExtendedData <Data>
// (lists joined with ", ", nulls left out).
std::string plan_geojson_to_kml(const nlohmann::json& plan, const KmlSchedule* schedule = nullptr);

// `t_s` seconds after `t0_utc` ("2020-09-30T05:45Z", "" for 1970-01-01T00:00Z) as an ISO 8601
// UTC dateTime, to the millisecond: "2020-09-30T05:46:02.5Z" is written "2020-09-30T05:46:02.500Z".
// std::invalid_argument for a t0_utc that is not "YYYY-MM-DDThh:mmZ".
std::string utc_time(const std::string& t0_utc, double t_s);

}  // namespace garst::io
