#include "garst/solvers/memetic.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <memory>
#include <numeric>
#include <optional>
#include <sstream>

#include "garst/schedule/crews.hpp"
#include "garst/search/crew_moves.hpp"
#include "garst/search/local_search.hpp"
#include "garst/search/neighbours.hpp"
#include "garst/solvers/budget.hpp"
#include "garst/solvers/greedy.hpp"
#include "garst/solvers/memetic_chain.hpp"
#include "garst/solvers/memetic_regroup.hpp"
#include "garst/solvers/warm_start.hpp"
#include "garst/util/worker_pool.hpp"

namespace garst {
namespace {

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// For each fire, who serves it and after which fire: uav·(n+1) + predecessor + 1, or -1 when
// unserved. Two plans differ in a fire's "pair" when these keys differ (broken pairs).
std::vector<int> pair_keys(const Routes& routes, int n) {
  std::vector<int> keys(n, -1);
  for (int r = 0; r < static_cast<int>(routes.size()); ++r)
    for (std::size_t k = 0; k < routes[r].size(); ++k)
      keys[routes[r][k]] = r * (n + 1) + (k == 0 ? 0 : routes[r][k - 1] + 1);
  return keys;
}

// A plan of the population, with its pair keys for the broken-pairs distance. (The paper's GA
// in garst_ga.cpp has its own scored chromosomes; the two share no operation, so no type.)
struct Individual {
  Routes routes;
  Objective objective;
  std::vector<int> keys;
};

constexpr search::CostEvaluator kObjective = search::CostEvaluator::lexicographic();

bool strictly_better(const Objective& a, const Objective& b) {
  if (a.unserved_weight != b.unserved_weight) return a.unserved_weight < b.unserved_weight;
  return a.total_quench < b.total_quench - 1e-9 * std::max(1.0, std::abs(b.total_quench));
}

// The population with its broken-pairs distance matrix, kept up to date on insert and erase.
class Population {
 public:
  explicit Population(int n) : n_(n) {}

  int size() const { return static_cast<int>(members_.size()); }
  const Individual& operator[](int i) const { return members_[i]; }
  void clear() {
    members_.clear();
    distance_.clear();
  }

  void add(Individual individual) {
    std::vector<double> row;
    for (int i = 0; i < size(); ++i) {
      const double d = broken_pairs(members_[i], individual);
      distance_[i].push_back(d);
      row.push_back(d);
    }
    row.push_back(0.0);
    distance_.push_back(std::move(row));
    members_.push_back(std::move(individual));
  }

  void erase(int index) {
    members_.erase(members_.begin() + index);
    distance_.erase(distance_.begin() + index);
    for (auto& row : distance_) row.erase(row.begin() + index);
  }

  // HGS biased fitness: rank by objective plus, weighted by (1 − elite/P), rank by the mean
  // distance to the `closest` nearest members (more distant = better). Lower is better.
  std::vector<double> biased_fitness(int elite, int closest) const {
    const int p = size();
    std::vector<double> fitness(p, 0.0);
    if (p <= 1) return fitness;
    std::vector<int> by_cost(p), by_diversity(p);
    std::iota(by_cost.begin(), by_cost.end(), 0);
    std::iota(by_diversity.begin(), by_diversity.end(), 0);
    std::stable_sort(by_cost.begin(), by_cost.end(),
                     [&](int a, int b) { return members_[a].objective < members_[b].objective; });
    std::vector<double> contribution(p);
    for (int i = 0; i < p; ++i) contribution[i] = diversity_contribution(i, closest);
    std::stable_sort(by_diversity.begin(), by_diversity.end(),
                     [&](int a, int b) { return contribution[a] > contribution[b]; });
    const double weight = 1.0 - std::min(1.0, static_cast<double>(elite) / p);
    for (int rank = 0; rank < p; ++rank) {
      fitness[by_cost[rank]] += static_cast<double>(rank) / (p - 1);
      fitness[by_diversity[rank]] += weight * rank / (p - 1);
    }
    return fitness;
  }

  // A member identical in structure to an earlier one (distance 0); -1 if none.
  int find_clone() const {
    for (int i = size() - 1; i > 0; --i)
      for (int j = 0; j < i; ++j)
        if (distance_[i][j] == 0.0) return i;
    return -1;
  }

