#include "garst/io/history_io.hpp"

#include <cmath>

#include "garst/io/json_fields.hpp"

namespace garst::io {

using nlohmann::json;

namespace {

// A finite number (J may be huge with the infeasibility penalty, so no range beyond finiteness).
double finite_number(const json& object, const Fields& fields, std::string_view key) {
  if (!fields.has(key)) fields.fail(key, "is missing");
  const json& v = object.at(key);
  if (!v.is_number()) fields.fail(key, "must be a number (got " + show(v) + ")");
  const double d = v.get<double>();
  if (!std::isfinite(d)) fields.fail(key, "must be finite (got " + show(v) + ")");
  return d;
}

// A count stored as a number: a whole number in [0, 2^31).
int whole_number(const json& object, const Fields& fields, std::string_view key) {
  const double d = finite_number(object, fields, key);
  if (d < 0 || d >= 2147483648.0 || std::floor(d) != d)
    fields.fail(key, "must be a whole number >= 0 (got " + show(object.at(key)) + ")");
  return static_cast<int>(d);
}

GenerationRecord parse_record(const json& entry, const std::string& file, std::size_t index) {
  const Fields fields(entry, file, "history[" + std::to_string(index) + "]");
  GenerationRecord g;
  g.generation = whole_number(entry, fields, "generation");
  g.best_J = finite_number(entry, fields, "best_J");
  g.mean_J = finite_number(entry, fields, "mean_J");
  if (fields.has("feasible")) g.feasible = whole_number(entry, fields, "feasible");
  if (fields.has("population")) g.population = whole_number(entry, fields, "population");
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
