// The plan as KML 2.2 for Google Earth and other KML viewers (docs/geo.md#kml-plans).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace garst::io {

// KML of a plan made by plan_to_geojson (the one place of what a plan's map holds): a Document
// named after the scenario with three Folders, "routes" (a LineString or Point Placemark per
// UAV, named by its id), "fires" (a Point Placemark per fire, named by its id, styled by its
// status) and "mission" (one Placemark without geometry). Every property becomes an
// ExtendedData <Data> (lists joined with ", ", nulls left out).
std::string plan_geojson_to_kml(const nlohmann::json& plan);

}  // namespace garst::io
