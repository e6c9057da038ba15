find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)

# One test binary mirroring the sources: tests/<area>/test_*.cpp.
file(GLOB_RECURSE GARST_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(garst_tests ${GARST_TEST_SOURCES})
# Compiled eight files at a time (a unity build): each file alone spends most of its time on the
# same gtest and nlohmann templates, so batches take about a third less CPU, in both CI builds
# (docs/contributing.md#ci-stages). -DGARST_UNITY_TESTS=OFF compiles file by file, for quicker
# rebuilds while one test file changes.
option(GARST_UNITY_TESTS "Compile the tests in batches (a unity build)" ON)
if(GARST_UNITY_TESTS)
  set_target_properties(garst_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
endif()
target_compile_options(garst_tests PRIVATE ${GARST_WARNINGS})
target_link_libraries(garst_tests PRIVATE garst_lib garst_service GTest::gtest GTest::gtest_main rapidcheck)
target_include_directories(garst_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(garst_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/cli)
target_include_directories(garst_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/study)  # run_codec.hpp
if(GARST_MPI)  # tests/cli/test_cmd_mpi.cpp starts the studies under mpirun; without MPI it skips
  target_compile_definitions(garst_tests PRIVATE GARST_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
target_compile_definitions(garst_tests PRIVATE
  GARST_BINARY="$<TARGET_FILE:garst>"
  GARST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(garst_tests garst)

include(GoogleTest)
# NO_PRETTY_VALUES: ctest names a parameterised case by its gtest name (every suite gives its
# cases names), not by a print of its parameter, which for a struct is a byte dump with addresses.
gtest_discover_tests(garst_tests DISCOVERY_TIMEOUT 60 NO_PRETTY_VALUES)

# The HTML viewer in headless Chromium with the network off (tests/plot/viewer_browser_test.py);
# skipped, with the reason, when chromium, chromium-driver or libjs-leaflet is missing.
add_test(NAME viewer_browser
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/plot/viewer_browser_test.py
          $<TARGET_FILE:garst> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/viewer_browser)
set_tests_properties(viewer_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 COST 33)  # COST: tests/slow.cmake
# garst serve over loopback: the docs' curl examples, the token, the errors, and SIGKILL during a
# stream of events (tests/service/test_service.py, docs/service.md).
add_test(NAME service
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/service/test_service.py
          $<TARGET_FILE:garst> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/service)
set_tests_properties(service PROPERTIES TIMEOUT 300)
# The live map in headless Chromium, following a mission as events arrive; skipped without
# chromium, chromium-driver or libjs-leaflet (tests/service/test_live_map.py).
add_test(NAME live_map
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/service/test_live_map.py
          $<TARGET_FILE:garst> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/live_map)
set_tests_properties(live_map PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
# The layers of docs/contributing.md: every include of include/ and src/ goes up its table.
add_test(NAME layers COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_layers.py
                             ${PROJECT_SOURCE_DIR})
# Per-test timeouts, set once discovery has made the tests (after the include file above).
# The sanitizer build (scripts/sanitize.sh) runs several times slower, so its limits are 4× as long;
# a quadratic reader still overruns them (it took minutes in an optimised build).
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  set(GARST_READ_TIMEOUT 240)
else()
  set(GARST_READ_TIMEOUT 60)
endif()
configure_file(timeouts.cmake ${CMAKE_CURRENT_BINARY_DIR}/timeouts.cmake @ONLY)
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/timeouts.cmake)
# The search-quality tests carry the label `slow` (tests/slow.cmake): the sanitizer build leaves
# them out.
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/slow.cmake)
