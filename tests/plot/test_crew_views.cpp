// Pictures of plans with crews read the evaluator's record of each crew: the viewer's radius
// samples of a crew fire follow an RK4 integration of its piecewise ODE, end at 0 when it is
// out, and the fire names its crew; the areas chart draws it without one UAV's rate.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "garst/plot/html.hpp"
#include "garst/plot/views.hpp"
#include "garst/schedule/evaluator.hpp"

namespace garst::crew_views_test {
namespace {

constexpr double kPi = std::numbers::pi;

// UAV 0 reaches the fire (r = 60 m, too large for one UAV) at 20 s, UAV 1 at 80 s.
Scenario two_uavs_one_big_fire() {
  ScenarioSpec s;
  s.speed = 10;
  s.quench_rate = 20;
  s.spread_rate = 0.07;
  s.uavs = {{0, 0, {}, {}}, {-600, 0, {}, {}}};
  s.fires = {{200, 0, kPi * 3600, 60, {}}};
  return Scenario(s);
}

// The fire's area by RK4 on dA/dt = c·sqrt(A) − 20·(members present), in steps of 1 ms, carried
// forward from one asked time to the next (ask in increasing time).
class Rk4Fire {
 public:
  double area_at(double t_end) {
    const double c = 2 * std::sqrt(kPi) * 0.07, h = 1e-3;
    auto rate = [&](double a, double t) {
      const double spray = (t >= 20 ? 20.0 : 0.0) + (t >= 80 ? 20.0 : 0.0);
      return c * std::sqrt(std::max(a, 0.0)) - spray;
    };
    while (t_ + h <= t_end) {
      const double k1 = rate(a_, t_), k2 = rate(a_ + h / 2 * k1, t_ + h / 2),
                   k3 = rate(a_ + h / 2 * k2, t_ + h / 2), k4 = rate(a_ + h * k3, t_ + h);
      a_ = std::max(a_ + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4), 0.0);
      t_ += h;
    }
    // The last part step, as one Euler step (under 1 ms).
    const double tail = t_end - t_;
    return a_ + tail * (2 * std::sqrt(kPi) * 0.07 * std::sqrt(a_) -
                        ((t_ >= 20 ? 20.0 : 0.0) + (t_ >= 80 ? 20.0 : 0.0)));
  }

 private:
  double a_ = kPi * 3600, t_ = 0;
};

TEST(CrewViews, TheViewerFollowsTheCrewsPhysics) {
  const Scenario s = two_uavs_one_big_fire();
  const Evaluation e = evaluate(s, {{0}, {0}});
  ASSERT_TRUE(e.fires[0].served);
  const nlohmann::json data = plot::plan_view_data(s, e, {});
  const nlohmann::json& fire = data["fires"][0];
  EXPECT_EQ(fire["status"], "served");
  EXPECT_EQ(fire["crew"], nlohmann::json({0, 1}));
  EXPECT_NE(fire["why"].get<std::string>().find("served by uav-0 and uav-1"), std::string::npos);
  const nlohmann::json& radius = fire["radius"];
  ASSERT_GT(radius.size(), 10u);
  EXPECT_NEAR(radius.back()[0].get<double>(), e.fires[0].out_s, 1e-9);
  EXPECT_EQ(radius.back()[1].get<double>(), 0.0);
  int checked = 0;
  Rk4Fire numeric;
  for (const auto& sample : radius) {
    const double t = sample[0].get<double>(), r = sample[1].get<double>();
    if (t < 1 || t > e.fires[0].out_s - 30) continue;  // RK4 near A = 0 is the ODE's stiff end
    const double expected = numeric.area_at(t);
    EXPECT_NEAR(kPi * r * r, expected, 1e-3 * expected) << "t = " << t;
    ++checked;
  }
  EXPECT_GT(checked, 20);
  EXPECT_EQ(data["totals"]["served"], 1);
}

TEST(CrewViews, TheAreasChartDrawsACrewFire) {
  const Scenario s = two_uavs_one_big_fire();
  const std::string svg = plot::areas_svg(s, evaluate(s, {{0}, {0}}), {});
  EXPECT_NE(svg.find("area-curve"), std::string::npos);
  EXPECT_EQ(svg.find("area-curve unserved"), std::string::npos);  // it is put out
  // Alone, UAV 0 cannot: the fire is unserved and grows freely.
  EXPECT_NE(plot::areas_svg(s, evaluate(s, {{0}, {}}), {}).find("area-curve unserved"),
            std::string::npos);
}

}  // namespace
}  // namespace garst::crew_views_test
