#include <functional>
#include <utility>

#include "garst/solvers/exact.hpp"
#include "garst/solvers/garst_ga.hpp"
#include "garst/solvers/cbba.hpp"
#include "garst/solvers/greedy.hpp"
#include "garst/solvers/random_search.hpp"
#include "garst/solvers/memetic.hpp"
#include "garst/solvers/solver.hpp"
#include "garst/util/error.hpp"

namespace garst {
namespace {

using Factory = std::function<std::unique_ptr<Solver>()>;

// The solvers `garst solve --solver NAME` knows, in the order `--help` lists them.
const std::vector<std::pair<std::string, Factory>>& registry() {
  static const std::vector<std::pair<std::string, Factory>> entries = {
      {"garst", [] { return std::make_unique<GarstSolver>(); }},
      {"greedy", [] { return std::make_unique<GreedySolver>(); }},
      {"exact", [] { return std::make_unique<ExactSolver>(); }},
      {"random", [] { return std::make_unique<RandomSearchSolver>(); }},
      {"cbba", [] { return std::make_unique<CbbaSolver>(); }},
      {"memetic", [] { return std::make_unique<MemeticSolver>(); }},
  };
  return entries;
}

}  // namespace

std::vector<std::string> solver_names() {
  std::vector<std::string> names;
  for (const auto& [name, factory] : registry()) names.push_back(name);
  return names;
}

std::unique_ptr<Solver> make_solver(std::string_view name) {
  for (const auto& [entry, factory] : registry())
    if (entry == name) return factory();
  std::string known;
  for (const auto& n : solver_names()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("unknown solver \"" + std::string(name) + "\" (one of " + known + ")");
}

}  // namespace garst
