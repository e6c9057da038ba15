// Solver "exact" with crews: the branch and bound of exact_crews.hpp; method and why the bound
// is valid in docs/exact.md#crews.
//
// The search. UAV by UAV, the *set* of fires its route names (2^n choices, the empty set
// included); once every UAV has its set, every order of every set (Π |T_i|! plans), each scored
// by evaluate_objective (crews simulated; a plan whose crews wait on each other scores below
// every plan with a schedule). Before going deeper with UAVs 0..k−1 given their sets, a lower
// bound on every plan that completes them is compared with the best plan so far, and the branch
// is cut when it cannot be strictly better.
//
// The bound. In a completion, fire j's crew is a subset of P_j = {i < k : j ∈ T_i} ∪ {k..m−1}.
// Every member i starts no earlier than e_ij = max(available_i + straight flight from its start,
// report of j) (a route only adds legs, waits and quenches before; under skip a member that does
// not go goes on from where it was, which by the triangle inequality is no nearer). Until its
// first spray at t1 ≥ t0 = min_{i∈P_j} e_ij the fire grows freely, so A(t1) ≥ A(t0); after it, the
// rate present never exceeds Φ = Σ_{i∈P_j} φq_i, so by comparison of dA/dt = c√A − φ(t) with
// φ(t) ≤ Φ the area stays above the trajectory at rate Φ from A(t0). Hence:
//  - if A(t0) ≥ A_c(Φ) (or P_j = ∅), the area never falls (c√A ≥ Φ there): j is unserved in
//    every completion and its weight is owed;
//  - else, if j is served, its quench time is at least Q(A(t0), Φ) (Q grows with the area and
//    falls with the rate).
// Every completion leaves at least the owed weight W unserved; one that leaves exactly W serves
// every other fire and so has quench time ≥ Σ of those Q; one that leaves more is worse
// lexicographically. So (W, Σ Q) is a lexicographic lower bound of the branch.
#include "exact_crews.hpp"

#include <algorithm>
#include <bit>
#include <limits>
#include <vector>

namespace garst::exact_detail {

std::int64_t crew_plan_count(int fires, int uavs) {
  constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();
  std::int64_t routes = 1, falling = 1;  // the empty route; n!/(n−k)! for k = 1..n
  for (int k = 1; k <= fires; ++k) {
    if (falling > kMax / (fires - k + 1)) return kMax;
    falling *= fires - k + 1;
    if (routes > kMax - falling) return kMax;
    routes += falling;
  }
  std::int64_t plans = 1;
  for (int i = 0; i < uavs; ++i) {
    if (plans > kMax / routes) return kMax;
    plans *= routes;
  }
  return plans;
}

namespace {

using Mask = std::uint32_t;

class Search {
 public:
  Search(const Scenario& s, const Routes& incumbent, InfeasiblePolicy policy, SolveBudget& stop)
      : s_(s),
        policy_(policy),
        stop_(stop),
        n_(s.num_fires()),
        m_(s.num_uavs()),
        sets_(m_, 0),
        plan_(m_) {
    out_.routes = incumbent;
    best_ = evaluate_objective(s, incumbent, policy);
    tabulate_bounds();
  }

  CrewSearch run() {
    out_.complete = descend(0);
    return out_;
  }

