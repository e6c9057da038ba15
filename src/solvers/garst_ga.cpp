#include "garst/solvers/garst_ga.hpp"

#include <algorithm>
#include <functional>
#include <unordered_set>

#include "garst/solvers/budget.hpp"
#include "garst/solvers/ga_operators.hpp"
#include "garst/solvers/greedy.hpp"
#include "garst/solvers/warm_start.hpp"
#include "garst/util/stopwatch.hpp"

namespace garst {
namespace {

// The paper's individual: a two-part chromosome and its fitness J. (memetic.cpp has its own
// population of route plans with broken-pairs distances; the two share no operation, so they
// share no type.)
struct ScoredChromosome {
  Chromosome chromosome;
  Objective objective;
  double J = 0;  // the paper's fitness
};
using Chromosomes = std::vector<ScoredChromosome>;

struct ChromosomeHash {
  std::size_t operator()(const Chromosome& c) const {
    std::size_t h = 0x9E3779B97F4A7C15ULL;
    auto mix = [&h](int v) { h = (h ^ static_cast<std::size_t>(v)) * 0x100000001B3ULL; };
    for (int f : c.order) mix(f);
    for (int k : c.counts) mix(k + 1'000'003);
    return h;
  }
};

double mean_J(const Chromosomes& p) {
  double sum = 0;
  for (const auto& x : p) sum += x.J;
  return p.empty() ? 0.0 : sum / static_cast<double>(p.size());
}

// Fitness order: the paper selects and keeps chromosomes by J. A stable sort keeps ties in the
// order the chromosomes were made, so a run is reproducible.
void sort_by_fitness(Chromosomes& p) {
  std::stable_sort(p.begin(), p.end(),
                   [](const ScoredChromosome& a, const ScoredChromosome& b) { return a.J < b.J; });
}

// One run of the GA: the state shared by its steps.
class GarstRun {
 public:
  GarstRun(const Scenario& s, const GarstParams& params, const SolveOptions& options, Rng& rng,
           SolveBudget& budget)
      : s_(s), params_(params), eval_(options.evaluation), rng_(rng), budget_(budget) {}

  ScoredChromosome score(Chromosome c) {
    budget_.count();
    const Objective o = evaluate_objective(s_, c.order, c.counts, eval_.policy);
    ScoredChromosome x{std::move(c), o, o.J(eval_.kappa)};
    // The answer is the best chromosome ever evaluated by the lexicographic objective, not by
    // J: near a deadline one quench time can exceed κ (docs/model.md#objective).
    if (!have_best_ || x.objective < best_.objective) {
      best_ = x;
      have_best_ = true;
    }
    return x;
  }

  // Generation 0: the warm start's chromosome (if any), the greedy seed, then random chromosomes
  // kept only with at most
  // max_initial_infeasible infeasible tasks. A slot gets initial_tries draws; when none passes,
  // it takes the best draw by the lexicographic objective (the paper does not say what happens
  // when the filter cannot be met, e.g. in crowded scenarios where every order misses some fire).
  // The warm start is one of the N, not an extra one; the elites keep it (or better) to the end.
  Chromosomes initial_population(const Routes* warm_start) {
    Chromosomes p;
    const int n = s_.num_fires(), m = s_.num_uavs();
    if (warm_start && params_.population > 0) p.push_back(score(to_chromosome(*warm_start, n)));
    if (params_.greedy_seed && static_cast<int>(p.size()) < params_.population)
      p.push_back(score(to_chromosome(greedy_routes(s_), n)));
    while (static_cast<int>(p.size()) < params_.population) {
      ScoredChromosome slot = score(ga::random_chromosome(n, m, rng_));
      for (int t = 1;
           t < params_.initial_tries && slot.objective.infeasible > params_.max_initial_infeasible;
           ++t) {
        ScoredChromosome draw = score(ga::random_chromosome(n, m, rng_));
        if (draw.objective < slot.objective) slot = std::move(draw);
      }
      p.push_back(std::move(slot));
    }
    return p;
  }

  // Mutation (Algorithm 1, lines 5–7): every offspring draws rand; it is mutated when
  // rand < μ or its infeasible-task ratio exceeds γ, then scored again.
  ScoredChromosome maybe_mutate(ScoredChromosome child) {
    const bool by_chance = rng_.bernoulli(params_.mutation_rate);
    const int n = s_.num_fires();
    const bool too_infeasible =
        n > 0 && static_cast<double>(child.objective.infeasible) / n > params_.infeasible_ratio;
    if (!by_chance && !too_infeasible) return child;
    Chromosome c = std::move(child.chromosome);
    ga::swap_mutation(c, ga::mutation_target(s_, c, eval_.policy), rng_);
    return score(std::move(c));
  }

