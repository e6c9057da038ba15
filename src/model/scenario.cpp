#include "garst/model/scenario.hpp"

#include <algorithm>
#include <cmath>

#include "garst/model/ids.hpp"
#include "garst/model/physics.hpp"

namespace garst {

Scenario::Scenario(ScenarioSpec spec) : spec_(std::move(spec)) {
  fill_default_ids(
      spec_);  // so that every plan written from this scenario names its UAVs and fires
  m_ = static_cast<int>(spec_.uavs.size());
  n_ = static_cast<int>(spec_.fires.size());

  for (const auto& u : spec_.uavs) {
    const double v = u.speed.value_or(spec_.speed);
    const double q = u.quench_rate.value_or(spec_.quench_rate);
    homogeneous_ = homogeneous_ && v == spec_.speed && q == spec_.quench_rate;
    inv_speed_.push_back(1.0 / v);
    quench_rate_.push_back(q);
    available_.push_back(u.available_s);
    lost_.push_back(u.lost_s.value_or(INFINITY));
  }
  for (const auto& f : spec_.fires) {
    const double s = f.spread_rate.value_or(spec_.spread_rate);
    fire_model_.emplace_back(s, f.wind_speed.value_or(0), f.wind_from_deg.value_or(0));
    homogeneous_ = homogeneous_ && s == spec_.spread_rate && fire_model_.back().windless();
    appears_.push_back(f.appears_s);
  }

  fire_distance_.resize(static_cast<std::size_t>(n_) * n_);
  for (int a = 0; a < n_; ++a)
    for (int b = 0; b < n_; ++b)
      fire_distance_[a * n_ + b] =
          std::hypot(spec_.fires[a].x - spec_.fires[b].x, spec_.fires[a].y - spec_.fires[b].y);

  const std::size_t pairs = static_cast<std::size_t>(m_) * n_;
  for (auto* v :
       {&start_flight_, &critical_area_, &deadline_, &load0_, &load_rate_, &quench_scale_})
    v->resize(pairs);
  for (int i = 0; i < m_; ++i) {
    for (int j = 0; j < n_; ++j) {
      const auto& u = spec_.uavs[i];
      const auto& f = spec_.fires[j];
      // The circle's closed forms at the fire's equivalent spread rate (model/fire_model.hpp).
      const double q = quench_rate_[i], s = fire_model_[j].equivalent_spread_rate();
      const double c = physics::kK * s;  // perimeter growth coefficient
      const int p = pair(i, j);
      start_flight_[p] = std::hypot(u.x - f.x, u.y - f.y) * inv_speed_[i];
      critical_area_[p] = fire_model_[j].critical_area(q);
      // A fire reported at t_a with area A0 grows from then on: its deadline is t_a later, and
      // the load, linear in time, is A0's at t_a (so load0, its value at t = 0, is lower).
      deadline_[p] = f.appears_s + fire_model_[j].growth_time(f.initial_area, critical_area_[p]);
      load_rate_[p] = c * physics::kSqrtPi * s / q;
      load0_[p] = c * std::sqrt(f.initial_area) / q - load_rate_[p] * f.appears_s;
      quench_scale_[p] = 2.0 * q / (c * c);
    }
  }
}

double Scenario::area_at(int fire, double t) const {
  return fire_model_[fire].area_after(initial_area(fire), std::max(0.0, t - appears(fire)));
}

}  // namespace garst
