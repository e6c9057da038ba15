// The views of an executed mission, on a mission written by hand (support/sample_mission.hpp):
// well-formed XML (the tag-balance checker, and xmllint / librsvg when installed), one element per
// flight leg with the diverted style on exactly the diverted ones, one line per re-plan at the
// time computed by hand, losses and unfinished quenches marked, text from the input escaped.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "garst/plot/views.hpp"
#include "support/run.hpp"
#include "support/sample_mission.hpp"
#include "support/svg_check.hpp"

namespace garst::plot {
namespace {

namespace fs = std::filesystem;
using test::count;
using test::xml_problem;

int matches(const std::string& text, const std::string& pattern) {
  const std::regex re(pattern);
  return static_cast<int>(
      std::distance(std::sregex_iterator(text.begin(), text.end(), re), std::sregex_iterator()));
}

class MissionViews : public ::testing::Test {
 protected:
  const Scenario scenario{test::sample_mission_spec()};
  const mission::MissionResult mission = test::sample_mission();
  const std::string map = mission_map_svg(scenario, mission);
  const std::string gantt = mission_gantt_svg(scenario, mission);
  const std::string areas = mission_areas_svg(scenario, mission);
};

TEST_F(MissionViews, AreWellFormed) {
  EXPECT_EQ(xml_problem(map), "") << map.substr(0, 400);
  EXPECT_EQ(xml_problem(gantt), "") << gantt.substr(0, 400);
  EXPECT_EQ(xml_problem(areas), "") << areas.substr(0, 400);
}

TEST_F(MissionViews, RealXmlClientsReadThem) {
  const bool xmllint = test::on_path("xmllint"), rsvg = test::on_path("rsvg-convert");
  if (!xmllint && !rsvg) GTEST_SKIP() << "neither xmllint nor rsvg-convert installed";
  const test::TempDir dir;
  for (const auto& [name, svg] : {std::pair{"map", map}, {"gantt", gantt}, {"areas", areas}}) {
    const fs::path in = dir / (std::string(name) + ".svg"),
                   out = dir / (std::string(name) + ".png");
    std::ofstream(in) << svg;
    const std::string quoted = test::shell_quoted(in.string());
    if (xmllint) {
      EXPECT_EQ(test::run("xmllint --noout " + quoted).status, 0) << name;
    }
    if (rsvg) {
      const test::CliRun r =
          test::run("rsvg-convert -w 300 " + quoted + " -o " + test::shell_quoted(out.string()));
      EXPECT_EQ(r.status, 0) << name << ": " << r.err;
      EXPECT_TRUE(fs::exists(out) && fs::file_size(out) > 100) << name;
    }
  }
}

TEST_F(MissionViews, MapDrawsEveryLegWithTheDivertedStyleOnlyOnDivertedOnes) {
  int diverted = 0, lost = 0, turned = 0;
  for (const auto& f : mission.flights) {
    diverted += f.diverted;
    lost += f.lost;
    turned += f.diverted && !f.lost;
  }
  ASSERT_EQ(mission.flights.size(), 5u);
  ASSERT_EQ(diverted, 1);
  EXPECT_EQ(matches(map, "<line [^>]*class=\"leg[ \"]"), 5);
  EXPECT_EQ(matches(map, "<line [^>]*class=\"leg diverted[ \"][^>]*stroke-dasharray"), diverted);
  EXPECT_EQ(count(map, "stroke-dasharray=\"6 4\""), diverted);  // nothing else is dashed so
  EXPECT_EQ(count(map, "class=\"turn-point\""), turned);
  EXPECT_EQ(count(map, "class=\"lost-mark\""), lost);
  // The first leg by hand: 0.6 px/m, frame from (80, 70), 600 × 300 px, y up:
  // (0, 0) → (80, 370), (100, 100) → (140, 310).
  EXPECT_NE(map.find("<line x1=\"80\" y1=\"370\" x2=\"140\" y2=\"310\" class=\"leg\""),
            std::string::npos);
  // The diverted leg ends at its turn point, (150, 100) → (170, 310).
  EXPECT_NE(map.find("x2=\"170\" y2=\"310\" class=\"leg diverted\""), std::string::npos);
}

TEST_F(MissionViews, MapMarksLaterFiresQuenchesAndFiresNeverPutOut) {
  EXPECT_EQ(count(map, "class=\"appeared-ring\""), 1);  // fire 2, reported at 120 s
  EXPECT_NE(map.find("<title>&lt;&amp;&gt;x: reported at 2 min</title>"), std::string::npos);
  EXPECT_EQ(count(map, "class=\"quench-at\""), 2);
  EXPECT_EQ(count(map, "class=\"quench-at unfinished\""), 1);
  EXPECT_EQ(count(map, "class=\"unserved-mark\""), 1);   // fire 1 escaped
  EXPECT_NE(map.find(">  fire-1<"), std::string::npos);  // listed in the legend
}

TEST_F(MissionViews, GanttDrawsOneLinePerReplanAtItsTime) {
  EXPECT_EQ(count(gantt, "class=\"replan-line\""), static_cast<int>(mission.replans.size()));
  // The axis ends at the last record, 300 s = 5 min (a multiple of the tick step): 790 px for
  // 5 min from x = 80, so 90 s → 80 + 790·1.5/5 = 317 and 120 s → 80 + 790·2/5 = 396.
  EXPECT_EQ(matches(gantt, "<line x1=\"317\" y1=\"[0-9.]+\" x2=\"317\"[^>]*class=\"replan-line\""),
            1);
  EXPECT_EQ(matches(gantt, "<line x1=\"396\" y1=\"[0-9.]+\" x2=\"396\"[^>]*class=\"replan-line\""),
            1);
  EXPECT_NE(gantt.find(">-uav-2</text>"), std::string::npos);  // short labels
  EXPECT_NE(gantt.find(">start</text>"), std::string::npos);
  EXPECT_NE(gantt.find("<title>plan 2 at 1.5 min: uav uav-2 lost (1 fires planned)</title>"),
            std::string::npos);
}

TEST_F(MissionViews, GanttShowsFlightsQuenchesReportsAndLosses) {
  EXPECT_EQ(count(gantt, "class=\"flight\""), 4);
  EXPECT_EQ(count(gantt, "class=\"flight diverted\""), 1);
  EXPECT_EQ(count(gantt, "class=\"quench\""), 2);
  EXPECT_EQ(count(gantt, "class=\"quench unfinished\""), 1);
  EXPECT_EQ(count(gantt, "class=\"uav-lost\""), 2);  // UAVs 1 and 2
  EXPECT_EQ(count(gantt, "class=\"after-loss\""), 2);
  EXPECT_EQ(count(gantt, "class=\"appears\""), 1);  // fire 2
}

TEST_F(MissionViews, AreasDrawEveryQuenchAndTheRegrowthOfFiresNotPutOut) {
  // One curve per quench (growth to it, then the quench as far as it went), and one of free
  // growth for fire 1, which UAV 1 left unfinished when it was lost at 300 s and nobody took.
  EXPECT_EQ(count(areas, "class=\"area-curve\""), 3);
  EXPECT_EQ(count(areas, "class=\"area-curve unserved\""), 1);
  EXPECT_NE(areas.find("fire-1 unserved"), std::string::npos);
}

TEST_F(MissionViews, EscapeTextFromTheInput) {
  for (const std::string* svg : {&map, &gantt, &areas}) {
    EXPECT_EQ(svg->find("<&>x"), std::string::npos);
    EXPECT_EQ(xml_problem(*svg), "");
  }
  EXPECT_NE(gantt.find(">+&lt;&amp;&gt;x</text>"), std::string::npos);
  EXPECT_NE(gantt.find("fire &lt;&amp;&gt;x appears (1 fires planned, budget cut)</title>"),
            std::string::npos);
}

}  // namespace
}  // namespace garst::plot

