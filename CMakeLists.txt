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
endif()
if(HEXCOMB_LIBFUZZER)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# The library: every translation unit under src/ except the command-line front end.
file(GLOB_RECURSE HEXCOMB_LIBRARY_SOURCES CONFIGURE_DEPENDS src/*.cpp)
list(FILTER HEXCOMB_LIBRARY_SOURCES EXCLUDE REGEX "/src/cli/")
add_library(hexcomb STATIC ${HEXCOMB_LIBRARY_SOURCES})
add_library(hexcomb::hexcomb ALIAS hexcomb)
if(HEXCOMB_SANITIZE)
  # A sanitized static library needs the sanitizer runtimes wherever it is
  # linked, including projects that find an installed copy.
  target_link_options(hexcomb INTERFACE -fsanitize=address,undefined)
endif()
target_include_directories(hexcomb PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_options(hexcomb PRIVATE ${HEXCOMB_WARNINGS})
# Header-only dependencies stay out of the exported link interface.
target_link_libraries(hexcomb PUBLIC fmt::fmt PRIVATE ZLIB::ZLIB $<BUILD_INTERFACE:Boost::boost>)
if(TARGET Eigen3::Eigen)
  target_link_libraries(hexcomb PRIVATE $<BUILD_INTERFACE:Eigen3::Eigen>)
  target_compile_definitions(hexcomb PRIVATE HEXCOMB_HAVE_EIGEN=1)
endif()

# The command-line tool.
file(GLOB HEXCOMB_CLI_SOURCES CONFIGURE_DEPENDS src/cli/*.cpp)
add_executable(hexcomb_cli ${HEXCOMB_CLI_SOURCES})
set_target_properties(hexcomb_cli PROPERTIES OUTPUT_NAME hexcomb)
target_compile_options(hexcomb_cli PRIVATE ${HEXCOMB_WARNINGS})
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
if(HEXCOMB_BUILD_FUZZ AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
if(HEXCOMB_CGAL_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

# Installation: find_package(hexcomb) then link hexcomb::hexcomb.
include(CMakePackageConfigHelpers)
install(TARGETS hexcomb EXPORT hexcombTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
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
