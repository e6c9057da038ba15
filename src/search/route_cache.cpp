#include "garst/search/route_cache.hpp"

namespace garst::search {

void RouteCache::rebuild(const Scenario& s, int uav, std::span<const int> route,
                         InfeasiblePolicy policy) {
  uav_ = uav;
  policy_ = policy;
  states_.assign(1, route_start(s, uav));
  prefix_.assign(1, RouteResult{});
  states_.reserve(route.size() + 1);
  prefix_.reserve(route.size() + 1);
  RouteState state = states_.front();
  RouteResult r;
  for (const int fire : route) {
    const TaskStep step = advance(s, uav, state, fire, policy);
    r.add(step, state, s.weight(fire));
    states_.push_back(state);
    prefix_.push_back(r);
  }
}

RouteResult RouteCache::with_tail(const Scenario& s, int k, std::span<const int> tail) const {
  RouteState state = states_[k];
  RouteResult r = prefix_[k];
  for (const int fire : tail) {
    const TaskStep step = advance(s, uav_, state, fire, policy_);
    r.add(step, state, s.weight(fire));
  }
  return r;
}

std::optional<RouteResult> RouteCache::with_tail(const Scenario& s, int k,
                                                 std::span<const int> tail,
                                                 const CostLimit& limit) const {
  RouteState state = states_[k];
  RouteResult r = prefix_[k];
  if (limit.reached_by(r)) return std::nullopt;
  for (const int fire : tail) {
    const TaskStep step = advance(s, uav_, state, fire, policy_);
    r.add(step, state, s.weight(fire));
    if (limit.reached_by(r)) return std::nullopt;
  }
  return r;
}

}  // namespace garst::search
