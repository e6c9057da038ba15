// Step 3 of solver "exact" as a set-packing integer program; the method, and why each pruning is
// safe, in docs/exact.md#step-3-as-an-integer-program. Rows: one per fire (≤ 1), one per UAV
// (≤ 1: a UAV with no column chosen serves nothing), and in the cost stage one weight row
// (Σ w(S) x ≥ w*). Columns: every feasible set of every UAV. w(S) is the weight of S in whole
// units (each fire's integer weight divided by their gcd: |S| when every priority is 1).
//
// Two stages, each "improve on an incumbent or prove it optimal":
//  1. weight: minimise −Σ w(S) x (skipped when the incumbent serves every fire);
//  2. cost: minimise Σ f_i(S) x subject to the weight row at the optimum weight w*.
// Each stage: the LP over all columns by column generation (CLP on a restricted master, pricing
// by a scan of all columns), then a bound valid for any duals (the Lagrangian bound below), then
// reduced-cost fixing, then CBC on the columns that can still be part of a better plan.
#include "exact_packing.hpp"

#include <stdexcept>

#ifdef GARST_HAVE_CBC
#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "CbcModel.hpp"
#include "ClpSimplex.hpp"
#include "CoinPackedMatrix.hpp"
#include "CoinPackedVector.hpp"
#include "OsiClpSolverInterface.hpp"
#endif

namespace garst::exact_detail {

#ifndef GARST_HAVE_CBC

bool packing_available() { return false; }

PackingPlan solve_packing(const std::vector<PackingColumns>&, const std::vector<std::int64_t>&,
                          const PackingPlan&, PackingStats&) {
  throw std::logic_error("exact: built without CBC (docs/exact.md)");
}

#else

bool packing_available() { return true; }

namespace {

using Mask = std::uint32_t;

// A column: UAV `uav`'s set number `index` in its PackingColumns.
struct Column {
  int uav = 0;
  std::size_t index = 0;
};

// One stage of the program. `by_count`: the weight stage (objective −w(S)), else the cost stage
// with the weight row Σ w(S) x ≥ min_count and costs in units of `cost_unit` seconds (the
// incumbent's cost), so that the LP's numbers are about 1 whatever the scenario's magnitudes and
// every tolerance below is relative. `units`: each fire's weight in whole units.
class Stage {
 public:
  Stage(const std::vector<PackingColumns>& uavs, const std::vector<std::int64_t>& units,
        bool by_count, std::int64_t min_count, double cost_unit = 1)
      : uavs_(uavs),
        units_(units),
        fires_(static_cast<int>(units.size())),
        m_(static_cast<int>(uavs.size())),
        by_count_(by_count),
        min_count_(min_count),
        unit_(cost_unit > 0 && std::isfinite(cost_unit) ? cost_unit : 1.0) {
    double total = 0;
    for (const std::int64_t u : units) total += static_cast<double>(u);
    // Rounding in the bound sums grows with the weights' magnitude: the slack grows with it
    // (1e-6 up to a total of 10^6 units, so exactly today's with every priority 1), and stays
    // below half a unit up to 5·10^11 units; a larger slack only keeps more columns.
    count_margin_ = std::max(1e-6, 1e-12 * total);
  }

  // The least objective among plans that reach `target` (objective ≤ target), or the incumbent
  // `best` unchanged when none does.
  PackingPlan improve(PackingPlan best, PackingStats& stats) const {
    std::vector<Column> master = columns_of(best);
    const Duals duals = column_generation(master, false, stats);
    // Price and branch over the master's columns first: a cheap, often optimal incumbent that
    // makes the fixing below keep fewer columns.
    take_if_better(run_mip(master, cutoff(best), increment(best), stats), best);
    const std::vector<Column> kept = fixed_columns(duals, target(best));
    if (!kept.empty()) take_if_better(run_mip(kept, cutoff(best), increment(best), stats), best);
    return best;
  }

  // Price and branch only, as a heuristic for the count stage: the cost LP with the count row
  // Σ |S| x ≥ min_count (kept feasible by an artificial column of prohibitive cost), then CBC on
  // the columns it generated. A plan it returns has that count; nullopt proves nothing.
  std::optional<PackingPlan> price_and_branch(PackingStats& stats) const {
    std::vector<Column> master;
    column_generation(master, true, stats);
    if (master.empty()) return std::nullopt;
    std::optional<PackingPlan> p = run_mip(master, COIN_DBL_MAX, 1e-6, stats);
    if (p && p->weight < min_count_) return std::nullopt;
    return p;
  }

 private:
  struct Duals {
    std::vector<double> fire, uav;
    double count = 0;
    double bound = 0;              // Lagrangian lower bound on any plan's objective
    std::vector<double> least_rc;  // per UAV: min(0, least reduced cost of its columns)
  };

