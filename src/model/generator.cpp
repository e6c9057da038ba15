#include "garst/model/generator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "garst/util/error.hpp"

namespace garst {

ScenarioSpec generate_scenario(const GeneratorOptions& o, Rng& rng) {
  ScenarioSpec spec;
  spec.name = "random-n" + std::to_string(o.fires) + "-m" + std::to_string(o.uavs);
  spec.area = AreaSpec{o.width, o.height};
  spec.speed = o.speed;
  spec.quench_rate = o.quench_rate;
  spec.spread_rate = o.spread_rate;
  for (int j = 0; j < o.fires; ++j) {
    FireSpec f;
    f.x = rng.uniform(0, o.width);
    f.y = rng.uniform(0, o.height);
    f.radius = rng.uniform(o.radius_min, o.radius_max);
    f.initial_area = std::numbers::pi * *f.radius * *f.radius;
    spec.fires.push_back(f);
  }
  for (int i = 0; i < o.uavs; ++i) {
    UavSpec u;
    u.x = rng.uniform(0, o.width);
    u.y = rng.uniform(0, o.height);
    spec.uavs.push_back(u);
  }
  return spec;
}

namespace {

constexpr int kSpotTries = 64;  // docs/model.md#dynamic-scenarios

// Spot fire `index` (its place in spec.fires), lit by a fire drawn among the `index` before it.
FireSpec spot_fire(const ScenarioSpec& spec, const GeneratorOptions& o, double mean_distance,
                   std::size_t index, double appears_s, Rng& rng) {
  const std::size_t parent = static_cast<std::size_t>(rng.below(index));
  FireSpec f;
  // A jump that leaves the area is drawn again (the law is the exponential given that the spot
  // lands inside); after kSpotTries the last is clamped, so a tiny area cannot loop for long.
  for (int attempt = 1;; ++attempt) {
    // 1 - u is in (0, 1], so the logarithm is finite.
    const double distance = -mean_distance * std::log(1.0 - rng.uniform01());
    const double direction = 2 * std::numbers::pi * rng.uniform01();
    f.x = spec.fires[parent].x + distance * std::cos(direction);
    f.y = spec.fires[parent].y + distance * std::sin(direction);
    const bool inside = f.x >= 0 && f.x <= o.width && f.y >= 0 && f.y <= o.height;
    if (inside || attempt == kSpotTries) break;
  }
  f.x = std::clamp(f.x, 0.0, o.width);
  f.y = std::clamp(f.y, 0.0, o.height);
  f.radius = rng.uniform(o.radius_min, o.radius_max);
  f.initial_area = std::numbers::pi * *f.radius * *f.radius;
  f.appears_s = appears_s;
  f.id = "spot-" + std::to_string(index) + "-of-" + std::to_string(parent);
  return f;
}

// Uniform in (0, window]: never exactly t = 0, so "appears later" and "lost" mean after the start.
double uniform_after_start(double window, Rng& rng) { return window * (1.0 - rng.uniform01()); }

}  // namespace

void check_dynamic_options(const DynamicOptions& d, const GeneratorOptions& g, int max_fires,
                           const std::function<std::string(const std::string& field)>& name) {
  auto number = [](double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", v);
    return std::string(text);
  };
  if (d.late_fires < 0 || d.late_fires > max_fires - g.fires)
    throw InputError(name("late_fires") + " must be a count in [0, " +
                     std::to_string(max_fires - g.fires) + "] (with " + name("fires") + " " +
                     std::to_string(g.fires) + "; got " + std::to_string(d.late_fires) + ")");
  auto check_window = [&](double v, const char* field) {
    if (!(v > 0 && v <= 1e9))
      throw InputError(name(field) + " must be a time in (0, 1e9] s (got " + number(v) + ")");
  };
  check_window(d.appear_window, "appear_window");
  check_window(d.loss_window, "loss_window");
  if (!(d.spot_distance > 0 && d.spot_distance <= 1e7))
    throw InputError(name("spot_distance") + " must be a distance in (0, 1e7] m (got " +
                     number(d.spot_distance) + ")");
  if (d.uav_losses < 0 || d.uav_losses > g.uavs)
    throw InputError(name("uav_losses") + " must be a count in [0, " + std::to_string(g.uavs) +
                     "] (the " + name("uavs") + "; got " + std::to_string(d.uav_losses) + ")");
}

ScenarioSpec generate_dynamic_scenario(const GeneratorOptions& o, const DynamicOptions& d,
                                       Rng& rng) {
  ScenarioSpec spec = generate_scenario(o, rng);
  spec.name = "random-n" + std::to_string(o.fires) + "+" + std::to_string(d.late_fires) + "-m" +
              std::to_string(o.uavs);
  std::vector<double> times;
  for (int k = 0; k < d.late_fires; ++k) times.push_back(uniform_after_start(d.appear_window, rng));
  std::sort(times.begin(), times.end());
  for (double t : times)
    spec.fires.push_back(spot_fire(spec, o, d.spot_distance, spec.fires.size(), t, rng));

  std::vector<std::size_t> order(spec.uavs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  rng.shuffle(std::span<std::size_t>(order));
  for (int k = 0; k < d.uav_losses; ++k)
    spec.uavs[order[k]].lost_s = uniform_after_start(d.loss_window, rng);
  if (d.uav_losses > 0) spec.name += "-lost" + std::to_string(d.uav_losses);
  return spec;
}

ScenarioSpec redraw_radii_and_uavs(const ScenarioSpec& base, const GeneratorOptions& o, Rng& rng) {
  ScenarioSpec spec = base;
  for (FireSpec& f : spec.fires) {
    f.radius = rng.uniform(o.radius_min, o.radius_max);
    f.initial_area = std::numbers::pi * *f.radius * *f.radius;
  }
  for (UavSpec& u : spec.uavs) {
    u.x = rng.uniform(0, o.width);
    u.y = rng.uniform(0, o.height);
  }
  return spec;
}

}  // namespace garst
