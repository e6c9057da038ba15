// A JSON value as an error message shows it: its text, shortened to keep the message on one
// line (non-finite numbers, which JSON cannot hold, by name). The one rule for every layer.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace garst {

std::string show_json(const nlohmann::json& value);

}  // namespace garst
