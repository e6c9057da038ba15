// The route bound. Method, proof and measured gaps: docs/bound.md#the-route-bound.
//
// The master is the set-packing LP of exact's integer program (docs/exact.md#method, step 2),
// over routes instead of sets: a row per fire (≤ 1), a row per UAV (≤ 1), and the served-priority
// row Σ w(route) x ≥ W (W: what the certified plan serves). A column is a route of one UAV,
// every task started before its deadline; its cost is the route's total quench time. CLP solves
// the restricted master; heuristic rounds (a capped search) add columns, and an exact round
// prices every UAV exactly over its ng-routes (below) and gives the Lagrangian bound, valid for
// any duals y clamped to their signs (y ≤ 0 on the ≤ rows, y ≥ 0 on the priority row): for any
// plan x of single-UAV routes,
//   Σ c x = Σ rc x + y·(A x) ≥ Σ_i min(0, least rc of UAV i) + y·b,
// as each UAV takes at most one route, A x ≤ 1 on the ≤ rows and ≥ W on the priority row. The
// least rc may be taken over any superset of the real routes (a relaxed pricing), and any lower
// bound on it will do: both only lower the bound.
//
// Pricing (one UAV, duals given): the least rc = Σ_route (Q − p_j) − y_i, p_j = y_j + y_W·w_j, is
// found by a label search. A label is a partial route: its last fire, when the UAV is free
// there, its rc so far, and its ng-memory (the fires of the route that are in the last fire's
// neighbourhood N_j and were not forgotten since: an ng-route may visit a fire again only after
// leaving its neighbourhood; with every N_j = all fires, ng-routes are the elementary routes).
// Dominance, at the same last fire: free ≤, rc ≤ and memory ⊆. Safe by the monotonicity proof
// at the top of exact.cpp: for any continuation the dominating label starts every later task no
// later, so with no larger quench and no missed deadline; the prizes p are the same, and its
// memory forbids no fire the other's allows. Two more prunings keep only routes that can be
// least: a fire whose task costs Q ≥ p where the route reaches it is never extended to (dropping
// it from a route keeps the route valid, makes the later tasks no later, so no dearer, and does
// not raise the rc); and a fire with Q ≥ p at its earliest possible start (the straight flight)
// is not a candidate at all. A search past its label limit is replaced by the weaker
// Σ_candidates (Q at the straight flight − p) − y_i (each fire at most once in an elementary
// route, at no less than its least quench time), still a lower bound.
#include "garst/solvers/route_bound.hpp"

#ifdef GARST_HAVE_CBC
#include <algorithm>
#include <bit>
#include <cmath>
#include <queue>
#include <set>
#include <utility>
#include <vector>

#include "ClpSimplex.hpp"
#include "garst/util/stopwatch.hpp"
#endif

namespace garst {

#ifndef GARST_HAVE_CBC

bool route_bound_available() { return false; }

RouteBound route_lower_bound(const Scenario&, const Routes&, std::int64_t,
                             const RouteBoundLimits&) {
  return {};
}

RouteBound route_count_bound(const Scenario&, const Routes&, int, const RouteBoundLimits&) {
  return {};
}

#else

bool route_bound_available() { return true; }

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPricingTolerance = 1e-9;  // a column enters when its rc is below −this (units)
constexpr double kArtificialCost = 1e6;     // per unit of the priority row left uncovered
constexpr std::size_t kColumnsPerUav = 8;   // entering columns per UAV and round
// The heuristic pricings, light and wide: from each label only the nearest candidates, and a
// capped search. Level kExact is the exact pricing.
constexpr int kExact = 2;
constexpr int kHeuristicNeighbours[kExact] = {8, 16};
constexpr std::int64_t kHeuristicLabels[kExact] = {20'000, 200'000};
// The Lagrangian bound is summed in double over n + m + 1 terms: it is lowered by this relative
// margin (of the sum of the absolute values of the terms) so that rounding never lifts it.
constexpr double kRoundingMargin = 1e-9;

struct Column {
  int uav = 0;
  std::vector<int> fires;  // visit order; an ng-route may repeat a fire
  double cost = 0;         // Σ quench, s
  double weight = 0;       // Σ priority over the visits
};

struct Label {
  double free = 0;  // when the UAV is free at `fire`
  double rc = 0;    // Σ (Q/unit − p) so far
  double cost = 0;  // Σ Q, s
  std::uint32_t memory = 0;
  int fire = 0;
  int parent = -1;
  bool dead = false;
};

class RouteMaster {
 public:
  // `count`: the count stage (objective −Σ visits, no priority row; docs/bound.md); else the
  // cost stage with the priority row ≥ `target`. The generation stops once its bound reaches
  // `enough` (nothing to gain past it).
  RouteMaster(const Scenario& s, const RouteBoundLimits& limits, double target, double unit,
              bool count, double enough)
      : s_(s),
        limits_(limits),
        n_(s.num_fires()),
        m_(s.num_uavs()),
        target_(target),
        unit_(unit),
        count_(count),
        enough_(enough),
        clock_(limits.time_limit_s, limits.interrupt) {
    weight_.resize(n_);
    for (int j = 0; j < n_; ++j) weight_[j] = count ? 1.0 : weight_as_priority(s.weight(j));
    build_neighbourhoods();
  }

