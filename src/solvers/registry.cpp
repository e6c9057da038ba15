#include <functional>
#include <map>
#include <mutex>
#include <utility>

#include "garst/solvers/cbba.hpp"
#include "garst/solvers/exact.hpp"
#include "garst/solvers/garst_ga.hpp"
#include "garst/solvers/greedy.hpp"
#include "garst/solvers/memetic.hpp"
#include "garst/solvers/random_search.hpp"
#include "garst/solvers/runtime_solvers.hpp"
#include "garst/solvers/solver.hpp"
#include "garst/util/error.hpp"
#include "supplied.hpp"

namespace garst {
namespace {

struct Entry {
  SolverInfo info;
  std::function<std::unique_ptr<Solver>(const OptionMap&)> make;
};

// A solver class S with `S::Params` and `S::option_table()` (see solvers/options.hpp).
template <class S>
Entry entry(std::string name, std::string summary) {
  Entry e{{name, std::move(summary), S::option_table().describe()}, {}};
  e.make = [name](const OptionMap& options) {
    return std::make_unique<S>(S::option_table().fill(name, options));
  };
  return e;
}

// The solvers `garst solve --solver NAME` knows, in the order `--help` and `garst solvers` list
// them. A new solver is one line here (docs/contributing.md#adding-a-solver).
const std::vector<Entry>& registry() {
  static const std::vector<Entry> entries = {
      entry<GarstSolver>("garst",
                         "the paper's genetic algorithm, faithful; one UAV per fire "
                         "(docs/garst-ga.md)"),
      entry<GreedySolver>("greedy",
                          "the UAV free earliest takes the reachable fire adding the least quench; "
                          "crews (joining or starting one) with --option crews=true"),
      entry<ExactSolver>("exact",
                         "proves the optimum over plans of one UAV per fire by dynamic "
                         "programming; over plans with crews on small instances with --option "
                         "crews=true; with tanks and stops on small instances, over plans that "
                         "visit a fire at most max_visits times (docs/exact.md)"),
      entry<RandomSearchSolver>("random",
                                "random chromosomes with the GA's evaluation budget; one UAV per "
                                "fire"),
      entry<CbbaSolver>("cbba",
                        "Consensus-Based Bundle Algorithm, decentralised auction; one UAV per fire "
                        "(docs/cbba.md)"),
      entry<MemeticSolver>("memetic",
                           "hybrid genetic search with granular local search; crews (several UAVs "
                           "on a fire) with --option crews=true (docs/memetic.md)"),
  };
  return entries;
}

const Entry& find(std::string_view name) {
  for (const Entry& e : registry())
    if (e.info.name == name) return e;
  std::string known;
  for (const auto& n : solver_names()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("unknown solver \"" + std::string(name) + "\" (one of " + known + ")");
}

}  // namespace

std::vector<SolverInfo> solver_catalogue() {
  std::vector<SolverInfo> out;
  for (const Entry& e : registry()) out.push_back(e.info);
  return out;
}

std::vector<std::string> solver_names() {
  std::vector<std::string> names;
  for (const Entry& e : registry()) names.push_back(e.info.name);
  return names;
}

namespace {

// The solvers add_runtime_solver added, by name.
struct RuntimeSolvers {
  std::mutex mutex;
  std::map<std::string, SolverFactory, std::less<>> factories;
};
RuntimeSolvers& runtime_solvers() {
  static RuntimeSolvers added;
  return added;
}

bool is_built_in(std::string_view name) {
  for (const Entry& e : registry())
    if (e.info.name == name) return true;
  return false;
}

}  // namespace

std::unique_ptr<Solver> make_solver(std::string_view name, const OptionMap& options) {
  if (!is_built_in(name)) {
    RuntimeSolvers& added = runtime_solvers();
    SolverFactory make;
    {
      const std::lock_guard lock(added.mutex);
      const auto it = added.factories.find(name);
      if (it != added.factories.end()) make = it->second;
    }
    if (make) {
      if (!options.empty())
        throw InputError("solver \"" + std::string(name) + "\" takes no options (got " +
                         options.begin()->first + ")");
      return make();
    }
  }
  // Every built-in solver plans with water and batteries through the refill rule
  // (solvers/supplied.hpp); a scenario without them goes straight to the solver.
  const auto crews = options.find("crews");
  const bool wants_crews =
      crews != options.end() &&
      (crews->second.is_boolean() ? crews->second.get<bool>() : crews->second == 1);
  return with_supplies(find(name).make(options), name == "memetic", name == "exact", wants_crews);
}

void add_runtime_solver(const std::string& name, SolverFactory make) {
  RuntimeSolvers& added = runtime_solvers();
  const std::lock_guard lock(added.mutex);
  if (is_built_in(name) || added.factories.count(name) > 0)
    throw InputError("solver name \"" + name + "\" is taken: give your solver another name");
  added.factories.emplace(name, std::move(make));
}

void remove_runtime_solver(const std::string& name) {
  RuntimeSolvers& added = runtime_solvers();
  const std::lock_guard lock(added.mutex);
  added.factories.erase(name);
}

}  // namespace garst
