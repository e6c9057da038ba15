// The SVG views: well-formed XML (a tag-balance checker here, and librsvg when installed), every
// fire labelled, one path per flying UAV, unserved fires marked, metres mapped onto the frame as
// computed by hand, text escaped; and `garst plot` refusing bad solutions with exit status 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "garst/io/history_io.hpp"
#include "garst/plot/svg.hpp"
#include "garst/plot/views.hpp"
#include "garst/util/error.hpp"
#include "support/run.hpp"
#include "support/svg_check.hpp"

namespace garst::plot {
namespace {

namespace fs = std::filesystem;
using test::count;
using test::xml_problem;

// Two UAVs at the left edge, three small fires close by: everything is feasible (each fire is
// under a minute's flight away, deadlines are ~8 min). Area 1000 × 500 m.
ScenarioSpec small_spec() {
  ScenarioSpec spec;
  spec.name = "small";
  spec.area = AreaSpec{1000, 500};
  spec.uavs = {{0, 0, {}, {}}, {0, 500, {}, {}}};
  for (auto [x, y] : {std::pair{100.0, 100.0}, {200.0, 100.0}, {100.0, 400.0}}) {
    FireSpec f;
    f.x = x, f.y = y, f.initial_area = std::numbers::pi * 100;  // radius 10 m
    spec.fires.push_back(f);
  }
  return spec;
}

// (cx, cy) of every <circle> whose class is exactly `css_class`.
std::vector<std::pair<double, double>> circle_centres(const std::string& svg,
                                                      const std::string& css_class) {
  std::vector<std::pair<double, double>> out;
  const std::regex circle("<circle cx=\"([-0-9.]+)\" cy=\"([-0-9.]+)\" r=\"[-0-9.]+\" class=\"" +
                          css_class + "\"");
  for (std::sregex_iterator it(svg.begin(), svg.end(), circle), end; it != end; ++it)
    out.emplace_back(std::stod((*it)[1]), std::stod((*it)[2]));
  return out;
}

std::vector<std::string> all_views(const Scenario& s, const Evaluation& e) {
  const std::vector<GenerationRecord> history = {
      {0, 9e5, 2e6, 0, 10}, {1, 800, 1e6, 1, 12}, {2, 700, 900, 5, 11}};
  return {route_map_svg(s, e), gantt_svg(s, e), areas_svg(s, e),
          convergence_svg(history, s.spec().name), convergence_svg({}, "")};
}

TEST(Svg, EscapesMarkupCharacters) {
  EXPECT_EQ(xml_escape("a<b & \"c\" 'd'>"), "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;");
}

TEST(Svg, NiceTicksByHand) {
  // span 1000 / 6 ≈ 167 → step 200: 0, 200, ..., 1000.
  EXPECT_EQ(nice_ticks(0, 1000, 6), (std::vector<double>{0, 200, 400, 600, 800, 1000}));
  // span 7.3 / 8 ≈ 0.91 → step 1; 0.5 is not on a tick, so the first is 1.
  EXPECT_EQ(nice_ticks(0.5, 7.3, 8), (std::vector<double>{1, 2, 3, 4, 5, 6, 7}));
  EXPECT_EQ(nice_range(0.3, 9.1, 5), (std::pair<double, double>{0, 10}));  // step 2
}

TEST(Svg, LinearScaleRunsBackwardsForY) {
  const LinearScale y(0, 500, 370, 70);
  EXPECT_DOUBLE_EQ(y(0), 370);
  EXPECT_DOUBLE_EQ(y(500), 70);
  EXPECT_DOUBLE_EQ(y(250), 220);
}

TEST(Views, EveryViewIsWellFormed) {
  const Scenario s(small_spec());
  const Evaluation e = evaluate(s, {{0, 1}, {2}});
  for (const auto& svg : all_views(s, e)) EXPECT_EQ(xml_problem(svg), "") << svg.substr(0, 400);
}

TEST(Views, CheckerCatchesBrokenXml) {  // the checker itself can fail
  EXPECT_NE(xml_problem("<svg><g></svg>"), "");
  EXPECT_NE(xml_problem("<svg>a & b</svg>"), "");
  EXPECT_EQ(xml_problem("<svg><g a=\"&amp;\"/></svg>"), "");
}

TEST(Views, RsvgRendersEveryView) {
  if (!test::on_path("rsvg-convert")) GTEST_SKIP() << "rsvg-convert not installed";
  const Scenario s(small_spec());
  const Evaluation e = evaluate(s, {{0, 1}, {2}});
  const test::TempDir dir;
  int k = 0;
  for (const auto& svg : all_views(s, e)) {
    const fs::path in = dir / ("v" + std::to_string(k) + ".svg"),
                   out = dir / ("v" + std::to_string(k) + ".png");
    std::ofstream(in) << svg;
    const test::CliRun r = test::run("rsvg-convert -w 300 " + test::shell_quoted(in.string()) +
                                     " -o " + test::shell_quoted(out.string()));
    EXPECT_EQ(r.status, 0) << "view " << k << ": " << r.err;
    EXPECT_TRUE(fs::exists(out) && fs::file_size(out) > 100) << "view " << k;
    ++k;
  }
}

TEST(RouteMap, LabelsEveryFireAndDrawsOnePathPerFlyingUav) {
  const Scenario s(small_spec());
  // UAV 1 has no route: only UAV 0 flies. Fires are labelled by id; small_spec gives none, so
  // each has the id of its position, "fire-<k>" (model/ids.hpp).
  const Evaluation e = evaluate(s, {{0, 1, 2}, {}});
  const std::string svg = route_map_svg(s, e);
  for (int f = 0; f < 3; ++f)
    EXPECT_EQ(count(svg,
                    "class=\"fire-label\" font-size=\"11\" font-weight=\"normal\" "
                    "fill=\"#222222\">fire-" +
                        std::to_string(f) + "<"),
              1)
        << f;
  EXPECT_EQ(count(svg, "class=\"uav-path\""), 1);
  const Evaluation both = evaluate(s, {{0, 1}, {2}});
  EXPECT_EQ(count(route_map_svg(s, both), "class=\"uav-path\""), 2);
  EXPECT_EQ(count(route_map_svg(s, both), "unserved-mark"), 0);
}

// A UAV available at 100 s (docs/model.md#release-times): its first flight bar starts at 100 s,
// not at t = 0. The time axis starts at the frame's left edge (80 px) and is linear, so the bar's
// ends are 80 + c·t for one scale c: (x0 − 80)/(x1 − 80) = 100/arrival, the arrival being
// 100 s + √(100² + 100²) m at the scenario's speed.
TEST(Gantt, AFirstFlightStartsWhenTheUavIsAvailable) {
  ScenarioSpec spec = small_spec();
  spec.uavs[0].available_s = 100;
  const Scenario s(spec);
  const Evaluation e = evaluate(s, {{0}, {}});
  const std::regex bar(
      "<rect x=\"([-0-9.]+)\" y=\"[-0-9.]+\" width=\"([-0-9.]+)\" height=\"6\" "
      "class=\"flight\"");
  const auto flight_bar = [&](const Evaluation& evaluation) {
    const std::string svg = gantt_svg(s, evaluation);
    std::smatch m;
    EXPECT_TRUE(std::regex_search(svg, m, bar)) << svg.substr(0, 400);
    EXPECT_EQ(count(svg, "class=\"flight\""), 1);
    return std::pair{std::stod(m[1]) - 80, std::stod(m[1]) + std::stod(m[2]) - 80};
  };
  const double arrive = 100 + std::hypot(100.0, 100.0) / spec.speed;
  const auto [x0, x1] = flight_bar(e);
  EXPECT_GT(x0, 1.0);
  EXPECT_NEAR(x0 / x1, 100 / arrive, 0.01);
  // The bar is the evaluation's leg, not a schedule of the chart's own: move the leg's
  // departure to 50 s and the bar follows.
  Evaluation moved = e;
  moved.legs[0].depart_s = 50;
  const auto [y0, y1] = flight_bar(moved);
  EXPECT_NEAR(y0 / y1, 50 / arrive, 0.01);
}

// The paths are the evaluation's legs: without them the map draws none.
// The y of every point of the <polyline> whose class is `css_class`.
std::vector<double> polyline_ys(const std::string& svg, const std::string& css_class) {
  std::smatch m;
  const std::regex line("<polyline points=\"([^\"]*)\" class=\"" + css_class + "\"");
  EXPECT_TRUE(std::regex_search(svg, m, line)) << css_class;
  std::vector<double> ys;
  std::istringstream points(m[1].str());
  for (std::string p; points >> p;) ys.push_back(std::stod(p.substr(p.find(',') + 1)));
  return ys;
}

TEST(Gantt, DrawsTheRefillsAndTheTankAndBatteryLevels) {
  // UAV 0 at a base with a tank of twice fire 0's quench: half of it is left after fire 0, full
  // again after the refill, and fire 1 takes it from there.
  ScenarioSpec spec = small_spec();
  spec.bases = {{"home", 0, 0, 30}};
  const double q0 = evaluate(Scenario(spec), {{0}, {}}).schedule[0].quench_s;
  spec.uavs[0].base = "home";
  spec.uavs[0].tank_s = 2 * q0;
  spec.uavs[0].endurance_s = 3600;
  const Scenario s(spec);
  const Evaluation e = evaluate(s, {{0, stop_item(0), 1}, {}});
  const std::string svg = gantt_svg(s, e);
  EXPECT_EQ(count(svg, "class=\"refill\""), 1);
  EXPECT_EQ(count(svg, "class=\"tank-level\""), 1);  // UAV 1 carries neither
  EXPECT_EQ(count(svg, "class=\"battery-level\""), 1);
  // Row 0 spans y 70 to 110; a level is drawn from 72 (full) to 108 (empty).
  const std::vector<double> tank = polyline_ys(svg, "tank-level");
  ASSERT_GE(tank.size(), 3u);
  EXPECT_NEAR(tank.front(), 72, 0.01);
  EXPECT_NEAR(tank[1], 72, 0.01);             // at fire 0
  EXPECT_NEAR(tank[2], 72 + 36 * 0.5, 0.01);  // after it: half left
  EXPECT_LE(*std::max_element(tank.begin(), tank.end()), 108.001);
  for (const double y : polyline_ys(svg, "battery-level")) EXPECT_LT(y, 72 + 36 * 0.05);
  // Without supplies the chart has none of these.
  const std::string plain =
      gantt_svg(Scenario(small_spec()), evaluate(Scenario(small_spec()), {{0, 1}, {}}));
  EXPECT_EQ(count(plain, "refill"), 0);
  EXPECT_EQ(count(plain, "level"), 0);
}

TEST(RouteMap, DrawsTheEvaluationsLegs) {
  const Scenario s(small_spec());
  Evaluation e = evaluate(s, {{0, 1}, {2}});
  EXPECT_EQ(count(route_map_svg(s, e), "class=\"uav-path\""), 2);
  e.legs.erase(e.legs.begin(), e.legs.begin() + 2);  // UAV 0's two legs
  EXPECT_EQ(count(route_map_svg(s, e), "class=\"uav-path\""), 1);
}

TEST(RouteMap, MarksUnservedFires) {
  ScenarioSpec spec = small_spec();
  // Fire 3 starts above A_c (≈ 6496 m² at the defaults): infeasible for everyone.
  FireSpec big;
  big.x = 900, big.y = 400, big.initial_area = 7000;
  spec.fires.push_back(big);
  const Scenario s(spec);
  // Fire 3 in UAV 0's route (reached too late), fire 2 in no route.
  const Evaluation e = evaluate(s, {{0, 3}, {1}});
  ASSERT_EQ(e.metrics.infeasible, 2);
  EXPECT_EQ(unserved_fires(s, e), (std::vector<int>{2, 3}));
  const std::string svg = route_map_svg(s, e);
  EXPECT_EQ(count(svg, "class=\"unserved-mark\""), 2);
  EXPECT_EQ(count(svg, "class=\"fire unserved\""), 2);
  EXPECT_NE(svg.find(">  fire-2, fire-3<"), std::string::npos);  // listed in the legend
  EXPECT_NE(gantt_svg(s, e).find("fire-3 late"), std::string::npos);
  EXPECT_NE(gantt_svg(s, e).find(">in no route: 1<"), std::string::npos);
  EXPECT_NE(gantt_svg(s, e).find(">  fire-2<"), std::string::npos);
}

// 157 fires in no route (the NorCal day with 3 UAVs) once made one legend line of 1 000 px on a
// 900 px page: now 5 names a line, 8 lines, the rest counted, and the page is as wide as before.
TEST(Gantt, AListOfManyFiresInNoRouteStaysOnThePage) {
  ScenarioSpec spec = small_spec();
  spec.fires.resize(1);
  for (int k = 0; k < 60; ++k) {
    FireSpec f = spec.fires[0];
    f.x = 10.0 * k;
    f.id = "";
    spec.fires.push_back(f);
  }
  const Scenario s(spec);
  const std::string svg = gantt_svg(s, evaluate(s, {{0}, {}}));
  EXPECT_NE(svg.find(">in no route: 60<"), std::string::npos);
  EXPECT_NE(svg.find(">  fire-1, fire-2, fire-3, fire-4, fire-5<"), std::string::npos);
  EXPECT_NE(svg.find(">  and 20 more<"), std::string::npos);
  EXPECT_EQ(svg.find("fire-41, fire-42"), std::string::npos);  // past the 40 listed
}

TEST(RouteMap, AreaCornersLandOnFrameCorners) {
  ScenarioSpec spec = small_spec();
  spec.fires[0].x = 1000, spec.fires[0].y = 500;  // top-right corner of the 1000 × 500 m area
  spec.fires[1].x = 0, spec.fires[1].y = 0;       // bottom-left corner
  const Scenario s(spec);
  const std::string svg = route_map_svg(s, evaluate(s, {{0, 1}, {2}}));
  // By hand: the longer side (1000 m) spans 600 px → 0.6 px/m; the frame's top-left is at
  // (80, 70), so it is 600 × 300 px. (1000, 500) → (80 + 600, 70) and (0, 0) → (80, 70 + 300);
  // (100, 400) → (80 + 60, 70 + 300 − 240) = (140, 130).
  const auto centres = circle_centres(svg, "fire");
  ASSERT_EQ(centres.size(), 3u);
  EXPECT_EQ(centres[0], (std::pair<double, double>{680, 70}));
  EXPECT_EQ(centres[1], (std::pair<double, double>{80, 370}));
  EXPECT_EQ(centres[2], (std::pair<double, double>{140, 130}));
  EXPECT_NE(svg.find("<rect x=\"80\" y=\"70\" width=\"600\" height=\"300\" fill=\"none\""),
            std::string::npos);
}

TEST(RouteMap, DrawsAWindDrivenFireAsTheWindsEllipse) {
  ScenarioSpec spec = small_spec();
  // Fire 0 at (100, 400) m... on the frame of AreaCornersLandOnFrameCorners: 0.6 px/m, (100, 400)
  // → (140, 130). A 10 mph wind (4.4704 m/s) from the north: LW = 3.5, e = 0.9583148, the head
  // runs south (down the page, +y in SVG).
  spec.fires[0].x = 100, spec.fires[0].y = 400;
  spec.fires[0].wind_speed = 4.4704;
  spec.fires[0].wind_from_deg = 0;
  spec.fires[1].x = 0, spec.fires[1].y = 0;
  const Scenario s(spec);
  const Evaluation e = evaluate(s, {{0, 1}, {2}});
  const std::string svg = route_map_svg(s, e);
  EXPECT_TRUE(xml_problem(svg).empty()) << xml_problem(svg);
  // Fire 0 is reached at area A: a = sqrt(A·3.5/π) m, b = a/3.5, the centre e·a south of it.
  const double area = e.schedule[0].start_area_m2;
  const double a = std::sqrt(area * 3.5 / std::numbers::pi) * 0.6;
  const std::regex ellipse(
      "<ellipse cx=\"([-0-9.]+)\" cy=\"([-0-9.]+)\" rx=\"([-0-9.]+)\" ry=\"([-0-9.]+)\" "
      "transform=\"rotate\\(([-0-9.]+) [-0-9.]+ [-0-9.]+\\)\" class=\"fire\"");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(svg, m, ellipse)) << svg.substr(0, 3000);
  EXPECT_NEAR(std::stod(m[1]), 140, 0.006);
  EXPECT_NEAR(std::stod(m[2]), 130 + 0.9583148 * a, 0.006);
  EXPECT_NEAR(std::stod(m[3]), a, 0.006);
  EXPECT_NEAR(std::stod(m[4]), a / 3.5, 0.006);
  EXPECT_NEAR(std::stod(m[5]), 90, 1e-6);  // the major axis points down the page
  // The other two fires, windless, are circles as before.
  EXPECT_EQ(circle_centres(svg, "fire").size(), 2u);
  EXPECT_EQ(count(svg, "<ellipse"), 2);  // the reached outline and the size when reported
  EXPECT_NE(svg.find("ellipses: wind-driven"), std::string::npos);  // the legend says so
  const Scenario calm(small_spec());
  EXPECT_EQ(route_map_svg(calm, evaluate(calm, {{0, 1}, {2}})).find("ellipse"), std::string::npos);
}

TEST(Views, EscapesTheScenarioName) {
  ScenarioSpec spec = small_spec();
  spec.name = "a<&>b";
  const Scenario s(spec);
  const Evaluation e = evaluate(s, {{0, 1}, {2}});
  for (const auto& svg : all_views(s, e)) {
    EXPECT_EQ(svg.find("a<&>b"), std::string::npos);
    EXPECT_EQ(xml_problem(svg), "");
  }
  EXPECT_NE(route_map_svg(s, e).find("a&lt;&amp;&gt;b: route map"), std::string::npos);
}

TEST(Convergence, SaysSoWithoutHistory) {
  const std::string svg = convergence_svg({}, "x");
  EXPECT_NE(svg.find("no history in this solution"), std::string::npos);
  EXPECT_EQ(count(svg, "<polyline"), 0);
  const std::string with = convergence_svg({{0, 600, 1200, 1, 10}, {1, 540, 900, 3, 10}}, "x");
  EXPECT_EQ(count(with, "class=\"best-J\""), 1);
  EXPECT_EQ(count(with, "class=\"mean-J\""), 1);
  // Final best J 540 s = 9 min is in the legend.
  EXPECT_NE(with.find("best J (final 9 min)"), std::string::npos);
}

TEST(History, ParsesAndRejectsWithFieldNames) {
  using nlohmann::json;
  EXPECT_FALSE(io::parse_history(json{{"routes", json::array()}}, "s.json").has_value());
  const auto h = io::parse_history(
      json::parse(R"({"history":[{"generation":0,"best_J":5,"mean_J":7.5}]})"), "s.json");
  ASSERT_TRUE(h.has_value());
  ASSERT_EQ(h->size(), 1u);
  EXPECT_EQ((*h)[0].mean_J, 7.5);
  auto message = [](const char* text) {
    try {
      io::parse_history(json::parse(text), "s.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(R"({"history": 3})"), "s.json: history must be a list (got 3)");
  EXPECT_EQ(message(R"({"history": [1]})"), "s.json: history[0] must be an object (got 1)");
  EXPECT_EQ(message(R"({"history": [{"generation":0,"best_J":"x","mean_J":1}]})"),
            "s.json: history[0].best_J must be a number (got \"x\")");
  EXPECT_EQ(message(R"({"history": [{"generation":0,"best_J":1}]})"),
            "s.json: history[0].mean_J is missing");
  EXPECT_EQ(message(R"({"history": [{"generation":0.5,"best_J":1,"mean_J":1}]})"),
            "s.json: history[0].generation must be a whole number >= 0 (got 0.5)");
}

}  // namespace
}  // namespace garst::plot
