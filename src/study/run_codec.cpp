#include "run_codec.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace garst::codec {
namespace {

using nlohmann::json;

json to_tree(const Metrics& m) {
  return {m.success,  m.infeasible, m.unserved_weight, m.total_quench_time_s, m.completion_time_s,
          m.mean_fer, m.J};
}

Metrics metrics_from(const json& t) {
  return {t[0].get<bool>(),   t[1].get<int>(),    t[2].get<std::int64_t>(), t[3].get<double>(),
          t[4].get<double>(), t[5].get<double>(), t[6].get<double>()};
}

json to_tree(const GenerationRecord& g) {
  return {g.generation, g.best_J, g.mean_J, g.feasible, g.population};
}

GenerationRecord record_from(const json& t) {
  return {t[0].get<int>(), t[1].get<double>(), t[2].get<double>(), t[3].get<int>(),
          t[4].get<int>()};
}

// An unset optional is null.
template <class T>
json optional_tree(const std::optional<T>& v) {
  if (!v) return nullptr;
  if constexpr (std::is_same_v<T, Metrics> || std::is_same_v<T, GenerationRecord>)
    return to_tree(*v);
  else
    return *v;
}

template <class T, class Read>
std::optional<T> optional_from(const json& t, Read read) {
  if (t.is_null()) return std::nullopt;
  return read(t);
}

json to_tree(const SolveReport& r) {
  return {r.stopped_by_time_limit,
          optional_tree(r.proven_optimal),
          optional_tree(r.iterations),
          optional_tree(r.evaluations),
          optional_tree(r.initial_population),
          optional_tree(r.final_population),
          r.extra,
          r.stopped_by_evaluation_limit};
}

SolveReport report_from(const json& t) {
  SolveReport r;
  r.stopped_by_time_limit = t[0].get<bool>();
  r.proven_optimal = optional_from<bool>(t[1], [](const json& v) { return v.get<bool>(); });
  const auto count = [](const json& v) { return v.get<std::int64_t>(); };
  r.iterations = optional_from<std::int64_t>(t[2], count);
  r.evaluations = optional_from<std::int64_t>(t[3], count);
  r.initial_population = optional_from<GenerationRecord>(t[4], record_from);
  r.final_population = optional_from<GenerationRecord>(t[5], record_from);
  r.extra = t[6];
  r.stopped_by_evaluation_limit = t[7].get<bool>();
  return r;
}

std::string bytes_of(const json& tree) {
  const std::vector<std::uint8_t> cbor = json::to_cbor(tree);
  return {cbor.begin(), cbor.end()};
}

json tree_of(const std::string& bytes) { return json::from_cbor(bytes); }

}  // namespace

std::string encode(const MonteCarloRun& r) {
  return bytes_of({r.fires, r.run, r.layout_seed, r.scenario_seed, r.solver_seed,
                   to_tree(r.metrics), to_tree(r.report), optional_tree(r.clairvoyant)});
}

MonteCarloRun decode_montecarlo_run(const std::string& bytes) {
  const json t = tree_of(bytes);
  return {t[0].get<int>(),           t[1].get<int>(),
          t[2].get<std::uint64_t>(), t[3].get<std::uint64_t>(),
          t[4].get<std::uint64_t>(), metrics_from(t[5]),
          report_from(t[6]),         optional_from<Metrics>(t[7], metrics_from)};
}

std::string encode(const CompareRun& r) {
  return bytes_of({r.instance, r.solver, r.seed, r.ran, r.refusal, to_tree(r.metrics),
                   optional_tree(r.clairvoyant), r.runtime_s, r.cpu_s, r.routes,
                   to_tree(r.report)});
}

CompareRun decode_compare_run(const std::string& bytes) {
  const json t = tree_of(bytes);
  CompareRun r;
  r.instance = t[0].get<int>();
  r.solver = t[1].get<std::string>();
  r.seed = t[2].get<std::uint64_t>();
  r.ran = t[3].get<bool>();
  r.refusal = t[4].get<std::string>();
  r.metrics = metrics_from(t[5]);
  r.clairvoyant = optional_from<Metrics>(t[6], metrics_from);
  r.runtime_s = t[7].get<double>();
  r.cpu_s = t[8].get<double>();
  r.routes = t[9].get<Routes>();
  r.report = report_from(t[10]);
  return r;
}

}  // namespace garst::codec