 private:
  // Per fire j and per possible crew P (a mask of UAVs): whether P can never take j, and else
  // the least quench time it could (the comment at the top).
  void tabulate_bounds() {
    const std::size_t crews = std::size_t{1} << m_;
    owed_.assign(static_cast<std::size_t>(n_) * crews, 1);
    least_q_.assign(static_cast<std::size_t>(n_) * crews, 0.0);
    for (int j = 0; j < n_; ++j) {
      const FireModel& fire = s_.fire_model(j);
      for (std::size_t P = 1; P < crews; ++P) {
        double t0 = std::numeric_limits<double>::infinity(), rate = 0;
        for (int i = 0; i < m_; ++i) {
          if (!(P >> i & 1u)) continue;
          t0 = std::min(t0,
                        std::max(s_.available(i) + s_.flight_time_from_start(i, j), s_.appears(j)));
          rate += s_.quench_rate(i);
        }
        // Owed only clearly past the critical area (a relative 1e-9 for the rounding of areas
        // the simulation reaches by another path); short of it, a quench time the closed form
        // cannot give (+inf at the edge) bounds nothing: 0.
        const double area = s_.area_at(j, t0);
        if (area >= fire.critical_area(rate) * (1 + 1e-9)) continue;
        const double q = fire.quench_time(area, rate);
        owed_[index(j, P)] = 0;
        least_q_[index(j, P)] = q < std::numeric_limits<double>::infinity() ? q : 0.0;
      }
    }
  }
  std::size_t index(int fire, std::size_t crew) const {
    return static_cast<std::size_t>(fire) * (std::size_t{1} << m_) + crew;
  }

  // The bound on every plan whose UAVs 0..k−1 name exactly sets_[0..k−1].
  Objective bound(int k) const {
    const Mask free_uavs =
        static_cast<Mask>(((std::size_t{1} << m_) - 1) & ~((std::size_t{1} << k) - 1));
    Objective b{0, 0, 0.0};
    for (int j = 0; j < n_; ++j) {
      Mask crew = free_uavs;
      for (int i = 0; i < k; ++i) crew |= static_cast<Mask>(sets_[i] >> j & 1u) << i;
      const std::size_t at = index(j, crew);
      if (owed_[at]) {
        b.unserved_weight += s_.weight(j);
        ++b.infeasible;
      } else {
        b.total_quench += least_q_[at];
      }
    }
    // Rounding: the evaluator sums the same quench times in another order.
    b.total_quench *= 1 - 1e-9;
    return b;
  }

  // Whether no plan below this branch can beat the best so far.
  bool cut(int k) {
    if ((++out_.set_nodes & 4095) == 0 && stop_.out_of_time()) stopped_ = true;
    if (stopped_) return true;
    const bool no_better = !(bound(k) < best_);
    out_.pruned += no_better;
    return no_better;
  }

  // UAV k chooses its set; false when the search was stopped.
  bool descend(int k) {
    if (k == m_) return orders(0);
    if (stopped_) return false;
    const Mask all = static_cast<Mask>((std::size_t{1} << n_) - 1);
    for (Mask T = all;; --T) {  // larger sets first: crews are found early
      sets_[k] = T;
      if (!cut(k + 1) && !descend(k + 1)) return false;
      if (stopped_) return false;
      if (T == 0) break;
    }
    sets_[k] = 0;
    return !stopped_;
  }

  // Every order of every UAV's set, from UAV k on; false when the search was stopped.
  bool orders(int k) {
    if (k == m_) return score();
    Route& route = plan_[k];
    route.clear();
    for (int j = 0; j < n_; ++j)
      if (sets_[k] >> j & 1u) route.push_back(j);
    do {  // sorted at first, so every order once
      if (!orders(k + 1)) return false;
    } while (std::next_permutation(route.begin(), route.end()));
    return true;
  }

  bool score() {
    if ((out_.plans & 255) == 0 && stop_.out_of_time()) return false;
    if (stop_.out_of_evaluations()) return false;
    stop_.count();
    ++out_.plans;
    const Objective o = evaluate_objective(s_, plan_, policy_);
    if (o < best_) {
      best_ = o;
      out_.routes = plan_;
    }
    return true;
  }

  const Scenario& s_;
  InfeasiblePolicy policy_;
  SolveBudget& stop_;
  int n_, m_;
  std::vector<Mask> sets_;
  Routes plan_;
  Objective best_;
  CrewSearch out_;
  bool stopped_ = false;  // the clock stopped the search between two plans
  std::vector<char> owed_;
  std::vector<double> least_q_;
};

}  // namespace

CrewSearch crew_optimum(const Scenario& s, const Routes& incumbent, InfeasiblePolicy policy,
                        SolveBudget& stop) {
  return Search(s, incumbent, policy, stop).run();
}

}  // namespace garst::exact_detail
