// CBBA against independent checks: hand counts of the graph and of the messages, the consensus
// invariants on many random instances, and a sequential greedy with the same (warped) bid rule
// written here from scratch as the oracle for the complete graph and for isolated UAVs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "garst/io/scenario_io.hpp"
#include "garst/io/solution_io.hpp"
#include "garst/model/generator.hpp"
#include "garst/solvers/cbba.hpp"
#include "support/run.hpp"

namespace garst::cbba_test {  // named: the unity build may batch it with test_bound.cpp
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

ScenarioSpec uavs_on_a_line(std::vector<double> xs, int fires) {
  ScenarioSpec spec;
  for (const double x : xs) spec.uavs.push_back({x, 0, {}, {}});
  for (int f = 0; f < fires; ++f) spec.fires.push_back({100.0 * f, 300, 50, {}, {}});
  return spec;
}

Scenario random_scenario(int fires, int uavs, std::uint64_t seed) {
  GeneratorOptions g;
  g.fires = fires;
  g.uavs = uavs;
  Rng rng(seed);
  return Scenario(generate_scenario(g, rng));
}

// The oracle: repeatedly give the globally best (agent, fire, position) insertion under CBBA's
// bid rule — bid c = R − extra quench time of the cheapest insertion keeping every fire of the
// path before its deadline, warped to w = min(c, the agent's previous bid), only if w > 0 —
// choosing by (w, c) highest, then lower agent, then lower fire. Only `agents` take part.
// `warped`, if given, counts the steps where the warp lowered the chosen bid (c > w).
Routes sequential_greedy(const Scenario& s, double reward, const std::vector<int>& agents,
                         int* warped = nullptr) {
  Routes paths(s.num_uavs());
  std::vector<double> last_bid(s.num_uavs(), kInf);
  std::vector<bool> taken(s.num_fires(), false);
  for (;;) {
    int best_agent = -1, best_fire = -1;
    double best_w = 0, best_c = 0;
    Route best_path;
    for (const int i : agents) {
      const double base = evaluate_route(s, i, paths[i]).total_quench;
      for (int f = 0; f < s.num_fires(); ++f) {
        if (taken[f]) continue;
        double least_extra = kInf;
        Route cheapest;
        for (std::size_t pos = 0; pos <= paths[i].size(); ++pos) {
          Route trial = paths[i];
          trial.insert(trial.begin() + static_cast<long>(pos), f);
          const RouteResult r = evaluate_route(s, i, trial);
          if (r.infeasible == 0 && r.total_quench - base < least_extra) {
            least_extra = r.total_quench - base;
            cheapest = trial;
          }
        }
        if (cheapest.empty()) continue;
        const double c = reward - least_extra, w = std::min(c, last_bid[i]);
        if (w <= 0) continue;
        if (best_agent < 0 || w > best_w || (w == best_w && c > best_c)) {
          best_agent = i, best_fire = f, best_w = w, best_c = c, best_path = cheapest;
        }
      }
    }
    if (best_agent < 0) return paths;
    if (warped && best_c > best_w) ++*warped;
    paths[best_agent] = best_path;
    last_bid[best_agent] = best_w;
    taken[best_fire] = true;
  }
}

std::vector<int> all_agents(const Scenario& s) {
  std::vector<int> a(s.num_uavs());
  for (int i = 0; i < s.num_uavs(); ++i) a[i] = i;
  return a;
}

// Component label of every agent, by flooding the neighbour lists.
std::vector<int> components(const std::vector<std::vector<int>>& g) {
  std::vector<int> label(g.size(), -1);
  int next = 0;
  for (std::size_t s = 0; s < g.size(); ++s) {
    if (label[s] >= 0) continue;
    std::vector<int> stack{static_cast<int>(s)};
    label[s] = next;
    while (!stack.empty()) {
      const int u = stack.back();
      stack.pop_back();
      for (const int v : g[u])
        if (label[v] < 0) label[v] = next, stack.push_back(v);
    }
    ++next;
  }
  return label;
}

TEST(Cbba, CommunicationGraphLinksStartsWithinTheRadius) {
  // Starts at x = 0, 100, 250: distances 100 (0–1), 150 (1–2), 250 (0–2).
  const Scenario s(uavs_on_a_line({0, 100, 250}, 1));
  EXPECT_EQ(communication_graph(s, 99.9), (std::vector<std::vector<int>>{{}, {}, {}}));
  EXPECT_EQ(communication_graph(s, 150), (std::vector<std::vector<int>>{{1}, {0, 2}, {1}}));
  EXPECT_EQ(communication_graph(s, kInf), (std::vector<std::vector<int>>{{1, 2}, {0, 2}, {0, 1}}));
}

// Choi et al. 2009, Table I, transcribed case by case. Receiver i = 0, sender k = 1, third
// agents m = 2 and n = 3; "newer(x)" means the sender's timestamp for x beats the receiver's.
TEST(Cbba, DecisionTableFollowsThePaper) {
  using A = CbbaAction;
  const int i = 0, k = 1, m = 2, n = 3, none = -1;
  const std::vector<int> old_t{0, 0, 0, 0}, new_m{0, 0, 5, 0}, new_n{0, 0, 0, 5},
      new_mn{0, 0, 5, 5};
  auto d = [&](int zk, double yk, int zi, double yi, const std::vector<int>& sk,
               const std::vector<int>& si = std::vector<int>{0, 0, 0, 0}) {
    return cbba_decide(i, k, zk, yk, zi, yi, sk, si);
  };
  // Sender says it wins itself.
  EXPECT_EQ(d(k, 5, i, 4, old_t), A::update);  // higher bid
  EXPECT_EQ(d(k, 4, i, 5, old_t), A::leave);
  EXPECT_EQ(d(k, 5, i, 5, old_t), A::leave);   // tie: receiver 0 has the lower index
  EXPECT_EQ(d(k, 1, k, 9, old_t), A::update);  // the sender's own word on its own bid
  EXPECT_EQ(d(k, 1, m, 9, new_m), A::update);  // fresher news of m
  EXPECT_EQ(d(k, 9, m, 1, old_t), A::update);  // higher than m's
  EXPECT_EQ(d(k, 1, m, 9, old_t), A::leave);
  EXPECT_EQ(d(k, 1, none, 0, old_t), A::update);
  // Sender says the receiver wins.
  EXPECT_EQ(d(i, 5, i, 5, old_t), A::leave);
  EXPECT_EQ(d(i, 5, k, 5, old_t), A::reset);
  EXPECT_EQ(d(i, 5, m, 5, new_m), A::reset);
  EXPECT_EQ(d(i, 5, m, 5, old_t), A::leave);
  EXPECT_EQ(d(i, 5, none, 0, old_t), A::leave);
  // Sender says a third agent m wins.
  EXPECT_EQ(d(m, 5, i, 4, new_m), A::update);  // fresher and higher
  EXPECT_EQ(d(m, 5, i, 4, old_t), A::leave);   // higher but not fresher
  EXPECT_EQ(d(m, 3, i, 4, new_m), A::leave);   // fresher but lower
  EXPECT_EQ(d(m, 5, k, 4, new_m), A::update);
  EXPECT_EQ(d(m, 5, k, 4, old_t), A::reset);
  EXPECT_EQ(d(m, 5, m, 4, new_m), A::update);
  EXPECT_EQ(d(m, 5, m, 4, old_t), A::leave);
  EXPECT_EQ(d(m, 1, n, 9, new_mn), A::update);  // fresher on both m and n
  EXPECT_EQ(d(m, 9, n, 1, new_m), A::update);   // fresher on m and higher than n's
  EXPECT_EQ(d(m, 1, n, 9, new_m), A::leave);
  EXPECT_EQ(d(m, 1, n, 9, new_n, {0, 0, 7, 0}), A::reset);  // fresher on n, older on m
  EXPECT_EQ(d(m, 1, n, 9, new_n), A::leave);                // fresher on n, same on m
  EXPECT_EQ(d(m, 5, none, 0, new_m), A::update);
  EXPECT_EQ(d(m, 5, none, 0, old_t), A::leave);
  // Sender knows no winner.
  EXPECT_EQ(d(none, 0, i, 5, new_mn), A::leave);
  EXPECT_EQ(d(none, 0, k, 5, old_t), A::update);
  EXPECT_EQ(d(none, 0, m, 5, new_m), A::update);
  EXPECT_EQ(d(none, 0, m, 5, old_t), A::leave);
  EXPECT_EQ(d(none, 0, none, 0, new_mn), A::leave);
}

TEST(Cbba, MessagesAreRoundsTimesDirectedEdges) {
  const Scenario s(uavs_on_a_line({0, 100, 250}, 4));
  // Complete graph on 3 agents: each sends to the 2 others, 3·2 = 6 messages per round.
  const CbbaRun complete = run_cbba(s, {});
  EXPECT_TRUE(complete.converged);
  EXPECT_EQ(complete.diameter, 1);
  EXPECT_EQ(complete.components, 1);
  EXPECT_GE(complete.rounds, 2);  // at least one round of bids and one quiet round
  EXPECT_EQ(complete.messages, 6 * complete.rounds);
  // Path 0–1–2: edges 0→1, 1→0, 1→2, 2→1, 4 messages per round; diameter 2.
  CbbaParams line;
  line.comm_radius = 150;
  const CbbaRun path = run_cbba(s, line);
  EXPECT_TRUE(path.converged);
  EXPECT_EQ(path.diameter, 2);
  EXPECT_EQ(path.messages, 4 * path.rounds);
  // Quiet rounds needed = diameter: the last change happened that many rounds before the end.
  EXPECT_EQ(path.rounds - path.last_change_round, 2);
}

// The consensus invariants on one run; `where` names the instance in failures.
void expect_conflict_free(const Scenario& s, const CbbaRun& run, const std::string& where) {
  const int m = s.num_uavs(), n = s.num_fires();
  ASSERT_TRUE(run.converged) << where;
  const std::vector<int> label = components(run.neighbours);
  for (int i = 0; i < m; ++i) {
    const CbbaAgent& a = run.agents[i];
    // Every agent's path holds exactly the fires it believes it wins, and its bundle too.
    std::set<int> wins;
    for (int f = 0; f < n; ++f)
      if (a.winner[f] == i) wins.insert(f);
    EXPECT_EQ(std::set<int>(a.path.begin(), a.path.end()), wins) << where << " agent " << i;
    EXPECT_EQ(std::set<int>(a.bundle.begin(), a.bundle.end()), wins) << where << " agent " << i;
    // Warped bids never increase along the bundle.
    for (std::size_t k = 1; k < a.bundle_bid.size(); ++k)
      EXPECT_LE(a.bundle_bid[k], a.bundle_bid[k - 1]) << where;
    // The path is feasible as planned.
    EXPECT_EQ(evaluate_route(s, i, a.path).infeasible, 0) << where;
    // Agents of one component agree on every winner and bid, hence each fire has one winner
    // there, and that winner is in the component.
    for (int k = 0; k < m; ++k) {
      if (label[k] != label[i]) continue;
      EXPECT_EQ(a.winner, run.agents[k].winner) << where << " agents " << i << ", " << k;
      EXPECT_EQ(a.winning_bid, run.agents[k].winning_bid) << where;
    }
    for (int f = 0; f < n; ++f)
      if (a.winner[f] >= 0) {
        EXPECT_EQ(label[a.winner[f]], label[i]) << where;
      }
  }
  // The routes after conflict resolution: valid, and every fire in them served in time.
  const Routes routes = cbba_routes(s, run);
  EXPECT_EQ(validate_routes(s, routes), std::nullopt) << where;
  for (int i = 0; i < m; ++i) EXPECT_EQ(evaluate_route(s, i, routes[i]).infeasible, 0) << where;
  // In one component nothing conflicts: the routes are the agents' paths.
  if (run.components == 1) {
    for (int i = 0; i < m; ++i) EXPECT_EQ(routes[i], run.agents[i].path) << where;
  }
}

TEST(Cbba, ConvergesConflictFreeOnRandomInstances) {
  const double radii[] = {kInf, 700, 400, 200};
  int instance = 0;
  for (int n = 5; n <= 30; n += 5) {
    for (int m = 2; m <= 6; m += 2) {
      for (const double radius : radii) {
        const std::uint64_t seed = 1000 + static_cast<std::uint64_t>(instance++);
        const Scenario s = random_scenario(n, m, seed);
        CbbaParams p;
        p.comm_radius = radius;
        expect_conflict_free(s, run_cbba(s, p),
                             "n=" + std::to_string(n) + " m=" + std::to_string(m) + " radius=" +
                                 std::to_string(radius) + " seed=" + std::to_string(seed));
      }
    }
  }
}

TEST(Cbba, CompleteGraphIsNoWorseThanTheSequentialGreedy) {
  int identical = 0, instances = 0;
  for (int n = 5; n <= 25; n += 5) {
    for (int m = 2; m <= 6; m += 2) {
      for (std::uint64_t seed = 1; seed <= 3; ++seed) {
        const Scenario s = random_scenario(n, m, 7000 + seed * 100 + n + m);
        const Routes cbba = cbba_routes(s, run_cbba(s, {}));
        const Routes sequential = sequential_greedy(s, CbbaParams{}.reward_value(), all_agents(s));
        const Objective oc = evaluate_objective(s, cbba), os = evaluate_objective(s, sequential);
        EXPECT_FALSE(os < oc) << "n=" << n << " m=" << m << " seed=" << seed << ": cbba ("
                              << oc.infeasible << ", " << oc.total_quench << ") sequential ("
                              << os.infeasible << ", " << os.total_quench << ")";
        identical += cbba == sequential;
        ++instances;
      }
    }
  }
  // With bids that never increase along a bundle, CBBA on a complete graph reproduces the
  // sequential greedy (Choi et al., Thm. 1); record how often that held here.
  RecordProperty("identical_to_sequential",
                 std::to_string(identical) + "/" + std::to_string(instances));
  EXPECT_EQ(identical, instances);
}

TEST(Cbba, WarpingCapsABidWhoseMarginalGainGrew) {
  // Found by searching generated scenarios: with one UAV and 8 fires (seed 30), one fire
  // becomes cheaper to add once the path has grown (it then fits between two fires), so its
  // true marginal gain exceeds the previous bid. The oracle confirms that here.
  const Scenario s = random_scenario(8, 1, 30);
  int warped = 0;
  const Routes sequential = sequential_greedy(s, CbbaParams{}.reward_value(), {0}, &warped);
  ASSERT_GT(warped, 0);
  const CbbaRun run = run_cbba(s, {});
  const std::vector<double>& bids = run.agents[0].bundle_bid;
  int capped = 0;
  for (std::size_t k = 1; k < bids.size(); ++k) {
    EXPECT_LE(bids[k], bids[k - 1]);
    capped += bids[k] == bids[k - 1];
  }
  EXPECT_EQ(capped, warped);
  EXPECT_EQ(run.agents[0].path, sequential[0]);
}

TEST(Cbba, IsolatedUavsEachPlanAloneAndConflictsGoToTheBetterClaimant) {
  const Scenario s = random_scenario(12, 3, 42);
  CbbaParams isolated;
  isolated.comm_radius = 0;  // generated starts are distinct, so no links
  const CbbaRun run = run_cbba(s, isolated);
  ASSERT_EQ(run.components, 3);
  EXPECT_EQ(run.messages, 0);
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(run.agents[i].path, sequential_greedy(s, isolated.reward_value(), {i})[i])
        << "agent " << i;
  // Alone, each UAV claims every fire it can serve in time, so conflicts are certain here.
  CbbaResolution resolution;
  const Routes routes = cbba_routes(s, run, CbbaParams{}.reward_value(), &resolution);
  EXPECT_GT(resolution.conflicts, 0);
  EXPECT_EQ(validate_routes(s, routes), std::nullopt);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(evaluate_route(s, i, routes[i]).infeasible, 0);
  // After the repair no unserved fire fits anywhere: every insertion makes some fire late.
  std::vector<bool> served(s.num_fires(), false);
  for (const Route& r : routes)
    for (const int f : r) served[f] = true;
  for (int f = 0; f < s.num_fires(); ++f) {
    if (served[f]) continue;
    for (int i = 0; i < 3; ++i)
      for (std::size_t pos = 0; pos <= routes[i].size(); ++pos) {
        Route trial = routes[i];
        trial.insert(trial.begin() + static_cast<long>(pos), f);
        EXPECT_GT(evaluate_route(s, i, trial).infeasible, 0) << "fire " << f << " fits UAV " << i;
      }
  }
}

TEST(Cbba, AConflictBetweenIsolatedUavsGoesToTheCloserOne) {
  // One fire at (0, 300); UAV 0 starts 100 m from it, UAV 1 300 m away, 200 m apart (no link
  // for radius 50). Each claims the fire alone. The fire grows, so the earlier arrival (UAV 0,
  // 5 s vs 15 s at 20 m/s) quenches a smaller fire in less time: UAV 0 keeps it.
  ScenarioSpec spec;
  spec.uavs = {{0, 200, {}, {}}, {0, 0, {}, {}}};
  spec.fires = {{0, 300, 50, {}, {}}};
  const Scenario s(spec);
  CbbaParams p;
  p.comm_radius = 50;
  const CbbaRun run = run_cbba(s, p);
  ASSERT_EQ(run.agents[0].path, (Route{0}));
  ASSERT_EQ(run.agents[1].path, (Route{0}));
  CbbaResolution resolution;
  EXPECT_EQ(cbba_routes(s, run, CbbaParams{}.reward_value(), &resolution), (Routes{{0}, {}}));
  EXPECT_EQ(resolution.conflicts, 1);
}

TEST(Cbba, SolverReportsRoundsMessagesAndConvergence) {
  const Scenario s = random_scenario(10, 4, 5);
  Rng rng(1);
  const SolveResult r = make_solver("cbba")->solve(s, rng, {});
  EXPECT_EQ(validate_routes(s, r.routes), std::nullopt);
  EXPECT_TRUE(r.report.extra.at("converged").get<bool>());
  // Complete graph on 4 agents: 4·3 = 12 messages per round.
  EXPECT_EQ(r.report.extra.at("messages").get<int>(), 12 * r.report.iterations.value());
  EXPECT_EQ(r.report.extra.at("comm_radius_m"), "inf");
}

TEST(Cbba, CliTakesTheCommunicationRadius) {
  const test::TempDir dir;
  const std::string scenario = dir.file("s.json"), solution = dir.file("s.solution.json");
  // Starts 100 m apart on a line: radius 150 gives the path graph 0–1–2 (4 directed edges).
  io::write_file_atomic(scenario, io::scenario_to_json(uavs_on_a_line({0, 100, 200}, 5)).dump());
  const std::string solve = "solve " + scenario + " --solver cbba -q -o " + solution;
  const test::CliRun run = test::garst(solve + " --comm-radius 150");
  ASSERT_EQ(run.status, 0) << run.err;
  std::ifstream in(solution);
  const nlohmann::json doc = nlohmann::json::parse(in);
  EXPECT_EQ(doc.at("info").at("diameter"), 2);
  EXPECT_EQ(doc.at("info").at("messages").get<int>(),
            4 * doc.at("info").at("iterations").get<int>());
  EXPECT_EQ(test::garst(solve + " --comm-radius -1").status, 2);
}

// A large instance must not hold a user hostage: with no time at all the solver stops before the
// first bundle is complete and still returns a valid plan, flagged as stopped by the clock.
TEST(Cbba, StopsOnTheClockWithAValidPlan) {
  const Scenario s = random_scenario(300, 10, 3);
  SolveOptions options;
  options.time_limit_s = 0;
  Rng rng(1);
  const SolveResult r = make_solver("cbba")->solve(s, rng, options);
  EXPECT_EQ(validate_routes(s, r.routes), std::nullopt);
  EXPECT_TRUE(r.report.stopped_by_time_limit);
  EXPECT_FALSE(r.report.extra.at("converged").get<bool>());
  EXPECT_EQ(r.report.iterations.value(), 1);

  const SolveResult unlimited = make_solver("cbba")->solve(s, rng, {});
  EXPECT_FALSE(unlimited.report.stopped_by_time_limit);
  EXPECT_TRUE(unlimited.report.extra.at("converged").get<bool>());
  options.time_limit_s = 1e6;  // a finite limit that is never reached is not a stop
  EXPECT_FALSE(make_solver("cbba")->solve(s, rng, options).report.stopped_by_time_limit);
}

TEST(Cbba, ReportsProgressPerAgentAndRound) {
  const Scenario s = random_scenario(10, 4, 5);
  CbbaParams params;
  params.progress_every_s = 0;  // a line after every agent's bundle
  std::vector<std::string> lines;
  SolveOptions options;
  options.progress = [&](const std::string& line) { lines.push_back(line); };
  Rng rng(1);
  const SolveResult r = CbbaSolver(params).solve(s, rng, options);
  ASSERT_EQ(lines.size(), 4u * static_cast<std::size_t>(r.report.iterations.value()));
  EXPECT_EQ(lines.front().rfind("cbba: round 1, agent 1/4, 0 messages, ", 0), 0u) << lines.front();
  EXPECT_EQ(lines.back().rfind(
                "cbba: round " + std::to_string(r.report.iterations.value()) + ", agent 4/4", 0),
            0u)
      << lines.back();
}

}  // namespace
}  // namespace garst::cbba_test
