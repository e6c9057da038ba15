# The Python module `garst` (docs/python.md): pybind11 bindings of garst_lib, built when pybind11
# and the interpreter are found; without them the rest of the build is unchanged.
# The interpreter defaults to Debian's /usr/bin/python3 (the one with python3-numpy and
# python3-pytest), not the first python3 on PATH; -DPython3_EXECUTABLE=... picks another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the garst module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development)
if(NOT Python3_FOUND)
  message(STATUS "garst Python module: not built (no Python 3 interpreter with its headers)")
  return()
endif()
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "garst Python module: not built (pybind11 not found; Debian: pybind11-dev)")
  return()
endif()
message(STATUS "garst Python module: built for ${Python3_EXECUTABLE}")

file(GLOB GARST_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# NO_EXTRAS: no link-time optimisation (the library it links is built without), no stripping.
pybind11_add_module(_garst NO_EXTRAS ${GARST_PY_SOURCES})
target_compile_options(_garst PRIVATE ${GARST_WARNINGS})
target_link_libraries(_garst PRIVATE garst_lib)
# build/python/garst is the importable package: the compiled module beside the Python files.
set(GARST_PY_PACKAGE ${CMAKE_CURRENT_BINARY_DIR}/garst)
set_target_properties(_garst PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${GARST_PY_PACKAGE})
foreach(file __init__.py __init__.pyi py.typed plotting.py)
  configure_file(garst/${file} ${GARST_PY_PACKAGE}/${file} COPYONLY)
endforeach()

if(GARST_TESTS)
  add_test(NAME python_tests
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
  set_tests_properties(python_tests PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};GARST_CLI=$<TARGET_FILE:garst>;GARST_DATA=${PROJECT_SOURCE_DIR}/data"
    TIMEOUT 600 COST 29)  # started among the first (COST: tests/slow.cmake)
  # pip install . (a venv, a wheel, a user install) reusing this build: docs/python.md#install.
  add_test(NAME python_install
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/python/install_test.sh ${PROJECT_SOURCE_DIR}
                   ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/install_test)
  set_tests_properties(python_install PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 COST 26)
endif()
