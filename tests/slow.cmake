# Read by ctest after the discovered tests exist (TEST_INCLUDE_FILES, tests/CMakeLists.txt).
#
# Label `slow`: the search-quality tests, which solve tens of instances to measure how often a
# solver finds the optimum or beats another (tens of seconds each in the optimised build, minutes
# under the sanitizers). The normal build runs them (scripts/test.sh runs every test);
# scripts/sanitize.sh leaves them out (ctest -LE slow): they run the code the quicker tests run,
# and what they check is the search, not memory safety. `ctest --test-dir build -L slow` runs
# only these.
#
# COST: ctest -j starts the costliest tests first. Without it a fresh build (no
# Testing/Temporary/CTestCostData.txt yet) starts them in file order, and a long test that starts
# last runs alone on one core at the end. The numbers are seconds in the optimised build.
#
# One call per test: a call with a name ctest does not know changes none of its tests, so a
# renamed test only loses its own label and cost (it then also runs under the sanitizers).
set_tests_properties(MemeticTight.RouteGroupsServeAsManyFiresAsTheOptimumWhenNoGroupIsTheMission PROPERTIES LABELS slow COST 100)
set_tests_properties(MemeticTight.ServesAsManyFiresAsTheOptimumOnTightDeadlines PROPERTIES LABELS slow COST 40)
set_tests_properties(SimulatorPolicies.ReoptimisingIsNotWorseThanNeverReplanningOnAverage PROPERTIES LABELS slow COST 60)
set_tests_properties(WarmStartAtASmallBudget.BeatsAColdStart PROPERTIES LABELS slow COST 18)
set_tests_properties(Memetic.NeverWorseThanGreedy PROPERTIES LABELS slow COST 12)
set_tests_properties(MemeticCrews.OptimalOnTinyInstancesAgainstBruteForce PROPERTIES LABELS slow COST 2)
set_tests_properties(PrioritySolvers.MemeticFindsTheWeightedBruteForceOptimum PROPERTIES LABELS slow COST 2)
set_tests_properties(MemeticSupplies.AtOrBelowTheBruteForceOnAlmostEveryTinyInstance PROPERTIES LABELS slow COST 1)
set_tests_properties(MemeticSupplies.NeverWorseThanGreedysRule PROPERTIES LABELS slow COST 1)
# Long, but not about the quality of a search: every build runs them. (viewer_browser and
# python_tests, added after this file is read, have their COST where they are added.)
set_tests_properties(CliSimulate.SameSeedSameMissionForAnyThreadCount PROPERTIES COST 100)
set_tests_properties(Searching/EvaluationLimit.StopsWithinTheLimitAndRepeats/memetic PROPERTIES COST 40)
set_tests_properties(Bound.NeverAboveAnySolversPlan PROPERTIES COST 30)
set_tests_properties(CliMpi.CtrlCToMpirunLeavesTheFinishedRunsAndSaysSo PROPERTIES COST 14)
set_tests_properties(HostileInputs.EveryReaderSharesTheInputLimit PROPERTIES COST 14)
set_tests_properties(HostileInputs.ConvergenceOfAMillionRecordsIsAPictureOfBoundedSize PROPERTIES COST 11)
