# Read by ctest after the discovered tests exist (TEST_INCLUDE_FILES, tests/CMakeLists.txt).
# A reader that turns super-linear again makes these tests fail on a timeout; they assert no
# wall-clock time themselves (docs/limits.md, "Reading is linear").
set_tests_properties(
  HostileInputs.LongListsOfObjectsAreReadInLinearTime
  HostileInputs.ConvergenceOfAMillionRecordsIsAPictureOfBoundedSize
  PROPERTIES TIMEOUT 60)
