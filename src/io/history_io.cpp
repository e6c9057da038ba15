#include "garst/io/history_io.hpp"

#include "garst/io/json_fields.hpp"

namespace garst::io {

using nlohmann::json;

namespace {

GenerationRecord parse_record(const json& entry, const std::string& file, std::size_t index) {
  const Fields fields(entry, file, "history[" + std::to_string(index) + "]");
  // Unknown keys are refused as in a scenario file: a misspelt "best_j" is an error, not a
  // record whose best J silently reads as missing.
  fields.allow_only({"generation", "best_J", "mean_J", "feasible", "population"});
  GenerationRecord g;
  g.generation = fields.whole_number("generation");
  g.best_J = fields.number("best_J");
  g.mean_J = fields.number("mean_J");
  if (fields.has("feasible")) g.feasible = fields.whole_number("feasible");
  if (fields.has("population")) g.population = fields.whole_number("population");
  return g;
}

}  // namespace

std::optional<std::vector<GenerationRecord>> parse_history(const json& doc,
                                                           const std::string& file) {
  const Fields top(doc, file, "");
  if (!top.has("history")) return std::nullopt;
  const json& list = top.array("history", kMaxHistory);
  std::vector<GenerationRecord> history;
  history.reserve(list.size());
  for (std::size_t i = 0; i < list.size(); ++i) history.push_back(parse_record(list[i], file, i));
  return history;
}

}  // namespace garst::io
