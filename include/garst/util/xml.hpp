// XML escaping, shared by the SVG views (plot/) and the KML writer (io/): a util so that neither
// layer includes the other for it (docs/contributing.md#the-layers).
#pragma once

#include <string>
#include <string_view>

namespace garst {

// XML escaping of text and attribute values: control bytes and ill-formed UTF-8 become \xNN
// (garst::one_line, the one rule for text from the input), then & < > " ' become entities.
std::string xml_escape(std::string_view text);

}  // namespace garst
