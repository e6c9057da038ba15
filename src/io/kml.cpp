#include "garst/io/kml.hpp"

#include <map>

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

std::string style_of(const json& p) {
  const std::string role = p.value("role", "");
  if (role == "route") return "#route";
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
const char* const kStyles =
    "<Style id=\"route\"><LineStyle><color>ffb45a1e</color><width>3</width></LineStyle>"
    "<IconStyle><color>ffb45a1e</color></IconStyle></Style>\n"
    "<Style id=\"fire-served\"><IconStyle><color>ff3ca02c</color></IconStyle></Style>\n"
    "<Style id=\"fire-too_late\"><IconStyle><color>ff0e7fff</color></IconStyle></Style>\n"
    "<Style id=\"fire-unassigned\"><IconStyle><color>ff2827d6</color></IconStyle></Style>\n";

}  // namespace

std::string plan_geojson_to_kml(const json& plan) {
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
      xml_escape(name) + "</name>\n" + kStyles;
  for (const char* role : {"route", "fire", "mission"}) {
    const std::string folder = std::string(role) == "mission" ? "mission" : std::string(role) + "s";
    out += "<Folder><name>" + folder + "</name>\n" + folders[role] + "</Folder>\n";
  }
  return out + "</Document>\n</kml>\n";
}

}  // namespace garst::io