  int rows() const { return fires_ + m_ + (by_count_ ? 0 : 1); }
  Mask mask(const Column& c) const { return (*uavs_[c.uav].masks)[c.index]; }
  // w(S): the weight of S in units (|S| with every priority 1).
  std::int64_t weight(Mask s) const {
    std::int64_t w = 0;
    for (; s != 0; s &= s - 1) w += units_[std::countr_zero(s)];
    return w;
  }
  double objective(const Column& c) const {
    return by_count_ ? -static_cast<double>(weight(mask(c)))
                     : (*uavs_[c.uav].costs)[c.index] / unit_;
  }
  double value(const PackingPlan& p) const {
    return by_count_ ? -static_cast<double>(p.weight) : p.cost / unit_;
  }
  // Slack for rounding in the bounds: below the cost tolerance, so the cutoff stays below the
  // incumbent.
  double margin() const { return by_count_ ? count_margin_ : 0.1 * kCostTolerance; }

  // The objective a better plan must reach. Weights are integers; a cost must be lower by more
  // than the tolerance of docs/exact.md#what-proven-means.
  double target(const PackingPlan& p) const {
    return by_count_ ? -static_cast<double>(p.weight + 1)
                     : value(p) - kCostTolerance * std::max(1.0, value(p));
  }

  std::vector<Column> columns_of(const PackingPlan& p) const {
    std::vector<Column> out;
    for (int i = 0; i < m_; ++i) {
      if (p.sets[i] == 0) continue;
      const auto& masks = *uavs_[i].masks;
      const auto it = std::lower_bound(masks.begin(), masks.end(), p.sets[i]);
      if (it == masks.end() || *it != p.sets[i])
        throw std::logic_error("exact: the incumbent's set is not a column");
      out.push_back({i, static_cast<std::size_t>(it - masks.begin())});
    }
    return out;
  }

  double reduced_cost(const Column& c, const Duals& d) const {
    double rc = objective(c) - d.uav[c.uav];
    const Mask s = mask(c);
    for (Mask rest = s; rest != 0; rest &= rest - 1) rc -= d.fire[std::countr_zero(rest)];
    if (!by_count_) rc -= d.count * static_cast<double>(weight(s));
    return rc;
  }

  // Duals of the LP, clamped to the signs that make the bound valid, and the bound itself:
  // for any plan x, Σ c x = Σ rc x + Σ_rows y (A x) ≥ Σ_i min(0, least rc of UAV i) + y·b, as
  // y ≤ 0 on the ≤ 1 rows, y ≥ 0 on the count row, and each UAV takes at most one column.
  Duals duals_of(const ClpSimplex& lp) const {
    const double* y = lp.dualRowSolution();
    Duals d;
    d.fire.resize(fires_);
    d.uav.resize(m_);
    d.bound = 0;
    for (int j = 0; j < fires_; ++j) d.bound += d.fire[j] = std::min(0.0, y[j]);
    for (int i = 0; i < m_; ++i) d.bound += d.uav[i] = std::min(0.0, y[fires_ + i]);
    if (!by_count_)
      d.bound += static_cast<double>(min_count_) * (d.count = std::max(0.0, y[fires_ + m_]));
    d.least_rc.assign(m_, 0.0);
    for (int i = 0; i < m_; ++i)
      for (std::size_t k = 0; k < uavs_[i].masks->size(); ++k)
        d.least_rc[i] = std::min(d.least_rc[i], reduced_cost({i, k}, d));
    for (const double r : d.least_rc) d.bound += r;
    return d;
  }

  void add_columns(ClpSimplex& lp, const std::vector<Column>& cols) const {
    if (cols.empty()) return;
    std::vector<double> lower(cols.size(), 0.0), upper(cols.size(), 1.0), obj;
    std::vector<CoinBigIndex> starts{0};
    std::vector<int> index;
    std::vector<double> element;
    for (const Column& c : cols) {
      obj.push_back(objective(c));
      append_rows(c, index, element);
      starts.push_back(static_cast<CoinBigIndex>(index.size()));
    }
    lp.addColumns(static_cast<int>(cols.size()), lower.data(), upper.data(), obj.data(),
                  starts.data(), index.data(), element.data());
  }

  void append_rows(const Column& c, std::vector<int>& index, std::vector<double>& element) const {
    const Mask s = mask(c);
    for (Mask rest = s; rest != 0; rest &= rest - 1) {
      index.push_back(std::countr_zero(rest));
      element.push_back(1.0);
    }
    index.push_back(fires_ + c.uav);
    element.push_back(1.0);
    if (!by_count_) {
      index.push_back(fires_ + m_);
      element.push_back(static_cast<double>(weight(s)));
    }
  }

