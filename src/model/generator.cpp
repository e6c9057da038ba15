#include "garst/model/generator.hpp"

#include <numbers>
#include <string>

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