  RouteBound run(const Routes& routes) {
    RouteBound out;
    out.served_weight = target_;
    ClpSimplex lp;
    lp.setLogLevel(0);
    lp.resize(n_ + m_ + 1, 0);
    for (int r = 0; r < n_ + m_; ++r) {
      lp.setRowLower(r, -COIN_DBL_MAX);
      lp.setRowUpper(r, 1.0);
    }
    lp.setRowLower(n_ + m_, count_ ? -COIN_DBL_MAX : target_);
    lp.setRowUpper(n_ + m_, COIN_DBL_MAX);
    {  // the artificial column keeps the priority row satisfiable
      int row = n_ + m_;
      double zero = 0, upper = COIN_DBL_MAX, cost = kArtificialCost,
             element = std::max(1.0, target_);
      CoinBigIndex starts[2] = {0, 1};
      lp.addColumns(1, &zero, &upper, &cost, starts, &row, &element);
    }
    std::vector<Column> first = plan_columns(routes);
    for (const Column& c : first) in_master_.insert({c.uav, c.fires});
    add_columns(lp, first);
    double best = -kInf;
    // Rounds price heuristically (a capped search near each fire: columns, no bound) until that
    // finds no column, then with a wider search, then exactly: an exact round gives the bound,
    // and its columns, if any, continue the generation from the lightest search again. Past half
    // the clock without an exact round, the next one is exact.
    int level = 0;
    for (;;) {
      if (out.rounds >= limits_.max_rounds) {
        out.stopped_by = "rounds";
        break;
      }
      lp.primal();
      if (lp.status() != 0) break;  // no bound from this round on; keep the best so far
      ++out.rounds;
      if (!out.available && clock_.elapsed_s() > 0.5 * limits_.time_limit_s) level = kExact;
      const bool exact = level == kExact;
      const double* y = lp.dualRowSolution();
      std::vector<double> prize(n_);
      const double yw = count_ ? 0.0 : std::max(0.0, y[n_ + m_]);
      double bound = yw * target_, magnitude = std::abs(bound);
      for (int j = 0; j < n_; ++j) {
        const double yj = std::min(0.0, y[j]);
        bound += yj;
        magnitude += -yj;
        prize[j] = count_ ? 1 + yj : yj + yw * weight_[j];
      }
      std::vector<Column> entering;
      bool complete = true;
      for (int i = 0; i < m_ && complete; ++i) {
        const double yi = std::min(0.0, y[n_ + i]);
        bound += yi;
        magnitude += -yi;
        const double least = std::min(0.0, price(i, prize, yi, level, entering, complete));
        bound += least;
        magnitude += -least;
      }
      if (!complete) {
        out.stopped_by = clock_.expired() ? "time" : "labels";
        break;
      }
      if (exact) {
        bound -= kRoundingMargin * magnitude;
        if (bound > best) best = bound;
        out.available = true;
        ++out.exact_rounds;
      }
      // Columns already in the master do not enter again (the clamped duals may price one out
      // that the LP's own duals do not).
      std::size_t fresh = 0;
      for (std::size_t k = 0; k < entering.size(); ++k)
        if (in_master_.insert({entering[k].uav, entering[k].fires}).second) {
          if (fresh != k) entering[fresh] = std::move(entering[k]);
          ++fresh;
        }
      entering.resize(fresh);
      if (entering.empty()) {
        if (exact) {
          out.converged = true;
          break;
        }
        ++level;
        continue;
      }
      level = 0;
      if (best >= enough_) break;
      if (clock_.expired()) {
        out.stopped_by = "time";
        break;
      }
      add_columns(lp, entering);
    }
    out.labels = labels_total_;
    if (count_) {
      // Σ visits ≤ −bound: no plan serves more fires than its floor (a slack of 10⁻⁶ for
      // rounding only weakens it).
      if (out.available) out.served_at_most = static_cast<int>(std::floor(-best + 1e-6));
    } else {
      out.quench_at_least = out.available ? std::max(0.0, best * unit_) : 0.0;
    }
    return out;
  }

