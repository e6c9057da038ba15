#include "garst/util/json_text.hpp"

#include <cmath>

#include "garst/util/text.hpp"

namespace garst {

std::string show_json(const nlohmann::json& value) {
  if (value.is_number_float() && !std::isfinite(value.get<double>())) {
    const double d = value.get<double>();
    return std::isnan(d) ? "NaN" : (d > 0 ? "inf" : "-inf");
  }
  std::string text;
  try {
    text = value.dump();
  } catch (const nlohmann::json::exception&) {
    text = "<unprintable>";
  }
  return shorten_utf8(text, 60);  // never half a UTF-8 letter
}

}  // namespace garst
