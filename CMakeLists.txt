cmake_minimum_required(VERSION 3.20)
project(garst VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(GARST_WERROR "Treat warnings as errors" OFF)
option(GARST_TESTS "Build the tests" ON)
option(GARST_BENCH "Build the benchmarks" ON)
option(GARST_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; instruments everything)" OFF)
if(GARST_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GARST_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PROJ REQUIRED IMPORTED_TARGET proj)  # libproj-dev: GeoJSON's local projection

set(GARST_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 reports false -Wrestrict positives inside std::string concatenation (GCC bug 105651).
  list(APPEND GARST_WARNINGS -Wno-restrict)
endif()
if(GARST_WERROR)
  list(APPEND GARST_WARNINGS -Werror)
endif()

# The library: model, evaluator, solvers, I/O. Every source under src/ except the CLI front end.
file(GLOB_RECURSE GARST_LIB_SOURCES CONFIGURE_DEPENDS src/*.cpp)
list(FILTER GARST_LIB_SOURCES EXCLUDE REGEX "/src/(cli|service)/")
add_library(garst_lib STATIC ${GARST_LIB_SOURCES})
# Where scripts/install-deps.sh puts the viewer's basemap data (docs/plots.md#the-offline-basemap);
# GARST_BASEMAP_DIR overrides it at run time. Only this file needs it.
set_source_files_properties(src/plot/basemap.cpp PROPERTIES COMPILE_DEFINITIONS
  "GARST_DEFAULT_BASEMAP_DIR=\"${PROJECT_SOURCE_DIR}/third_party/basemap/node_modules\"")
target_include_directories(garst_lib PUBLIC include)
target_compile_options(garst_lib PRIVATE ${GARST_WARNINGS})
target_compile_definitions(garst_lib PUBLIC GARST_VERSION="${PROJECT_VERSION}")
target_link_libraries(garst_lib PUBLIC nlohmann_json::nlohmann_json Threads::Threads)
target_link_libraries(garst_lib PRIVATE PkgConfig::PROJ)
# Position-independent so that the Python module (python/, a shared object) can link it.
set_target_properties(garst_lib PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Text files built into a target as a generated header (cmake/embed_text.cmake): each NAME=FILE
# becomes a std::string_view garst::plot::resources::NAME.
function(garst_embed_text target header)
  set(inputs "")
  set(files "")
  foreach(pair IN LISTS ARGN)
    string(REPLACE "=" ";" parts "${pair}")
    list(GET parts 1 file)
    list(APPEND files ${file})
    if(inputs)
      string(APPEND inputs "|")
    endif()
    string(APPEND inputs "${pair}")
  endforeach()
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${header} "-DINPUTS=${inputs}"
            -P ${CMAKE_SOURCE_DIR}/cmake/embed_text.cmake
    DEPENDS ${files} ${CMAKE_SOURCE_DIR}/cmake/embed_text.cmake
    VERBATIM)
  target_sources(${target} PRIVATE ${header})
  target_include_directories(${target} PRIVATE ${CMAKE_BINARY_DIR}/generated)
endfunction()

# The HTML viewer's page template (src/plot/html/), built into the library as a generated header.
set(GARST_VIEWER_DIR ${CMAKE_SOURCE_DIR}/src/plot/html)
garst_embed_text(garst_lib ${CMAKE_BINARY_DIR}/generated/viewer_resources.hpp
  kViewerHtml=${GARST_VIEWER_DIR}/viewer.html kViewerJs=${GARST_VIEWER_DIR}/viewer.js
  kViewerCss=${GARST_VIEWER_DIR}/viewer.css)

# COIN-OR CBC/CLP (coinor-libcbc-dev, coinor-libclp-dev): solver exact combines its per-UAV sets
# with an integer program (docs/exact.md#method). Built in when found; without it exact combines
# with its dense tables (slower past 20 fires).
pkg_check_modules(CBC QUIET IMPORTED_TARGET cbc clp)
option(GARST_CBC "Solve exact's combination step with COIN-OR CBC (needs cbc.pc, clp.pc)" ${CBC_FOUND})
if(GARST_CBC)
  if(NOT CBC_FOUND)
    message(FATAL_ERROR "GARST_CBC=ON but no cbc/clp found: install coinor-libcbc-dev coinor-libclp-dev or set -DGARST_CBC=OFF")
  endif()
  target_link_libraries(garst_lib PRIVATE PkgConfig::CBC)
  target_compile_definitions(garst_lib PRIVATE GARST_HAVE_CBC)
endif()
message(STATUS "garst: exact with CBC ${GARST_CBC}")
# MPI (libopenmpi-dev): studies spread their runs over the processes of an mpirun/srun job
# (docs/cluster.md). Built in when found; without it every study runs in one process.
find_package(MPI COMPONENTS CXX QUIET)
option(GARST_MPI "Spread study runs over MPI processes (needs MPI)" ${MPI_CXX_FOUND})
if(GARST_MPI)
  if(NOT MPI_CXX_FOUND)
    message(FATAL_ERROR "GARST_MPI=ON but no MPI found: install libopenmpi-dev or set -DGARST_MPI=OFF")
  endif()
  target_link_libraries(garst_lib PRIVATE MPI::MPI_CXX)
  target_compile_definitions(garst_lib PRIVATE GARST_HAVE_MPI)
endif()
message(STATUS "garst: MPI studies ${GARST_MPI}")

# The planning service (docs/service.md): HTTP with Debian's cpp-httplib, its database in SQLite.
# A library of its own so that the Python module does not link a web server.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
pkg_check_modules(SQLITE REQUIRED IMPORTED_TARGET sqlite3)
file(GLOB GARST_SERVICE_SOURCES CONFIGURE_DEPENDS src/service/*.cpp)
add_library(garst_service STATIC ${GARST_SERVICE_SOURCES})
target_compile_options(garst_service PRIVATE ${GARST_WARNINGS})
target_link_libraries(garst_service PUBLIC garst_lib PRIVATE PkgConfig::HTTPLIB PkgConfig::SQLITE)
# The live map's script (src/service/live/), built in as the viewer's template is.
garst_embed_text(garst_service ${CMAKE_BINARY_DIR}/generated/live_resources.hpp
  kLiveJs=${CMAKE_SOURCE_DIR}/src/service/live/live.js)

# The thin command-line executable: main.cpp and the front end, compiled once as an object
# library that fuzz_cli (fuzz/CMakeLists.txt) links too.
file(GLOB GARST_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cpp)
list(FILTER GARST_CLI_SOURCES EXCLUDE REGEX "/src/cli/main\\.cpp$")
add_library(garst_cli OBJECT ${GARST_CLI_SOURCES})
target_compile_options(garst_cli PRIVATE ${GARST_WARNINGS})
target_include_directories(garst_cli PUBLIC src/cli)
target_link_libraries(garst_cli PUBLIC garst_lib garst_service CLI11::CLI11)
add_executable(garst src/cli/main.cpp)
target_compile_options(garst PRIVATE ${GARST_WARNINGS})
target_link_libraries(garst PRIVATE garst_cli)

if(GARST_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
option(GARST_PYTHON "Build the Python module when pybind11 is found (docs/python.md)" ON)
if(GARST_PYTHON)
  add_subdirectory(python)  # the Python module, when pybind11 is there (docs/python.md)
endif()
if(GARST_BENCH)
  add_subdirectory(bench)
endif()
if(GARST_FUZZ)
  add_subdirectory(fuzz)
endif()
