#include "garst/search/local_search.hpp"

#include <numeric>
#include <span>

namespace garst::search {

LocalSearch::LocalSearch(const Scenario& s, const Neighbours& neighbours, InfeasiblePolicy policy,
                         LocalSearchOptions options)
    : s_(&s),
      neighbours_(&neighbours),
      options_(options),
      operators_(default_operators()),
      plan_(s, policy) {
  for (int r = 0; r < kRelations; ++r)
    for (const auto& op : operators_)
      if (op->handles(static_cast<Relation>(r))) by_relation_[r].push_back(op.get());
}

void LocalSearch::run(Routes& routes, Rng& rng, const CostEvaluator& cost, const Stopwatch* clock,
                      int max_passes) {
  plan_.load(routes, cost);
  last_tested_.assign(s_->num_fires(), -1);
  std::vector<int> order(s_->num_fires());
  std::iota(order.begin(), order.end(), 0);
  // The clock is read before the first fire and then every 256 fires: a pass over a thousand
  // fires can take seconds, and a search begun after the limit does nothing.
  std::size_t visited = 0;
  auto out_of_time = [&] { return clock && visited++ % 256 == 0 && clock->expired(); };
  bool stopped = false;
  for (int pass = 0; pass < max_passes && !stopped; ++pass) {
    rng.shuffle(std::span<int>(order));
    bool improved = false;
    for (const int u : order) {
      if ((stopped = out_of_time())) break;
      improved |= improve_fire(u);
    }
    plan_.strip_skipped();
    if (!improved) break;
  }
  routes = plan_.routes();
}

// Every move for u changes u's container (its route, or the pool it leaves), so after a move
// u's pairs are all tried again; after a fruitless try, a pair is tried again only once one of
// its two containers has changed.
bool LocalSearch::improve_fire(int u) {
  const std::int64_t tried = last_tested_[u];
  last_tested_[u] = plan_.version();
  const bool u_unchanged =
      options_.skip_unchanged && plan_.modified_at(plan_.container_of(u)) <= tried;
  auto unchanged = [&](int container) {
    return u_unchanged && plan_.modified_at(container) <= tried;
  };
  for (const int v : neighbours_->fires[u]) {
    const Relation relation = relation_to_fire(plan_, u, v);
    if (relation == Relation::none || unchanged(plan_.container_of(v))) continue;
    if (apply_first(by_relation_[static_cast<int>(relation)], u, v)) return true;
  }
  const auto& to_uav = by_relation_[static_cast<int>(Relation::uav)];
  for (const int r : neighbours_->uavs[u])
    if (!unchanged(r) && apply_first(to_uav, u, r)) return true;
  return false;
}

bool LocalSearch::apply_first(const std::vector<const Operator*>& ops, int u, int target) {
  for (const Operator* op : ops) {
    if (const auto move = op->evaluate(plan_, u, target)) {
      plan_.apply(*move);
      return true;
    }
  }
  return false;
}

}  // namespace garst::search
