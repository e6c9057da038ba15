# libFuzzer targets, one per reader: every fuzz_<name>.cpp here becomes an executable fuzz_<name>.
# Configured only with clang and -DGARST_FUZZ=ON (scripts/fuzz.sh does it); the top level then
# compiles everything with -fsanitize=address,undefined,fuzzer-no-link.
file(GLOB GARST_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
set(GARST_FUZZ_TARGETS "")
foreach(source ${GARST_FUZZ_SOURCES})
  get_filename_component(target ${source} NAME_WE)
  add_executable(${target} ${source})
  target_compile_options(${target} PRIVATE ${GARST_WARNINGS})
  target_link_libraries(${target} PRIVATE garst_lib)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  list(APPEND GARST_FUZZ_TARGETS ${target})
endforeach()
add_custom_target(fuzz_all DEPENDS ${GARST_FUZZ_TARGETS})

# fuzz_cli parses command lines with the front end itself: the CLI's object library (all of
# src/cli/ but main.cpp, CMakeLists.txt), the same objects as garst's.
target_link_libraries(fuzz_cli PRIVATE garst_cli)
