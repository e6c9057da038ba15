// Scenario files: every field validated, with one-line errors naming file, field and value.
#include <gtest/gtest.h>

#include <numbers>
#include <ostream>
#include <string>

#include "garst/io/scenario_io.hpp"
#include "garst/util/error.hpp"

namespace garst::io::scenario_io_test {  // named: the unity build batches io tests together
namespace {

using nlohmann::json;

json valid() {
  return json::parse(R"({"name": "t", "area": {"width": 1000, "height": 1000},
    "speed": 20, "quench_rate": 20, "spread_rate": 0.1,
    "uavs": [{"x": 120, "y": 40}, {"x": 1, "y": 2, "speed": 25, "quench_rate": 18}],
    "fires": [{"x": 500, "y": 610, "radius": 12}, {"x": 5, "y": 6, "area": 300, "spread_rate": 0.12}]})");
}

std::string error_of(const json& doc) {
  try {
    parse_scenario(doc, "s.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ScenarioIo, ReadsEveryField) {
  const ScenarioSpec s = parse_scenario(valid(), "s.json");
  EXPECT_EQ(s.name, "t");
  ASSERT_TRUE(s.area.has_value());
  EXPECT_EQ(s.area->width, 1000);
  EXPECT_EQ(s.uavs.size(), 2u);
  EXPECT_EQ(s.uavs[1].speed, 25);
  EXPECT_EQ(s.uavs[1].quench_rate, 18);
  EXPECT_FALSE(s.uavs[0].speed.has_value());
  EXPECT_NEAR(s.fires[0].initial_area, std::numbers::pi * 144, 1e-9);
  EXPECT_EQ(s.fires[1].initial_area, 300);
  EXPECT_EQ(s.fires[1].spread_rate, 0.12);
}

TEST(ScenarioIo, RoundTripsExactly) {
  const ScenarioSpec s = parse_scenario(valid(), "s.json");
  const json again = scenario_to_json(s);
  EXPECT_EQ(again, valid());
}

// Release times (docs/model.md#release-times) read and written back; absent ones read as 0.
TEST(ScenarioIo, RoundTripKeepsReleaseTimes) {
  json doc = valid();
  doc["fires"][1]["appears_s"] = 120.5;
  doc["uavs"][0]["available_s"] = 30;
  const ScenarioSpec s = parse_scenario(doc, "s.json");
  EXPECT_EQ(s.fires[0].appears_s, 0.0);
  EXPECT_EQ(s.fires[1].appears_s, 120.5);
  EXPECT_EQ(s.uavs[0].available_s, 30.0);
  EXPECT_EQ(s.uavs[1].available_s, 0.0);
  EXPECT_EQ(scenario_to_json(s), doc);
}

// A wind (docs/model.md#wind-driven-fires) read and written back; absent stays absent, so a
// file without wind is written as before.
TEST(ScenarioIo, RoundTripKeepsWind) {
  json doc = valid();
  doc["fires"][1].update({{"wind_speed", 6.5}, {"wind_from_deg", 270}});
  doc["fires"][0]["wind_speed"] = 0;  // given as 0: kept as given
  const ScenarioSpec s = parse_scenario(doc, "s.json");
  EXPECT_EQ(s.fires[1].wind_speed, 6.5);
  EXPECT_EQ(s.fires[1].wind_from_deg, 270);
  EXPECT_EQ(s.fires[0].wind_speed, 0);
  EXPECT_FALSE(s.fires[0].wind_from_deg.has_value());
  EXPECT_EQ(scenario_to_json(s), doc);
  const ScenarioSpec plain = parse_scenario(valid(), "s.json");
  EXPECT_FALSE(plain.fires[1].wind_speed.has_value());
  EXPECT_EQ(scenario_to_json(plain), valid());
}

// A priority (docs/model.md#priorities) read and written back; absent stays absent; a priority
// that is not positive, too small to keep in millionths, too large or not a number is one line.
TEST(ScenarioIo, RoundTripKeepsPrioritiesAndRefusesBadOnes) {
  json doc = valid();
  doc["fires"][1]["priority"] = 2.5;
  const ScenarioSpec s = parse_scenario(doc, "s.json");
  EXPECT_EQ(s.fires[1].priority, 2.5);
  EXPECT_FALSE(s.fires[0].priority.has_value());
  EXPECT_EQ(scenario_to_json(s), doc);
  EXPECT_FALSE(
      scenario_to_json(parse_scenario(valid(), "s.json"))["fires"][1].contains("priority"));
  doc["fires"][1]["priority"] = 0;
  EXPECT_EQ(error_of(doc), "s.json: fires[1].priority must be positive (got 0.0)");
  doc["fires"][1]["priority"] = -3;
  EXPECT_EQ(error_of(doc), "s.json: fires[1].priority must be positive (got -3.0)");
  doc["fires"][1]["priority"] = 1e-7;
  EXPECT_EQ(error_of(doc), "s.json: fires[1].priority must be in [1e-6, 1e6] (got 1e-07)");
  doc["fires"][1]["priority"] = 2e6;
  EXPECT_EQ(error_of(doc), "s.json: fires[1].priority must be in [1e-6, 1e6] (got 2000000.0)");
  doc["fires"][1]["priority"] = "high";
  EXPECT_NE(error_of(doc).find("fires[1].priority"), std::string::npos) << error_of(doc);
}

// A loss (docs/model.md#losses) read and written back; it must come after the release time.
TEST(ScenarioIo, RoundTripKeepsLosses) {
  json doc = valid();
  doc["uavs"][0]["available_s"] = 30;
  doc["uavs"][0]["lost_s"] = 900.5;
  const ScenarioSpec s = parse_scenario(doc, "s.json");
  EXPECT_EQ(s.uavs[0].lost_s, 900.5);
  EXPECT_FALSE(s.uavs[1].lost_s.has_value());
  EXPECT_EQ(scenario_to_json(s), doc);
  doc["uavs"][0]["lost_s"] = 20;
  EXPECT_EQ(error_of(doc), "s.json: uavs[0].lost_s must be after available_s = 30 (got 20)");
}

// Ids survive a write and a read: as given (a whole number as its text), the default of the
// position where none is given, which the writer leaves out since it reads back the same.
TEST(ScenarioIo, RoundTripKeepsIds) {
  json doc = valid();
  doc["uavs"][0]["id"] = "alpha";
  doc["uavs"][1]["id"] = 7;
  doc["fires"][1]["id"] = "fire-1";  // the default of its position, written out
  const ScenarioSpec s = parse_scenario(doc, "s.json");
  ASSERT_EQ(s.uavs.size(), 2u);
  EXPECT_EQ(s.uavs[0].id, "alpha");
  EXPECT_EQ(s.uavs[1].id, "7");
  EXPECT_EQ(s.fires[0].id, "fire-0");
  EXPECT_EQ(s.fires[1].id, "fire-1");

  const json written = scenario_to_json(s);
  EXPECT_EQ(written["uavs"][0]["id"], "alpha");
  EXPECT_EQ(written["uavs"][1]["id"], "7");
  EXPECT_FALSE(written["fires"][0].contains("id"));
  EXPECT_FALSE(written["fires"][1].contains("id"));
  const ScenarioSpec again = parse_scenario(written, "s.json");
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(again.uavs[k].id, s.uavs[k].id) << k;
    EXPECT_EQ(again.fires[k].id, s.fires[k].id) << k;
  }
}

struct BadCase {
  const char* name;     // the test's name: stable, so ctest and --gtest_filter can name it
  const char* pointer;  // JSON pointer to change
  json value;           // new value (null: remove the field)
  const char* message;
};

// What gtest prints for a failing case, instead of the struct's bytes.
void PrintTo(const BadCase& c, std::ostream* out) {
  *out << c.name << ": " << c.pointer << " = " << c.value.dump();
}

class ScenarioIoBad : public ::testing::TestWithParam<BadCase> {};

TEST_P(ScenarioIoBad, GivesOneLineErrorNamingFileFieldAndValue) {
  json doc = valid();
  const BadCase& c = GetParam();
  const json::json_pointer p(c.pointer);
  if (c.value.is_null())
    doc[p.parent_pointer()].erase(p.back());
  else
    doc[p] = c.value;
  EXPECT_EQ(error_of(doc), c.message);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ScenarioIoBad,
    ::testing::Values(
        BadCase{"FireAreaNegative", "/fires/1/area", -2,
                "s.json: fires[1].area must be > 0 (got -2)"},
        BadCase{"FireRadiusZero", "/fires/0/radius", 0,
                "s.json: fires[0].radius must be > 0 (got 0)"},
        BadCase{"FireRadiusIsAString", "/fires/0/radius", "12",
                "s.json: fires[0].radius must be a number (got \"12\")"},
        BadCase{"FireRadiusAndAreaBothGiven", "/fires/0/area", 5,
                "s.json: fires[0].radius and area are both given: give one"},
        BadCase{"FireSizeMissing", "/fires/0/radius", nullptr,
                "s.json: fires[0].radius is missing (give radius or area)"},
        BadCase{"SpeedMissing", "/speed", nullptr, "s.json: speed is missing"},
        BadCase{"SpeedNegative", "/speed", -20, "s.json: speed must be > 0 (got -20)"},
        BadCase{"QuenchRateIsABoolean", "/quench_rate", true,
                "s.json: quench_rate must be a number (got true)"},
        BadCase{"SpreadRateAboveTheCeiling", "/spread_rate", 1e300,
                "s.json: spread_rate must be at most 1e12 (got 1e+300)"},
        // Below the floor the physics underflows (docs/limits.md,
        // tests/solvers/test_extreme_values.cpp).
        BadCase{"SpeedBelowTheFloor", "/speed", 5e-324,
                "s.json: speed must be at least 1e-12 (got 5e-324)"},
        BadCase{"QuenchRateBelowTheFloor", "/quench_rate", 5e-324,
                "s.json: quench_rate must be at least 1e-12 (got 5e-324)"},
        BadCase{"SpreadRateBelowTheFloor", "/spread_rate", 5e-324,
                "s.json: spread_rate must be at least 1e-12 (got 5e-324)"},
        BadCase{"FireRadiusBelowTheFloor", "/fires/0/radius", 1e-13,
                "s.json: fires[0].radius must be at least 1e-12 (got 1e-13)"},
        BadCase{"UavXOutOfRange", "/uavs/0/x", 1e300,
                "s.json: uavs[0].x must be within ±1e8 m (got 1e+300)"},
        BadCase{"UavYMissing", "/uavs/0/y", nullptr, "s.json: uavs[0].y is missing"},
        BadCase{"UavSpeedZero", "/uavs/1/speed", 0, "s.json: uavs[1].speed must be > 0 (got 0)"},
        BadCase{"UavsEmpty", "/uavs", json::array(), "s.json: uavs must not be empty"},
        BadCase{"UavsNotAList", "/uavs", json::object(), "s.json: uavs must be a list (got {})"},
        BadCase{"FiresNotAList", "/fires", 3, "s.json: fires must be a list (got 3)"},
        BadCase{"FireNotAnObject", "/fires/0", 3, "s.json: fires[0] must be an object (got 3)"},
        BadCase{"FireUnknownField", "/fires/0/radus", 3,
                "s.json: fires[0].radus is not a known field"},
        BadCase{"AreaWidthNegative", "/area/width", -1, "s.json: area.width must be > 0 (got -1)"},
        BadCase{"NameNotAString", "/name", 5, "s.json: name must be a string (got 5)"},
        BadCase{"FireAppearsNegative", "/fires/0/appears_s", -1,
                "s.json: fires[0].appears_s must be a time in [0, 1e9] s (got -1)"},
        BadCase{"FireAppearsPastTheHorizon", "/fires/1/appears_s", 2e9,
                "s.json: fires[1].appears_s must be a time in [0, 1e9] s (got 2000000000.0)"},
        BadCase{"UavAvailableIsAString", "/uavs/0/available_s", "soon",
                "s.json: uavs[0].available_s must be a number (got \"soon\")"},
        BadCase{"UavLostNegative", "/uavs/0/lost_s", -5,
                "s.json: uavs[0].lost_s must be a time in [0, 1e9] s (got -5)"},
        BadCase{"UavLostAtTheStart", "/uavs/1/lost_s", 0,
                "s.json: uavs[1].lost_s must be after available_s = 0 (got 0)"},
        BadCase{"FireWindTooStrong", "/fires/0/wind_speed", 120,
                "s.json: fires[0].wind_speed must be in [0, 100] m/s (got 120)"},
        BadCase{"FireWindNegative", "/fires/1/wind_speed", -1,
                "s.json: fires[1].wind_speed must be in [0, 100] m/s (got -1)"},
        BadCase{"FireWindFromPastAFullTurn", "/fires/0/wind_from_deg", 361.5,
                "s.json: fires[0].wind_from_deg must be in [0, 360] degrees (got 361.5)"},
        BadCase{"FireWindIsAString", "/fires/0/wind_speed", "5",
                "s.json: fires[0].wind_speed must be a number (got \"5\")"}),
    [](const ::testing::TestParamInfo<BadCase>& c) { return std::string(c.param.name); });

TEST(ScenarioIo, RejectsNonFiniteNumbers) {
  json doc = valid();
  doc["speed"] = std::numeric_limits<double>::infinity();  // nlohmann keeps it as a float
  EXPECT_EQ(error_of(doc), "s.json: speed must be finite (got inf)");
  doc["speed"] = std::nan("");
  EXPECT_EQ(error_of(doc), "s.json: speed must be finite (got NaN)");
}

TEST(ScenarioIo, RejectsTooManyFires) {
  json doc = valid();
  doc["fires"] = json::array();
  for (std::size_t k = 0; k <= kMaxFires; ++k)
    doc["fires"].push_back({{"x", 0}, {"y", 0}, {"radius", 1}});
  EXPECT_EQ(error_of(doc), "s.json: fires must have at most 10000 entries (got 10001)");
}

TEST(ScenarioIo, TopLevelMustBeAnObject) {
  EXPECT_EQ(error_of(json::array()), "s.json: the top level must be an object (got [])");
}

}  // namespace
}  // namespace garst::io::scenario_io_test
