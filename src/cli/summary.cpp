#include "summary.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "garst/io/output.hpp"

namespace garst::cli {

namespace {
std::string format(const char* fmt, auto... values) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, fmt, values...);
  return buffer;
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
  std::vector<std::string> routes(s.num_uavs());
  for (const Task& t : e.schedule)
    routes[t.uav] += (routes[t.uav].empty() ? "" : " -> ") + std::to_string(t.fire) +
                     (t.feasible ? "" : "(late)");
  for (int i = 0; i < s.num_uavs(); ++i)
    out << format("UAV %d: %s\n", i, routes[i].empty() ? "(idle)" : routes[i].c_str());

  out << "\n  uav  fire   start_s   area_m2  deadline_s  quench_s     end_s\n";
  for (const Task& t : e.schedule) {
    if (t.feasible)
      out << format("  %3d  %4d  %8.1f  %8.1f  %10.1f  %8.1f  %8.1f\n", t.uav, t.fire, t.start_s,
                    t.start_area_m2, s.deadline(t.uav, t.fire), t.quench_s, t.end_s);
    else
      out << format("  %3d  %4d  %8.1f  %8.1f  %10.1f  too late (infeasible)\n", t.uav, t.fire,
                    t.start_s, t.start_area_m2, s.deadline(t.uav, t.fire));
  }
  const Metrics& m = e.metrics;
  out << format(
      "\nsuccess %s, infeasible %d, total quench %.1f s (%.2f min), completion %.1f s (%.2f min), "
      "mean FER %.3f, J %.1f\n",
      m.success ? "yes" : "no", m.infeasible, m.total_quench_time_s, m.total_quench_time_s / 60,
      m.completion_time_s, m.completion_time_s / 60, m.mean_fer, m.J);
  if (bound)
    out << format(
        "bound (%s): at least %d unserved; serving %d fires takes at least %.1f s of quench; "
        "gap %.2f %%\n",
        bound->method.c_str(), bound->unserved_at_least, s.num_fires() - m.infeasible,
        bound->quench_time_s_at_least, 100 * bound->gap);
}

}  // namespace garst::cli
