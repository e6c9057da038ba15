// Local-search operators: each family of moves is one class in its own file
// (search/operators/*), registered in default_operators(); LocalSearch only walks fires,
// neighbours and this list. To add an operator: a header and a source under operators/, and
// one line in default_operators() (its place in the list is its place in the move order).
//
// An operator relates a fire u to a target, another fire (a granular neighbour of u) or a UAV
// (one whose start is near u); LocalSearch offers it only the pairs whose relation (below) it
// handles. It tries its moves in a fixed order: evaluate() writes each
// move's new routes into the plan's candidate buffers, scores them with plan.score() and
// returns the first that improves. Applying a move is the same for every operator (the
// candidate routes replace the old ones: SearchPlan::apply), so it is not an operator's method.
#pragma once

#include <algorithm>
#include <memory>
#include <optional>
#include <vector>

#include "garst/search/search_plan.hpp"

namespace garst::search {

// How fire u stands to the target of a move.
enum class Relation {
  u_unserved,    // target: a routed fire; u is in the pool
  v_unserved,    // target: a fire in the pool; u is routed
  same_route,    // target: another fire of u's route
  other_routes,  // target: a fire of another route than u's
  uav,           // target: a UAV (u routed or not)
  none,          // target: a fire, both in the pool: no move relates them
};
constexpr int kRelations = static_cast<int>(Relation::none);

inline Relation relation_to_fire(const SearchPlan& plan, int u, int v) {
  const int ru = plan.where(u).route, rv = plan.where(v).route;
  if (ru < 0) return rv < 0 ? Relation::none : Relation::u_unserved;
  if (rv < 0) return Relation::v_unserved;
  return ru == rv ? Relation::same_route : Relation::other_routes;
}

class Operator {
 public:
  virtual ~Operator() = default;
  virtual const char* name() const = 0;
  virtual bool handles(Relation r) const = 0;
  // The first improving move of this operator relating fire u to `target` (a UAV for
  // Relation::uav, a fire otherwise); its routes wait in the plan's candidate buffers until
  // plan.apply(). nullopt when no move of this operator applies to the pair or none improves.
  virtual std::optional<Move> evaluate(SearchPlan& plan, int u, int target) const = 0;
};

// Every operator, in the order LocalSearch tries them for each (fire, target) pair.
std::vector<std::unique_ptr<Operator>> default_operators();

// Helpers shared by the operators.

constexpr int kRouteEnd = 1 << 30;  // "to the end of the route" for append_range()

// Appends route[from, to) to out (bounds clamped to the route). Inline: moves build routes
// from a few such ranges each, and a call per range cost ≈ 10 % of a solve's instructions.
inline void append_range(std::vector<int>& out, const std::vector<int>& route, int from, int to) {
  from = std::clamp(from, 0, static_cast<int>(route.size()));
  to = std::clamp(to, from, static_cast<int>(route.size()));
  out.insert(out.end(), route.begin() + from, route.begin() + to);
}

// Both fires are in routes, and in the same route / in different routes.
inline bool in_same_route(const SearchPlan& plan, int u, int v) {
  return relation_to_fire(plan, u, v) == Relation::same_route;
}
inline bool in_different_routes(const SearchPlan& plan, int u, int v) {
  return relation_to_fire(plan, u, v) == Relation::other_routes;
}

// u and v in different routes a and b: a[pu, pu+la) goes into b in place of b[pv, pv+lb)
// (inserted at pv + shift), and b's segment into a in u's place. nullopt when a segment runs
// past its route's end or the exchange does not improve.
struct SegmentExchange {
  int la, lb, shift;
};
std::optional<Move> exchange_segments(SearchPlan& plan, int u, int v, SegmentExchange e);

}  // namespace garst::search
