// The values of import-firms' options (the command line's flags and garst.import_firms'
// arguments, so that both check them the same way): "W,S,E,N" (--bbox), "LON,LAT" (--uav),
// "YYYY-MM-DD[(T| )hh:mm[Z]]" in UTC (--since), "frp" or "fixed:R" (--radius-from). Each throws
// InputError naming `option` (the flag) and the value on a bad one.
#pragma once

#include <string>

#include "garst/io/firms.hpp"

namespace garst::io {

BBox parse_bbox(const std::string& text, const std::string& option);
LonLat parse_lonlat(const std::string& text, const std::string& option);
FirmsTime parse_firms_time(const std::string& text, const std::string& option);
RadiusRule parse_radius_rule(const std::string& text, const std::string& option);

}  // namespace garst::io
