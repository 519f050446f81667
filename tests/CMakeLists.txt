find_package(doctest 2.4 REQUIRED)
include(doctest)

add_library(hexcomb_doctest_main OBJECT doctest_main.cpp)
target_link_libraries(hexcomb_doctest_main PRIVATE doctest::doctest)

# One doctest program per source file, its test cases discovered by ctest.
function(hexcomb_add_test_program src prefix label)
  get_filename_component(name ${src} NAME_WE)
  set(target ${prefix}${name})
  add_executable(${target} ${src} $<TARGET_OBJECTS:hexcomb_doctest_main>)
  target_link_libraries(${target} PRIVATE hexcomb::hexcomb doctest::doctest)
  target_compile_definitions(${target} PRIVATE HEXCOMB_CORPUS_DIR="${PROJECT_SOURCE_DIR}/corpus"
                                               HEXCOMB_CLI="$<TARGET_FILE:hexcomb_cli>"
                                               HEXCOMB_TEST_SCRATCH_DIR="${CMAKE_CURRENT_BINARY_DIR}/scratch")
  # src/ for the library's internal headers ("strategy/cavity.hpp"), which
  # are not installed.
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
  add_dependencies(${target} hexcomb_cli)
  # A test without the outside program it needs says so (needs_program.hpp):
  # skipped, not passed.
  doctest_discover_tests(${target} TEST_PREFIX "${target}:"
                         PROPERTIES LABELS ${label} SKIP_REGULAR_EXPRESSION "hexcomb-test-skipped:")
endfunction()

# tests/test_*.cpp: the default suite, one program per area.
file(GLOB HEXCOMB_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src ${HEXCOMB_TEST_SOURCES})
  hexcomb_add_test_program(${src} "" unit)
endforeach()

# tests/long/test_*.cpp: long corpus sweeps, labelled "long" and left out of
# the default run (ctest -LE long); run them with ctest -L long.
file(GLOB HEXCOMB_LONG_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/long/test_*.cpp)
foreach(src ${HEXCOMB_LONG_TEST_SOURCES})
  hexcomb_add_test_program(${src} long_ long)
endforeach()

# End-to-end checks of the command-line contract (exit codes, messages, JSON).
file(GLOB HEXCOMB_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cmake)
foreach(script ${HEXCOMB_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli:${name}
           COMMAND ${CMAKE_COMMAND} -DHEXCOMB=$<TARGET_FILE:hexcomb_cli> -DCORPUS=${PROJECT_SOURCE_DIR}/corpus
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_${name} -P ${script})
  set_tests_properties(cli:${name} PROPERTIES LABELS cli)
endforeach()

# The layering (cmake/HexcombLayers.cmake): the tree keeps it, and the check
# fails, naming file, line and layer, on a fixture tree that breaks it.
add_test(NAME layers:includes
         COMMAND ${CMAKE_COMMAND} -DHEXCOMB_SOURCE_ROOT=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
add_test(NAME layers:upward_include_fails
         COMMAND ${CMAKE_COMMAND} -DCHECK=${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake
                 -DFIXTURE=${CMAKE_CURRENT_SOURCE_DIR}/layers/upward -P ${CMAKE_CURRENT_SOURCE_DIR}/layers/expect_violations.cmake)
set_tests_properties(layers:includes layers:upward_include_fails PROPERTIES LABELS layers)

# find_package(hexcomb) from an installed tree works for a downstream project.
add_test(NAME install:find_package
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install_test -P ${CMAKE_CURRENT_SOURCE_DIR}/install/find_package.cmake)
set_tests_properties(install:find_package PROPERTIES LABELS install)
