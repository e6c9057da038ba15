#include "garst/solvers/cbba.hpp"

#include <algorithm>
#include <limits>
#include <queue>

#include "garst/solvers/warm_start.hpp"

namespace garst {
namespace {

constexpr int kNone = -1;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Bid a beats bid b (made by agents a_id and b_id): higher value, ties to the lower agent index.
// A bid never beats "no winner" with value 0 unless it is > 0.
bool outbids(double a, int a_id, double b, int b_id) {
  return a > b || (a == b && b_id != kNone && a_id < b_id);
}

// ---- Phase 1: bundle building -------------------------------------------------------------

struct Insertion {
  double extra_quench = kInf;  // increase of the path's total quench time
  int position = -1;           // index in the path where the fire goes (-1: nowhere feasible)
};

// The cheapest place to put `fire` into `path` such that every fire of the new path still
// starts strictly before its deadline (skip policy: an infeasible fire is never planned).
// Ties go to the earlier position. Each position is simulated with the evaluator's own step,
// advance(), from the cached state after the prefix, summing quench times in route order as
// evaluate_route does, so the costs are the evaluator's to the bit. Two cuts that cannot change
// the answer: a position whose prefix is already free at or after the fire's deadline is hopeless,
// and so is every later one (free times only grow along a path); and a suffix is abandoned once
// its extra quench time reaches the best found, since quench times are never negative.
Insertion best_insertion(const Scenario& s, int uav, const std::vector<int>& path,
                         double path_quench, int fire) {
  Insertion best;
  RouteState prefix = route_start(s, uav);  // the UAV after path[0, pos)
  RouteResult prefix_total;                 // and the totals of path[0, pos)
  for (std::size_t pos = 0; pos <= path.size(); ++pos) {
    if (!(prefix.free < s.deadline(uav, fire))) break;
    RouteState state = prefix;
    const TaskStep inserted = advance(s, uav, state, fire, InfeasiblePolicy::skip);
    if (inserted.feasible) {
      RouteResult total = prefix_total;
      total.add(inserted, state, s.weight(fire));
      for (std::size_t k = pos; k < path.size() && total.infeasible == 0 &&
                                total.total_quench - path_quench < best.extra_quench;
           ++k)
        total.add(advance(s, uav, state, path[k], InfeasiblePolicy::skip), state,
                  s.weight(path[k]));
      const double extra = total.total_quench - path_quench;
      if (total.infeasible == 0 && extra < best.extra_quench) best = {extra, static_cast<int>(pos)};
    }
    if (pos == path.size()) break;
    const TaskStep kept = advance(s, uav, prefix, path[pos], InfeasiblePolicy::skip);
    if (!kept.feasible) break;  // the path itself fails here, so every insertion fails too
    prefix_total.add(kept, prefix, s.weight(path[pos]));
  }
  return best;
}

// Adds fires to agent `id`'s bundle until it can outbid no one (Choi et al., Alg. 3).
// Bid warping (Johnson et al. 2012): the true marginal score c of a fire can exceed the bids
// already in the bundle, because inserting a fire between two others may cost less quench time
// than flying to it first. CBBA's convergence needs bids that do not increase along a bundle,
// so the bid made is w = min(c, last bid in the bundle). The agent can bid on fires where w
// beats the winning bid it knows and, among them, takes the one with the highest c (equivalent
// to the highest (w, c) pair); ties go to the lower fire index.
// Returns false when the clock expired before the bundle was complete.
bool build_bundle(const Scenario& s, int id, double reward, CbbaAgent& a, SolveBudget& budget) {
  const int n = s.num_fires();
  std::vector<char> in_path(n, 0);
  for (const int f : a.path) in_path[f] = 1;
  for (;;) {
    const double path_quench = evaluate_route(s, id, a.path).total_quench;
    const double cap = a.bundle_bid.empty() ? kInf : a.bundle_bid.back();
    int best_fire = kNone;
    double best_w = 0, best_c = 0;
    int best_pos = -1;
    for (int f = 0; f < n; ++f) {
      if (in_path[f]) continue;
      if (f % 64 == 0 && budget.out_of_time()) return false;
      const Insertion ins = best_insertion(s, id, a.path, path_quench, f);
      if (ins.position < 0) continue;
      const double c = reward - ins.extra_quench;
      const double w = std::min(c, cap);
      if (!outbids(w, id, a.winning_bid[f], a.winner[f])) continue;
      if (best_fire == kNone || w > best_w || (w == best_w && c > best_c)) {
        best_fire = f;
        best_w = w;
        best_c = c;
        best_pos = ins.position;
      }
    }
    if (best_fire == kNone) return true;
    a.bundle.push_back(best_fire);
    a.bundle_bid.push_back(best_w);
    a.path.insert(a.path.begin() + best_pos, best_fire);
    a.winning_bid[best_fire] = best_w;
    a.winner[best_fire] = id;
    in_path[best_fire] = 1;
  }
}

// ---- Phase 2: consensus ---------------------------------------------------------------------

}  // namespace

// Choi et al. 2009, Table I: what receiver i does with fire j on a message from sender k.
// zk, yk: the sender's winner and bid for j; zi, yi: the receiver's. sk, si: the timestamps.
CbbaAction cbba_decide(int i, int k, int zk, double yk, int zi, double yi,
                       const std::vector<int>& sk, const std::vector<int>& si) {
  auto newer = [&](int m) { return sk[m] > si[m]; };
  if (zk == k) {
    if (zi == i) return outbids(yk, k, yi, i) ? CbbaAction::update : CbbaAction::leave;
    if (zi == k || zi == kNone) return CbbaAction::update;
    return newer(zi) || outbids(yk, k, yi, zi) ? CbbaAction::update : CbbaAction::leave;
  }
  if (zk == i) {
    if (zi == i || zi == kNone) return CbbaAction::leave;
    if (zi == k) return CbbaAction::reset;
    return newer(zi) ? CbbaAction::reset : CbbaAction::leave;
  }
  if (zk != kNone) {  // zk = m, a third agent
    const int m = zk;
    if (zi == i) return newer(m) && outbids(yk, m, yi, i) ? CbbaAction::update : CbbaAction::leave;
    if (zi == k) return newer(m) ? CbbaAction::update : CbbaAction::reset;
    if (zi == m || zi == kNone) return newer(m) ? CbbaAction::update : CbbaAction::leave;
    // zi = n, a fourth agent
    if (newer(m) && newer(zi)) return CbbaAction::update;
    if (newer(m) && outbids(yk, m, yi, zi)) return CbbaAction::update;
    if (newer(zi) && si[m] > sk[m]) return CbbaAction::reset;
    return CbbaAction::leave;
  }
  // The sender knows no winner.
  if (zi == i || zi == kNone) return CbbaAction::leave;
  if (zi == k) return CbbaAction::update;
  return newer(zi) ? CbbaAction::update : CbbaAction::leave;
}

namespace {

// Receiver `id` processes its inbox: the senders' states as they were at the start of the round
// (`sent`, so the outcome does not depend on the order in which agents are processed), in
// increasing sender index. Its own timestamps are also those of the start of the round.
void receive(int id, int round, const std::vector<int>& inbox, const std::vector<CbbaAgent>& sent,
             CbbaAgent& a) {
  const std::vector<int>& si = sent[id].timestamp;
  const int n = static_cast<int>(a.winner.size());
  for (const int k : inbox) {
    const CbbaAgent& msg = sent[k];
    for (int j = 0; j < n; ++j) {
      switch (cbba_decide(id, k, msg.winner[j], msg.winning_bid[j], a.winner[j], a.winning_bid[j],
                          msg.timestamp, si)) {
        case CbbaAction::update:
          a.winner[j] = msg.winner[j];
          a.winning_bid[j] = msg.winning_bid[j];
          break;
        case CbbaAction::reset:
          a.winner[j] = kNone;
          a.winning_bid[j] = 0;
          break;
        case CbbaAction::leave: break;
      }
    }
  }
  // s_ik = now for neighbours; relayed information for everyone else.
  for (const int k : inbox)
    for (std::size_t m = 0; m < a.timestamp.size(); ++m)
      a.timestamp[m] = std::max(a.timestamp[m], sent[k].timestamp[m]);
  for (const int k : inbox) a.timestamp[k] = round;
  a.timestamp[id] = round;
}

// After an outbid item, every later bundle item was bid for on a wrong path: release them all.
// The later items this agent still believes it wins are reset (y = 0, no winner); what it has
// learned about items someone else now wins is kept.
void release_after_outbid(int id, CbbaAgent& a) {
  std::size_t lost = 0;
  while (lost < a.bundle.size() && a.winner[a.bundle[lost]] == id) ++lost;
  if (lost == a.bundle.size()) return;
  for (std::size_t k = lost + 1; k < a.bundle.size(); ++k) {
    const int f = a.bundle[k];
    if (a.winner[f] == id) {
      a.winner[f] = kNone;
      a.winning_bid[f] = 0;
    }
  }
  const std::vector<int> dropped(a.bundle.begin() + static_cast<std::ptrdiff_t>(lost),
                                 a.bundle.end());
  a.bundle.resize(lost);
  a.bundle_bid.resize(lost);
  std::erase_if(
      a.path, [&](int f) { return std::find(dropped.begin(), dropped.end(), f) != dropped.end(); });
}

bool same_state(const CbbaAgent& a, const CbbaAgent& b) {
  return a.bundle == b.bundle && a.winner == b.winner && a.winning_bid == b.winning_bid;
}

// ---- The graph --------------------------------------------------------------------------

// Number of components and largest eccentricity within them, by BFS from every node.
std::pair<int, int> components_and_diameter(const std::vector<std::vector<int>>& g) {
  const int m = static_cast<int>(g.size());
  std::vector<int> component(m, -1);
  int components = 0, diameter = 0;
  for (int src = 0; src < m; ++src) {
    std::vector<int> dist(m, -1);
    std::queue<int> q;
    dist[src] = 0;
    q.push(src);
    while (!q.empty()) {
      const int u = q.front();
      q.pop();
      diameter = std::max(diameter, dist[u]);
      for (const int v : g[u])
        if (dist[v] < 0) {
          dist[v] = dist[u] + 1;
          q.push(v);
        }
    }
    if (component[src] < 0) {
      for (int v = 0; v < m; ++v)
        if (dist[v] >= 0) component[v] = components;
      ++components;
    }
  }
  return {components, diameter};
}

}  // namespace

std::vector<std::vector<int>> communication_graph(const Scenario& s, double radius) {
  const auto& uavs = s.spec().uavs;
  const int m = s.num_uavs();
  std::vector<std::vector<int>> g(m);
  for (int i = 0; i < m; ++i)
    for (int k = 0; k < m; ++k)
      if (i != k && std::hypot(uavs[i].x - uavs[k].x, uavs[i].y - uavs[k].y) <= radius)
        g[i].push_back(k);
  return g;
}

CbbaRun run_cbba(const Scenario& s, const CbbaParams& params, SolveBudget& budget,
                 const ProgressSink& progress) {
  const int m = s.num_uavs(), n = s.num_fires();
  CbbaRun run;
  run.neighbours = communication_graph(s, params.comm_radius);
  std::tie(run.components, run.diameter) = components_and_diameter(run.neighbours);
  std::int64_t directed_edges = 0;
  for (const auto& nb : run.neighbours) directed_edges += static_cast<std::int64_t>(nb.size());

  CbbaAgent blank;
  blank.winning_bid.assign(n, 0.0);
  blank.winner.assign(n, kNone);
  blank.timestamp.assign(m, 0);
  run.agents.assign(m, blank);

  const int quiet_needed = std::max(run.diameter, 1);
  const int cap = params.max_rounds > 0 ? params.max_rounds : 2 * n * quiet_needed + 10;
  int quiet = 0;
  while (run.rounds < cap) {
    if (budget.out_of_evaluations(m)) break;  // the round would pass the evaluation limit
    const int round = ++run.rounds;
    budget.count(m);
    const std::vector<CbbaAgent> before = run.agents;
    for (int i = 0; i < m; ++i) {
      // Out of time mid-round: the bundles stand as they are, unreconciled; cbba_routes settles
      // the conflicts that leaves.
      if (!build_bundle(s, i, params.reward_value(), run.agents[i], budget)) return run;
      if (progress && budget.clock().report_due(params.progress_every_s))
        progress("cbba: round " + std::to_string(round) + ", agent " + std::to_string(i + 1) + "/" +
                 std::to_string(m) + ", " + std::to_string(run.messages) + " messages, " +
                 std::to_string(static_cast<int>(budget.clock().elapsed_s())) + " s");
    }
    const std::vector<CbbaAgent> sent = run.agents;  // every agent sends, then all receive
    run.messages += directed_edges;
    for (int i = 0; i < m; ++i) {
      // A large complete graph makes this m²·n work; stop on time here too.
      if (budget.out_of_time()) return run;
      receive(i, round, run.neighbours[i], sent, run.agents[i]);
      release_after_outbid(i, run.agents[i]);
    }
    bool changed = false;
    for (int i = 0; i < m && !changed; ++i) changed = !same_state(before[i], run.agents[i]);
    if (changed) {
      run.last_change_round = round;
      quiet = 0;
    } else if (++quiet >= quiet_needed) {
      run.converged = true;
      break;
    }
    if (budget.out_of_time()) break;
  }
  return run;
}

CbbaRun run_cbba(const Scenario& s, const CbbaParams& params) {
  SolveBudget unlimited{SolveOptions{}};
  return run_cbba(s, params, unlimited);
}

namespace {

// After conflicts between components are resolved, the losers have spare time and some fires
// may be claimed by no one. Repeatedly insert the unserved fire whose cheapest feasible
// insertion over all routes costs least (extra quench < R, the bid threshold). Returns the
// number of fires inserted. With one converged component there is nothing to insert: any such
// fire would have drawn a positive bid.
int insert_unserved(const Scenario& s, double reward, Routes& routes, SolveBudget& budget) {
  const int m = s.num_uavs(), n = s.num_fires();
  std::vector<char> served(n, 0);
  for (const Route& r : routes)
    for (const int f : r) served[f] = 1;
  int inserted = 0;
  for (;;) {
    int best_uav = kNone, best_fire = kNone;
    Insertion best;
    for (int i = 0; i < m; ++i) {
      if (budget.out_of_time()) return inserted;
      const double base = evaluate_route(s, i, routes[i]).total_quench;
      for (int f = 0; f < n; ++f) {
        if (served[f]) continue;
        const Insertion ins = best_insertion(s, i, routes[i], base, f);
        if (ins.position >= 0 && ins.extra_quench < reward &&
            ins.extra_quench < best.extra_quench) {
          best = ins;
          best_uav = i;
          best_fire = f;
        }
      }
    }
    if (best_uav == kNone) return inserted;
    routes[best_uav].insert(routes[best_uav].begin() + best.position, best_fire);
    served[best_fire] = 1;
    ++inserted;
  }
}

}  // namespace

Routes cbba_routes(const Scenario& s, const CbbaRun& run, double reward, CbbaResolution* report,
                   SolveBudget& budget) {
  const int m = s.num_uavs(), n = s.num_fires();
  Routes routes(m);
  std::vector<std::vector<int>> claimants(n);
  for (int i = 0; i < m; ++i) {
    routes[i] = run.agents[i].path;
    for (const int f : routes[i]) claimants[f].push_back(i);
  }
  CbbaResolution done;
  for (int f = 0; f < n; ++f) {
    const std::vector<int>& claim = claimants[f];
    if (claim.size() < 2) continue;
    ++done.conflicts;
    // Try each claimant as the keeper; removing a fire from a route only lets the later fires
    // start earlier (triangle inequality, quench times ≥ 0), so every variant stays feasible.
    // Only the claimants' routes differ between the variants, so only they are scored.
    std::vector<RouteResult> with, without;
    std::vector<Route> shorter;
    for (const int i : claim) {
      shorter.push_back(routes[i]);
      std::erase(shorter.back(), f);
      with.push_back(evaluate_route(s, i, routes[i]));
      without.push_back(evaluate_route(s, i, shorter.back()));
    }
    // Every variant assigns the same fires, so the claimants' routes alone rank the variants.
    std::size_t keeper = 0;
    Objective best_objective;
    for (std::size_t k = 0; k < claim.size(); ++k) {
      PlanTotal total(s);
      for (std::size_t i = 0; i < claim.size(); ++i)
        total.add(i == k ? with[i] : without[i], i == k ? routes[claim[i]] : shorter[i]);
      const Objective o = total.objective();
      if (k == 0 || o < best_objective) {
        keeper = k;
        best_objective = o;
      }
    }
    for (std::size_t i = 0; i < claim.size(); ++i)
      if (i != keeper) std::erase(routes[claim[i]], f);
  }
  // Rounding could in principle make a fire start a hair late after a removal; never plan one.
  const Evaluation e = evaluate(s, routes);
  for (const Task& t : e.schedule)
    if (!t.feasible) std::erase(routes[t.uav], t.fire);
  if (done.conflicts > 0 || !run.converged)
    done.inserted = insert_unserved(s, reward, routes, budget);
  if (report) *report = done;
  return routes;
}

Routes cbba_routes(const Scenario& s, const CbbaRun& run, double reward, CbbaResolution* report) {
  SolveBudget unlimited{SolveOptions{}};
  return cbba_routes(s, run, reward, report, unlimited);
}

SolveResult CbbaSolver::solve(const Scenario& scenario, Rng&, const SolveOptions& options) const {
  SolveBudget budget(options);
  CbbaParams params = params_;
  params.reward = params_.reward_value(options.evaluation.kappa);
  const CbbaRun run = run_cbba(scenario, params, budget, options.progress);
  SolveResult result;
  CbbaResolution resolution;
  result.routes = cbba_routes(scenario, run, *params.reward, &resolution, budget);
  // CBBA builds its bundles from scratch and has no place for a plan: the warm start is only
  // the floor of the result (docs/cbba.md#warm-start-and-budget).
  keep_initial_if_better(scenario, options, result);
  result.report.iterations = run.rounds;
  result.report.evaluations = budget.evaluations();
  budget.record(result.report);
  result.report.extra = {{"last_change_round", run.last_change_round},
                         {"messages", run.messages},
                         {"converged", run.converged},
                         {"components", run.components},
                         {"diameter", run.diameter},
                         {"conflicts_resolved", resolution.conflicts},
                         {"fires_inserted_after_resolution", resolution.inserted},
                         {"comm_radius_m", std::isfinite(params_.comm_radius)
                                               ? nlohmann::json(params_.comm_radius)
                                               : nlohmann::json("inf")},
                         {"reward_s", *params.reward}};
  return result;
}

const OptionTable<CbbaParams>& CbbaSolver::option_table() {
  using P = CbbaParams;
  static const auto table =
      OptionTable<P>()
          .add("comm_radius", &P::comm_radius, 0, 1e9,  // coordinates are within ±1e8 m
               "UAVs whose starts are at most this far apart (m) talk; default: all")
          .add("reward", &P::reward, 0, 1e12,
               "R (s): reward for serving a fire; a bid is R minus the "
               "extra quench time",
               "kappa")
          .add("max_rounds", &P::max_rounds, 0, 1e9,
               "round cap; 0 = automatic (2·n·max(D, 1) + 10)");
  return table;
}

}  // namespace garst
