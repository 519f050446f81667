cmake_minimum_required(VERSION 3.25)
project(hexcomb VERSION 0.1.0 DESCRIPTION "All-hexahedral meshing by pure combinatorics" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HEXCOMB_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(HEXCOMB_BUILD_EXAMPLES "Build the example programs of examples/ (and test them with HEXCOMB_BUILD_TESTS)" ${PROJECT_IS_TOP_LEVEL})
option(HEXCOMB_BUILD_FUZZ "Build the fuzz targets (libFuzzer with clang, corpus replay otherwise)" ${PROJECT_IS_TOP_LEVEL})
option(HEXCOMB_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HEXCOMB_LIBFUZZER "Link fuzz targets against libFuzzer (needs clang)" OFF)
option(HEXCOMB_CGAL_BENCH "Build the optional CGAL comparison benchmark" OFF)
option(HEXCOMB_PYTHON "Build the Python module (python/) where pybind11 and a Python with numpy are found" ON)

include(GNUInstallDirs)
find_package(fmt 9 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 2 REQUIRED)
find_package(Eigen3 3.4 QUIET NO_MODULE)

set(HEXCOMB_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(HEXCOMB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # The kernel's HEXCOMB_ASSERT checks too (kernel/assert.hpp), in every target alike.
  add_compile_definitions(HEXCOMB_ASSERTIONS=1)
endif()
if(HEXCOMB_LIBFUZZER)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# The library: one static library per layer (src/<layer>/*.cpp), each linking
# only the layers it may use (cmake/HexcombLayers.cmake), and the umbrella
# hexcomb::hexcomb that programs and find_package users link.
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/HexcombLayers.cmake)
foreach(layer ${HEXCOMB_LAYERS})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS src/${layer}/*.cpp)
  add_library(hexcomb_${layer} STATIC ${sources})
  add_library(hexcomb::${layer} ALIAS hexcomb_${layer})
  set_target_properties(hexcomb_${layer} PROPERTIES EXPORT_NAME ${layer})
  target_include_directories(hexcomb_${layer} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_options(hexcomb_${layer} PRIVATE ${HEXCOMB_WARNINGS})
  # PUBLIC: a layer's headers include the layers below it.
  foreach(used ${HEXCOMB_LAYER_USES_${layer}})
    target_link_libraries(hexcomb_${layer} PUBLIC hexcomb_${used})
  endforeach()
  target_link_libraries(hexcomb_${layer} PUBLIC fmt::fmt)
  if(HEXCOMB_SANITIZE)
    # A sanitized static library needs the sanitizer runtimes wherever it is
    # linked, including projects that find an installed copy.
    target_link_options(hexcomb_${layer} INTERFACE -fsanitize=address,undefined)
  endif()
endforeach()
# Outside libraries go to the layers that use them; header-only ones stay out
# of the exported link interface.
target_link_libraries(hexcomb_io PRIVATE ZLIB::ZLIB)
target_link_libraries(hexcomb_geometry PRIVATE ZLIB::ZLIB)
if(TARGET Eigen3::Eigen)
  target_link_libraries(hexcomb_geometry PRIVATE $<BUILD_INTERFACE:Eigen3::Eigen>)
  target_compile_definitions(hexcomb_geometry PRIVATE HEXCOMB_HAVE_EIGEN=1)
endif()

# The layering is checked before any layer compiles: a file that includes a
# layer it may not use fails the build, naming file, line and layer
# (cmake/check_layers.cmake; re-run when a header or source changes).
file(GLOB_RECURSE HEXCOMB_LAYERED_FILES CONFIGURE_DEPENDS
     include/hexcomb/*.hpp include/hexcomb/*.h src/*.hpp src/*.h src/*.cpp)
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/hexcomb_layers.checked
  COMMAND ${CMAKE_COMMAND} -DHEXCOMB_SOURCE_ROOT=${CMAKE_CURRENT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_layers.cmake
  COMMAND ${CMAKE_COMMAND} -E touch ${CMAKE_CURRENT_BINARY_DIR}/hexcomb_layers.checked
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/check_layers.cmake ${CMAKE_CURRENT_SOURCE_DIR}/cmake/HexcombLayers.cmake
          ${HEXCOMB_LAYERED_FILES}
  COMMENT "Checking that each layer includes only the layers it may use"
  VERBATIM)
add_custom_target(hexcomb_layers_check DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/hexcomb_layers.checked)
foreach(layer ${HEXCOMB_LAYERS})
  add_dependencies(hexcomb_${layer} hexcomb_layers_check)
endforeach()

add_library(hexcomb INTERFACE)
add_library(hexcomb::hexcomb ALIAS hexcomb)
target_link_libraries(hexcomb INTERFACE hexcomb_mesher hexcomb_io)

# The command-line tool.
file(GLOB HEXCOMB_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cpp)
add_executable(hexcomb_cli ${HEXCOMB_CLI_SOURCES})
set_target_properties(hexcomb_cli PROPERTIES OUTPUT_NAME hexcomb)
target_compile_options(hexcomb_cli PRIVATE ${HEXCOMB_WARNINGS})
add_dependencies(hexcomb_cli hexcomb_layers_check)
target_link_libraries(hexcomb_cli PRIVATE hexcomb::hexcomb nlohmann_json::nlohmann_json CLI11::CLI11)
# CLI11 and nlohmann-json dominate the front end's compile time; every
# subcommand file includes both.
target_precompile_headers(hexcomb_cli PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp> <fmt/format.h>)

if(HEXCOMB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HEXCOMB_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(HEXCOMB_PYTHON)
  add_subdirectory(python)
endif()
if(HEXCOMB_BUILD_FUZZ AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
if(HEXCOMB_CGAL_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

# Installation: find_package(hexcomb) then link hexcomb::hexcomb.
include(CMakePackageConfigHelpers)
list(TRANSFORM HEXCOMB_LAYERS PREPEND hexcomb_ OUTPUT_VARIABLE HEXCOMB_LAYER_TARGETS)
install(TARGETS hexcomb ${HEXCOMB_LAYER_TARGETS} EXPORT hexcombTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS hexcomb_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/hexcomb DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT hexcombTargets NAMESPACE hexcomb:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hexcomb)
configure_package_config_file(cmake/hexcombConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/hexcombConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hexcomb)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/hexcombConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hexcombConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/hexcombConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hexcomb)
