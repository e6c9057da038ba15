// Every numeric option is checked like a file field (issue 12 §4): the whole value is a finite
// number (a whole number for a count or a seed) within the option's range, else exit status 2 and
// one line naming the option and the value. The expected messages are written out by hand from
// the ranges in docs/cli.md, not taken from a run.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "garst/io/firms.hpp"
#include "support/run.hpp"

namespace garst::test {
namespace {

struct RefusedOption {
  const char* name;     // the gtest name of the case
  std::string args;     // the command line after `garst`
  std::string message;  // a part of the one line on stderr
};

const std::string kScenario = source_path("tests/data/tiny-scenario.json");
const std::string kSolution = source_path("tests/data/tiny-solution.json");
const std::string kState = source_path("tests/data/tiny-state.json");
const std::string kFirms = source_path("tests/data/tiny-firms.csv");
const std::string kSolve = "solve " + kScenario + " -o out.json ";
const std::string kGenerate = "generate --fires 3 --uavs 2 ";
const std::string kSimulate = "simulate " + kScenario + " -o mission.json ";
const std::string kFirmsImport = "import-firms " + kFirms + " --uav=-122,38 ";
const std::string kSeedRange = " in [0, 18446744073709551615]";

std::vector<RefusedOption> refused_options() {
  return {
      // NaN and infinities: CLI::Range let them through.
      {"SolveTimeLimitNan", kSolve + "--time-limit nan",
       "--time-limit: \"nan\" is not a finite number in [0, 1000000000]"},
      {"SolveTimeLimitInf", kSolve + "--time-limit inf", "--time-limit: \"inf\" is not a finite"},
      {"SolveKappaNan", kSolve + "--kappa nan",
       "--kappa: \"nan\" is not a finite number in [0, 1000000000000]"},
      {"SolveCommRadiusNan", kSolve + "--comm-radius nan",
       "--comm-radius: \"nan\" is not a finite number in [0, 1000000000]"},
      {"SolveEvaluationLimitNan", kSolve + "--evaluation-limit nan",
       "--evaluation-limit: \"nan\" needs a whole number in [0, 1000000000000]"},
      {"SolveOptionNan", kSolve + "--solver memetic --option population=nan", "\"nan\""},
      {"SolveOptionHuge", kSolve + "--solver cbba --option comm_radius=1e999", "comm_radius"},
      {"CompareTimeLimitNan", "compare --time-limit nan", "--time-limit: \"nan\" is not a finite"},
      {"CompareKappaNan", "compare --kappa nan", "--kappa: \"nan\" is not a finite"},
      {"CompareSpreadRateNan", "compare --spread-rate nan",
       "--spread-rate: \"nan\" is not a finite number in [1e-06, 1000]"},
      {"CompareWidthNan", "compare --width nan",
       "--width: \"nan\" is not a finite number in [1, 10000000]"},
      {"GenerateSpreadRateNan", kGenerate + "--spread-rate nan", "--spread-rate: \"nan\""},
      {"GenerateWidthNan", kGenerate + "--width nan", "--width: \"nan\""},
      {"GenerateHeightInf", kGenerate + "--height=-inf", "--height: \"-inf\" is not a finite"},
      {"GenerateAppearWindowNan", kGenerate + "--appear-window nan",
       "--appear-window must be a time in (0, 1e9] s (got nan)"},
      {"GenerateSpotDistanceNan", kGenerate + "--spot-distance nan",
       "--spot-distance must be a distance in (0, 1e7] m (got nan)"},
      {"GenerateLossWindowNan", kGenerate + "--loss-window nan",
       "--loss-window must be a time in (0, 1e9] s (got nan)"},
      {"MontecarloSpreadRateNan", "montecarlo --spread-rate nan", "--spread-rate: \"nan\""},
      {"MontecarloTimeLimitNan", "montecarlo --time-limit nan", "--time-limit: \"nan\""},
      {"MontecarloWidthNan", "montecarlo --width nan", "--width: \"nan\""},
      {"CalibrateFromNan", "calibrate --from nan", "--from: \"nan\" is not a finite"},
      {"CalibrateKappaNan", "calibrate --kappa nan", "--kappa: \"nan\""},
      {"EvaluateKappaNan", "evaluate " + kScenario + " " + kSolution + " --kappa nan",
       "--kappa: \"nan\""},
      {"PlotKappaNan", "plot " + kScenario + " " + kSolution + " -o p.svg --kappa nan",
       "--kappa: \"nan\""},
      {"SimulateReplanTimeLimitNan", kSimulate + "--replan-time-limit nan",
       "--replan-time-limit: \"nan\" is not a finite number in [0, 1000000000]"},
      {"SimulateStateAtNan", kSimulate + "--state-at nan --state s.json",
       "--state-at: \"nan\" is not a finite"},
      {"SimulateKappaNan", kSimulate + "--kappa nan", "--kappa: \"nan\""},
      {"ReplanKappaNan", "replan " + kState + " -o plan.json --kappa nan", "--kappa: \"nan\""},
      {"ImportFirmsClusterDistanceNan", kFirmsImport + "--cluster-distance nan",
       "--cluster-distance: \"nan\" is not a finite number in [0, 100000]"},
      // Seeds: a negative one was wrapped to 2^64 - 1 + 1 - |s|, 2^64 to 0.
      {"SolveSeedNegative", kSolve + "--seed=-1",
       "--seed: \"-1\" needs a whole number" + kSeedRange},
      {"SolveSeedTooLarge", kSolve + "--seed 18446744073709551616",
       "--seed: \"18446744073709551616\" is not" + kSeedRange},
      {"GenerateSeedNegative", kGenerate + "--seed=-5", "--seed: \"-5\" needs a whole number"},
      {"CompareSeedTooLarge", "compare --seed 99999999999999999999",
       "--seed: \"99999999999999999999\""},
      {"MontecarloSeedNegative", "montecarlo --seed=-1", "--seed: \"-1\""},
      {"SimulateSeedNegative", kSimulate + "--seed=-1", "--seed: \"-1\""},
      {"CalibrateSeedsNegative", "calibrate --seeds=1,-2", "--seeds: \"-2\" needs a whole number"},
      {"CalibrateSeedsEmpty", "calibrate --seeds ''", "--seeds"},
      // Counts: "1e3" and "2.5" are no whole numbers (they were "not in range").
      {"GenerateFiresExponent", "generate --fires 1e3 --uavs 2",
       "--fires: \"1e3\" needs a whole number in [1, 10000]"},
      {"GenerateFiresFraction", "generate --fires 2.5 --uavs 2",
       "--fires: \"2.5\" needs a whole number in [1, 10000]"},
      {"GenerateFiresTooMany", "generate --fires 10001 --uavs 2",
       "--fires: \"10001\" is not in [1, 10000]"},
      {"GenerateLateFiresFraction", kGenerate + "--late-fires 1.5",
       "--late-fires: \"1.5\" needs a whole number"},
      {"GenerateUavLossesFraction", kGenerate + "--uav-losses 0.5",
       "--uav-losses: \"0.5\" needs a whole number"},
      {"MontecarloFiresFraction", "montecarlo --fires 15,2.5", "--fires: \"2.5\" needs a whole"},
      {"CompareInstancesExponent", "compare --instances 1e3", "--instances: \"1e3\" needs a whole"},
      {"SolveThreadsFraction", kSolve + "--threads 2.5", "--threads: \"2.5\" needs a whole number"},
      {"SimulateReplanEvaluationsExponent", kSimulate + "--replan-evaluations 1e3",
       "--replan-evaluations: \"1e3\" needs a whole number"},
      // Choices name the choices, not CLI11's map of them.
      {"SolvePolicyUnknown", kSolve + "--policy sometimes",
       "--policy: \"sometimes\" is not one of skip, visit"},
      {"SimulateReplanUnknown", kSimulate + "--replan never",
       "--replan: \"never\" is not one of reoptimise, insert, none"},
      // An unknown command is named.
      {"UnknownCommand", "bogus", "\"bogus\" is not a garst command"},
  };
}

class CliRefusesOption : public ::testing::TestWithParam<RefusedOption> {};

TEST_P(CliRefusesOption, WithStatusTwoAndOneLine) {
  const RefusedOption& c = GetParam();
  const CliRun r = garst(c.args);
  EXPECT_EQ(r.status, 2) << c.args << "\n" << r.err;
  EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
  EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "one line: " << r.err;
  EXPECT_EQ(r.out, "");
}

INSTANTIATE_TEST_SUITE_P(Issue12, CliRefusesOption, ::testing::ValuesIn(refused_options()),
                         [](const ::testing::TestParamInfo<RefusedOption>& c) {
                           return std::string(c.param.name);
                         });

// The ends of the ranges are values, not errors: 2^64 - 1 is a seed, 10000 fires a count.
TEST(CliOptions, AcceptsTheEndsOfTheRanges) {
  const CliRun seed = garst("generate --fires 3 --uavs 2 --seed 18446744073709551615");
  EXPECT_EQ(seed.status, 0) << seed.err;
  const CliRun zero = garst("generate --fires 3 --uavs 2 --seed 0 --width 1 --height 1e7");
  EXPECT_EQ(zero.status, 0) << zero.err;
  // Different seeds, different scenarios: the largest seed is not wrapped onto another.
  EXPECT_NE(seed.out, garst("generate --fires 3 --uavs 2 --seed 0").out);
}

TEST(CliOptions, HelpShowsNoCli11Internals) {
  for (const char* cmd : {"", "generate", "solve", "evaluate", "plot", "compare", "montecarlo",
                          "calibrate", "import-firms", "solvers", "simulate", "replan"}) {
    const CliRun h = garst(std::string(cmd) + " --help");
    EXPECT_EQ(h.status, 0) << cmd;
    EXPECT_EQ(h.out.find("->"), std::string::npos) << cmd << "\n" << h.out;
  }
  const CliRun solve = garst("solve --help");
  EXPECT_NE(solve.out.find("Scenario JSON or GeoJSON (.geojson"), std::string::npos) << solve.out;
  EXPECT_NE(solve.out.find("{skip, visit}"), std::string::npos) << solve.out;
}

// 5e-324 m made cell numbers beyond 2^63 (UndefinedBehaviorSanitizer): now the tiniest distance
// merges exactly the detections at one place, as the definition "closer than d" says.
TEST(CliOptions, ClusterDistanceOfTheSmallestDouble) {
  const std::vector<io::PlanePoint> points = {{0, 0}, {1e-3, 0}, {0, 0}, {-5e7, 5e7}, {-5e7, 5e7}};
  const std::vector<std::size_t> expected = {0, 1, 0, 2, 2};
  EXPECT_EQ(io::cluster_detections(points, 5e-324), expected);
  EXPECT_EQ(io::cluster_detections(points, 1e-300), expected);
  const CliRun r = garst("import-firms " + kFirms + " --uav=-122,38 --cluster-distance 5e-324");
  EXPECT_EQ(r.status, 0) << r.err;
}

}  // namespace
}  // namespace garst::test