  // One generation: `current` sorted by fitness. Parents = the best `population` chromosomes;
  // every unordered pair (i < j, in fitness order) crosses with probability crossover_rate and
  // gives two children; pairs that do not cross give none (the elites already carry the parents
  // on). Next generation = the elites, then the offspring not already present.
  Chromosomes next_generation(const Chromosomes& current) {
    const int parents = std::min<int>(params_.population, static_cast<int>(current.size()));
    const int elites = std::clamp(params_.elites, 0, static_cast<int>(current.size()));
    Chromosomes next(current.begin(), current.begin() + elites);
    std::unordered_set<Chromosome, ChromosomeHash> present;
    for (const auto& e : next) present.insert(e.chromosome);
    auto add = [&](ScoredChromosome child) {
      if (present.insert(child.chromosome).second) next.push_back(std::move(child));
    };
    for (int i = 0; i < parents; ++i)
      for (int j = i + 1; j < parents; ++j) {
        if (!rng_.bernoulli(params_.crossover_rate)) continue;
        auto [first, second] = ga::crossover(current[i].chromosome, current[j].chromosome, rng_);
        ScoredChromosome a = maybe_mutate(score(std::move(first)));
        ScoredChromosome b = maybe_mutate(score(std::move(second)));
        add(std::move(a));
        add(std::move(b));
      }
    return next;
  }

  const ScoredChromosome& best() const { return best_; }

 private:
  const Scenario& s_;
  const GarstParams& params_;
  EvaluationOptions eval_;
  Rng& rng_;
  SolveBudget& budget_;  // counts every chromosome scored
  ScoredChromosome best_;
  bool have_best_ = false;
};

GenerationRecord record(int generation, const Chromosomes& p) {
  GenerationRecord r;
  r.generation = generation;
  r.best_J = p.empty() ? 0.0 : p.front().J;  // p is sorted by fitness
  r.mean_J = mean_J(p);
  r.feasible = static_cast<int>(std::count_if(
      p.begin(), p.end(), [](const ScoredChromosome& x) { return x.objective.infeasible == 0; }));
  r.population = static_cast<int>(p.size());
  return r;
}

}  // namespace

const OptionTable<GarstParams>& GarstSolver::option_table() {
  using P = GarstParams;
  static const auto table =
      OptionTable<P>()
          .add("population", &P::population, 0, 1000, "N: initial population, also the parents P")
          .add("generations", &P::generations, 0, 1e6, "N_g: generations")
          .add("crossover_rate", &P::crossover_rate, 0, 1,
               "probability that a pair of parents crosses")
          .add("mutation_rate", &P::mutation_rate, 0, 1, "mu: probability of mutating an offspring")
          .add("infeasible_ratio", &P::infeasible_ratio, 0, 1,
               "gamma: mutate every offspring with (infeasible fires)/n above it")
          .add("elites", &P::elites, 0, 1000, "best chromosomes passed on unchanged")
          .add("max_initial_infeasible", &P::max_initial_infeasible, 0, 1e6,
               "a random initial chromosome is kept with at most this many infeasible fires")
          .add("initial_tries", &P::initial_tries, 1, 1e6,
               "random draws per initial slot before taking the best seen")
          .add("greedy_seed", &P::greedy_seed, 0, 1,
               "seed the initial population with greedy's plan");
  return table;
}

long nominal_evaluations(const GarstParams& params) {
  const long p = params.population;
  return p + static_cast<long>(params.generations) * p * (p - 1);
}

SolveResult GarstSolver::solve(const Scenario& scenario, Rng& rng,
                               const SolveOptions& options) const {
  SolveBudget budget(options);
  const Routes* warm_start = checked_initial_routes(scenario, options);
  GarstRun run(scenario, params_, options, rng, budget);
  SolveResult result;
  Chromosomes population = run.initial_population(warm_start);
  sort_by_fitness(population);
  result.history.push_back(record(0, population));
  const auto initial = result.history.front();

  int generation = 0;
  while (generation < params_.generations) {
    if (budget.out_of_time()) break;  // checked between generations only
    // The evaluation budget too: a generation once begun is finished, so a run may pass the
    // limit by one generation's evaluations (docs/garst-ga.md#warm-start-and-budget).
    if (budget.out_of_evaluations()) break;
    population = run.next_generation(population);
    sort_by_fitness(population);
    result.history.push_back(record(++generation, population));
    if (options.progress && !population.empty() &&
        budget.clock().report_due(params_.progress_every_s)) {
      const Chromosome& best = population.front().chromosome;
      const Objective o =
          evaluate_objective(scenario, best.order, best.counts, options.evaluation.policy);
      options.progress(progress_line("garst", budget.clock().elapsed_s(), scenario, o, options,
                                     "generation " + std::to_string(generation) + "/" +
                                         std::to_string(params_.generations)));
    }
  }

  if (population.empty()) {  // population 0: nothing was evaluated
    result.routes.assign(scenario.num_uavs(), {});
  } else {
    result.routes = to_routes(run.best().chromosome);
  }
  // to_chromosome may make a warm start worse (it gives every UAV a fire), so the plan itself is
  // the floor, not only its chromosome.
  keep_initial_if_better(scenario, options, result);
  result.report.iterations = generation;
  result.report.evaluations = budget.evaluations();
  budget.record(result.report);
  result.report.initial_population = initial;
  result.report.final_population = result.history.back();
  return result;
}

}  // namespace garst
