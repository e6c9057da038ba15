// The optional "history" array of a solution file (docs/formats.md#history), read back for plots.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "garst/schedule/history.hpp"

namespace garst::io {

inline constexpr std::size_t kMaxHistory = 1000000;  // generations

// nullopt when the solution has no "history". Otherwise it must be a list of objects with
// numeric "generation", "best_J" and "mean_J" (and, if present, numeric "feasible" and
// "population"); else InputError naming the file and the field, e.g.
// "sol.json: history[2].best_J must be a number (got "x")".
std::optional<std::vector<GenerationRecord>> parse_history(const nlohmann::json& doc,
                                                           const std::string& file);

}  // namespace garst::io