 private:
  // N_j: fire j first, then its ng_size − 1 nearest fires.
  void build_neighbourhoods() {
    const int wanted = limits_.ng_size > 0 ? limits_.ng_size : n_ <= 50 ? 8 : 4;
    const int size = std::clamp(wanted, 1, std::min(32, std::max(1, n_)));
    neighbours_.assign(n_, {});
    std::vector<int> order(n_);
    for (int j = 0; j < n_; ++j) {
      for (int k = 0; k < n_; ++k) order[k] = k;
      std::swap(order[0], order[j]);
      std::partial_sort(order.begin() + 1, order.begin() + size, order.end(),
                        [&](int a, int b) { return s_.distance(j, a) < s_.distance(j, b); });
      neighbours_[j].assign(order.begin(), order.begin() + size);
    }
    by_distance_.assign(n_, {});
    for (int j = 0; j < n_; ++j) {
      std::vector<int>& list = by_distance_[j];
      for (int k = 0; k < n_; ++k)
        if (k != j) list.push_back(k);
      std::sort(list.begin(), list.end(), [&](int a, int b) {
        return s_.distance(j, a) < s_.distance(j, b) ||
               (s_.distance(j, a) == s_.distance(j, b) && a < b);
      });
    }
  }

  // The least arrival at `fire` from which a task of `uav` there is of no use: late, or its
  // quench costs at least the prize. `useful_at` is an arrival known to be of use.
  double useless_arrival(int uav, int fire, double useful_at, double prize) const {
    const auto of_use = [&](double a) {
      const TaskStep t = task_on_arrival(s_, uav, fire, a);
      return t.feasible && quench_term(t.quench) - prize < 0;
    };
    // From the deadline on no start is feasible (start ≥ arrival).
    double lo = useful_at, hi = std::max(lo, s_.deadline(uav, fire));
    for (int k = 0; k < 60 && lo < hi; ++k) {
      const double mid = lo + 0.5 * (hi - lo);
      if (mid <= lo || mid >= hi) break;
      (of_use(mid) ? lo : hi) = mid;
    }
    return hi;
  }

  // A task's part of the objective: its quench time in units, or nothing when counting.
  double quench_term(double quench) const { return count_ ? 0.0 : quench / unit_; }

  int position(int of, int fire) const {
    const std::vector<int>& nb = neighbours_[of];
    for (std::size_t b = 0; b < nb.size(); ++b)
      if (nb[b] == fire) return static_cast<int>(b);
    return -1;
  }

  // The plan's routes, each cut to the tasks it serves under the skip policy: real routes.
  std::vector<Column> plan_columns(const Routes& routes) const {
    std::vector<Column> out;
    for (int i = 0; i < m_ && i < static_cast<int>(routes.size()); ++i) {
      Column c{i, {}, 0, 0};
      RouteState state = route_start(s_, i);
      for (const int fire : routes[i]) {
        const TaskStep t = advance(s_, i, state, fire, InfeasiblePolicy::skip);
        if (!t.feasible) continue;
        c.fires.push_back(fire);
        c.cost += t.quench;
        c.weight += weight_[fire];
      }
      if (!c.fires.empty()) out.push_back(std::move(c));
    }
    return out;
  }