 private:
  double broken_pairs(const Individual& a, const Individual& b) const {
    int differ = 0;
    for (int f = 0; f < n_; ++f) differ += a.keys[f] != b.keys[f];
    return n_ > 0 ? static_cast<double>(differ) / n_ : 0.0;
  }

  double diversity_contribution(int i, int closest) const {
    std::vector<double> d;
    for (int j = 0; j < size(); ++j)
      if (j != i) d.push_back(distance_[i][j]);
    const auto take = std::min<std::size_t>(d.size(), static_cast<std::size_t>(closest));
    std::partial_sort(d.begin(), d.begin() + take, d.end());
    return take > 0 ? std::accumulate(d.begin(), d.begin() + take, 0.0) / static_cast<double>(take)
                    : 0.0;
  }

  int n_;
  std::vector<Individual> members_;
  std::vector<std::vector<double>> distance_;
};

// A plan to improve, with its own random stream (so the result of the local search does not
// depend on which thread runs it).
struct Job {
  Routes routes;
  std::uint64_t seed = 0;
  bool explore = false;         // search with the adaptive penalty first
  Objective before, objective;  // before and after the local search
  Routes original;              // the plan before the local search
  int explored_infeasible = 0;  // unserved fires after the penalised search
  bool done = false;            // false: skipped, the time limit came first
};

Job make_job(Routes routes, std::uint64_t seed, bool explore) {
  Job job;
  job.routes = std::move(routes);
  job.seed = seed;
  job.explore = explore;
  return job;
}

class Memetic {
 public:
  Memetic(const Scenario& s, Rng& rng, const SolveOptions& options, const MemeticParams& params)
      : s_(s),
        rng_(rng),
        options_(options),
        params_(params),
        population_(s.num_fires()),
        neighbours_(search::granular_neighbours(s, std::min(params.granular_k, s.num_fires() - 1),
                                                std::min(params.granular_uavs, s.num_uavs()))),
        groups_(s, neighbours_, {params.regroup_uavs, params.regroup_fires, params.regroup_labels}),
        pool_(worker_count(s, options, params)),
        budget_(options) {
    for (int t = 0; t < pool_.size(); ++t)
      workers_.push_back(std::make_unique<Scratch>(s, neighbours_, options.evaluation.policy));
  }

  SolveResult run();

 private:
  // Threads only pay when a child's local search is long against waking a thread (tens of
  // microseconds, more on a busy machine). Which thread runs a child never changes its result,
  // so this choice cannot change the plan.
  static int worker_count(const Scenario& s, const SolveOptions& options,
                          const MemeticParams& params) {
    return s.num_fires() >= params.parallel_from_fires ? std::max(1, options.threads) : 1;
  }
  // The clock, read without stopping the run: on worker threads, and before optional work (the
  // loop's check, should_stop(), is the one that stops it and records why).
  bool clock_expired() const { return budget_.clock().expired(); }
  // The evaluation budget counts searched plans (admit), checked between batches only: the
  // jobs of a batch all run to the end, so where the run stops never depends on thread timing.
  bool should_stop() {
    return budget_.out_of_time() || budget_.out_of_evaluations() ||
           iterations_ >= params_.max_iterations || since_best_ >= params_.stop_after;
  }
  // At most `wanted` more jobs beside `pending` ones, fewer when the budget has less left.
  int jobs_within_budget(int wanted, std::size_t pending = 0) const {
    const auto pending_jobs = static_cast<std::int64_t>(pending);
    return static_cast<int>(std::min<std::int64_t>(wanted, budget_.evaluations_left(pending_jobs)));
  }

  void start_population(const Routes* warm_start = nullptr);
  Routes random_plan();
  Routes ruined(const Routes& plan);
  Routes crossover(const Individual& a, const Individual& b);
  int tournament(const std::vector<double>& fitness);
  void improve(std::vector<Job>& jobs, bool check_time = false);
  void improve_one(search::LocalSearch& worker, Job& job) const;
  void admit(Job& job, bool count_as_child);
  void regroup_best();
  void select_survivors();
  void adapt_penalty();
  void report_progress();

