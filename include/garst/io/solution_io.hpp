// Solution files (docs/formats.md#solution). (Output files: garst/io/output.hpp.)
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "garst/io/output.hpp"
#include "garst/schedule/certificate.hpp"
#include "garst/schedule/evaluator.hpp"
#include "garst/schedule/history.hpp"
#include "garst/schedule/report.hpp"

namespace garst::io {

inline constexpr std::size_t kMaxRoutes = 1000;  // = the UAV limit of scenario files

// Only "routes" is required; it is checked against the scenario (one list per UAV, known fires,
// none twice). Other fields are ignored, so any solution file written by garst reads back.
Routes parse_routes(const nlohmann::json& doc, const std::string& file, const Scenario& scenario);
Routes read_routes_file(const std::string& path, const Scenario& scenario);

// Seeds in files garst writes (docs/formats.md#conventions): a JSON number when at most 2^53, so
// that readers holding numbers as doubles (jq, JavaScript) get it exactly, else its decimal text.
inline constexpr std::uint64_t kMaxExactSeed = std::uint64_t{1} << 53;
nlohmann::json seed_to_json(std::uint64_t seed);
// A seed as written by seed_to_json (or by older garst, always a number): either form.
std::uint64_t parse_seed(const nlohmann::json& value, const std::string& file,
                         const std::string& field);

// A route's item as a file writes it: a fire's index, or a stop {"stop": "ID"}
// (docs/formats.md#stops); and the plan's routes so.
nlohmann::json route_item_to_json(const Scenario& scenario, int item);
nlohmann::json routes_to_json(const Scenario& scenario, const Routes& routes);
// The plan's stops at refill points (docs/formats.md#stops), per UAV in visit order.
nlohmann::json stops_to_json(const Scenario& scenario, const std::vector<StopVisit>& stops);
// The UAVs' tank and battery levels (docs/formats.md#levels): one point per change, per UAV in
// time order; a level the UAV does not carry is left out.
nlohmann::json levels_to_json(const Scenario& scenario, const std::vector<LevelPoint>& levels);

nlohmann::json metrics_to_json(const Metrics& m);
// One entry per task; beside the indices "uav" and "fire", their ids "uav_id" and "fire_id",
// and the task's deadline "deadline_s" (Scenario::deadline of that UAV and fire).
nlohmann::json schedule_to_json(const Scenario& scenario, const std::vector<Task>& schedule);
// The schedule of `e`; a plan with crews gives each entry its arrival ("arrive_s") too.
nlohmann::json schedule_to_json(const Scenario& scenario, const Evaluation& e);
// One record per fire (docs/formats.md#fires): its crew and out time, or why it is unserved and
// the smallest team that could take it.
nlohmann::json fires_to_json(const Scenario& scenario, const std::vector<FireOutcome>& fires);
nlohmann::json history_to_json(const std::vector<GenerationRecord>& history);
// The solution file's "info": the typed facts under their own names (the population records as
// "initial" and "final"), then the solver's extra facts.
nlohmann::json report_to_json(const SolveReport& report);
// {"unserved_at_least", "quench_time_s_at_least", "gap", "method"} (docs/bound.md).
nlohmann::json certificate_to_json(const PlanCertificate& c);

// The clock of a `garst solve` (docs/formats.md#solution, "timing"): from the command's start to
// the solver's (reading, the tables, the lower bound), and the limit that bounds both.
struct SolveTiming {
  double setup_s = 0;
  std::optional<double> time_limit_s;  // under a limit only
  bool time_limit_default = false;     // the limit was the default budget
};
nlohmann::json timing_to_json(const SolveTiming& timing, double solve_s);

struct SolutionRecord {
  std::string solver;
  std::uint64_t seed = 0;
  double runtime_s = 0;
  const Scenario* scenario = nullptr;
  const Routes* routes = nullptr;                          // the plan, as the solver returned it
  const std::vector<GenerationRecord>* history = nullptr;  // written when not empty
  const SolveReport* report = nullptr;                     // the solver's report, as "info"
  const Evaluation* evaluation = nullptr;
  const PlanCertificate* bound = nullptr;  // written as "bound" when set (docs/bound.md)
  const SolveTiming* timing = nullptr;     // written as "timing" when set, solve_s = runtime_s
};
// Beside "routes" (fire indices per UAV), "uav_ids" (one per route) and "route_fire_ids" (the
// routes with fire ids), so that the plan reads without the scenario; parse_routes ignores them.
nlohmann::json solution_to_json(const SolutionRecord& record);

}  // namespace garst::io
