#include "mission_views.hpp"

#include <cmath>

#include "plan.hpp"

namespace garst::plot::detail {

using mission::FireStatus;

std::vector<int> fires_not_out(const mission::MissionResult& m) {
  std::vector<int> out;
  for (std::size_t f = 0; f < m.final_status.size(); ++f)
    if (m.final_status[f] != FireStatus::out) out.push_back(static_cast<int>(f));
  return out;
}

std::string mission_subtitle(const Scenario& s, const mission::MissionResult& m) {
  int later = 0, lost = 0;
  for (int f = 0; f < s.num_fires(); ++f) later += s.appears(f) > 0;
  for (int u = 0; u < s.num_uavs(); ++u) lost += std::isfinite(s.lost(u));
  const int n = s.num_fires();
  const int out = n - static_cast<int>(fires_not_out(m).size());
  std::string text = std::to_string(n) + " fires (" + std::to_string(later) + " reported later), " +
                     std::to_string(s.num_uavs()) + " UAVs (" + std::to_string(lost) +
                     " lost) \u00b7 put out " + std::to_string(out) + "/" + std::to_string(n) +
                     " \u00b7 " + std::to_string(m.replans.size()) + " plans \u00b7 total quench " +
                     label_number(minutes(m.metrics.total_quench_time_s), 4) + " min";
  if (m.clairvoyant)
    text += " (clairvoyant " + label_number(minutes(m.clairvoyant->total_quench_time_s), 4) + ")";
  return text + " \u00b7 completion " + label_number(minutes(m.metrics.completion_time_s), 4) +
         " min";
}

std::string fire_tooltip(const Scenario& s, int fire) {
  return fire_name(s, fire) + ": reported at " + label_number(minutes(s.appears(fire)), 4) + " min";
}

}  // namespace garst::plot::detail
