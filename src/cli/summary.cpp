#include "summary.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "garst/io/output.hpp"

namespace garst::cli {

namespace {
// printf into a string of the size it needs (a long bound method once cut a line short).
std::string format(const char* fmt, auto... values) {
  const int size = std::snprintf(nullptr, 0, fmt, values...);
  std::string text(static_cast<std::size_t>(std::max(size, 0)) + 1, '\0');
  std::snprintf(text.data(), text.size(), fmt, values...);
  text.pop_back();
  return text;
}
// A sum of priorities, as short as it is exact (weights are whole millionths).
std::string priority_text(std::int64_t weight) {
  return format("%.6g", weight_as_priority(weight));
}

// The crews of the plan, and why fires are unserved (docs/model.md#crews), when there are any.
void print_fires(std::ostream& out, const Scenario& s, const Evaluation& e) {
  std::string crews;
  int unserved = 0, out_of_reach = 0, too_large = 0, out_of_water = 0;
  for (std::size_t j = 0; j < e.fires.size(); ++j) {
    const FireOutcome& f = e.fires[j];
    unserved += !f.served;
    out_of_reach += f.reason == UnservedReason::out_of_reach;
    too_large += f.reason == UnservedReason::too_large;
    out_of_water += f.reason == UnservedReason::out_of_water;
    if (f.crew.size() < 2) continue;
    std::string uavs;
    for (const int u : f.crew) uavs += (uavs.empty() ? "" : ", ") + s.spec().uavs[u].id;
    crews += (crews.empty() ? "" : "; ") +
             format("%s by %s", s.spec().fires[j].id.c_str(), uavs.c_str());
  }
  if (!crews.empty()) out << "crews: " << crews << "\n";
  // Out of water only with tanks (docs/model.md#water-and-batteries): without, the line is as it
  // was.
  const std::string water = out_of_water > 0 ? format(", %d out of water", out_of_water) : "";
  if (unserved > 0)
    out << format(
        "unserved: %d out of reach, %d too large for the crew sent%s, %d not sent "
        "(garst evaluate --fires lists them)\n",
        out_of_reach, too_large, water.c_str(), unserved - out_of_reach - too_large - out_of_water);
}

}  // namespace

std::ostream& report_stream(const std::vector<std::string>& outputs) {
  const bool taken = std::any_of(outputs.begin(), outputs.end(), io::is_stdio);
  return taken ? std::cerr : std::cout;
}

void print_summary(std::ostream& out, const Scenario& s, const Evaluation& e,
                   const std::string& solver, double runtime_s, const PlanCertificate* bound) {
  out << format("solver %s: %d UAVs, %d fires, %.3f s\n", solver.c_str(), s.num_uavs(),
                s.num_fires(), runtime_s);
  // UAVs and fires by the scenario's ids, as the SVG, the viewer and the GeoJSON name them.
  const auto& uavs = s.spec().uavs;
  const auto& fires = s.spec().fires;
  std::vector<std::string> routes(s.num_uavs());
  if (s.has_supplies()) {
    // Stops too, as [id] (docs/model.md#water-and-batteries): read from the flights made, in order.
    for (const Leg& leg : e.legs) {
      const std::string place =
          leg.to.is_point()
              ? "[" + s.point(leg.to.index).id + (e.stops[leg.stop].home ? " home]" : "]")
              : fires[leg.to.index].id + (e.schedule[leg.task].tank_empty ? "(dry)" : "") +
                    (e.schedule[leg.task].feasible ? "" : "(late)");
      routes[leg.uav] += (routes[leg.uav].empty() ? "" : " -> ") + place;
    }
  } else {
    for (const Task& t : e.schedule)
      routes[t.uav] +=
          (routes[t.uav].empty() ? "" : " -> ") + fires[t.fire].id + (t.feasible ? "" : "(late)");
  }
  for (int i = 0; i < s.num_uavs(); ++i)
    out << format("UAV %s: %s\n", uavs[i].id.c_str(),
                  routes[i].empty() ? "(idle)" : routes[i].c_str());

  int uw = 3, fw = 4;
  for (const Task& t : e.schedule) {
    uw = std::max(uw, static_cast<int>(uavs[t.uav].id.size()));
    fw = std::max(fw, static_cast<int>(fires[t.fire].id.size()));
  }
  out << format("\n  %*s  %*s   start_s   area_m2  deadline_s  quench_s     end_s\n", uw, "uav", fw,
                "fire");
  for (const Task& t : e.schedule) {
    const char* uav = uavs[t.uav].id.c_str();
    const char* fire = fires[t.fire].id.c_str();
    if (t.feasible)
      out << format("  %*s  %*s  %8.1f  %8.1f  %10.1f  %8.1f  %8.1f\n", uw, uav, fw, fire,
                    t.start_s, t.start_area_m2, s.deadline(t.uav, t.fire), t.quench_s, t.end_s);
    else
      out << format("  %*s  %*s  %8.1f  %8.1f  %10.1f  too late (infeasible)\n", uw, uav, fw, fire,
                    t.start_s, t.start_area_m2, s.deadline(t.uav, t.fire));
  }
  const Metrics& m = e.metrics;
  out << format(
      "\nsuccess %s, infeasible %d, total quench %.1f s (%.2f min), completion %.1f s (%.2f min), "
      "mean FER %.3f, J %.1f\n",
      m.success ? "yes" : "no", m.infeasible, m.total_quench_time_s, m.total_quench_time_s / 60,
      m.completion_time_s, m.completion_time_s / 60, m.mean_fer, m.J);
  if (m.battery_excess_s && *m.battery_excess_s > 0)
    out << format("battery: the plan flies %.1f s past the UAVs' endurance: it cannot be flown\n",
                  *m.battery_excess_s);
  // With priorities, what the objective weighs first (docs/model.md#priorities).
  if (!s.unit_priorities())
    out << format("unserved priority %s of %s\n", priority_text(m.unserved_weight).c_str(),
                  priority_text(s.total_weight()).c_str());
  print_fires(out, s, e);
  if (bound)
    out << format(
        "bound (%s): at least %d unserved; serving %d fires takes at least %.1f s of quench; "
        "gap %.2f %%\n",
        bound->method.c_str(), bound->unserved_at_least, s.num_fires() - m.infeasible,
        bound->quench_time_s_at_least, 100 * bound->gap);
}

}  // namespace garst::cli
