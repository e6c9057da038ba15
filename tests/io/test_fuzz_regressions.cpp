// Replays every input that ever crashed or troubled a reader (tests/data/regressions/, see
// docs/fuzzing.md), and the fuzz seeds in tests/data/, through every reader: each must parse
// or be refused with an InputError; any other exception, a crash or a sanitizer report fails.
#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "garst/io/firms.hpp"
#include "garst/io/geojson.hpp"
#include "garst/io/history_io.hpp"
#include "garst/io/json_fields.hpp"
#include "garst/io/scenario_io.hpp"
#include "garst/io/solution_io.hpp"
#include "garst/util/error.hpp"

namespace garst::io {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> files_under(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file()) files.push_back(entry.path());
  return files;
}

// The same fixed scenario the solution fuzz target reads routes against
// (fuzz/fuzz_solution_json.cpp).
Scenario fixed_scenario() {
  ScenarioSpec spec;
  spec.speed = 20;
  spec.quench_rate = 20;
  spec.spread_rate = 0.1;
  spec.uavs = {{0, 0, {}, {}}, {500, 500, {}, {}}, {1000, 0, 30.0, 25.0}};
  for (int j = 0; j < 5; ++j) spec.fires.push_back({100.0 * j, 300.0, 50.0 + j, {}, {}});
  return Scenario(spec);
}

// As fuzz/fuzz_scenario_json.cpp: an accepted scenario must also be computable.
void evaluate_all_on_first_uav(const Scenario& s) {
  Routes routes(s.num_uavs());
  for (int j = 0; j < s.num_fires(); ++j) routes[0].push_back(j);
  (void)evaluate(s, routes);
}

template <class Read>
void expect_parses_or_input_error(const fs::path& file, const char* reader, Read read) {
  try {
    read();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << file << " (" << reader << ")";
  } catch (const std::exception& e) {
    ADD_FAILURE() << file << " (" << reader << "): escaped as " << e.what();
  }
}

TEST(FuzzRegressions, EveryKeptInputParsesOrIsRefused) {
  const fs::path data = fs::path(GARST_SOURCE_DIR) / "tests" / "data";
  const auto files = files_under(data);
  ASSERT_GE(files_under(data / "regressions").size(), 1u);
  const Scenario scenario = fixed_scenario();
  for (const fs::path& file : files) {
    const std::string path = file.string();
    expect_parses_or_input_error(
        file, "scenario", [&] { evaluate_all_on_first_uav(Scenario(read_scenario_file(path))); });
    expect_parses_or_input_error(
        file, "routes", [&] { (void)evaluate(scenario, read_routes_file(path, scenario)); });
    expect_parses_or_input_error(file, "history",
                                 [&] { (void)parse_history(read_json_file(path), path); });
    expect_parses_or_input_error(
        file, "geojson", [&] { evaluate_all_on_first_uav(Scenario(read_geojson_scenario(path))); });
    expect_parses_or_input_error(file, "firms", [&] { (void)read_firms_csv(path); });
  }
}

TEST(FuzzRegressions, TheSeedFilesAreValid) {
  // The seeds must reach the readers' deep paths, so they must themselves be accepted.
  const fs::path data = fs::path(GARST_SOURCE_DIR) / "tests" / "data";
  const ScenarioSpec tiny = read_scenario_file((data / "tiny-scenario.json").string());
  EXPECT_EQ(tiny.fires.size(), 3u);
  const Scenario scenario(tiny);
  const std::string solution = (data / "tiny-solution.json").string();
  EXPECT_EQ(read_routes_file(solution, scenario), (Routes{{0, 1}, {2}}));
  EXPECT_EQ(parse_history(read_json_file(solution), solution)->size(), 2u);
}

}  // namespace
}  // namespace garst::io
