cmake_minimum_required(VERSION 3.25)
project(gt_shearband VERSION 0.1.0 LANGUAGES CXX)

# Gardiner & Tordesillas (2004) micropolar granular model and its shear-band analysis.
# Layout: generator/ (GiNaC, emits generated/), generated/ (checked in, do not edit),
# runtime/ (regions, evaluate, solver, CLI), verification/ (independent multiprecision
# reference), tests/ (Catch2), bench/ (benchmarks: ratios, not timed tests).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

option(GT_BUILD_TESTS "Build the Catch2 test suite" ON)
# The libFuzzer targets of fuzz/ and the library they need (clang only, the fuzz preset).
option(GT_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)

find_package(PkgConfig REQUIRED)
pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac)
pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)

# ---------------------------------------------------------------- generator
file(GLOB GT_GENERATOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/generator/*.cpp)
add_executable(gt_generator ${GT_GENERATOR_SOURCES})
target_link_libraries(gt_generator PRIVATE PkgConfig::GINAC)

# `cmake --build --preset release --target regenerate` rewrites generated/ in the source tree.
add_custom_target(regenerate
  COMMAND gt_generator --out ${CMAKE_SOURCE_DIR}/generated
  DEPENDS gt_generator
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
  COMMENT "Regenerating generated/ from generator/laws.cpp"
  VERBATIM)

# ---------------------------------------------------------------- runtime
file(GLOB GT_RUNTIME_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/runtime/*.cpp)
add_library(gt_runtime STATIC ${GT_RUNTIME_SOURCES})
target_include_directories(gt_runtime PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(gt_runtime PUBLIC Eigen3::Eigen Boost::boost tomlplusplus::tomlplusplus)
target_compile_definitions(gt_runtime PUBLIC GT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# The default scene is embedded in the binary from scenes/default.toml (re-read on change).
file(READ ${CMAKE_SOURCE_DIR}/scenes/default.toml GT_DEFAULT_SCENE)
configure_file(${CMAKE_SOURCE_DIR}/runtime/default_scene.hpp.in
               ${CMAKE_BINARY_DIR}/configured/default_scene.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/scenes/default.toml)
target_include_directories(gt_runtime PRIVATE ${CMAKE_BINARY_DIR}/configured)

# ---------------------------------------------------------------- verification
# The reference never includes generated/ and shares no kernel code with runtime/.
file(GLOB GT_REFERENCE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/verification/reference*.cpp)
add_library(gt_reference STATIC ${GT_REFERENCE_SOURCES})
target_include_directories(gt_reference PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(gt_reference PUBLIC Boost::boost PkgConfig::MPFR quadmath)

# Every evaluation method behind one call, the multiprecision reference included
# (runtime/methods/: the only runtime code that links the reference).
file(GLOB GT_METHODS_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/runtime/methods/*.cpp)
add_library(gt_methods STATIC ${GT_METHODS_SOURCES})
target_link_libraries(gt_methods PUBLIC gt_runtime gt_reference)

file(GLOB GT_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/runtime/cli/*.cpp)
add_executable(shearband ${GT_CLI_SOURCES})
target_link_libraries(shearband PRIVATE gt_methods CLI11::CLI11)

file(GLOB GT_VERIFY_TOOLS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/verification/tools/*.cpp)
foreach(src ${GT_VERIFY_TOOLS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE gt_methods)
endforeach()

# ---------------------------------------------------------------- benchmarks
file(GLOB GT_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/*.cpp)
foreach(src ${GT_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE gt_methods)
endforeach()

# ---------------------------------------------------------------- fuzzers
if(GT_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# ---------------------------------------------------------------- tests
if(GT_BUILD_TESTS)
  enable_testing()
  find_package(Catch2 REQUIRED)
  include(Catch)
  file(GLOB GT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*.cpp)
  add_executable(gt_tests ${GT_TEST_SOURCES})
  target_link_libraries(gt_tests PRIVATE gt_methods Catch2::Catch2)
  target_compile_definitions(gt_tests PRIVATE
    GT_GENERATOR_EXE="$<TARGET_FILE:gt_generator>"
    GT_SHEARBAND_EXE="$<TARGET_FILE:shearband>"
    GT_CXX_COMPILER="${CMAKE_CXX_COMPILER}"
    GT_METHODS_LIB="$<TARGET_FILE:gt_methods>"
    GT_CXX_FLAGS="${CMAKE_CXX_FLAGS}"
    GT_RUNTIME_LIB="$<TARGET_FILE:gt_runtime>"
    GT_REFERENCE_LIB="$<TARGET_FILE:gt_reference>"
    GT_BINARY_DIR="${CMAKE_BINARY_DIR}")
  add_dependencies(gt_tests gt_generator shearband)
  catch_discover_tests(gt_tests)
endif()