  void set_row_bounds(std::vector<double>& lower, std::vector<double>& upper) const {
    lower.assign(rows(), -COIN_DBL_MAX);
    upper.assign(rows(), 1.0);
    if (!by_count_) {
      lower.back() = static_cast<double>(min_count_);
      upper.back() = COIN_DBL_MAX;
    }
  }

  // The LP over all columns: the master starts from `master` (the incumbent's columns, so the
  // count row is satisfiable) and grows by the most negative reduced-cost columns of each UAV.
  Duals column_generation(std::vector<Column>& master, bool artificial, PackingStats& stats) const {
    ClpSimplex lp;
    lp.setLogLevel(0);
    lp.resize(rows(), 0);
    std::vector<double> lower, upper;
    set_row_bounds(lower, upper);
    for (int r = 0; r < rows(); ++r) {
      lp.setRowLower(r, lower[r]);
      lp.setRowUpper(r, upper[r]);
    }
    std::vector<std::vector<char> > in_master(m_);
    for (int i = 0; i < m_; ++i) in_master[i].assign(uavs_[i].masks->size(), 0);
    for (const Column& c : master) in_master[c.uav][c.index] = 1;
    // CLP needs a column to start from: one of each UAV that has none yet (x = 0 is feasible).
    for (int i = 0; i < m_; ++i)
      if (!uavs_[i].masks->empty() &&
          std::find(in_master[i].begin(), in_master[i].end(), 1) == in_master[i].end()) {
        master.push_back({i, 0});
        in_master[i][0] = 1;
      }
    add_columns(lp, master);
    if (artificial) {
      int row = fires_ + m_;
      double zero = 0, one = 1, cost = kArtificialCost, element = static_cast<double>(min_count_);
      CoinBigIndex starts[2] = {0, 1};
      lp.addColumns(1, &zero, &one, &cost, starts, &row, &element);
    }
    for (;;) {
      ++stats.lp_rounds;
      lp.primal();
      if (lp.status() != 0) throw std::logic_error("exact: CLP did not solve the master LP");
      Duals d = duals_of(lp);
      std::vector<Column> entering;
      for (int i = 0; i < m_; ++i) {
        std::vector<std::pair<double, std::size_t> > negative;
        for (std::size_t k = 0; k < uavs_[i].masks->size(); ++k) {
          if (in_master[i][k]) continue;
          const double rc = reduced_cost({i, k}, d);
          if (rc < -kPricingTolerance) negative.emplace_back(rc, k);
        }
        const std::size_t take = std::min(negative.size(), kColumnsPerRound);
        std::partial_sort(negative.begin(), negative.begin() + static_cast<std::ptrdiff_t>(take),
                          negative.end());
        for (std::size_t t = 0; t < take; ++t) {
          entering.push_back({i, negative[t].second});
          in_master[i][negative[t].second] = 1;
        }
      }
      if (entering.empty()) return d;
      add_columns(lp, entering);
      master.insert(master.end(), entering.begin(), entering.end());
    }
  }

  // Reduced-cost fixing: a column can be part of a plan with objective ≤ target only if the
  // bound with that column forced in, bound − least_rc(uav) + rc, is ≤ target (docs/exact.md).
  std::vector<Column> fixed_columns(const Duals& d, double goal) const {
    std::vector<Column> kept;
    if (d.bound > goal + margin()) return kept;  // the incumbent is optimal for this stage
    for (int i = 0; i < m_; ++i)
      for (std::size_t k = 0; k < uavs_[i].masks->size(); ++k)
        if (d.bound - d.least_rc[i] + reduced_cost({i, k}, d) <= goal + margin())
          kept.push_back({i, k});
    return kept;
  }

  double cutoff(const PackingPlan& best) const { return target(best) + margin(); }
  double increment(const PackingPlan& best) const {
    return by_count_ ? 0.5 : kCostTolerance * std::max(1.0, value(best));
  }