  const Scenario& s_;
  Rng& rng_;
  const SolveOptions& options_;
  const MemeticParams& params_;
  Population population_;
  search::Neighbours neighbours_;
  RouteGroups groups_;
  // One LocalSearch per pool worker (workers_[w] for worker w), each on its own cache lines:
  // side by side in one vector, one worker's move counter shared a line with the next
  // worker's read-mostly fields (false sharing).
  struct alignas(64) Scratch {
    Scratch(const Scenario& s, const search::Neighbours& n, InfeasiblePolicy p) : search(s, n, p) {}
    search::LocalSearch search;
  };
  std::vector<std::unique_ptr<Scratch>> workers_;
  WorkerPool pool_;
  // The clock, the interrupt and the evaluation budget; it counts the plans searched and admitted.
  SolveBudget budget_;

  Individual best_;
  std::optional<Objective> regrouped_;  // the best's objective when regroup_best() last ran
  // The exploring search's cost: its infeasibility penalty adapts (adapt_penalty()). Every
  // other search runs with the lexicographic objective, kObjective.
  search::CostEvaluator explore_cost_{1.0};
  int best_infeasible_at_batch_ = 0;  // the best's infeasible count when the batch began
  std::int64_t iterations_ = 0, since_best_ = 0, since_restart_ = 0;
  int restarts_ = 0, generations_ = 0;
  int window_children_ = 0, window_feasible_ = 0;
  double last_share_ = 0;
  std::vector<GenerationRecord> history_;
};

Routes Memetic::random_plan() {
  // Each fire to one of its nearest UAV starts at random, each route in deadline order or (half
  // the time) in random order: a cheap, varied start that the local search then repairs.
  const int n = s_.num_fires();
  Routes routes(s_.num_uavs());
  for (int f = 0; f < n; ++f) {
    const auto& near = neighbours_.uavs[f];
    routes[near[rng_.below(near.size())]].push_back(f);
  }
  for (int r = 0; r < static_cast<int>(routes.size()); ++r) {
    if (rng_.bernoulli(0.5)) {
      rng_.shuffle(std::span<int>(routes[r]));
    } else {
      std::stable_sort(routes[r].begin(), routes[r].end(),
                       [&](int a, int b) { return s_.deadline(r, a) < s_.deadline(r, b); });
    }
  }
  return routes;
}

// `plan` with each fire taken out with probability 1/4 (routes keep their order): the local
// search puts them back where they now cost least, a start near `plan` but not at it.
Routes Memetic::ruined(const Routes& plan) {
  Routes out(plan.size());
  for (std::size_t r = 0; r < plan.size(); ++r)
    for (const int f : plan[r])
      if (!rng_.bernoulli(0.25)) out[r].push_back(f);
  return out;
}

// Route-based crossover: each UAV's route comes whole from parent a, or as b's route without
// the fires already taken from a, or (order crossover, OX) as a random segment of a's route at
// its place in a, with b's remaining fires of that route around it in b's order. Fires in no
// child route go to the pool, where the local search's insertion moves place them. Routes stay
// with their UAV, whose start and speed their cost depends on; the OX case recombines orders,
// which matters most with few UAVs (with one UAV the other two cases only clone a parent).
Routes Memetic::crossover(const Individual& a, const Individual& b) {
  const int m = s_.num_uavs();
  enum class From { a_whole, a_segment, b_rest };
  std::vector<From> from(m);
  std::vector<std::pair<int, int>> segment(m);  // [begin, end) in a's route
  std::vector<char> used(s_.num_fires(), 0);
  for (int r = 0; r < m; ++r) {
    const double p = rng_.uniform01();
    const int size = static_cast<int>(a.routes[r].size());
    from[r] = p < 0.4 ? From::a_whole : (p < 0.6 && size >= 2 ? From::a_segment : From::b_rest);
    if (from[r] == From::a_segment) {
      int i = rng_.uniform_int(0, size - 1), j = rng_.uniform_int(0, size - 1);
      if (i > j) std::swap(i, j);
      segment[r] = {i, j + 1};
    } else if (from[r] == From::a_whole) {
      segment[r] = {0, size};
    }
    if (from[r] != From::b_rest)
      for (int k = segment[r].first; k < segment[r].second; ++k) used[a.routes[r][k]] = 1;
  }
  Routes child(m);
  for (int r = 0; r < m; ++r) {
    if (from[r] == From::a_whole) {
      child[r] = a.routes[r];
      continue;
    }
    std::vector<int> rest;
    for (const int f : b.routes[r])
      if (!used[f]) rest.push_back(f);
    for (const int f : rest) used[f] = 1;
    if (from[r] == From::b_rest) {
      child[r] = std::move(rest);
      continue;
    }
    const auto [begin, end] = segment[r];
    const auto before = std::min<std::size_t>(static_cast<std::size_t>(begin), rest.size());
    child[r].assign(rest.begin(), rest.begin() + before);
    child[r].insert(child[r].end(), a.routes[r].begin() + begin, a.routes[r].begin() + end);
    child[r].insert(child[r].end(), rest.begin() + before, rest.end());
  }
  return child;
}

int Memetic::tournament(const std::vector<double>& fitness) {
  const int p = population_.size();
  const int i = static_cast<int>(rng_.below(p)), j = static_cast<int>(rng_.below(p));
  return fitness[j] < fitness[i] ? j : i;
}

// The penalised search explores (a finite penalty lets it trade a served fire for time); a
// second search with an infinite penalty, the true lexicographic objective, then ends every
// child in a local optimum of the objective. A finite penalty alone can leave a plan that
// serves a fire with a long quench (near its deadline) for one that drops it, which the
// objective forbids. Plans of a (re)start are searched with the true objective only.
void Memetic::improve_one(search::LocalSearch& worker, Job& job) const {
  job.done = true;
  Rng rng(job.seed);
  job.original = job.routes;
  job.before = evaluate_objective(s_, job.routes, options_.evaluation.policy);
  if (job.explore) {
    worker.run(job.routes, rng, explore_cost_, &budget_.clock());
    job.explored_infeasible =
        evaluate_objective(s_, job.routes, options_.evaluation.policy).infeasible;
  }
  worker.run(job.routes, rng, kObjective, &budget_.clock());
  job.objective = evaluate_objective(s_, job.routes, options_.evaluation.policy);
  // Serving one more fire on tight deadlines takes steps that serve no more and add much
  // quench time, which neither search takes: ejection chains (docs/memetic.md#ejection-chains-
  // for-the-count) aim at the count alone, and the lexicographic search then repairs the rest.
  if (job.objective.infeasible > 0 && params_.chain_depth > 0 && !clock_expired()) {
    const EjectionChainParams chain{params_.chain_depth, params_.chain_branching,
                                    params_.chain_insertions};
    if (serve_more_by_chains(s_, neighbours_, job.routes, options_.evaluation.policy, rng, chain) >
        0) {
      worker.run(job.routes, rng, kObjective, &budget_.clock());
      job.objective = evaluate_objective(s_, job.routes, options_.evaluation.policy);
    }
  }
}

// Local search on every job, spread over the pool: a free worker takes the next job. Each job
// has its own seed and the worker's scratch keeps nothing from one job to the next, so the
// results are the same whichever worker runs a job, for any number of threads. With
// `check_time`, a job not begun when the time limit is reached is skipped (done = false).
void Memetic::improve(std::vector<Job>& jobs, bool check_time) {
  std::vector<double> cpu_s(params_.timings ? jobs.size() : 0);
  pool_.run(static_cast<int>(jobs.size()), [&](int worker, int j) {
    if (check_time && clock_expired()) return;
    const double begin = params_.timings ? thread_cpu_seconds() : 0;
    improve_one(workers_[worker]->search, jobs[j]);
    if (params_.timings) cpu_s[j] = thread_cpu_seconds() - begin;
  });
  if (params_.timings) params_.timings->push_back({check_time, std::move(cpu_s)});
}

void Memetic::admit(Job& job, bool count_as_child) {
  budget_.count();
  if (count_as_child) {
    ++iterations_;
    ++since_best_;
    ++since_restart_;
    ++window_children_;
    if (job.explored_infeasible <= best_infeasible_at_batch_) ++window_feasible_;
  }
  // The best seen includes plans before their search (never return worse than anything seen).
  if (job.before < best_.objective && job.before < job.objective)
    best_ = {job.original, job.before, {}};
  if (strictly_better(job.objective, best_.objective)) {
    since_best_ = 0;
    since_restart_ = 0;
  }
  if (job.objective < best_.objective) best_ = {job.routes, job.objective, {}};
  population_.add({std::move(job.routes), job.objective, pair_keys(job.routes, s_.num_fires())});
}

// The best plan, re-optimised a group of routes at a time by the set DP of `exact`
// (docs/memetic.md#route-group-re-optimisation) and then by the lexicographic local search,
// joins the population when that made it better. Once per new best (the DP costs milliseconds
// per group, too much for every child), on the calling thread, so the plan does not depend on
// the thread count. The re-optimised plan counts as a plan searched.
void Memetic::regroup_best() {
  if (params_.regroup_uavs <= 0 || clock_expired() || jobs_within_budget(1) < 1) return;
  // Aimed at the count: with every fire served, the local search alone finds the optima
  // (docs/solvers.md), and the DP over loose deadlines is the costliest (many feasible sets).
  if (best_.objective.infeasible == 0) return;
  if (regrouped_ && !(best_.objective < *regrouped_)) return;
  regrouped_ = best_.objective;
  Job job = make_job(best_.routes, rng_.child_seed(), false);
  job.done = true;
  job.original = job.routes;
  job.before = best_.objective;
  if (groups_.improve(job.routes, options_.evaluation.policy, budget_.clock()) == 0) return;
  Rng rng(job.seed);
  workers_[0]->search.run(job.routes, rng, kObjective, &budget_.clock());
  job.objective = evaluate_objective(s_, job.routes, options_.evaluation.policy);
  admit(job, false);
  regrouped_ = best_.objective;
}

void Memetic::select_survivors() {
  while (population_.size() > params_.population) {
    int worst = population_.find_clone();
    if (worst < 0) {
      const auto fitness = population_.biased_fitness(params_.elite, params_.closest);
      worst = static_cast<int>(std::max_element(fitness.begin(), fitness.end()) - fitness.begin());
    }
    population_.erase(worst);
  }
  GenerationRecord record;
  record.generation = generations_++;
  record.best_J = best_.objective.J(options_.evaluation.kappa);
  record.population = population_.size();
  double sum = 0;
  for (int i = 0; i < population_.size(); ++i) {
    sum += population_[i].objective.J(options_.evaluation.kappa);
    record.feasible += population_[i].objective.infeasible == 0;
  }
  record.mean_J = sum / std::max(1, population_.size());
  history_.push_back(record);
}

// Aim the penalty at a target share of children with no more unserved fires than the best.
void Memetic::adapt_penalty() {
  if (window_children_ < 100) return;
  const double share = static_cast<double>(window_feasible_) / window_children_;
  double penalty = explore_cost_.infeasible_penalty();
  if (share < params_.target_feasible - 0.05) penalty *= 1.2;
  if (share > params_.target_feasible + 0.05) penalty *= 0.85;
  explore_cost_ = search::CostEvaluator(std::clamp(penalty, 0.1, 1e7));
  last_share_ = share;
  window_children_ = window_feasible_ = 0;
}

void Memetic::report_progress() {
  if (!options_.progress) return;
  if (!budget_.clock().report_due(params_.progress_every_s)) return;
  std::ostringstream detail;
  detail << "iteration " << iterations_ << ", feasible share " << last_share_ << ", penalty "
         << explore_cost_.infeasible_penalty();
  options_.progress(progress_line("memetic", budget_.clock().elapsed_s(), s_, best_.objective,
                                  options_, detail.str()));
}

// All the start plans form one batch: more jobs to spread over the workers than a batch of
// children, and the same random draws in the same order as building them `batch` at a time
// (nothing between two batches used the Rng), so the plan is the same as with small batches.
// The time limit is checked before each plan's search instead of between batches.
// A warm start (the first start only) is searched with `initial` − 1 other plans, every other
// one a ruined copy of it rather than a random plan: a re-plan's warm start is already good, and
// a population partly around it reaches a cold start's quality in a fraction of the work, while
// the random half keeps the diversity that lets it leave the warm plan's basin (measured in
// docs/dynamic.md#re-plan-latency: all ruined copies missed on one instance of five, half and
// half on none). Restarts stay random. The evaluation budget may cut the other plans, never the
// warm start.
void Memetic::start_population(const Routes* warm_start) {
  population_.clear();
  std::vector<Job> jobs;
  if (warm_start) jobs.push_back(make_job(*warm_start, rng_.child_seed(), false));
  const int others = jobs_within_budget(params_.initial - (warm_start ? 1 : 0), jobs.size());
  for (int j = 0; j < others; ++j)
    jobs.push_back(make_job(warm_start && j % 2 == 0 ? ruined(*warm_start) : random_plan(),
                            rng_.child_seed(), false));
  improve(jobs, true);
  for (auto& job : jobs)
    if (job.done) admit(job, false);
  regroup_best();
  report_progress();
}

SolveResult Memetic::run() {
  // The greedy plan and the warm start are the floor: the result is never worse than either,
  // even when the clock stops the run before their local search.
  Job seed = make_job(greedy_routes(s_), rng_.child_seed(), false);
  best_ = {seed.routes, evaluate_objective(s_, seed.routes, options_.evaluation.policy), {}};
  const Routes* warm_start = checked_initial_routes(s_, options_);
  if (warm_start) {
    const Objective warm = evaluate_objective(s_, *warm_start, options_.evaluation.policy);
    if (warm < best_.objective) best_ = {*warm_start, warm, {}};
  }
  double served = std::max(1, s_.num_fires() - best_.objective.infeasible);
  explore_cost_ = search::CostEvaluator(
      best_.objective.total_quench > 0 ? 2.0 * best_.objective.total_quench / served : 100.0);
  std::vector<Job> first{seed};
  best_infeasible_at_batch_ = best_.objective.infeasible;
  improve(first);
  admit(first[0], false);
  // Restarts begin from random plans only: they are there to leave the basin the search is in,
  // and best_ already keeps the warm start.
  start_population(warm_start);

  while (!should_stop()) {
    if (since_restart_ >= params_.restart_after) {
      ++restarts_;
      since_restart_ = 0;
      start_population();
      continue;
    }
    const auto fitness = population_.biased_fitness(params_.elite, params_.closest);
    std::vector<Job> jobs;
    const int children = jobs_within_budget(params_.batch);
    for (int j = 0; j < children; ++j) {
      const int a = tournament(fitness), b = tournament(fitness);
      jobs.push_back(make_job(crossover(population_[a], population_[b]), rng_.child_seed(), true));
    }
    best_infeasible_at_batch_ = best_.objective.infeasible;
    improve(jobs, true);
    for (auto& job : jobs)
      if (job.done) admit(job, true);
    regroup_best();
    if (population_.size() >= params_.population + params_.generation) select_survivors();
    adapt_penalty();
    report_progress();
  }

  // The loop has just ended: on the clock, on the evaluation limit? Both are asked, for the
  // report (should_stop() asks the second only when the first says no).
  budget_.out_of_time();
  budget_.out_of_evaluations();
  std::uint64_t moves = 0;
  for (const auto& w : workers_) moves += w->search.moves_evaluated();
  SolveResult result{best_.routes, history_, {}};
  result.report.iterations = iterations_;
  result.report.evaluations = budget_.evaluations();
  budget_.record(result.report);
  result.report.extra = {{"restarts", restarts_},
                         {"local_search_moves", moves},
                         {"penalty", explore_cost_.infeasible_penalty()}};
  return result;
}

}  // namespace

namespace {

SolveResult solve_without_crews(const Scenario& scenario, Rng& rng, const SolveOptions& options,
                                const MemeticParams& params) {
  if (scenario.num_fires() == 0 || scenario.num_uavs() == 0) {
    SolveResult trivial{greedy_routes(scenario), {}, {}};
    keep_initial_if_better(scenario, options, trivial);
    return trivial;
  }
  Memetic search(scenario, rng, options, params);
  return search.run();
}

// The share of a time limit the search without crews takes when crews are on; the crew moves
// have the rest (docs/memetic.md#crews).
constexpr double kSearchShareWithCrews = 0.8;

// The best plan without crews, then crew moves on it until none helps or the clock stops them.
SolveResult solve_with_crews(const Scenario& scenario, Rng& rng, const SolveOptions& options,
                             const MemeticParams& params) {
  SolveBudget budget(options);  // the whole solve's clock: the crew moves stop on it
  SolveOptions first = options;
  if (std::isfinite(options.time_limit_s))
    first.time_limit_s = kSearchShareWithCrews * options.time_limit_s;
  // A warm start with crews (a re-plan of a plan with crews) cannot enter the search without
  // them: it is the floor of the crew moves instead.
  const bool crewed_start = options.initial_routes && has_crews(scenario, *options.initial_routes);
  if (crewed_start) first.initial_routes.reset();
  SolveResult result = solve_without_crews(scenario, rng, first, params);
  if (crewed_start) {
    const InfeasiblePolicy policy = options.evaluation.policy;
    if (evaluate_objective(scenario, *options.initial_routes, policy) <
        evaluate_objective(scenario, result.routes, policy))
      result.routes = *options.initial_routes;
  }
  const search::CrewSearchStats stats = search::improve_with_crews(
      scenario, result.routes, options.evaluation.policy, [&] { return budget.out_of_time(); }, rng,
      params.crew_kicks, params.crew_evaluations);
  result.report.extra["crew_moves"] = stats.moves;
  result.report.extra["crew_evaluations"] = stats.evaluations;
  if (budget.out_of_time()) {  // the clock cut the crew moves: the budget says how
    SolveReport cut;
    budget.record(cut);
    result.report.stopped_by_time_limit = cut.stopped_by_time_limit;
    result.report.interrupted = cut.interrupted;
  }
  return result;
}

}  // namespace

SolveResult solve_memetic(const Scenario& scenario, Rng& rng, const SolveOptions& options,
                          const MemeticParams& params) {
  if (params.crews) return solve_with_crews(scenario, rng, options, params);
  return solve_without_crews(scenario, rng, options, params);
}

const OptionTable<MemeticParams>& MemeticSolver::option_table() {
  using P = MemeticParams;
  static const auto table =
      OptionTable<P>()
          .add("population", &P::population, 1, 1000, "mu: survivors after each selection")
          .add("generation", &P::generation, 1, 1000, "lambda: children added before a selection")
          .add("initial", &P::initial, 1, 1000, "random plans built and improved at each (re)start")
          .add("elite", &P::elite, 0, 1000, "individuals protected by cost in the biased fitness")
          .add("closest", &P::closest, 1, 1000, "neighbours averaged in the diversity contribution")
          .add("granular_k", &P::granular_k, 1, 1000, "nearest compatible fires per fire")
          .add("granular_uavs", &P::granular_uavs, 1, 1000, "nearest UAV starts per fire")
          .add("batch", &P::batch, 1, 256,
               "children made and improved together (the parallel unit)")
          .add("parallel_from_fires", &P::parallel_from_fires, 0, 1e6,
               "with fewer fires the solve runs on one thread")
          .add("max_iterations", &P::max_iterations, 0, 1e12, "children in all")
          .add("stop_after", &P::stop_after, 1, 1e12, "children without a new best before stopping")
          .add("restart_after", &P::restart_after, 1, 1e12,
               "children without a new best before a restart")
          .add("target_feasible", &P::target_feasible, 0, 1,
               "target share of children as feasible as the best so far")
          .add("chain_depth", &P::chain_depth, 0, 100,
               "ejection chains: fires placed by one chain (0 = no chains)")
          .add("chain_branching", &P::chain_branching, 1, 100,
               "ejection chains: links followed from each fire")
          .add("chain_insertions", &P::chain_insertions, 1, 1e12,
               "ejection chains: insertions tried per searched plan, over all its chains")
          .add("regroup_uavs", &P::regroup_uavs, 0, 100,
               "route groups re-optimised exactly on each new best: UAVs per group (0 = none)")
          .add("regroup_fires", &P::regroup_fires, 1, RouteGroups::kMaxFires,
               "route groups: candidate fires per group (its routes' and the nearest unserved)")
          .add("regroup_labels", &P::regroup_labels, 1, 1e12,
               "route groups: Pareto labels per group, past which the group is skipped")
          .add("crews", &P::crews, 0, 1,
               "plan crews: several UAVs on one fire (crew moves after the search)")
          .add("crew_kicks", &P::crew_kicks, 0, 1e6,
               "crews: random kicks of the best plan, each followed by crew moves")
          .add("crew_evaluations", &P::crew_evaluations, 1, 1e12,
               "crews: plans scored by the crew moves at most");
  return table;
}

}  // namespace garst
