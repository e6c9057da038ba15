#include "garst/model/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <queue>

#include "garst/model/ids.hpp"
#include "garst/model/physics.hpp"

namespace garst {

std::optional<std::string> level_problem(const std::optional<double>& level,
                                         const std::optional<double>& full,
                                         const std::string& full_name) {
  if (!level) return std::nullopt;
  if (!full) return "is given but the UAV has no " + full_name;
  if (!(*level > *full)) return std::nullopt;
  char numbers[64];  // as people write them: 61, not 61.000000
  std::snprintf(numbers, sizeof numbers, "(got %g, %s %g)", *level, full_name.c_str(), *full);
  return "must be at most the UAV's " + full_name + " " + numbers;
}

Scenario::Scenario(ScenarioSpec spec) : Scenario(std::move(spec), nullptr, nullptr) {}

Scenario::Scenario(ScenarioSpec spec, const Scenario& parent, const std::vector<int>& parent_fire)
    : Scenario(std::move(spec), &parent, &parent_fire) {}

Scenario::Scenario(ScenarioSpec spec, const Scenario* parent, const std::vector<int>* parent_fire)
    : spec_(std::move(spec)) {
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
    weight_.push_back(priority_weight(f.priority.value_or(1.0)));
    total_weight_ += weight_.back();
    unit_priorities_ = unit_priorities_ && weight_.back() == kPriorityUnit;
  }

  fire_distance_.resize(static_cast<std::size_t>(n_) * n_);
  // A fire of the parent at its parent's place keeps the parent's distances (the same values).
  std::vector<int> from_parent(n_, -1);
  if (parent)
    for (int a = 0; a < n_ && a < static_cast<int>(parent_fire->size()); ++a) {
      const int pa = (*parent_fire)[a];
      if (parent->spec_.fires[pa].x == spec_.fires[a].x &&
          parent->spec_.fires[pa].y == spec_.fires[a].y)
        from_parent[a] = pa;
    }
  for (int a = 0; a < n_; ++a)
    for (int b = 0; b < n_; ++b)
      fire_distance_[a * n_ + b] = from_parent[a] >= 0 && from_parent[b] >= 0
                                       ? parent->distance(from_parent[a], from_parent[b])
                                       : std::hypot(spec_.fires[a].x - spec_.fires[b].x,
                                                    spec_.fires[a].y - spec_.fires[b].y);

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
  for (int j = 0; j < n_; ++j) smallest_team_.push_back(fewest_uavs_for(j));
  settle_supplies();
}

void Scenario::settle_supplies() {
  points_ = spec_.bases;
  points_.insert(points_.end(), spec_.water_points.begin(), spec_.water_points.end());
  const int p = num_points();
  has_supplies_ = garst::has_supplies(spec_);
  for (const auto& u : spec_.uavs) {
    tank_.push_back(u.tank_s.value_or(INFINITY));
    endurance_.push_back(u.endurance_s.value_or(INFINITY));
    tank_at_start_.push_back(u.tank_left_s.value_or(tank_.back()));
    sortie_flown_at_start_.push_back(u.battery_left_s ? endurance_.back() - *u.battery_left_s
                                                      : 0.0);
    start_base_.push_back(u.base ? point_index(*u.base) : -1);
  }
  point_distance_.resize(static_cast<std::size_t>(p) * n_);
  start_point_distance_.resize(static_cast<std::size_t>(m_) * p);
  for (int k = 0; k < p; ++k) {
    for (int j = 0; j < n_; ++j)
      point_distance_[k * n_ + j] =
          std::hypot(points_[k].x - spec_.fires[j].x, points_[k].y - spec_.fires[j].y);
    for (int i = 0; i < m_; ++i)
      start_point_distance_[i * p + k] =
          std::hypot(points_[k].x - spec_.uavs[i].x, points_[k].y - spec_.uavs[i].y);
  }
  const int bases = static_cast<int>(spec_.bases.size());
  for (int j = 0; j < n_; ++j) {
    int base = -1, any = -1;
    for (int k = 0; k < p; ++k) {
      if (any < 0 || point_distance(k, j) < point_distance(any, j)) any = k;
      if (k < bases && (base < 0 || point_distance(k, j) < point_distance(base, j))) base = k;
    }
    nearest_base_.push_back(base);
    nearest_point_.push_back(any);
  }
}

int Scenario::point_index(const std::string& id) const {
  for (int k = 0; k < num_points(); ++k)
    if (points_[k].id == id) return k;
  return -1;
}

namespace {

// The fewest of `rates` whose sum lets `model` shrink a fire of `area`, largest first; 0 if all
// of them together cannot.
int fewest_of(std::vector<double> rates, const FireModel& model, double area) {
  std::sort(rates.begin(), rates.end(), std::greater<>());
  double sum = 0;
  for (std::size_t k = 0; k < rates.size(); ++k) {
    sum += rates[k];
    if (area < model.critical_area(sum)) return static_cast<int>(k) + 1;
  }
  return 0;
}

}  // namespace

// For each assembly time (each UAV's earliest start there, in order) the best team is the
// fastest quenchers there by then. Once a team of `best` is found, a smaller one is possible
// later only if the best − 1 fastest there then can do it: a min-heap keeps their sum, so a
// fire costs O(m log m) unless the answer shrinks, when the count is redone.
int Scenario::fewest_uavs_for(int fire) const {
  std::vector<std::pair<double, int>> earliest;
  for (int u = 0; u < m_; ++u) {
    const double start = std::max(available_[u] + start_flight_[pair(u, fire)], appears_[fire]);
    if (start < lost_[u]) earliest.emplace_back(start, u);
  }
  std::sort(earliest.begin(), earliest.end());
  const FireModel& model = fire_model_[fire];
  std::vector<double> there;
  double total = 0;
  int best = 0;
  std::priority_queue<double, std::vector<double>, std::greater<>> fastest;  // the best − 1
  double fastest_sum = 0;
  auto recount = [&](double area) {
    best = fewest_of(there, model, area);
    std::vector<double> sorted = there;
    std::sort(sorted.begin(), sorted.end(), std::greater<>());
    fastest = {};
    fastest_sum = 0;
    for (int k = 0; k + 1 < best; ++k) fastest.push(sorted[k]), fastest_sum += sorted[k];
  };
  for (const auto& [start, uav] : earliest) {
    const double rate = quench_rate_[uav], area = area_at(fire, start);
    there.push_back(rate);
    total += rate;
    if (best == 0) {
      if (area < model.critical_area(total)) recount(area);
      continue;
    }
    if (best == 1) break;
    if (static_cast<int>(fastest.size()) < best - 1) {
      fastest.push(rate), fastest_sum += rate;
    } else if (rate > fastest.top()) {
      fastest_sum += rate - fastest.top();
      fastest.pop();
      fastest.push(rate);
    }
    if (area < model.critical_area(fastest_sum)) recount(area);
  }
  return best;
}

double Scenario::area_at(int fire, double t) const {
  return fire_model_[fire].area_after(initial_area(fire), std::max(0.0, t - appears(fire)));
}

}  // namespace garst
