// Local-search operators: each family of moves is one class in its own file
// (search/operators/*), registered in default_operators(); LocalSearch only walks fires,
// neighbours and this list. To add an operator: a header and a source under operators/, and
// one line in default_operators() (its place in the list is its place in the move order).
//
// An operator relates a fire u to a target, another fire (a granular neighbour of u) or a UAV
// (one whose start is near u), and tries its moves in a fixed order: evaluate() writes each
// move's new routes into the plan's candidate buffers, scores them with plan.score() and
// returns the first that improves. Applying a move is the same for every operator (the
// candidate routes replace the old ones: SearchPlan::apply), so it is not an operator's method.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "garst/search/search_plan.hpp"

namespace garst::search {

enum class Target { fire, uav };

class Operator {
 public:
  virtual ~Operator() = default;
  virtual const char* name() const = 0;
  virtual Target target() const { return Target::fire; }
  // The first improving move of this operator relating fire u to `target` (a fire or a UAV,
  // as target() says); its routes wait in the plan's candidate buffers until plan.apply().
  // nullopt when no move of this operator applies to the pair or none improves.
  virtual std::optional<Move> evaluate(SearchPlan& plan, int u, int target) const = 0;
};

// Every operator, in the order LocalSearch tries them for each (fire, target) pair.
std::vector<std::unique_ptr<Operator>> default_operators();

// Helpers shared by the operators.

constexpr int kRouteEnd = 1 << 30;  // "to the end of the route" for append_range()

// Appends route[from, to) to out (bounds clamped to the route).
void append_range(std::vector<int>& out, const std::vector<int>& route, int from, int to);

// Both fires are in routes, and in the same route / in different routes.
bool in_same_route(const SearchPlan& plan, int u, int v);
bool in_different_routes(const SearchPlan& plan, int u, int v);

// u and v in different routes a and b: a[pu, pu+la) goes into b in place of b[pv, pv+lb)
// (inserted at pv + shift), and b's segment into a in u's place. nullopt when a segment runs
// past its route's end or the exchange does not improve.
struct SegmentExchange {
  int la, lb, shift;
};
std::optional<Move> exchange_segments(SearchPlan& plan, int u, int v, SegmentExchange e);

}  // namespace garst::search
