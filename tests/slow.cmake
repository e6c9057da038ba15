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
set_tests_properties(Memetic.FindsTheBruteForceOptimumOnTinyInstances PROPERTIES LABELS slow COST 3)
set_tests_properties(MemeticCrews.OptimalOnTinyInstancesAgainstBruteForce PROPERTIES LABELS slow COST 2)
set_tests_properties(PrioritySolvers.MemeticFindsTheWeightedBruteForceOptimum PROPERTIES LABELS slow COST 2)
set_tests_properties(MemeticSupplies.AtOrBelowTheBruteForceOnAlmostEveryTinyInstance PROPERTIES LABELS slow COST 1)
set_tests_properties(MemeticSupplies.NeverWorseThanGreedysRule PROPERTIES LABELS slow COST 1)
# Label `long`: tests whose cost is their size (many instances, or a large one), each running
# code that quicker tests also run under the sanitizers: the thread-count determinism of a
# mission (Memetic.SameSeedSameResultForOneAndTwoThreads and the other CliSimulate tests run the
# same paths), the bound against every solver on 12 instances (Bound.* runs the bound on its own
# and against exact), and 96 replayed missions (the SimulatorReplay and Execution tests run the
# same execution). Under the sanitizers they took 101 s, 91 s and 32 s of the stage's 464 s, so
# scripts/sanitize.sh leaves them out with the slow ones (ctest -LE "slow|long"), as it must to
# keep CI under 30 minutes (docs/contributing.md#ci-stages); the optimised build runs them.
set_tests_properties(CliSimulate.SameSeedSameMissionForAnyThreadCount PROPERTIES LABELS long COST 100)
set_tests_properties(Bound.NeverAboveAnySolversPlan PROPERTIES LABELS long COST 30)
set_tests_properties(SimulatorReplay.EveryExecutedMissionFollowsFromThePhysics PROPERTIES LABELS long)
# Long, but not about the quality of a search, and run everywhere. (viewer_browser and
# python_tests, added after this file is read, have their COST where they are added.)
set_tests_properties(Searching/EvaluationLimit.StopsWithinTheLimitAndRepeats/memetic PROPERTIES COST 40)
set_tests_properties(CliMpi.CtrlCToMpirunLeavesTheFinishedRunsAndSaysSo PROPERTIES COST 14)
set_tests_properties(HostileInputs.EveryReaderSharesTheInputLimit PROPERTIES COST 14)
set_tests_properties(HostileInputs.ConvergenceOfAMillionRecordsIsAPictureOfBoundedSize PROPERTIES COST 11)
