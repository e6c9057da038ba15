#include "garst/solvers/ga_operators.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

namespace garst::ga {
namespace {

// k distinct values drawn uniformly from 0..range-1, sorted: a partial Fisher–Yates shuffle.
std::vector<int> distinct_sorted(int range, int k, Rng& rng) {
  std::vector<int> pool(range);
  std::iota(pool.begin(), pool.end(), 0);
  for (int i = 0; i < k; ++i) {
    const int j = i + static_cast<int>(rng.below(static_cast<std::uint64_t>(range - i)));
    std::swap(pool[i], pool[j]);
  }
  pool.resize(k);
  std::sort(pool.begin(), pool.end());
  return pool;
}

std::vector<int> random_counts(int n, int m, Rng& rng) {
  std::vector<int> counts(m);
  if (m == 0) return counts;
  if (min_count(n, m) == 1) {
    // Cut points among the gaps 1..n-1 between consecutive fires of the tour.
    const std::vector<int> cuts = distinct_sorted(n - 1, m - 1, rng);
    int previous = 0;
    for (int i = 0; i + 1 < m; ++i) {
      counts[i] = cuts[i] + 1 - previous;
      previous = cuts[i] + 1;
    }
    counts[m - 1] = n - previous;
  } else {
    // Stars and bars: the m-1 bars take slots among n+m-1; the stars between them are counts.
    const std::vector<int> bars = distinct_sorted(n + m - 1, m - 1, rng);
    int previous = -1;
    for (int i = 0; i + 1 < m; ++i) {
      counts[i] = bars[i] - previous - 1;
      previous = bars[i];
    }
    counts[m - 1] = n + m - 1 - previous - 1;
  }
  return counts;
}

// a's genes before `cut`, then the rest in b's order.
std::vector<int> order_child(std::span<const int> a, std::span<const int> b, int cut) {
  std::vector<int> child(a.begin(), a.begin() + cut);
  std::vector<char> taken(a.size(), 0);
  for (int f : child) taken[f] = 1;
  for (int f : b)
    if (!taken[f]) child.push_back(f);
  return child;
}

std::vector<int> counts_child(std::span<const int> a, std::span<const int> b, int cut) {
  std::vector<int> child(a.begin(), a.begin() + cut);
  child.insert(child.end(), b.begin() + cut, b.end());
  return child;
}

// A cut in [1, size-1] so that both parents contribute; `size` itself when that range is empty.
int random_cut(int size, Rng& rng) { return size < 2 ? size : rng.uniform_int(1, size - 1); }

}  // namespace

int min_count(int num_fires, int num_uavs) { return num_fires >= num_uavs ? 1 : 0; }

Chromosome random_chromosome(int num_fires, int num_uavs, Rng& rng) {
  Chromosome c;
  c.order.resize(num_fires);
  std::iota(c.order.begin(), c.order.end(), 0);
  rng.shuffle(std::span<int>(c.order));
  c.counts = random_counts(num_fires, num_uavs, rng);
  return c;
}

void repair_counts(std::vector<int>& counts, int total, Rng& rng) {
  const int m = static_cast<int>(counts.size());
  if (m == 0) return;
  const int floor = min_count(total, m);
  long sum = 0;
  for (int& k : counts) {
    k = std::max(k, floor);
    sum += k;
  }
  for (; sum < total; ++sum) ++counts[rng.below(static_cast<std::uint64_t>(m))];
  std::vector<int> eligible;
  for (; sum > total; --sum) {
    eligible.clear();
    for (int i = 0; i < m; ++i)
      if (counts[i] > floor) eligible.push_back(i);
    --counts[eligible[rng.below(eligible.size())]];
  }
}

std::pair<Chromosome, Chromosome> crossover(const Chromosome& a, const Chromosome& b, Rng& rng) {
  const int n = static_cast<int>(a.order.size()), m = static_cast<int>(a.counts.size());
  const int order_cut = random_cut(n, rng);
  const int counts_cut = random_cut(m, rng);
  Chromosome first{order_child(a.order, b.order, order_cut),
                   counts_child(a.counts, b.counts, counts_cut)};
  Chromosome second{order_child(b.order, a.order, order_cut),
                    counts_child(b.counts, a.counts, counts_cut)};
  repair_counts(first.counts, n, rng);
  repair_counts(second.counts, n, rng);
  return {std::move(first), std::move(second)};
}

MutationTarget mutation_target(const Scenario& s, const Chromosome& c, InfeasiblePolicy policy) {
  const Evaluation e = evaluate(s, to_routes(c), {policy, 0.0, false});
  std::vector<int> position(c.order.size());
  for (std::size_t k = 0; k < c.order.size(); ++k) position[c.order[k]] = static_cast<int>(k);

  MutationTarget late, tight;  // most late infeasible task, least slack feasible task
  double most_late = -std::numeric_limits<double>::infinity();
  double least_slack = std::numeric_limits<double>::infinity();
  for (const Task& t : e.schedule) {
    const double lateness = t.start_s - s.deadline(t.uav, t.fire);
    const MutationTarget here{position[t.fire], t.uav};
    auto earlier = [&](const MutationTarget& than) {
      return than.position < 0 || here.position < than.position;
    };
    if (!t.feasible) {
      if (lateness > most_late || (lateness == most_late && earlier(late))) {
        most_late = lateness;
        late = here;
      }
    } else if (-lateness < least_slack || (-lateness == least_slack && earlier(tight))) {
      least_slack = -lateness;
      tight = here;
    }
  }
  return late.position >= 0 ? late : tight;
}

void swap_mutation(Chromosome& c, MutationTarget target, Rng& rng) {
  const int n = static_cast<int>(c.order.size()), m = static_cast<int>(c.counts.size());
  if (target.position < 0) return;
  if (n >= 2) {
    const int p = target.position;
    // Earlier position when there is one; otherwise any other position (1..n-1).
    const int other = p > 0 ? static_cast<int>(rng.below(static_cast<std::uint64_t>(p)))
                            : 1 + static_cast<int>(rng.below(static_cast<std::uint64_t>(n - 1)));
    std::swap(c.order[p], c.order[other]);
  }
  if (m >= 2 && target.uav >= 0) {
    int other = static_cast<int>(rng.below(static_cast<std::uint64_t>(m - 1)));
    if (other >= target.uav) ++other;  // uniform over the UAVs other than target.uav
    std::swap(c.counts[target.uav], c.counts[other]);
  }
}

}  // namespace garst::ga
