#include "garst/search/operators/swap_tails.hpp"

namespace garst::search {
namespace {

// Route a keeps [0, cut_a) and takes b from cut_b on; b keeps [0, cut_b) and takes a's rest.
std::optional<Move> swap_tails_at(SearchPlan& plan, int ra, int cut_a, int rb, int cut_b) {
  const std::vector<int>& a = plan.route(ra);
  const std::vector<int>& b = plan.route(rb);
  std::vector<int>& ca = plan.candidate(0);
  ca.clear();
  append_range(ca, a, 0, cut_a);
  append_range(ca, b, cut_b, kRouteEnd);
  std::vector<int>& cb = plan.candidate(1);
  cb.clear();
  append_range(cb, b, 0, cut_b);
  append_range(cb, a, cut_a, kRouteEnd);
  return plan.score(ra, rb, 0);
}

}  // namespace

std::optional<Move> SwapTails::evaluate(SearchPlan& plan, int u, int v) const {
  if (!in_different_routes(plan, u, v)) return std::nullopt;
  const Place pu = plan.where(u), pv = plan.where(v);
  if (auto move = swap_tails_at(plan, pu.route, pu.pos + 1, pv.route, pv.pos)) return move;
  return swap_tails_at(plan, pu.route, pu.pos, pv.route, pv.pos + 1);
}

}  // namespace garst::search
