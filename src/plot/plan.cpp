#include "plan.hpp"

#include <algorithm>

namespace garst::plot {

std::vector<int> unserved_fires(const Scenario& scenario, const Evaluation& evaluation) {
  std::vector<char> served(scenario.num_fires(), 0);
  for (const Task& t : evaluation.schedule)
    if (t.feasible) served[t.fire] = 1;
  std::vector<int> out;
  for (int f = 0; f < scenario.num_fires(); ++f)
    if (!served[f]) out.push_back(f);
  return out;
}

}  // namespace garst::plot

namespace garst::plot::detail {

std::string view_title(const Scenario& scenario, const std::string& view) {
  const std::string& name = scenario.spec().name;
  return (name.empty() ? std::string("garst") : name) + ": " + view;
}

std::string plan_subtitle(const Scenario& scenario, const Evaluation& evaluation, double kappa) {
  const Metrics& m = evaluation.metrics;
  const int n = scenario.num_fires();
  const int served = n - static_cast<int>(unserved_fires(scenario, evaluation).size());
  return std::to_string(n) + " fires, " + std::to_string(scenario.num_uavs()) +
         " UAVs \u00b7 served " + std::to_string(served) + "/" + std::to_string(n) +
         " \u00b7 total quench " + label_number(minutes(m.total_quench_time_s), 4) +
         " min \u00b7 completion " + label_number(minutes(m.completion_time_s), 4) +
         " min \u00b7 J = " + label_number(minutes(evaluation.objective().J(kappa)), 5) + " min";
}

}  // namespace garst::plot::detail
