// The data the HTML viewer embeds, against hand computations and the evaluator: flight legs at
// the scenario's speed, each fire's radius growing at φs (r = r0 + φs·t, docs/model.md) and
// reaching 0 when the evaluator's quench ends, statuses and reasons in words; the page carries
// that data whole and parseable, Leaflet inlined; `garst plot --view html` refuses what it
// cannot do with exit status 2. The browser test (viewer_browser_test.py) checks the page itself.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "garst/io/projection.hpp"
#include "garst/mission/simulator.hpp"
#include "garst/plot/html.hpp"
#include "garst/util/error.hpp"
#include "support/ode.hpp"
#include "support/run.hpp"

namespace garst::plot {
namespace {

using nlohmann::json;

FireSpec fire_at(double x, double y, double radius, const std::string& id) {
  FireSpec f;
  f.x = x, f.y = y, f.initial_area = std::numbers::pi * radius * radius, f.id = id;
  return f;
}

// One UAV at the origin (20 m/s); fire 0 500 m away (25 s), radius 10 m; fire 1 of radius 60 m,
// above A_c ≈ 6497 m² (≈ 45.5 m) from the start, so always too late; fire 2 in no route.
ScenarioSpec spec() {
  ScenarioSpec s;
  s.name = "viewer";
  UavSpec u;
  u.id = "alpha";
  s.uavs = {u};
  s.fires = {fire_at(300, 400, 10, "a</script>b"), fire_at(300, 0, 60, "big"),
             fire_at(0, 100, 10, "lonely")};
  return s;
}

// The radius the page draws at time t: the linear interpolation of the samples.
double radius_at(const json& samples, double t) {
  for (std::size_t k = 1; k < samples.size(); ++k)
    if (t <= samples[k][0].get<double>()) {
      const double t0 = samples[k - 1][0], t1 = samples[k][0];
      const double r0 = samples[k - 1][1], r1 = samples[k][1];
      return t1 > t0 ? r0 + (r1 - r0) * (t - t0) / (t1 - t0) : r1;
    }
  return samples.back()[1];
}

TEST(ViewerData, PlanLegsTimesAndRadiiFollowTheHandComputation) {
  const Scenario s(spec());
  const Evaluation e = evaluate(s, {{0, 1}});
  const json d = plan_view_data(s, e, {});
  EXPECT_EQ(d["format"], "garst-viewer/1");
  EXPECT_EQ(d["crs"], "metres");
  EXPECT_TRUE(d["t0_utc"].is_null());
  // Under skip the UAV flies only to fire 0: from [y, x] = [0, 0] at t = 0, 500 m at 20 m/s.
  ASSERT_EQ(d["legs"].size(), 1u);
  ASSERT_EQ(d["legs"][0].size(), 1u);
  const json& leg = d["legs"][0][0];
  EXPECT_EQ(leg["from"], json::array({0.0, 0.0}));
  EXPECT_EQ(leg["to"], json::array({400.0, 300.0}));
  EXPECT_DOUBLE_EQ(leg["depart_s"].get<double>(), 0.0);
  EXPECT_NEAR(leg["arrive_s"].get<double>(), 25.0, 1e-12);
  // The evaluator starts the quench on arrival; the fire's radius then is 10 + 0.07·25 m.
  const json& f0 = d["fires"][0];
  EXPECT_EQ(f0["status"], "served");
  EXPECT_NEAR(f0["arrive_s"].get<double>(), 25.0, 1e-12);
  EXPECT_NEAR(radius_at(f0["radius"], 0), 10.0, 1e-12);
  EXPECT_NEAR(radius_at(f0["radius"], 12.5), 10.0 + 0.07 * 12.5, 1e-9);
  EXPECT_NEAR(radius_at(f0["radius"], 25), 11.75, 1e-9);
  EXPECT_NEAR(std::numbers::pi * 11.75 * 11.75, e.schedule[0].start_area_m2, 1e-6);
  // It shrinks through the quench and is out when the evaluator's quench ends.
  const double end = e.schedule[0].end_s;
  EXPECT_DOUBLE_EQ(f0["out_s"].get<double>(), end);
  EXPECT_LT(radius_at(f0["radius"], (25 + end) / 2), 11.75);
  EXPECT_GT(radius_at(f0["radius"], (25 + end) / 2), 0.0);
  EXPECT_EQ(radius_at(f0["radius"], end), 0.0);
  EXPECT_EQ(radius_at(f0["radius"], end + 100), 0.0);
  // Fire 1 is reached too late, fire 2 is in no route; both grow freely to the slider's end.
  const json& f1 = d["fires"][1];
  EXPECT_EQ(f1["status"], "too late");
  // Past one UAV's critical area when reported: no deadline to show (it would be negative) and
  // the reason, with what a crew could do: the one UAV is the whole fleet.
  EXPECT_EQ(f1["why"],
            "too large when reported: already past the critical area of alpha (not "
            "even the whole fleet together could)");
  EXPECT_TRUE(f1["deadline_s"].is_null());
  const json& f2 = d["fires"][2];
  EXPECT_EQ(f2["status"], "in no route");
  EXPECT_NE(f2["why"].get<std::string>().find("in no route"), std::string::npos);
  const double t_end = d["t_end_s"];
  EXPECT_GE(t_end, end);
  EXPECT_NEAR(radius_at(f2["radius"], t_end), 10.0 + 0.07 * t_end, 1e-9);
  EXPECT_EQ(d["totals"]["served"], 1);
  EXPECT_EQ(d["totals"]["too_late"], 1);
  EXPECT_EQ(d["totals"]["in_no_route"], 1);
  EXPECT_DOUBLE_EQ(d["totals"]["J_s"].get<double>(), e.objective().J(1e6));
  // The tasks are the evaluator's.
  ASSERT_EQ(d["tasks"].size(), 1u);
  EXPECT_DOUBLE_EQ(d["tasks"][0]["start_s"].get<double>(), e.schedule[0].start_s);
  EXPECT_DOUBLE_EQ(d["tasks"][0]["end_s"].get<double>(), e.schedule[0].end_s);
}

TEST(ViewerData, UnderVisitTheUavFliesToTheFireItReachesTooLate) {
  const Scenario s(spec());
  const Evaluation e = evaluate(s, {{0, 1}}, {InfeasiblePolicy::visit, 1e6});
  ViewerOptions o;
  o.plot.policy = InfeasiblePolicy::visit;
  const json d = plan_view_data(s, e, o);
  ASSERT_EQ(d["legs"][0].size(), 2u);
  const json& leg = d["legs"][0][1];
  EXPECT_DOUBLE_EQ(leg["depart_s"].get<double>(), e.schedule[0].end_s);
  EXPECT_NEAR(leg["arrive_s"].get<double>(), e.schedule[0].end_s + 400.0 / 20, 1e-9);
  EXPECT_EQ(leg["to"], json::array({0.0, 300.0}));
}

// Release times: the UAV, available at 100 s, leaves its start then (500 m at 20 m/s: there at
// 125 s) and waits for fire 0's report at 200 s. The legs and the tasks carry the evaluator's
// legs, which the data reads rather than recomputing: a leg moved in the evaluation moves there.
TEST(ViewerData, LegsAreTheEvaluatorsWithReleaseTimes) {
  ScenarioSpec g = spec();
  g.uavs[0].available_s = 100;
  g.fires[0].appears_s = 200;
  const Scenario s(g);
  Evaluation e = evaluate(s, {{0}});
  json d = plan_view_data(s, e, {});
  ASSERT_EQ(d["legs"][0].size(), 1u);
  EXPECT_DOUBLE_EQ(d["legs"][0][0]["depart_s"].get<double>(), 100.0);
  EXPECT_NEAR(d["legs"][0][0]["arrive_s"].get<double>(), 125.0, 1e-12);
  EXPECT_DOUBLE_EQ(d["tasks"][0]["depart_s"].get<double>(), 100.0);
  EXPECT_NEAR(d["tasks"][0]["arrive_s"].get<double>(), 125.0, 1e-12);
  EXPECT_DOUBLE_EQ(d["tasks"][0]["start_s"].get<double>(), 200.0);
  e.legs[0].depart_s = 110;
  d = plan_view_data(s, e, {});
  EXPECT_DOUBLE_EQ(d["legs"][0][0]["depart_s"].get<double>(), 110.0);
  EXPECT_DOUBLE_EQ(d["tasks"][0]["depart_s"].get<double>(), 110.0);
}

// A stop (docs/model.md#water-and-batteries): a leg to the refill point, drawn apart, with its
// refill; no task. By hand: the UAV at (0, 0) flies 500 m to fire 0 (25 s), sprays Q, flies 500 m
// back to the base at the origin (25 s) and refills for 40 s.
TEST(ViewerData, AStopIsALegToItsRefillPointWithItsRefill) {
  ScenarioSpec g = spec();
  g.bases = {{"home", 0, 0, 40}};
  g.uavs[0].base = "home";
  const Scenario s(g);
  const Evaluation e = evaluate(s, {{0, stop_item(0)}});
  const double q = e.schedule[0].quench_s;
  const json d = plan_view_data(s, e, {});
  ASSERT_EQ(d["legs"][0].size(), 2u);
  const json& stop = d["legs"][0][1];
  EXPECT_EQ(stop["stop"], "home");
  EXPECT_TRUE(stop["fire"].is_null());
  EXPECT_NEAR(stop["depart_s"].get<double>(), 25 + q, 1e-9);
  EXPECT_NEAR(stop["arrive_s"].get<double>(), 50 + q, 1e-9);
  EXPECT_NEAR(stop["refill_end_s"].get<double>(), 90 + q, 1e-9);
  EXPECT_EQ(d["tasks"].size(), 1u);  // the stop is no task
}

TEST(ViewerData, AUavWithATankCarriesItsLevelsForTheSchedule) {
  ScenarioSpec g = spec();
  g.bases = {{"home", 0, 0, 40}};
  g.uavs[0].base = "home";
  g.uavs[0].tank_s = 1000;
  const Scenario s(g);
  const Evaluation e = evaluate(s, {{0}});
  const json d = plan_view_data(s, e, {});
  const json& uav = d["uavs"][0];
  EXPECT_EQ(uav["tank_s"], 1000.0);
  EXPECT_TRUE(uav["endurance_s"].is_null());
  // Full at the start, less fire 0's quench after it; no battery limit: null.
  ASSERT_EQ(uav["levels"].size(), e.levels.size());
  EXPECT_EQ(uav["levels"].front()["tank_s"], 1000.0);
  EXPECT_NEAR(uav["levels"].back()["tank_s"].get<double>(), 1000 - e.schedule[0].quench_s, 1e-9);
  EXPECT_TRUE(uav["levels"].back()["battery_s"].is_null());
  // Without supplies the UAV's data is as before.
  EXPECT_FALSE(
      plan_view_data(Scenario(spec()), evaluate(Scenario(spec()), {{0}}), {})["uavs"][0].contains(
          "levels"));
}

TEST(ViewerData, GeographicPositionsAreLatitudeLongitude) {
  const io::LocalProjection projection({-122.5, 38.4});
  ScenarioSpec g = spec();
  const io::PlanePoint p = projection.forward({-122.51, 38.441});
  g.fires[0].x = p.x, g.fires[0].y = p.y;
  const Scenario s(g);
  ViewerOptions o;
  o.projection = &projection;
  o.t0_utc = "2020-09-30T05:45Z";
  const json d = plan_view_data(s, evaluate(s, {{0}}), o);
  EXPECT_EQ(d["crs"], "lonlat");
  EXPECT_EQ(d["t0_utc"], "2020-09-30T05:45Z");
  EXPECT_NEAR(d["fires"][0]["at"][0].get<double>(), 38.441, 1e-9);
  EXPECT_NEAR(d["fires"][0]["at"][1].get<double>(), -122.51, 1e-9);
  EXPECT_NEAR(d["uavs"][0]["start"][0].get<double>(), 38.4, 1e-9);  // the origin: the centre
  EXPECT_EQ(d["legs"][0][0]["to"], d["fires"][0]["at"]);
}

TEST(ViewerPage, EmbedsTheDataWholeAndLeafletOnce) {
  const Scenario s(spec());
  const json d = plan_view_data(s, evaluate(s, {{0, 1}}), {});
  const std::string page = viewer_html(d, {"/*FAKE LEAFLET JS*/ var x = '</b>';", ".fake-css{}"});
  const std::string open = "<script type=\"application/json\" id=\"garst-data\">";
  const std::size_t from = page.find(open);
  ASSERT_NE(from, std::string::npos);
  const std::size_t begin = from + open.size(), end = page.find("</script>", begin);
  ASSERT_NE(end, std::string::npos);
  // The id "a</script>b" cannot end the element: the data is whole and reads back equal.
  EXPECT_EQ(json::parse(page.substr(begin, end - begin)), d);
  EXPECT_EQ(page.find("FAKE LEAFLET JS"), page.rfind("FAKE LEAFLET JS"));
  EXPECT_NE(page.find("var x = '<\\/b>';"), std::string::npos);
  EXPECT_NE(page.find(".fake-css{}"), std::string::npos);
  EXPECT_NE(page.find("garstViewer"), std::string::npos);  // the viewer's script is in
  EXPECT_EQ(page.find("/*GARST_"), std::string::npos);     // every marker replaced
  EXPECT_EQ(page.find("http://"), page.find("http://www.w3.org/2000/svg"));  // nothing to fetch
}

TEST(ViewerPage, MissingLeafletNamesThePackage) {
  try {
    read_leaflet("/nonexistent-leaflet-dir");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("libjs-leaflet"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("/nonexistent-leaflet-dir/leaflet.js"), std::string::npos);
  }
}

TEST(ViewerCli, RefusesWhatItCannotDoWithStatus2AndNoFile) {
  const test::TempDir dir;
  const std::string scenario = test::source_path("data/paper-n15.json");
  ASSERT_EQ(test::garst("solve " + scenario + " --solver greedy -q -o sol.json", dir).status, 0);
  auto r = test::garst("plot " + scenario + " sol.json --view html -o p.html", dir);
  if (r.status == 2 && r.err.find("libjs-leaflet") != std::string::npos)
    GTEST_SKIP() << "Leaflet is not installed: " << r.err;
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(test::read_text(dir / "p.html").find("garst-viewer/1"), std::string::npos);
  r = test::run("GARST_LEAFLET_DIR=/nonexistent " +
                    test::garst_command("plot " + scenario + " sol.json --view html -o q.html"),
                dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("libjs-leaflet"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "q.html"));
  r = test::garst("plot " + scenario +
                      " sol.json --view html --tiles https://t/{z}/{x}/{y}.png -o t.html",
                  dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("geographic"), std::string::npos) << r.err;
  r = test::garst("plot " + scenario + " sol.json --tiles https://t/{z}/{x}/{y}.png -o t.svg", dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_FALSE(std::filesystem::exists(dir / "t.html"));
  EXPECT_FALSE(std::filesystem::exists(dir / "t.svg"));
}

}  // namespace
}  // namespace garst::plot

namespace garst::plot {
namespace {

// Each unserved fire carries the evaluator's reason, as `garst evaluate --fires` names it; a
// served fire none. Fire 1 is too large for the one UAV sent to it; fire 2 is in no route.
TEST(ViewerData, UnservedFiresCarryTheEvaluatorsReason) {
  const Scenario s(spec());
  const Evaluation e = evaluate(s, {{0, 1}});
  const json d = plan_view_data(s, e, {});
  ASSERT_EQ(e.fires.size(), 3u);
  EXPECT_FALSE(d["fires"][0].contains("reason"));
  for (int f : {1, 2}) {
    ASSERT_TRUE(d["fires"][f].contains("reason")) << f;
    EXPECT_EQ(d["fires"][f]["reason"], std::string(name_of(kUnservedReasons, e.fires[f].reason)));
  }
  EXPECT_EQ(d["fires"][2]["reason"], "not_sent");
}

TEST(ViewerData, AMissionCrewsFireIsDrawnFromEveryChangeOfItsCrew) {
  // "big" (r = 60 m) is too large for one UAV: a mission with crews sends both, and the page's
  // radius at each sample is the RK4 integration through the crew's changes (free growth, one
  // UAV spraying, then both), 0 when the fire is out.
  ScenarioSpec spec;
  spec.speed = 10;
  UavSpec north, south;
  north.id = "north", south.id = "south", south.x = -600;
  spec.uavs = {north, south};
  spec.fires = {fire_at(200, 0, 60, "big")};
  const Scenario s(spec);
  mission::SimulateOptions o;
  o.solver_options = {{"crews", true}};
  o.plan.evaluation_limit = 5000;
  o.clairvoyant = false;
  Rng rng(1);
  const mission::MissionResult m = mission::simulate(s, rng, o);
  ASSERT_EQ(m.tasks.size(), 2u);
  const json d = mission_view_data(s, m, {});
  const json& fire = d["fires"][0];
  ASSERT_EQ(fire["crew"].size(), 2u);
  EXPECT_EQ(fire["status"], "out");
  const double first = std::min(m.tasks[0].start_s, m.tasks[1].start_s),
               second = std::max(m.tasks[0].start_s, m.tasks[1].start_s);
  const double out = fire["out_s"].get<double>();
  EXPECT_NEAR(out, std::max(m.tasks[0].end_s, m.tasks[1].end_s), 1e-9);
  const auto rk4 = [&](double t) {  // the area at t by the ODE, piece by piece, 0.01 s steps
    double a = s.initial_area(0), from = 0;
    for (const auto& [until, rate] : {std::pair{first, 0.0}, {second, 20.0}, {t, 40.0}}) {
      const double to = std::min(until, t);
      if (to > from)
        a = test::rk4_area_after(a, rate, 0.07, to - from,
                                 std::max(1, static_cast<int>((to - from) / 0.01)));
      from = std::max(from, to);
    }
    return a;
  };
  int checked = 0;
  for (const json& sample : fire["radius"]) {
    const double t = sample[0], r = sample[1];
    if (t >= out - 1e-9) {
      EXPECT_NEAR(r, 0, 1e-9);
      continue;
    }
    const double a = rk4(t);
    EXPECT_NEAR(std::numbers::pi * r * r, a, 1e-6 * a) << "t = " << t;
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

}  // namespace
}  // namespace garst::plot
