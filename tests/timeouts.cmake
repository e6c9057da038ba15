# Read by ctest after the discovered tests exist (TEST_INCLUDE_FILES, tests/CMakeLists.txt, which
# fills in @GARST_READ_TIMEOUT@: 60 s, 240 s in the sanitizer build).
# A reader that turns super-linear again makes these tests fail on a timeout; they assert no
# wall-clock time themselves (docs/limits.md, "Reading is linear").
set_tests_properties(
  HostileInputs.LongListsOfObjectsAreReadInLinearTime
  HostileInputs.ConvergenceOfAMillionRecordsIsAPictureOfBoundedSize
  PROPERTIES TIMEOUT @GARST_READ_TIMEOUT@)