  // CBC over `cols`, looking for a plan with objective below `cut`; its gaps are 0.
  std::optional<PackingPlan> run_mip(const std::vector<Column>& cols, double cut, double step,
                                     PackingStats& stats) const {
    if (cols.empty()) return std::nullopt;  // CBC needs a column
    ++stats.mip_runs;
    stats.mip_columns += static_cast<std::int64_t>(cols.size());
    std::vector<double> obj, col_lower(cols.size(), 0.0), col_upper(cols.size(), 1.0), element;
    std::vector<int> index, length;
    std::vector<CoinBigIndex> starts{0};
    for (const Column& c : cols) {
      append_rows(c, index, element);
      starts.push_back(static_cast<CoinBigIndex>(index.size()));
      length.push_back(static_cast<int>(starts.back() - starts[starts.size() - 2]));
      obj.push_back(objective(c));
    }
    // Built in one go: appending column by column copies the matrix each time.
    const CoinPackedMatrix matrix(true, rows(), static_cast<int>(cols.size()),
                                  static_cast<CoinBigIndex>(index.size()), element.data(),
                                  index.data(), starts.data(), length.data());
    std::vector<double> row_lower, row_upper;
    set_row_bounds(row_lower, row_upper);
    OsiClpSolverInterface solver;
    solver.messageHandler()->setLogLevel(0);
    solver.loadProblem(matrix, col_lower.data(), col_upper.data(), obj.data(), row_lower.data(),
                       row_upper.data());
    for (int c = 0; c < static_cast<int>(cols.size()); ++c) solver.setInteger(c);
    CbcModel model(solver);
    model.setLogLevel(0);
    model.messageHandler()->setLogLevel(0);
    model.setAllowableGap(0);
    model.setAllowableFractionGap(0);
    model.setAllowablePercentageGap(0);
    model.setDblParam(CbcModel::CbcCutoffIncrement, step);
    model.setCutoff(cut);
    model.initialSolve();
    model.branchAndBound();
    if (!model.isProvenOptimal() && !model.isProvenInfeasible())
      throw std::logic_error("exact: CBC stopped without a proof");
    const double* x = model.bestSolution();
    if (x == nullptr) return std::nullopt;
    return plan_of(cols, x);
  }

  PackingPlan plan_of(const std::vector<Column>& cols, const double* x) const {
    PackingPlan p;
    p.sets.assign(m_, 0);
    Mask used = 0;
    for (std::size_t c = 0; c < cols.size(); ++c) {
      if (x[c] < 0.5) continue;
      const Mask s = mask(cols[c]);
      if ((used & s) != 0 || p.sets[cols[c].uav] != 0)
        throw std::logic_error("exact: CBC's solution is not a packing");
      used |= s;
      p.sets[cols[c].uav] = s;
    }
    // Summed in UAV order, each f_i(S) as the label DP computed it.
    for (int i = 0; i < m_; ++i) {
      if (p.sets[i] == 0) continue;
      const auto& masks = *uavs_[i].masks;
      const auto k = static_cast<std::size_t>(
          std::lower_bound(masks.begin(), masks.end(), p.sets[i]) - masks.begin());
      p.served += std::popcount(p.sets[i]);
      p.weight += weight(p.sets[i]);
      p.cost += (*uavs_[i].costs)[k];
    }
    return p;
  }

  // A plan CBC returns below the weight row (possible only through its feasibility tolerance,
  // which the integer weights make far smaller than a unit) would leave the cost stage without
  // its proof: an error, never a silent "proven" (docs/exact.md#what-proven-means).
  void take_if_better(const std::optional<PackingPlan>& candidate, PackingPlan& best) const {
    if (!candidate) return;
    if (!by_count_ && candidate->weight < min_count_)
      throw std::logic_error("exact: CBC's plan serves less weight than the weight row asks");
    if (value(*candidate) < value(best)) best = *candidate;
  }

  static constexpr double kArtificialCost = 1e9;     // per unit of the count row left uncovered
  static constexpr double kCostTolerance = 1e-9;     // relative, on the total quench time
  static constexpr double kPricingTolerance = 1e-9;  // a column enters when its rc is below −this
  static constexpr std::size_t kColumnsPerRound = 64;  // entering columns per UAV and round

  const std::vector<PackingColumns>& uavs_;
  const std::vector<std::int64_t>& units_;
  int fires_, m_;
  bool by_count_;
  std::int64_t min_count_;
  double unit_;
  double count_margin_ = 1e-6;
};

}  // namespace

PackingPlan solve_packing(const std::vector<PackingColumns>& uavs,
                          const std::vector<std::int64_t>& units, const PackingPlan& incumbent,
                          PackingStats& stats) {
  PackingPlan best = incumbent;
  if (std::all_of(uavs.begin(), uavs.end(),
                  [](const PackingColumns& u) { return u.masks->empty(); }))
    return best;  // no UAV can serve any fire
  std::int64_t total = 0;
  for (const std::int64_t u : units) total += u;
  if (best.weight < total) {
    // Serving every fire needs no proof of the weight: try that first, cheaply.
    if (auto all = Stage(uavs, units, false, total, best.cost).price_and_branch(stats)) best = *all;
  }
  if (best.weight < total) best = Stage(uavs, units, true, 0).improve(best, stats);
  return Stage(uavs, units, false, best.weight, best.cost).improve(best, stats);
}

#endif

}  // namespace garst::exact_detail
