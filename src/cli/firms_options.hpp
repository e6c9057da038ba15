// The values of import-firms' options: "W,S,E,N" (--bbox), "LON,LAT" (--uav),
// "YYYY-MM-DD[(T| )hh:mm[Z]]" in UTC (--since), "frp" or "fixed:R" (--radius-from). Each throws
// InputError naming `option` (the flag) and the value on a bad one.
#pragma once

#include <string>

#include "garst/io/firms.hpp"

namespace garst::cli {

io::BBox parse_bbox(const std::string& text, const std::string& option);
io::LonLat parse_lonlat(const std::string& text, const std::string& option);
io::FirmsTime parse_firms_time(const std::string& text, const std::string& option);
io::RadiusRule parse_radius_rule(const std::string& text, const std::string& option);

}  // namespace garst::cli