  void add_columns(ClpSimplex& lp, const std::vector<Column>& cols) const {
    if (cols.empty()) return;
    std::vector<double> lower(cols.size(), 0.0), upper(cols.size(), 1.0), obj, element;
    std::vector<CoinBigIndex> starts{0};
    std::vector<int> index;
    for (const Column& c : cols) {
      obj.push_back(count_ ? -c.weight : c.cost / unit_);
      std::vector<int> fires = c.fires;
      std::sort(fires.begin(), fires.end());
      for (std::size_t k = 0; k < fires.size();) {
        std::size_t e = k;
        while (e < fires.size() && fires[e] == fires[k]) ++e;
        index.push_back(fires[k]);
        element.push_back(static_cast<double>(e - k));
        k = e;
      }
      index.push_back(n_ + c.uav);
      element.push_back(1.0);
      index.push_back(n_ + m_);
      element.push_back(c.weight);
      starts.push_back(static_cast<CoinBigIndex>(index.size()));
    }
    lp.addColumns(static_cast<int>(cols.size()), lower.data(), upper.data(), obj.data(),
                  starts.data(), index.data(), element.data());
  }

  // The least rc of UAV `uav`'s ng-routes (or a lower bound on that of its elementary routes
  // when the search passes its limit); appends its most negative routes to `entering`.
  // `complete` becomes false when the clock or the total label limit stopped the search.
  double price(int uav, const std::vector<double>& prize, double y_uav, int level,
               std::vector<Column>& entering, bool& complete) {
    const RouteState begin = route_start(s_, uav);
    std::vector<Label> labels;
    // Per last fire, the labels still alive there, kept beside their values so that the
    // dominance scan reads one array.
    struct Entry {
      double free, rc;
      std::uint32_t memory;
      int label;
    };
    std::vector<std::vector<Entry> > bucket(n_);
    std::vector<int> candidates;
    double fallback = -y_uav;  // Σ over candidates of their best (Q − p), minus y_uav
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<> > queue;
    auto insert = [&](const Label& l) {
      std::vector<Entry>& b = bucket[l.fire];
      for (const Entry& o : b)
        if (o.free <= l.free && o.rc <= l.rc && (o.memory & ~l.memory) == 0) return;
      std::size_t kept = 0;
      for (const Entry& o : b) {
        if (l.free <= o.free && l.rc <= o.rc && (l.memory & ~o.memory) == 0)
          labels[o.label].dead = true;
        else
          b[kept++] = o;
      }
      b.resize(kept);
      const int index = static_cast<int>(labels.size());
      b.push_back({l.free, l.rc, l.memory, index});
      queue.emplace(l.free, index);
      labels.push_back(l);
    };
    // useful[k]: an arrival at k from this time on is of no use (late, or Q ≥ p there, so the
    // route without k is no worse); found by bisection, Q being non-decreasing in the arrival.
    std::vector<double>& useful = useful_;
    std::vector<char>& candidate = candidate_;
    useful.assign(n_, -kInf);
    candidate.assign(n_, 0);
    double latest = -kInf;
    for (int j = 0; j < n_; ++j) {
      const TaskStep t = next_task(s_, uav, begin, j);
      if (!t.feasible) continue;
      const double gain = quench_term(t.quench) - prize[j];
      if (!(gain < 0)) continue;
      candidates.push_back(j);
      candidate[j] = 1;
      fallback += gain;
      useful[j] = useless_arrival(uav, j, t.arrive, prize[j]);
      latest = std::max(latest, useful[j]);
      insert({t.start + t.quench, gain, t.quench, 1u, j, -1, false});
    }
    const double speed = s_.speed(uav);
    // The candidates by distance from each candidate (the scenario's order, filtered).
    std::vector<std::vector<int> >& near = near_;
    near.resize(n_);
    for (const int j : candidates) {
      near[j].clear();
      for (const int k : by_distance_[j])
        if (candidate[k]) near[j].push_back(k);
    }
    std::int64_t created = static_cast<std::int64_t>(labels.size());
    bool capped = false;
    for (std::int64_t pops = 1; !queue.empty(); ++pops) {
      const int at = queue.top().second;
      queue.pop();
      if (labels[at].dead) continue;
      if ((pops & 1023) == 0 && clock_.expired()) {
        complete = false;
        return 0;
      }
      const Label from = labels[at];
      const std::vector<int>& nb = neighbours_[from.fire];
      // Fires by distance from here: none farther than the latest useful arrival allows.
      const double reach = (latest - from.free) * speed * (1 + 1e-9);  // slack for rounding
      int tried = 0;
      for (const int k : near[from.fire]) {
        if (s_.distance(from.fire, k) >= reach) break;
        if (level < kExact && ++tried > kHeuristicNeighbours[level]) break;
        const double arrive = from.free + s_.flight_time(uav, from.fire, k);
        if (!(arrive < useful[k])) continue;
        const int pk = position(from.fire, k);
        if (pk >= 0 && (from.memory >> pk & 1u)) continue;
        const TaskStep t = task_on_arrival(s_, uav, k, arrive);
        if (!t.feasible) continue;
        const double gain = quench_term(t.quench) - prize[k];
        if (!(gain < 0)) continue;
        // The memory keeps only fires the route could still use: one whose useful arrivals
        // end before the UAV is free forbids nothing (a stronger dominance, no other routes).
        const double free = t.start + t.quench;
        std::uint32_t memory = 1u;
        for (std::uint32_t rest = from.memory; rest != 0; rest &= rest - 1) {
          const int f = nb[std::countr_zero(rest)];
          if (useful[f] <= free) continue;
          const int p = position(k, f);
          if (p >= 0) memory |= 1u << p;
        }
        insert({free, from.rc + gain, from.cost + t.quench, memory, k, at, false});
        ++created;
      }
      if (level < kExact && created > kHeuristicLabels[level]) break;
      if (created > limits_.max_labels_per_pricing) {
        capped = true;
        break;
      }
    }
    labels_total_ += created;
    if (labels_total_ > limits_.max_labels) {
      complete = false;
      return 0;
    }
    // The most negative routes enter (distinct labels are distinct routes).
    std::vector<std::pair<double, int> > negative;
    double least = kInf;
    for (std::size_t k = 0; k < labels.size(); ++k) {
      const double rc = labels[k].rc - y_uav;
      least = std::min(least, rc);
      if (rc < -kPricingTolerance) negative.emplace_back(rc, static_cast<int>(k));
    }
    const std::size_t take = std::min(negative.size(), kColumnsPerUav);
    std::partial_sort(negative.begin(), negative.begin() + static_cast<std::ptrdiff_t>(take),
                      negative.end());
    for (std::size_t t = 0; t < take; ++t) {
      Column c{uav, {}, labels[negative[t].second].cost, 0};
      for (int k = negative[t].second; k >= 0; k = labels[k].parent) {
        c.fires.push_back(labels[k].fire);
        c.weight += weight_[labels[k].fire];
      }
      std::reverse(c.fires.begin(), c.fires.end());
      entering.push_back(std::move(c));
    }
    if (capped) return std::min(fallback, least);
    return least;
  }

