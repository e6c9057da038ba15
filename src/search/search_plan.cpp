#include "garst/search/search_plan.hpp"

#include <algorithm>
#include <span>

namespace garst::search {

void SearchPlan::load(const Routes& routes, const CostEvaluator& cost) {
  cost_ = cost;
  routes_ = routes;
  caches_.resize(routes_.size());
  where_.assign(s_->num_fires(), Place{});
  for (int r = 0; r < num_routes(); ++r) refresh_route(r);
  version_ = 0;
  modified_.assign(routes_.size() + 1, 0);
  strip_skipped();
}

void SearchPlan::refresh_route(int r) {
  caches_[r].rebuild(*s_, r, routes_[r], policy_);
  for (int k = 0; k < static_cast<int>(routes_[r].size()); ++k) where_[routes_[r][k]] = {r, k};
}

void SearchPlan::strip_skipped() {
  if (policy_ != InfeasiblePolicy::skip) return;
  bool stamped = false;
  for (int r = 0; r < num_routes(); ++r) {
    const RouteCache& c = caches_[r];
    if (c.total().infeasible == 0) continue;
    std::vector<int> kept;
    for (int k = 0; k < c.size(); ++k) {
      const int fire = routes_[r][k];
      if (c.result_before(k + 1).infeasible == c.result_before(k).infeasible)
        kept.push_back(fire);
      else
        where_[fire] = Place{};
    }
    if (!stamped) ++version_;
    stamped = true;
    routes_[r] = std::move(kept);
    refresh_route(r);
    modified_[r] = modified_[pool()] = version_;
  }
}

int SearchPlan::first_change(int r, const std::vector<int>& candidate) const {
  const std::vector<int>& old = routes_[r];
  const std::size_t common = std::min(old.size(), candidate.size());
  std::size_t k = 0;
  while (k < common && old[k] == candidate[k]) ++k;
  return static_cast<int>(k);
}

// The move improves iff new(r1) + new(r2) + pool_change < old(r1) + old(r2) (penalised). With
// L = old(r1) + old(r2) − pool_change, route r1 is re-simulated with the limit
// L − (unchanged prefix of r2), a lower bound of new(r2), then r2 with the limit L − new(r1):
// most moves are rejected a few tasks after the change.
std::optional<Move> SearchPlan::score(int r1, int r2, std::int64_t pool_change) {
  ++moves_evaluated_;
  const int k1 = first_change(r1, cand_[0]);
  const int k2 = r2 >= 0 ? first_change(r2, cand_[1]) : 0;
  const bool same1 = k1 == static_cast<int>(cand_[0].size()) && k1 == caches_[r1].size();
  const bool same2 =
      r2 < 0 || (k2 == static_cast<int>(cand_[1].size()) && k2 == caches_[r2].size());
  if (same1 && same2 && pool_change == 0) return std::nullopt;

  const RouteResult old1 = caches_[r1].total();
  const RouteResult old2 = r2 >= 0 ? caches_[r2].total() : RouteResult{};
  const RouteResult prefix2 = r2 >= 0 ? caches_[r2].result_before(k2) : RouteResult{};
  // Improvement must beat L by the margin; the limits below are L minus that margin.
  const double margin = 1e-9 * std::max(1.0, old1.total_quench + old2.total_quench);
  const CostTerms limit{old1.unserved_weight + old2.unserved_weight - pool_change,
                        old1.total_quench + old2.total_quench - margin};

  const CostLimit limit1{
      {limit.unserved - prefix2.unserved_weight, limit.quench - prefix2.total_quench}, cost_};
  const auto tail1 = std::span<const int>(cand_[0]).subspan(k1);
  const auto new1 = caches_[r1].with_tail(*s_, k1, tail1, limit1);
  if (!new1) return std::nullopt;
  RouteResult new2;
  if (r2 >= 0) {
    const CostLimit limit2{
        {limit.unserved - new1->unserved_weight, limit.quench - new1->total_quench}, cost_};
    const auto tail2 = std::span<const int>(cand_[1]).subspan(k2);
    const auto result2 = caches_[r2].with_tail(*s_, k2, tail2, limit2);
    if (!result2) return std::nullopt;
    new2 = *result2;
  }
  Move move{r1, r2, pool_change, *new1, new2, 0, 0};
  move.delta_unserved = move.after1.unserved_weight + move.after2.unserved_weight + pool_change -
                        old1.unserved_weight - old2.unserved_weight;
  move.delta_quench = (move.after1.total_quench + move.after2.total_quench) -
                      (old1.total_quench + old2.total_quench);
  return move;
}

void SearchPlan::apply(const Move& move) {
  ++version_;
  const int changed = move.r2 >= 0 ? 2 : 1;
  bool pool_changed = false;  // a fire entered a route from the pool or left one for it
  for (int i = 0; i < changed; ++i)
    for (const int f : cand_[i]) pool_changed |= where_[f].route < 0;
  // Fires leaving both routes end in the pool; fires in the new routes get their new places.
  for (const int f : routes_[move.r1]) where_[f] = Place{};
  if (move.r2 >= 0)
    for (const int f : routes_[move.r2]) where_[f] = Place{};
  replace_route(move.r1, cand_[0]);
  if (move.r2 >= 0) replace_route(move.r2, cand_[1]);
  for (int i = 0; i < changed; ++i)  // the buffers now hold the old routes
    for (const int f : cand_[i]) pool_changed |= where_[f].route < 0;
  if (pool_changed) modified_[pool()] = version_;
}

void SearchPlan::replace_route(int r, std::vector<int>& candidate) {
  routes_[r].swap(candidate);
  refresh_route(r);
  modified_[r] = version_;
}

}  // namespace garst::search
