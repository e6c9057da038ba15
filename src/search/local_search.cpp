#include "garst/search/local_search.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace garst::search {
namespace {

using Seq = std::vector<int>;

// Appends route[from, to) to out (bounds clamped to the route).
void append(Seq& out, const Seq& route, int from, int to) {
  from = std::clamp(from, 0, static_cast<int>(route.size()));
  to = std::clamp(to, from, static_cast<int>(route.size()));
  out.insert(out.end(), route.begin() + from, route.begin() + to);
}

constexpr int kEnd = 1 << 30;  // "to the end of the route" for append()

}  // namespace

LocalSearch::LocalSearch(const Scenario& s, const Neighbours& neighbours, InfeasiblePolicy policy)
    : s_(&s), neighbours_(&neighbours), policy_(policy) {}

void LocalSearch::run(Routes& routes, Rng& rng, double penalty, const Stopwatch* clock, int max_passes) {
  penalty_ = penalty;
  load(routes);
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
    strip_skipped();
    if (!improved) break;
  }
  routes = routes_;
}

void LocalSearch::load(const Routes& routes) {
  routes_ = routes;
  caches_.resize(routes_.size());
  where_.assign(s_->num_fires(), Place{});
  for (int r = 0; r < static_cast<int>(routes_.size()); ++r) refresh_route(r);
  strip_skipped();
}

void LocalSearch::refresh_route(int r) {
  caches_[r].rebuild(*s_, r, routes_[r], policy_);
  for (int k = 0; k < static_cast<int>(routes_[r].size()); ++k) where_[routes_[r][k]] = {r, k};
}

// Under the skip policy a skipped task changes nothing for the tasks after it, so moving it to
// the pool keeps the cost exactly and lets the insertion moves find it a better place.
void LocalSearch::strip_skipped() {
  if (policy_ != InfeasiblePolicy::skip) return;
  for (int r = 0; r < static_cast<int>(routes_.size()); ++r) {
    const RouteCache& c = caches_[r];
    if (c.total().infeasible == 0) continue;
    Seq kept;
    for (int k = 0; k < c.size(); ++k) {
      const int fire = routes_[r][k];
      if (c.result_before(k + 1).infeasible == c.result_before(k).infeasible) kept.push_back(fire);
      else where_[fire] = Place{};
    }
    routes_[r] = std::move(kept);
    refresh_route(r);
  }
}

bool LocalSearch::improve_fire(int u) {
  const Place pu = where_[u];
  for (const int v : neighbours_->fires[u]) {
    const bool moved = pu.route < 0 ? (where_[v].route >= 0 && try_insert(u, v)) : try_pair(u, v);
    if (moved) return true;
  }
  for (const int r : neighbours_->uavs[u])
    if (!(pu.route == r && pu.pos == 0) && try_front(u, r)) return true;
  return false;
}

bool LocalSearch::try_pair(int u, int v) {
  const Place pv = where_[v];
  if (pv.route < 0) {
    // Exchange with the pool: v takes u's place, u becomes unserved.
    const Place pu = where_[u];
    cand_[0] = routes_[pu.route];
    cand_[0][pu.pos] = v;
    return consider(pu.route, -1, 0);
  }
  return pv.route == where_[u].route ? try_intra(u, v) : try_inter(u, v);
}

bool LocalSearch::try_front(int u, int r) {
  const Place pu = where_[u];
  if (pu.route < 0) {
    cand_[0] = {u};
    append(cand_[0], routes_[r], 0, kEnd);
    return consider(r, -1, -1);
  }
  const Seq& from = routes_[pu.route];
  Seq& without = pu.route == r ? cand_[0] : cand_[1];
  without.clear();
  append(without, from, 0, pu.pos);
  append(without, from, pu.pos + 1, kEnd);
  if (pu.route == r) {
    cand_[0].insert(cand_[0].begin(), u);
    return consider(r, -1, 0);
  }
  cand_[0] = {u};
  append(cand_[0], routes_[r], 0, kEnd);
  return consider(r, pu.route, 0);
}

bool LocalSearch::try_insert(int u, int v) {
  const Place pv = where_[v];
  const Seq& route = routes_[pv.route];
  for (const int at : {pv.pos, pv.pos + 1}) {  // before v, after v
    cand_[0].clear();
    append(cand_[0], route, 0, at);
    cand_[0].push_back(u);
    append(cand_[0], route, at, kEnd);
    if (consider(pv.route, -1, -1)) return true;
  }
  return false;
}

bool LocalSearch::try_intra(int u, int v) {
  const int r = where_[u].route, pu = where_[u].pos, pv = where_[v].pos;
  const Seq& route = routes_[r];
  Seq& c = cand_[0];
  // Relocate u right after v, then right before v.
  for (const int offset : {1, 0}) {
    c.clear();
    for (int k = 0; k < static_cast<int>(route.size()); ++k) {
      if (k == pu) continue;
      if (k == pv && offset == 0) c.push_back(u);
      c.push_back(route[k]);
      if (k == pv && offset == 1) c.push_back(u);
    }
    if (consider(r, -1, 0)) return true;
  }
  // Swap u and v.
  c = route;
  std::swap(c[pu], c[pv]);
  if (consider(r, -1, 0)) return true;
  // 2-opt: reverse the segment after the earlier of the two up to the later one, so that they
  // become consecutive (u then v when u is first, v then u otherwise).
  c = route;
  const int lo = std::min(pu, pv), hi = std::max(pu, pv);
  std::reverse(c.begin() + lo + 1, c.begin() + hi + 1);
  return consider(r, -1, 0);
}

