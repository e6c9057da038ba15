#include "garst/io/study_io.hpp"

#include <cmath>
#include <optional>
#include <sstream>
#include <string>

#include "garst/io/solution_io.hpp"

namespace garst::io {

using nlohmann::json;

namespace {
// JSON has no NaN or infinity: an undefined figure (no gap, no run) is written as null.
json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// A Table II row, as montecarlo and calibrate write it.
json row_to_json(const MonteCarloRow& row) {
  return {{"fires", row.fires},
          {"uavs", row.uavs},
          {"runs", row.runs},
          {"success_rate", row.success_rate},
          {"mean_completion_min", row.mean_completion_min},
          {"mean_quench_min", row.mean_quench_min},
          {"mean_fer", row.mean_fer},
          {"mean_infeasible", row.mean_infeasible}};
}

// Every double written back exactly (17 significant digits), after the header line.
void start_csv(std::ostringstream& out, const std::string& header) {
  out.precision(17);
  out << header << "\n";
}

// success,infeasible,total_quench_time_s,completion_time_s,mean_fer: the metrics columns that
// compare's and montecarlo's run tables share.
void metrics_csv(std::ostringstream& out, const Metrics& m) {
  out << m.success << "," << m.infeasible << "," << m.total_quench_time_s << ","
      << m.completion_time_s << "," << m.mean_fer;
}

// An online study's run tables end with the clairvoyant plan's two figures.
constexpr const char* kClairvoyantColumns =
    ",clairvoyant_infeasible,clairvoyant_total_quench_time_s";
void clairvoyant_csv(std::ostringstream& out, const std::optional<Metrics>& m) {
  if (m) out << "," << m->infeasible << "," << m->total_quench_time_s;
}
}  // namespace

json compare_to_json(const CompareResult& r) {
  json doc;
  for (const CompareRow& row : r.rows)
    doc["rows"].push_back({{"solver", row.solver},
                           {"ran", row.ran},
                           {"successes", row.successes},
                           {"mean_infeasible", row.mean_infeasible},
                           {"mean_quench_s", row.mean_quench_s},
                           {"gap_defined", row.gap_defined},
                           {"mean_gap_pct", number_or_null(row.mean_gap_pct)},
                           {"best_hits", row.best_hits},
                           {"median_runtime_s", number_or_null(row.median_runtime_s)},
                           {"median_cpu_s", number_or_null(row.median_cpu_s)}});
  for (std::size_t k = 0; k < r.rows.size(); ++k)
    if (const auto& c = r.rows[k].clairvoyant)
      doc["rows"][k]["clairvoyant"] = {{"successes", c->successes},
                                       {"mean_infeasible", c->mean_infeasible},
                                       {"mean_quench_s", c->mean_quench_s}};
  for (const CompareRun& run : r.runs) {
    json j = {{"instance", r.instance_names[run.instance]},
              {"solver", run.solver},
              {"seed", seed_to_json(run.seed)},
              {"ran", run.ran}};
    if (run.ran) {
      j["metrics"] = metrics_to_json(run.metrics);
      j["runtime_s"] = run.runtime_s;
      j["cpu_s"] = run.cpu_s;
      j["routes"] = run.routes;
      j["info"] = report_to_json(run.report);
      j["proven_optimal"] = run.proven_optimal();
      j["gap_pct"] = number_or_null(gap_pct(run.objective(), r.best_known[run.instance]));
      if (run.clairvoyant) j["clairvoyant"] = metrics_to_json(*run.clairvoyant);
    } else {
      j["refusal"] = run.refusal;
    }
    doc["runs"].push_back(j);
  }
  return doc;
}

std::string compare_to_csv(const CompareResult& r) {
  std::ostringstream out;
  const bool online = !r.rows.empty() && r.rows[0].clairvoyant;
  start_csv(out, std::string("instance,solver,seed,ran,success,infeasible,total_quench_time_s,"
                             "completion_time_s,mean_fer,runtime_s,proven_optimal,gap_pct,cpu_s") +
                     (online ? kClairvoyantColumns : ""));
  for (const CompareRun& run : r.runs) {
    out << r.instance_names[run.instance] << "," << run.solver << "," << run.seed << "," << run.ran
        << ",";
    if (run.ran) {
      metrics_csv(out, run.metrics);
      out << "," << run.runtime_s << "," << run.proven_optimal() << ","
          << gap_pct(run.objective(), r.best_known[run.instance]) << "," << run.cpu_s;
      if (online) clairvoyant_csv(out, run.clairvoyant);
    } else {
      out << (online ? ",,,,,,,,,," : ",,,,,,,,");
    }
    out << "\n";
  }
  return out.str();
}

json montecarlo_to_json(const MonteCarloResult& r, const std::string& solver, std::uint64_t seed) {
  json doc = {{"solver", solver}, {"seed", seed_to_json(seed)}, {"rows", json::array()}};
  for (const auto& row : r.rows) {
    json j = row_to_json(row);
    if (const auto& c = row.clairvoyant)
      j["clairvoyant"] = {{"success_rate", c->success_rate},
                          {"mean_quench_min", c->mean_quench_min},
                          {"mean_infeasible", c->mean_infeasible}};
    if (const auto& t = row.table1)
      j["table1"] = {
          {"J0_best_min", t->J0_best_min},           {"J0_mean_min", t->J0_mean_min},
          {"JN_best_min", t->JN_best_min},           {"JN_mean_min", t->JN_mean_min},
          {"initial_feasible", t->initial_feasible}, {"final_feasible", t->final_feasible}};
    doc["rows"].push_back(j);
  }
  for (const auto& run : r.runs) {
    doc["runs"].push_back({{"fires", run.fires},
                           {"run", run.run},
                           {"layout_seed", seed_to_json(run.layout_seed)},
                           {"scenario_seed", seed_to_json(run.scenario_seed)},
                           {"solver_seed", seed_to_json(run.solver_seed)},
                           {"metrics", metrics_to_json(run.metrics)}});
    if (run.clairvoyant) doc["runs"].back()["clairvoyant"] = metrics_to_json(*run.clairvoyant);
  }
  return doc;
}

std::string montecarlo_to_csv(const MonteCarloResult& r) {
  std::ostringstream out;
  const bool online = !r.runs.empty() && r.runs[0].clairvoyant;
  start_csv(out, std::string("fires,run,layout_seed,scenario_seed,solver_seed,success,infeasible,"
                             "total_quench_time_s,completion_time_s,mean_fer,J") +
                     (online ? kClairvoyantColumns : ""));
  for (const auto& run : r.runs) {
    out << run.fires << "," << run.run << "," << run.layout_seed << "," << run.scenario_seed << ","
        << run.solver_seed << ",";
    metrics_csv(out, run.metrics);
    out << "," << run.metrics.J;
    if (online) clairvoyant_csv(out, run.clairvoyant);
    out << "\n";
  }
  return out.str();
}

json calibration_to_json(const CalibrationResult& r) {
  json doc = {{"best_spread_rate", r.points[r.best].spread_rate}, {"points", json::array()}};
  for (const auto& point : r.points) {
    json rows = json::array();
    for (const auto& row : point.rows) rows.push_back(row_to_json(row));
    doc["points"].push_back(
        {{"spread_rate", point.spread_rate}, {"score", point.score}, {"rows", rows}});
  }
  return doc;
}

}  // namespace garst::io
