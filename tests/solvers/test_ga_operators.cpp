// The GA's operators: properties over many seeds and sizes (rapidcheck), plus the mutation's
// target on hand-built scenarios.
#include <gtest/gtest.h>
#include <rapidcheck.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <numeric>

#include "garst/model/generator.hpp"
#include "garst/solvers/ga_operators.hpp"

namespace garst {
namespace {

bool counts_ok(const std::vector<int>& counts, int n) {
  const int floor = n >= static_cast<int>(counts.size()) ? 1 : 0;
  return std::accumulate(counts.begin(), counts.end(), 0) == n &&
         std::all_of(counts.begin(), counts.end(), [&](int k) { return k >= floor; });
}

struct Sizes {
  int n, m;
  std::uint64_t seed;
};
// n from 0..40 and m from 1..8, so n < m happens often.
Sizes draw_sizes() {
  return {*rc::gen::inRange(0, 41), *rc::gen::inRange(1, 9), *rc::gen::arbitrary<std::uint64_t>()};
}

// `child` keeps `prefix_parent`'s first `cut` genes and then lists the other fires in the order
// `rest_parent` has them.
bool is_one_point_child(const std::vector<int>& child, const std::vector<int>& prefix_parent,
                        const std::vector<int>& rest_parent, int cut) {
  if (!std::equal(prefix_parent.begin(), prefix_parent.begin() + cut, child.begin())) return false;
  std::vector<int> rest;  // rest_parent without the prefix's fires
  for (int f : rest_parent)
    if (std::find(child.begin(), child.begin() + cut, f) == child.begin() + cut) rest.push_back(f);
  return std::equal(rest.begin(), rest.end(), child.begin() + cut, child.end());
}

RC_GTEST_PROP(GaOperators, RandomChromosomeIsValid, ()) {
  const auto [n, m, seed] = draw_sizes();
  Rng rng(seed);
  RC_ASSERT(is_valid(ga::random_chromosome(n, m, rng), n, m, true));
}

RC_GTEST_PROP(GaOperators, CrossoverGivesValidOnePointChildren, ()) {
  const auto [n, m, seed] = draw_sizes();
  Rng rng(seed);
  const Chromosome a = ga::random_chromosome(n, m, rng), b = ga::random_chromosome(n, m, rng);
  const auto [first, second] = ga::crossover(a, b, rng);
  RC_ASSERT(is_valid(first, n, m, true));
  RC_ASSERT(is_valid(second, n, m, true));
  // Some cut in [1, n-1] (n itself when n < 2) explains both children at once.
  bool explained = false;
  for (int cut = n < 2 ? n : 1; cut <= (n < 2 ? n : n - 1) && !explained; ++cut)
    explained = is_one_point_child(first.order, a.order, b.order, cut) &&
                is_one_point_child(second.order, b.order, a.order, cut);
  RC_ASSERT(explained);
}

// The counts part without repair: a prefix of one parent and the suffix of the other. When that
// is already valid, repair must leave it alone, so one cut explains the child exactly.
RC_GTEST_PROP(GaOperators, CrossoverCountsAreOnePointWhenNoRepairIsNeeded, ()) {
  const auto [n, m, seed] = draw_sizes();
  Rng rng(seed);
  const Chromosome a = ga::random_chromosome(n, m, rng), b = ga::random_chromosome(n, m, rng);
  const auto [first, second] = ga::crossover(a, b, rng);
  bool some_cut_valid = false, explained = false;
  for (int cut = m < 2 ? m : 1; cut <= (m < 2 ? m : m - 1); ++cut) {
    std::vector<int> raw(a.counts.begin(), a.counts.begin() + cut);
    raw.insert(raw.end(), b.counts.begin() + cut, b.counts.end());
    if (!counts_ok(raw, n)) continue;
    some_cut_valid = true;
    explained = explained || raw == first.counts;
  }
  // If no cut needs repair, the child must be one of them (a needed repair can coincide too,
  // so only this direction is a theorem).
  bool all_cuts_valid = true;
  for (int cut = m < 2 ? m : 1; cut <= (m < 2 ? m : m - 1); ++cut) {
    std::vector<int> raw(a.counts.begin(), a.counts.begin() + cut);
    raw.insert(raw.end(), b.counts.begin() + cut, b.counts.end());
    all_cuts_valid = all_cuts_valid && counts_ok(raw, n);
  }
  RC_ASSERT(!all_cuts_valid || (some_cut_valid && explained));
}

// Repair on arbitrary counts: the result is valid, and it only moves in one direction from the
// counts raised to the floor (it adds when short, removes when over, never both), so it changes
// them by exactly |sum − n|.
RC_GTEST_PROP(GaOperators, RepairIsValidAndMinimal, ()) {
  const int m = *rc::gen::inRange(1, 9), n = *rc::gen::inRange(0, 41);
  std::vector<int> counts = *rc::gen::container<std::vector<int>>(m, rc::gen::inRange(-3, 15));
  Rng rng(*rc::gen::arbitrary<std::uint64_t>());
  const int floor = n >= m ? 1 : 0;
  std::vector<int> raised = counts;
  for (int& k : raised) k = std::max(k, floor);
  const int raised_sum = std::accumulate(raised.begin(), raised.end(), 0);
  ga::repair_counts(counts, n, rng);
  RC_ASSERT(counts_ok(counts, n));
  int up = 0, down = 0;
  for (int i = 0; i < m; ++i)
    (counts[i] > raised[i] ? up : down) += std::abs(counts[i] - raised[i]);
  RC_ASSERT(up + down == std::abs(raised_sum - n));
  RC_ASSERT(up == 0 || down == 0);
}

RC_GTEST_PROP(GaOperators, SwapMutationIsValidAndMovesTheTargetEarlier, ()) {
  const auto [n, m, seed] = draw_sizes();
  Rng rng(seed);
  const Chromosome before = ga::random_chromosome(n, m, rng);
  if (n == 0) return;
  const ga::MutationTarget target{*rc::gen::inRange(0, n), *rc::gen::inRange(0, m)};
  Chromosome after = before;
  ga::swap_mutation(after, target, rng);
  RC_ASSERT(is_valid(after, n, m, true));
  // Order: exactly two genes swapped when n >= 2, one of them the target, which moves earlier
  // unless it was first.
  std::vector<int> changed;
  for (int k = 0; k < n; ++k)
    if (after.order[k] != before.order[k]) changed.push_back(k);
  if (n >= 2) {
    RC_ASSERT(changed.size() == 2u);
    const int moved_to = static_cast<int>(
        std::find(after.order.begin(), after.order.end(), before.order[target.position]) -
        after.order.begin());
    const bool moved_earlier = target.position == 0 ? moved_to > 0 : moved_to < target.position;
    RC_ASSERT(moved_earlier);
  } else {
    RC_ASSERT(changed.empty());
  }
  // Counts: a swap of the target UAV's count with another's (the multiset is unchanged).
  std::vector<int> b = before.counts, a = after.counts;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  RC_ASSERT(a == b);
  int differ = 0;
  for (int i = 0; i < m; ++i) differ += after.counts[i] != before.counts[i] ? 1 : 0;
  RC_ASSERT(differ == 0 || (differ == 2 && after.counts[target.uav] != before.counts[target.uav]));
}

// The operators used by the GA together, on a real scenario: a mutation aimed by
// mutation_target keeps every child valid.
RC_GTEST_PROP(GaOperators, TargetedMutationOnGeneratedScenariosIsValid, ()) {
  const auto [n, m, seed] = draw_sizes();
  Rng rng(seed);
  GeneratorOptions g;
  g.fires = n;
  g.uavs = m;
  g.spread_rate = *rc::gen::element(0.07, 0.15, 0.3);
  const Scenario s(generate_scenario(g, rng));
  Chromosome c = ga::random_chromosome(n, m, rng);
  const ga::MutationTarget t = ga::mutation_target(s, c, InfeasiblePolicy::skip);
  RC_ASSERT((n == 0) == (t.position < 0));
  if (n > 0) {
    RC_ASSERT(t.position < n);
    RC_ASSERT(t.uav >= 0 && t.uav < m);
  }
  ga::swap_mutation(c, t, rng);
  RC_ASSERT(is_valid(c, n, m, true));
}

// Composition counts are uniform: with n = 4 fires and m = 2 UAVs the counts (1,3), (2,2), (3,1)
// each come up a third of the time; with n = 1 and m = 2 (idle UAVs allowed), (0,1) and (1,0)
// each half. 30000 draws: a binomial standard deviation of 0.0027 on a third, so ±0.02 is ~7σ.
TEST(GaOperators, RandomCountsAreUniformCompositions) {
  Rng rng(3);
  int first_counts[4] = {0, 0, 0, 0};
  const int draws = 30000;
  for (int i = 0; i < draws; ++i) ++first_counts[ga::random_chromosome(4, 2, rng).counts[0]];
  EXPECT_EQ(first_counts[0], 0);
  for (int k = 1; k <= 3; ++k) EXPECT_NEAR(first_counts[k] / double(draws), 1.0 / 3, 0.02) << k;
  int idle_first = 0;
  for (int i = 0; i < draws; ++i)
    idle_first += ga::random_chromosome(1, 2, rng).counts[0] == 0 ? 1 : 0;
  EXPECT_NEAR(idle_first / double(draws), 0.5, 0.02);
}

// Hand-built line scenarios. Paper constants: v = 20 m/s, φq = 20 m²/s, φs = 0.07 m/s, so
// A_c = (φq / (2·sqrt(pi)·φs))² ≈ 80.6² m² and, for a 10 m fire (sqrt(A0) ≈ 17.7),
// T_d = (80.6 − 17.7) / (sqrt(pi)·0.07) ≈ 507 s. A quench of a 10 m fire takes about 16–20 s.
ScenarioSpec line_spec(std::vector<std::pair<double, double>> uavs,
                       std::vector<std::pair<double, double>> fires) {
  ScenarioSpec spec;
  for (auto [x, y] : uavs) spec.uavs.push_back({x, y, {}, {}});
  for (auto [x, y] : fires) spec.fires.push_back({x, y, 3.14159265358979 * 100, 10.0, {}});
  return spec;
}

TEST(GaOperators, MutationTargetIsTheLatestInfeasibleTask) {
  // One UAV at 0; fires at 100 m, 15 km, 20 km on a line.
  const Scenario s(line_spec({{0, 0}}, {{100, 0}, {15000, 0}, {20000, 0}}));
  // Order [2, 0, 1]: fire 2 first, arrival 1000 s, late by ~493 s (skipped); fire 0 at 5 s,
  // feasible; fire 1 from fire 0 at ~5 + 18 + 745 = ~768 s, late by ~261 s. Target: fire 2,
  // position 0.
  const ga::MutationTarget t = ga::mutation_target(s, {{2, 0, 1}, {3}}, InfeasiblePolicy::skip);
  EXPECT_EQ(t.position, 0);
  EXPECT_EQ(t.uav, 0);
  // Order [0, 1, 2]: fire 1 late by ~261 s, fire 2 (from fire 0, as 1 was skipped) at
  // ~5 + 18 + 995 s, late by ~511 s. Target: fire 2, now at position 2.
  const ga::MutationTarget u = ga::mutation_target(s, {{0, 1, 2}, {3}}, InfeasiblePolicy::skip);
  EXPECT_EQ(u.position, 2);
}

TEST(GaOperators, MutationTargetWithoutInfeasibleTasksIsTheLeastSlack) {
  // UAV 0 at (0,0) takes fire 0 at 100 m (arrival 5 s). UAV 1 at (0,5000) takes fire 1 at 100 m
  // (arrival 5 s) and then fire 2, 200 m further (arrival ~5 + 18 + 10 s): fire 2 has the least
  // slack (all three deadlines are equal, ~507 s). It is at position 2 and belongs to UAV 1.
  const Scenario s(line_spec({{0, 0}, {0, 5000}}, {{100, 0}, {0, 5100}, {0, 5300}}));
  const ga::MutationTarget t = ga::mutation_target(s, {{0, 1, 2}, {1, 2}}, InfeasiblePolicy::skip);
  EXPECT_EQ(t.position, 2);
  EXPECT_EQ(t.uav, 1);
}

}  // namespace
}  // namespace garst
