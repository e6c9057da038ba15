#include <gtest/gtest.h>

#include <string>

#include "garst/mission/simulator.hpp"
#include "garst/schedule/evaluator.hpp"
#include "garst/util/choices.hpp"

namespace garst {
namespace {

TEST(Choices, EveryValueHasOneNameThatReadsBackAsIt) {
  for (const InfeasiblePolicy p : {InfeasiblePolicy::skip, InfeasiblePolicy::visit})
    EXPECT_EQ(value_named(kInfeasiblePolicies, name_of(kInfeasiblePolicies, p)), p);
  using mission::ReplanPolicy;
  for (const ReplanPolicy p : {ReplanPolicy::reoptimise, ReplanPolicy::insert, ReplanPolicy::none})
    EXPECT_EQ(value_named(mission::kReplanPolicies, mission::policy_name(p)), p);
  // The names the files and the docs use (docs/formats.md, docs/dynamic.md).
  EXPECT_EQ(name_of(kInfeasiblePolicies, InfeasiblePolicy::visit), "visit");
  EXPECT_EQ(mission::policy_name(ReplanPolicy::reoptimise), "reoptimise");
}

TEST(Choices, AnUnknownNameIsNone) {
  EXPECT_FALSE(value_named(kInfeasiblePolicies, "Skip").has_value());  // exact, as in files
  EXPECT_FALSE(value_named(kInfeasiblePolicies, "").has_value());
  EXPECT_FALSE(value_named(mission::kReplanPolicies, "never").has_value());
}

TEST(Choices, TheNamesInAMessageFollowTheTable) {
  EXPECT_EQ(names_text(kInfeasiblePolicies), "skip or visit");
  EXPECT_EQ(names_text(mission::kReplanPolicies), "reoptimise, insert or none");
}

}  // namespace
}  // namespace garst
