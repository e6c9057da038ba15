// Solver "cbba": the Consensus-Based Bundle Algorithm (Choi, Brunet, How, IEEE T-RO 2009),
// adapted to growing fires, with bid warping for its non-submodular scores (Johnson, Choi,
// Ponda, How, CDC 2012). The UAVs are simulated in one process and talk only through explicit
// messages over a communication graph. docs/cbba.md explains every choice.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "garst/solvers/budget.hpp"
#include "garst/solvers/solver.hpp"

namespace garst {

struct CbbaParams {
  // Two UAVs talk iff their start positions are at most this far apart (m); infinity = the
  // complete graph.
  double comm_radius = INFINITY;
  // Reward R (s) for serving a fire: an agent's score of a path is R·|path| − (total quench
  // time), so a bid is R minus the extra quench time the insertion causes. Only bids > 0 are
  // made, so R is also the largest extra quench time worth paying for one more fire. The
  // default is the evaluation's κ (SolveOptions; the bare run_cbba below takes the default κ),
  // which makes the team score −J + const.
  std::optional<double> reward;
  double reward_value(double kappa = EvaluationOptions{}.kappa) const {
    return reward.value_or(kappa);
  }
  // Round cap; 0 = automatic (2·n·max(D, 1) + 10 with D the graph's diameter; Choi et al. bound
  // the rounds of CBBA by n·D).
  int max_rounds = 0;
  double progress_every_s = 2.0;  // seconds between progress lines on stderr
};

// One agent's local knowledge (Choi et al.'s b_i, p_i, y_i, z_i, s_i).
struct CbbaAgent {
  std::vector<int> bundle;          // fires in the order they were added
  std::vector<double> bundle_bid;   // the (warped) bid made for each bundle item
  std::vector<int> path;            // the same fires in visit order
  std::vector<double> winning_bid;  // y: per fire, highest bid known (0 = none)
  std::vector<int> winner;          // z: per fire, who made it (-1 = none)
  std::vector<int> timestamp;       // s: per agent, round of the newest information from it
};

struct CbbaRun {
  std::vector<CbbaAgent> agents;
  std::vector<std::vector<int>> neighbours;  // the communication graph, sorted lists
  int components = 0;
  int diameter = 0;           // largest diameter over the components (0 for isolated UAVs)
  int rounds = 0;             // rounds executed (including the quiet rounds that confirm)
  int last_change_round = 0;  // last round in which some agent's (bundle, y, z) changed
  std::int64_t messages = 0;  // one per directed edge per round
  bool converged = false;     // stopped because no state changed for max(D, 1) rounds
};

// Neighbour lists: i and k are neighbours iff their starts are at most `radius` metres apart.
std::vector<std::vector<int>> communication_graph(const Scenario& scenario, double radius);

// The bare algorithm: rounds of bundle building and consensus until quiet or the round cap, or
// until `budget` says stop: its clock is asked between candidate fires (so a large instance
// stops on time mid-round), its evaluation limit before each round, in bundle builds (one agent
// building its bundle in one round: a round that would pass the limit is not begun), and it
// counts them. Progress lines go to `progress`, if set, every few seconds. Deterministic; uses
// no random numbers. Without a budget: no limit.
using ProgressSink = std::function<void(const std::string&)>;
CbbaRun run_cbba(const Scenario& scenario, const CbbaParams& params, SolveBudget& budget,
                 const ProgressSink& progress = {});
CbbaRun run_cbba(const Scenario& scenario, const CbbaParams& params = {});

// Routes from the agents' paths. A fire claimed by several agents (possible only between
// disconnected components, or without convergence) goes to the claimant whose keeping it gives
// the best team objective; the others drop it. Then, if there were conflicts or no convergence,
// fires left unserved are inserted greedily where they cost least (extra quench < reward).
// The greedy insertion stops when `budget`'s clock expires (none without a budget). Optionally
// reports what it did.
struct CbbaResolution {
  int conflicts = 0;  // fires claimed by more than one agent
  int inserted = 0;   // unserved fires inserted afterwards
};
Routes cbba_routes(const Scenario& scenario, const CbbaRun& run, double reward,
                   CbbaResolution* report, SolveBudget& budget);
Routes cbba_routes(const Scenario& scenario, const CbbaRun& run,
                   double reward = CbbaParams{}.reward_value(), CbbaResolution* report = nullptr);

// One rule of the consensus: what a receiver does with one fire on one message (Choi et al.
// 2009, Table I). update: copy the sender's (winner, bid); reset: no winner, bid 0; leave.
// Winners are agent indices or -1 (none); times are per-agent timestamps. Ties between equal
// bids go to the lower agent index.
enum class CbbaAction { leave, update, reset };
CbbaAction cbba_decide(int receiver, int sender, int sender_winner, double sender_bid,
                       int receiver_winner, double receiver_bid,
                       const std::vector<int>& sender_time, const std::vector<int>& receiver_time);

// report: iterations = rounds; evaluations = bundle builds (the unit of
// SolveOptions::evaluation_limit, docs/cbba.md#warm-start-and-budget); extra: the run's graph,
// convergence and conflict facts.
class CbbaSolver final : public Solver {
 public:
  using Params = CbbaParams;
  static const OptionTable<CbbaParams>& option_table();

  explicit CbbaSolver(CbbaParams params = {}) : params_(params) {}
  std::string name() const override { return "cbba"; }
  SolveResult solve(const Scenario& scenario, Rng& rng, const SolveOptions& options) const override;

 private:
  CbbaParams params_;
};

}  // namespace garst
