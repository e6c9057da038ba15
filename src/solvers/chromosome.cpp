#include "garst/solvers/chromosome.hpp"

#include <algorithm>

namespace garst {

Routes to_routes(const Chromosome& c) {
  Routes routes(c.counts.size());
  std::size_t begin = 0;
  for (std::size_t i = 0; i < c.counts.size(); ++i) {
    routes[i].assign(c.order.begin() + begin, c.order.begin() + begin + c.counts[i]);
    begin += c.counts[i];
  }
  return routes;
}

Chromosome to_chromosome(const Routes& routes_in, int num_fires) {
  Routes routes = routes_in;
  std::vector<char> seen(num_fires, 0);
  for (const auto& r : routes)
    for (int f : r) seen[f] = 1;
  if (!routes.empty())
    for (int f = 0; f < num_fires; ++f)
      if (!seen[f]) routes.back().push_back(f);

  if (num_fires >= static_cast<int>(routes.size())) {
    for (auto& r : routes) {
      if (!r.empty()) continue;
      auto longest =
          std::max_element(routes.begin(), routes.end(),
                           [](const Route& a, const Route& b) { return a.size() < b.size(); });
      r.push_back(longest->back());
      longest->pop_back();
    }
  }
  Chromosome c;
  for (const auto& r : routes) {
    c.order.insert(c.order.end(), r.begin(), r.end());
    c.counts.push_back(static_cast<int>(r.size()));
  }
  return c;
}

bool is_valid(const Chromosome& c, int num_fires, int num_uavs, bool counts_positive) {
  if (static_cast<int>(c.order.size()) != num_fires) return false;
  if (static_cast<int>(c.counts.size()) != num_uavs) return false;
  std::vector<char> seen(num_fires, 0);
  for (int f : c.order) {
    if (f < 0 || f >= num_fires || seen[f]) return false;
    seen[f] = 1;
  }
  long sum = 0;
  for (int k : c.counts) {
    if (k < 0 || (counts_positive && num_fires >= num_uavs && k < 1)) return false;
    sum += k;
  }
  return sum == num_fires;
}

}  // namespace garst
