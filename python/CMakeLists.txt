# The Python module `hexcomb` (pybind11): surfaces and hex meshes as numpy
# arrays, the library's analyses as dicts shaped like the CLI's JSON, meshio
# interop.  Built when pybind11 and a Python with numpy are found; the tests
# run with that same interpreter.

# A sanitized extension cannot be loaded into an unsanitized interpreter (the
# ASan runtime must come first in the process, and libFuzzer's coverage hooks
# have no runtime there), so sanitized and fuzzing builds leave the module out.
if(HEXCOMB_SANITIZE OR HEXCOMB_LIBFUZZER)
  message(STATUS "hexcomb Python module: off in sanitized and libFuzzer builds")
  return()
endif()

# The interpreter: HEXCOMB_PYTHON_EXECUTABLE when given, else the first of
# python3 on PATH (the one a plain find of pybind11 would take) and Debian's
# /usr/bin/python3 that imports numpy.  A PATH python3 can be a private one
# without numpy (pyenv) while apt's numpy and meshio live under /usr/bin/python3.
set(HEXCOMB_PYTHON_EXECUTABLE "" CACHE FILEPATH "Python interpreter for the hexcomb module (must import numpy)")
if(HEXCOMB_PYTHON_EXECUTABLE)
  set(candidates ${HEXCOMB_PYTHON_EXECUTABLE})
else()
  find_program(HEXCOMB_PATH_PYTHON NAMES python3 NO_CACHE)
  set(candidates ${HEXCOMB_PATH_PYTHON} /usr/bin/python3)
endif()
set(chosen)
foreach(python IN LISTS candidates)
  if(EXISTS ${python})
    execute_process(COMMAND ${python} -c "import numpy" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
    if(rc EQUAL 0)
      set(chosen ${python})
      break()
    endif()
  endif()
endforeach()
if(NOT chosen)
  message(STATUS "hexcomb Python module: off (no Python with numpy among: ${candidates})")
  return()
endif()

set(Python_EXECUTABLE ${chosen})
find_package(Python 3.8 COMPONENTS Interpreter Development.Module QUIET)
if(NOT Python_FOUND)
  message(STATUS "hexcomb Python module: off (${chosen} has no development headers: python3-dev)")
  return()
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "hexcomb Python module: off (pybind11 not found: pybind11-dev)")
  return()
endif()
message(STATUS "hexcomb Python module: on, for ${Python_EXECUTABLE} (Python ${Python_VERSION}, pybind11 ${pybind11_VERSION})")

# The static layers end up inside a shared object.
list(TRANSFORM HEXCOMB_LAYERS PREPEND hexcomb_ OUTPUT_VARIABLE layer_targets)
set_target_properties(${layer_targets} PROPERTIES POSITION_INDEPENDENT_CODE ON)

pybind11_add_module(hexcomb_python MODULE NO_EXTRAS hexcomb_module.cpp)
set_target_properties(hexcomb_python PROPERTIES OUTPUT_NAME hexcomb LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/module)
target_compile_options(hexcomb_python PRIVATE ${HEXCOMB_WARNINGS})
target_link_libraries(hexcomb_python PRIVATE hexcomb::hexcomb)
add_dependencies(hexcomb_python hexcomb_layers_check)

# Installed where the interpreter looks under the install prefix: its own
# scheme's platlib relative to the prefix (Debian's posix_local scheme adds a
# "local/" that the /usr/local prefix already holds).
execute_process(
  COMMAND ${Python_EXECUTABLE} -c
    "import sysconfig; s = sysconfig.get_default_scheme() if hasattr(sysconfig, 'get_default_scheme') else ''; p = sysconfig.get_path('platlib', vars={'base': '', 'platbase': ''}).lstrip('/'); print(p[len('local/'):] if s == 'posix_local' and p.startswith('local/') else p)"
  OUTPUT_VARIABLE site OUTPUT_STRIP_TRAILING_WHITESPACE)
set(HEXCOMB_PYTHON_INSTALL_DIR ${site} CACHE STRING "Where the hexcomb Python module is installed, relative to the prefix")
install(TARGETS hexcomb_python LIBRARY DESTINATION ${HEXCOMB_PYTHON_INSTALL_DIR})

if(NOT HEXCOMB_BUILD_TESTS)
  return()
endif()
# One ctest test per TestCase of tests/test_hexcomb.py, run by the module's
# interpreter with the built module first on its path.  A test whose outside
# package is missing (meshio) prints the skip marker (tests/needs_program.hpp).
set(test_env PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}/module:${CMAKE_CURRENT_SOURCE_DIR}/tests
             HEXCOMB_CLI=$<TARGET_FILE:hexcomb_cli> HEXCOMB_CORPUS_DIR=${PROJECT_SOURCE_DIR}/corpus
             HEXCOMB_TEST_SCRATCH_DIR=${CMAKE_CURRENT_BINARY_DIR}/scratch
             HEXCOMB_EXAMPLE=${PROJECT_SOURCE_DIR}/examples/python/mesh_surface.py)
foreach(case Surface_test Info_test Chords_test Mesh_test Check_test Sheets_test Errors_test Meshio_test Example_test)
  add_test(NAME python:${case} COMMAND ${Python_EXECUTABLE} -m unittest -v test_hexcomb.${case}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python:${case} PROPERTIES LABELS python ENVIRONMENT "${test_env}" TIMEOUT 300
                       SKIP_REGULAR_EXPRESSION "hexcomb-test-skipped:")
endforeach()
# The module as installed: cmake --install into a scratch prefix, then imported from there.
add_test(NAME python:installed
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DPYTHON=${Python_EXECUTABLE}
                 -DSITE=${HEXCOMB_PYTHON_INSTALL_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install_test
                 -DSURFACE=${PROJECT_SOURCE_DIR}/corpus/named/cube.txt -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/installed.cmake)
set_tests_properties(python:installed PROPERTIES LABELS "python;install")