namespace garst::plot {
namespace {

// A fire left burning through a 40-hour mission grows to millions of m²: its curve is held just
// above the frame (top at y = 70 px), which the clip path hides, instead of running to −2·10⁷ px
// (issue 24's first-time viewer: Chromium drew nothing).
TEST(MissionAreas, AnEscapedFireOfALongMissionStaysNearTheFrame) {
  const Scenario scenario{test::sample_mission_spec()};
  mission::MissionResult m = test::sample_mission();
  m.tasks[1].end_s = 144'000;  // the axis now runs 40 hours
  m.metrics.completion_time_s = 144'000;
  const std::string svg = mission_areas_svg(scenario, m);
  const std::size_t group = svg.find("class=\"area-curves\"");
  ASSERT_NE(group, std::string::npos);
  const std::string curves = svg.substr(group, svg.find("</g>", group) - group);
  const std::regex pair(R"((-?[0-9.]+(?:e[-+]?[0-9]+)?),(-?[0-9.]+(?:e[-+]?[0-9]+)?))");
  double lowest = INFINITY;
  int points = 0;
  for (auto it = std::sregex_iterator(curves.begin(), curves.end(), pair);
       it != std::sregex_iterator(); ++it, ++points)
    lowest = std::min(lowest, std::stod((*it)[2]));
  ASSERT_GT(points, 10);
  EXPECT_GE(lowest, 70 - 4 - 1e-9);
  EXPECT_LE(lowest, 70 - 4 + 1e-9);  // the escaped fire does reach past the top
  EXPECT_EQ(test::xml_problem(svg), "");
}

}  // namespace
}  // namespace garst::plot