  const Scenario& s_;
  RouteBoundLimits limits_;
  int n_, m_;
  double target_, unit_;
  bool count_;
  double enough_;
  Stopwatch clock_;
  std::vector<double> weight_;
  std::vector<std::vector<int> > neighbours_, by_distance_, near_;
  std::vector<double> useful_;
  std::vector<char> candidate_;
  std::int64_t labels_total_ = 0;
  std::set<std::pair<int, std::vector<int> > > in_master_;
};

}  // namespace

RouteBound route_lower_bound(const Scenario& scenario, const Routes& routes,
                             std::int64_t served_weight, const RouteBoundLimits& limits) {
  const Objective plan = evaluate_objective(scenario, routes);
  RouteBound none;
  if (scenario.num_uavs() == 0 || served_weight <= 0) {
    none.available = none.converged = true;  // serving nothing costs nothing
    return none;
  }
  // Costs in units of the plan's quench time, so that the LP's numbers are about 1.
  const double unit = plan.total_quench > 0 ? plan.total_quench : 1.0;
  const double target = weight_as_priority(served_weight) * (1 - 1e-12) - 1e-9;
  return RouteMaster(scenario, limits, target, unit, false, 1.0).run(routes);
}

RouteBound route_count_bound(const Scenario& scenario, const Routes& routes, int served,
                             const RouteBoundLimits& limits) {
  if (scenario.num_uavs() == 0 || scenario.num_fires() == 0) {
    RouteBound none;
    none.available = none.converged = true;
    none.served_at_most = 0;
    return none;
  }
  // Past −(served + 1) + 10⁻⁶ the bound proves that no plan serves more than `served`.
  return RouteMaster(scenario, limits, 0, 1.0, true, -(served + 1) + 1e-6).run(routes);
}

#endif

}  // namespace garst
