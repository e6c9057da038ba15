// Solver options by name: each value reaches the solver it names, every other name or value is
// refused with a message that says which. The checks look at what the solver then does (the
// population size in its history, the reward its bids used), not at the table itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "garst/model/generator.hpp"
#include "garst/solvers/solver.hpp"
#include "garst/util/error.hpp"
#include "support/run.hpp"
#include "support/temp_dir.hpp"

namespace garst {
namespace {

Scenario small_scenario() {
  GeneratorOptions g;
  g.fires = 8;
  g.uavs = 2;
  Rng rng(4);
  return Scenario(generate_scenario(g, rng));
}

std::string refusal(std::string_view solver, const OptionMap& options) {
  try {
    make_solver(solver, options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SolverOptions, AValueReachesTheSolver) {
  const Scenario s = small_scenario();
  Rng rng(1);
  const SolveResult r =
      make_solver("garst", {{"population", 4}, {"generations", 3}})->solve(s, rng, {});
  ASSERT_EQ(r.history.size(), 4u);  // generation 0 and three more
  EXPECT_EQ(r.history.front().population, 4);
}

// CBBA's reward defaults to the evaluation's κ (a bid is R minus the extra quench time, so
// R = κ makes the team score −J), and an explicit reward wins over κ.
TEST(SolverOptions, CbbaRewardIsKappaUnlessGiven) {
  const Scenario s = small_scenario();
  SolveOptions options;
  options.evaluation.kappa = 1234.5;
  Rng rng(1);
  EXPECT_EQ(make_solver("cbba")->solve(s, rng, options).report.extra.at("reward_s"), 1234.5);
  EXPECT_EQ(
      make_solver("cbba", {{"reward", 99.0}})->solve(s, rng, options).report.extra.at("reward_s"),
      99.0);
  // With a reward of 0 no bid is positive, so CBBA serves nothing: the value is really used.
  const SolveResult none = make_solver("cbba", {{"reward", 0.0}})->solve(s, rng, options);
  for (const Route& route : none.routes) EXPECT_TRUE(route.empty());
}

TEST(SolverOptions, AnOptionTheSolverDoesNotTakeIsRefused) {
  EXPECT_EQ(refusal("greedy", {{"comm_radius", 5}}),
            "solver \"greedy\" has no option \"comm_radius\" (it takes crews)");
  EXPECT_EQ(refusal("random", {{"population", 5}}),
            "solver \"random\" has no option \"population\" (it takes evaluations)");
}

TEST(SolverOptions, ValuesOfTheWrongKindOrOutOfRangeAreRefused) {
  EXPECT_EQ(
      refusal("garst", {{"population", 2.5}}),
      "solver \"garst\": option \"population\" must be a whole number in [0, 1000] (got 2.5)");
  EXPECT_EQ(
      refusal("garst", {{"population", 1001}}),
      "solver \"garst\": option \"population\" must be a whole number in [0, 1000] (got 1001)");
  EXPECT_EQ(refusal("garst", {{"greedy_seed", 1}}),
            "solver \"garst\": option \"greedy_seed\" must be true or false (got 1)");
  EXPECT_EQ(refusal("garst", {{"mutation_rate", "high"}}),
            "solver \"garst\": option \"mutation_rate\" must be a number in [0, 1] (got \"high\")");
  EXPECT_NE(refusal("cbba", {{"comm_radius", -1.0}}), "");
  EXPECT_NE(refusal("garst", {{"population", 3'000'000'000LL}}), "");  // past int, not wrapped
}

// Every option of every solver accepts its own default, and the catalogue lists every solver.
TEST(SolverOptions, EveryDefaultIsAcceptedBack) {
  ASSERT_EQ(solver_catalogue().size(), solver_names().size());
  for (const SolverInfo& solver : solver_catalogue()) {
    for (const OptionInfo& o : solver.options) {
      if (o.default_value == "kappa" || o.default_value == "inf") continue;  // derived defaults
      const nlohmann::json value = nlohmann::json::parse(o.default_value);
      EXPECT_EQ(refusal(solver.name, {{o.name, value}}), "") << solver.name << "." << o.name;
      if (value.is_boolean()) continue;
      EXPECT_GE(value.get<double>(), o.min) << solver.name << "." << o.name;
      EXPECT_LE(value.get<double>(), o.max) << solver.name << "." << o.name;
    }
  }
}

TEST(SolverOptionsCli, OptionsReachTheSolverFromFlagsAndFiles) {
  const test::TempDir dir;
  ASSERT_EQ(test::garst("generate --fires 8 --uavs 2 --seed 4 -o s.json", dir).status, 0);
  ASSERT_EQ(
      test::garst(
          "solve s.json --solver garst --option population=4 --option generations=2 -q -o a.json",
          dir)
          .status,
      0);
  const auto a = nlohmann::json::parse(test::read_text(dir / "a.json"));
  EXPECT_EQ(a["history"].size(), 3u);
  EXPECT_EQ(a["history"][0]["population"], 4);

  // The file's section for the solver is used, --option wins over it, other sections wait.
  test::write_text(
      dir / "p.json",
      R"({"garst": {"population": 6, "generations": 1}, "memetic": {"population": 3}})");
  ASSERT_EQ(
      test::garst(
          "solve s.json --solver garst --options p.json --option generations=2 -q -o b.json", dir)
          .status,
      0);
  const auto b = nlohmann::json::parse(test::read_text(dir / "b.json"));
  EXPECT_EQ(b["history"].size(), 3u);
  EXPECT_EQ(b["history"][0]["population"], 6);
}

TEST(SolverOptionsCli, OptionsTheSolverDoesNotTakeExitWithTwo) {
  const test::TempDir dir;
  ASSERT_EQ(test::garst("generate --fires 8 --uavs 2 --seed 4 -o s.json", dir).status, 0);
  const test::CliRun greedy =
      test::garst("solve s.json --solver greedy --comm-radius 500 -o out.json", dir);
  EXPECT_EQ(greedy.status, 2);
  EXPECT_EQ(greedy.err,
            "error: solver \"greedy\" has no option \"comm_radius\" (it takes crews)\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "out.json"));

  test::write_text(dir / "p.json", R"({"memetc": {"population": 3}})");
  const test::CliRun typo = test::garst("solve s.json --options p.json -o out.json", dir);
  EXPECT_EQ(typo.status, 2);
  EXPECT_EQ(typo.err, "error: p.json: \"memetc\" is not a solver\n");

  const test::CliRun other =
      test::garst("solve s.json --solver memetic --option garst.population=3", dir);
  EXPECT_EQ(other.status, 2);
  EXPECT_NE(other.err.find("is for solver \"garst\""), std::string::npos) << other.err;
}

// `garst solvers --json` lists every registered solver with the options its table declares.
TEST(SolverOptionsCli, SolversCommandListsEveryOption) {
  const test::CliRun r = test::garst("solvers --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  ASSERT_EQ(doc.size(), solver_catalogue().size());
  for (const SolverInfo& solver : solver_catalogue()) {
    const auto listed = std::find_if(doc.begin(), doc.end(),
                                     [&](const auto& j) { return j["name"] == solver.name; });
    ASSERT_NE(listed, doc.end()) << solver.name;
    ASSERT_EQ((*listed)["options"].size(), solver.options.size()) << solver.name;
  }
  const auto cbba =
      std::find_if(doc.begin(), doc.end(), [](const auto& j) { return j["name"] == "cbba"; });
  EXPECT_EQ((*cbba)["options"][1]["name"], "reward");
  EXPECT_EQ((*cbba)["options"][1]["default"], "kappa");
}

}  // namespace
}  // namespace garst
