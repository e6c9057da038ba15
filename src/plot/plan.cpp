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

CrewFireCurve crew_fire_curve(const Scenario& s, int fire, const FireOutcome& outcome,
                              int growth_samples, int spray_samples) {
  CrewFireCurve c;
  const std::vector<SprayChange>& changes = outcome.spray_changes;
  if (changes.empty()) return c;
  const double t0 = s.appears(fire), t1 = changes.front().t_s;
  for (int k = 0; k <= growth_samples; ++k) {
    const double t = t0 + (t1 - t0) * k / growth_samples;
    c.points.emplace_back(t, s.area_at(fire, t));
  }
  const FireModel& model = s.fire_model(fire);
  for (std::size_t i = 0; i + 1 < changes.size(); ++i) {
    const SprayChange& from = changes[i];
    const double span = changes[i + 1].t_s - from.t_s;
    for (int k = 1; k <= spray_samples; ++k) {
      const double tau = span * k / spray_samples;
      c.points.emplace_back(from.t_s + tau, model.area_under_spray(from.area_m2, from.rate, tau));
    }
    c.points.back().second = changes[i + 1].area_m2;  // the record's own value at the change
  }
  const SprayChange& last = changes.back();
  if (last.area_m2 > 0) c.given_up = std::pair{last.t_s, last.area_m2};
  return c;
}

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
