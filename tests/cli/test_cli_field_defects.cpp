// Defects found when the field workflow was tried as a new user would (issue 24, item 7), each
// as that user met it: a GeoJSON saved as .json, a GeoPackage or a CSV given as a scenario, one
// FRP = 0 row in a FIRMS export, a base given as LAT,LON, and -q that still printed progress.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "support/run.hpp"

namespace garst::test::field_defects {  // named: the unity build batches CLI tests together
namespace {

const std::string kSource = GARST_SOURCE_DIR;
const std::string kNorcal = kSource + "/data/firms-norcal-2020-09-30.geojson";
const std::string kTinyFirms = kSource + "/tests/data/tiny-firms.csv";

TEST(FieldDefects, AGeojsonSavedAsJsonIsReadAsGeojson) {
  const TempDir dir;
  std::filesystem::copy_file(kNorcal, dir.path() / "norcal.json");
  const CliRun r =
      garst("solve norcal.json --solver greedy -q -o sol.json --geojson plan.geojson", dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json plan = nlohmann::json::parse(read_text(dir.path() / "plan.geojson"));
  EXPECT_EQ(plan["type"], "FeatureCollection");  // a map: the positions were read as lon/lat
}

TEST(FieldDefects, AGisFileOrACsvGivenAsAScenarioSaysHowToConvertIt) {
  const TempDir dir;
  write_text(dir.path() / "fires.gpkg", "SQLite format 3");
  CliRun r = garst("solve fires.gpkg -q -o sol.json", dir.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            "error: fires.gpkg: garst reads scenarios as JSON or GeoJSON, not .gpkg; convert it "
            "first: ogr2ogr -f GeoJSON fires.geojson fires.gpkg (docs/geo.md)\n");
  r = garst("solve " + kTinyFirms + " -q -o sol.json", dir.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("a CSV is not a scenario; for NASA FIRMS detections run garst "
                       "import-firms"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "sol.json"));
}

TEST(FieldDefects, AnFrpOfZeroLeavesThatDetectionOutNotTheImport) {
  const TempDir dir;
  std::string csv = read_text(kTinyFirms);
  // Line 3 (the second detection) gets FRP 0: ",22.4,N" becomes ",0,N".
  const std::size_t at = csv.find(",22.4,N");
  ASSERT_NE(at, std::string::npos);
  csv.replace(at, 7, ",0,N");
  write_text(dir.path() / "zero.csv", csv);
  const CliRun r = garst("import-firms zero.csv --uav=-122.5,38.5 -o s.geojson", dir.path());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("warning: zero.csv: 1 detection(s) with an frp below 1e-6 MW left out "
                       "(the first on line 3)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("10 detections, 9 kept by the filters, 9 fires"), std::string::npos)
      << r.err;
}

TEST(FieldDefects, ABaseFarFromTheDetectionsIsNamedWithItsNumbers) {
  const TempDir dir;
  // 38.5,-122.5 read as LON,LAT is not even a latitude; -70,40 is a real place 4 500 km away.
  const CliRun r = garst(
      "import-firms " + kTinyFirms + " --uav=-122.5,38.5 --uav=-70,40 -o s.geojson", dir.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("UAV base 2 (--uav -70,40) is"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("check its longitude and latitude (LON,LAT, in that order)"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("narrow the bounding box"), std::string::npos) << r.err;
}

TEST(FieldDefects, QuietMeansNoProgressLinesInMissionsToo) {
  const TempDir dir;
  ASSERT_EQ(garst("generate --dynamic --fires 6 --uavs 2 --seed 3 -o d.json", dir.path()).status,
            0);
  const CliRun loud = garst("simulate d.json --no-clairvoyant -o m.json", dir.path());
  ASSERT_EQ(loud.status, 0) << loud.err;
  EXPECT_NE(loud.err.find("t = "), std::string::npos) << loud.err;  // a progress line per plan
  const CliRun quiet = garst(
      "simulate d.json --no-clairvoyant -q -o m.json --state-at 100 --state st.json", dir.path());
  ASSERT_EQ(quiet.status, 0) << quiet.err;
  EXPECT_EQ(quiet.err, "mission written to m.json\n");
  const CliRun replan = garst("replan st.json -q -o plan.json", dir.path());
  ASSERT_EQ(replan.status, 0) << replan.err;
  EXPECT_EQ(replan.err, "plan written to plan.json\n");
}

}  // namespace
}  // namespace garst::test::field_defects

namespace garst::test::field_defects {
namespace {

// A mission drawn on another scenario with as many fires and the same ids: its flights end where
// no fire of this scenario is, and plot says so instead of drawing it.
TEST(FieldDefects, PlotRefusesAMissionOfAnotherScenario) {
  const TempDir dir;
  ASSERT_EQ(garst("generate --dynamic --fires 8 --uavs 2 --seed 3 -o d.json", dir.path()).status,
            0);
  ASSERT_EQ(garst("simulate d.json -q -o m.json", dir.path()).status, 0);
  ASSERT_EQ(garst("plot d.json m.json --view map -o ok.svg", dir.path()).status, 0);
  nlohmann::json moved = nlohmann::json::parse(read_text(dir.path() / "d.json"));
  for (nlohmann::json& f : moved["fires"]) f["x"] = f["x"].get<double>() + 100;
  write_text(dir.path() / "moved.json", moved.dump());
  const CliRun r = garst("plot moved.json m.json --view map -o bad.svg", dir.path());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("m.json: flights["), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("position"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("is this mission of another scenario?"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "bad.svg"));
}

}  // namespace
}  // namespace garst::test::field_defects