bool LocalSearch::try_inter(int u, int v) {
  const int ru = where_[u].route, pu = where_[u].pos;
  const int rv = where_[v].route, pv = where_[v].pos;
  const Seq& a = routes_[ru];
  const Seq& b = routes_[rv];
  Seq& ca = cand_[0];
  Seq& cb = cand_[1];
  // Move segment a[pu, pu+la) into b in place of b[pv, pv+lb) (inserted at pv + shift), and
  // b's segment into a in u's place. (la, lb, shift) covers relocate (1,0), swap (1,1),
  // cross-exchange (2,2), (2,1), (1,2) and relocating two consecutive fires (2,0).
  struct Exchange {
    int la, lb, shift;
  };
  static constexpr Exchange kExchanges[] = {{1, 0, 1}, {1, 0, 0}, {1, 1, 0}, {2, 0, 1},
                                            {2, 0, 0}, {2, 2, 0}, {2, 1, 0}, {1, 2, 0}};
  for (const Exchange& e : kExchanges) {
    if (pu + e.la > static_cast<int>(a.size()) || pv + e.lb > static_cast<int>(b.size())) continue;
    const int at = pv + e.shift;
    ca.clear();
    append(ca, a, 0, pu);
    append(ca, b, pv, pv + e.lb);
    append(ca, a, pu + e.la, kEnd);
    cb.clear();
    append(cb, b, 0, at);
    append(cb, a, pu, pu + e.la);
    append(cb, b, at + e.lb, kEnd);
    if (consider(ru, rv, 0)) return true;
  }
  // 2-opt*: exchange the tails so that u is followed by v ...
  ca.clear();
  append(ca, a, 0, pu + 1);
  append(ca, b, pv, kEnd);
  cb.clear();
  append(cb, b, 0, pv);
  append(cb, a, pu + 1, kEnd);
  if (consider(ru, rv, 0)) return true;
  // ... or v by u.
  ca.clear();
  append(ca, a, 0, pu);
  append(ca, b, pv + 1, kEnd);
  cb.clear();
  append(cb, b, 0, pv + 1);
  append(cb, a, pu, kEnd);
  return consider(ru, rv, 0);
}

int LocalSearch::first_change(int r, const Seq& candidate) const {
  const Seq& old = routes_[r];
  const std::size_t common = std::min(old.size(), candidate.size());
  std::size_t k = 0;
  while (k < common && old[k] == candidate[k]) ++k;
  return static_cast<int>(k);
}

// The move improves iff new(r1) + new(r2) + pool_change < old(r1) + old(r2) (penalised). With
// L = old(r1) + old(r2) − pool_change, route r1 is re-simulated with the limit
// L − (unchanged prefix of r2), a lower bound of new(r2), then r2 with the limit L − new(r1):
// most moves are rejected a few tasks after the change.
bool LocalSearch::consider(int r1, int r2, int pool_change) {
  ++moves_evaluated_;
  const int k1 = first_change(r1, cand_[0]);
  const int k2 = r2 >= 0 ? first_change(r2, cand_[1]) : 0;
  const bool same1 = k1 == static_cast<int>(cand_[0].size()) && k1 == caches_[r1].size();
  const bool same2 = r2 < 0 || (k2 == static_cast<int>(cand_[1].size()) && k2 == caches_[r2].size());
  if (same1 && same2 && pool_change == 0) return false;

  const RouteResult old1 = caches_[r1].total();
  const RouteResult old2 = r2 >= 0 ? caches_[r2].total() : RouteResult{};
  const RouteResult prefix2 = r2 >= 0 ? caches_[r2].result_before(k2) : RouteResult{};
  // Improvement must beat L by the margin; the limits below are L minus that margin.
  const double margin = 1e-9 * std::max(1.0, old1.total_quench + old2.total_quench);
  const int limit_infeasible = old1.infeasible + old2.infeasible - pool_change;
  const double limit_quench = old1.total_quench + old2.total_quench - margin;

  const CostLimit limit1{limit_infeasible - prefix2.infeasible, limit_quench - prefix2.total_quench,
                         penalty_};
  const auto new1 = caches_[r1].with_tail(*s_, k1, std::span<const int>(cand_[0]).subspan(k1), limit1);
  if (!new1) return false;
  if (r2 >= 0) {
    const CostLimit limit2{limit_infeasible - new1->infeasible, limit_quench - new1->total_quench,
                           penalty_};
    const auto new2 =
        caches_[r2].with_tail(*s_, k2, std::span<const int>(cand_[1]).subspan(k2), limit2);
    if (!new2) return false;
  }
  // Fires leaving both routes end in the pool; fires in the new routes get their new places.
  for (const int f : routes_[r1]) where_[f] = Place{};
  if (r2 >= 0)
    for (const int f : routes_[r2]) where_[f] = Place{};
  apply_route(r1, cand_[0]);
  if (r2 >= 0) apply_route(r2, cand_[1]);
  return true;
}

void LocalSearch::apply_route(int r, Seq& candidate) {
  routes_[r].swap(candidate);
  refresh_route(r);
}

}  // namespace garst::search
