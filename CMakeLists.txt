cmake_minimum_required(VERSION 3.25)
project(gt_shearband VERSION 0.1.0 LANGUAGES C CXX)  # C: the C ABI's test (tests/capi)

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

# GiNaC (and CLN) only build the generator; without it the checked-in generated/ is used and
# the freshness test (test_generated) and the regenerate-and-build test (test_workflow) are off.
option(GT_BUILD_GENERATOR "Build the GiNaC generator and the tests that need it" ON)

find_package(PkgConfig REQUIRED)
if(GT_BUILD_GENERATOR)
  pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac)
endif()
pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)

# ---------------------------------------------------------------- generator
if(GT_BUILD_GENERATOR)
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
endif()

# ---------------------------------------------------------------- runtime, by layer
# core (runtime/core, public headers runtime/include/gt): parameters, roots on the circle, the
# model; the standard library and generated/ only. The installed C++ library.
file(GLOB GT_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/runtime/core/*.cpp)
add_library(gt_core STATIC ${GT_CORE_SOURCES})
add_library(gtshearband::model ALIAS gt_core)
set_target_properties(gt_core PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME model)
# Public: the installed headers only; the source root (runtime/core/*.hpp, generated/) is private.
target_include_directories(gt_core
  PUBLIC $<BUILD_INTERFACE:${CMAKE_SOURCE_DIR}/runtime/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_features(gt_core PUBLIC cxx_std_20)
# gt_internal: gt_core with the source root on the include path, for the project's own targets
# that use the layers' headers (runtime/<layer>/*.hpp, the internal runtime/core ones); never
# installed or exported.
add_library(gt_internal INTERFACE)
target_include_directories(gt_internal INTERFACE ${CMAKE_SOURCE_DIR})
target_link_libraries(gt_internal INTERFACE gt_core)

# analysis (runtime/analysis): biaxial path, bifurcation, the solver; Eigen.
file(GLOB GT_ANALYSIS_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/runtime/analysis/*.cpp)
add_library(gt_analysis STATIC ${GT_ANALYSIS_SOURCES})
add_library(gtshearband::analysis ALIAS gt_analysis)
target_link_libraries(gt_analysis PUBLIC gt_internal Eigen3::Eigen)  # Eigen: bifurcation.hpp

# layer (runtime/layer): the nonlinear Cosserat shear layer (LAYER.md); Eigen sparse LU.
file(GLOB GT_LAYER_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/runtime/layer/*.cpp)
add_library(gt_layer STATIC ${GT_LAYER_SOURCES})
target_link_libraries(gt_layer PUBLIC gt_analysis)

# io (runtime/io): the writers: JSON, CSV, atomic files, interrupts, the plot runner, the run
# directory; nothing above core.
file(GLOB GT_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/runtime/io/*.cpp)
add_library(gt_io STATIC ${GT_IO_SOURCES})
add_library(gtshearband::io ALIAS gt_io)
target_link_libraries(gt_io PUBLIC gt_internal)
# No source path in the binaries: the plot runner finds plot.py beside the executable (the build
# tree, copied there below) or at this path relative to the executable's directory (the install).
include(GNUInstallDirs)
set(GT_PLOT_SCRIPT_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/gtshearband)
file(RELATIVE_PATH GT_PLOT_SCRIPT_FROM_BINDIR ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_PREFIX}/${GT_PLOT_SCRIPT_INSTALL_DIR}/plot.py)
set_source_files_properties(${CMAKE_SOURCE_DIR}/runtime/io/plot_runner.cpp PROPERTIES
  COMPILE_DEFINITIONS GT_PLOT_SCRIPT_FROM_BINDIR="${GT_PLOT_SCRIPT_FROM_BINDIR}")
# The default scene is embedded in the binary from scenes/default.toml (re-read on change).
file(READ ${CMAKE_SOURCE_DIR}/scenes/default.toml GT_DEFAULT_SCENE)
configure_file(${CMAKE_SOURCE_DIR}/runtime/scene/default_scene.hpp.in
               ${CMAKE_BINARY_DIR}/configured/default_scene.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/scenes/default.toml)

# scene (runtime/scene): the scene files of `run` and `layer` and their key tables (schema),
# above the layer whose options they read, and the summaries' validity object; toml++.
file(GLOB GT_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/runtime/scene/*.cpp)
add_library(gt_scene STATIC ${GT_SCENE_SOURCES})
target_link_libraries(gt_scene PUBLIC gt_analysis gt_layer gt_io PRIVATE tomlplusplus::tomlplusplus)  # gt_io: validity_json
target_include_directories(gt_scene PRIVATE ${CMAKE_BINARY_DIR}/configured)

# ---------------------------------------------------------------- verification
# The reference never includes generated/ and shares no kernel code with runtime/.
file(GLOB GT_REFERENCE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/verification/reference*.cpp)
add_library(gt_reference STATIC ${GT_REFERENCE_SOURCES})
target_include_directories(gt_reference PUBLIC ${CMAKE_SOURCE_DIR}/verification/include)
target_link_libraries(gt_reference PUBLIC Boost::boost PkgConfig::MPFR quadmath)

# methods (runtime/methods): the quadrature alternatives and every evaluation method behind one
# call, the multiprecision reference included (the only runtime code that links the reference).
file(GLOB GT_METHODS_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/runtime/methods/*.cpp)
add_library(gt_methods STATIC ${GT_METHODS_SOURCES})
add_library(gtshearband::methods ALIAS gt_methods)
target_link_libraries(gt_methods PUBLIC gt_internal gt_reference PRIVATE Boost::boost)

# the CLI app (runtime/cli): the `shearband run` orchestration (run_scene, its CSV series and
# summary.json) in gt_app, which the tests and benchmarks link too; main.cpp is the program.
file(GLOB GT_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/runtime/cli/*.cpp)
list(REMOVE_ITEM GT_APP_SOURCES ${CMAKE_SOURCE_DIR}/runtime/cli/main.cpp)
add_library(gt_app STATIC ${GT_APP_SOURCES})
target_link_libraries(gt_app PUBLIC gt_io gt_scene gt_layer CLI11::CLI11)  # CLI11: runtime/cli/run.hpp
# The default layer scene, embedded from scenes/layer.toml (`shearband layer`).
file(READ ${CMAKE_SOURCE_DIR}/scenes/layer.toml GT_LAYER_SCENE)
configure_file(${CMAKE_SOURCE_DIR}/runtime/cli/layer_scene.hpp.in
               ${CMAKE_BINARY_DIR}/configured/layer_scene.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/scenes/layer.toml)
target_include_directories(gt_app PRIVATE ${CMAKE_BINARY_DIR}/configured)
add_executable(shearband ${CMAKE_SOURCE_DIR}/runtime/cli/main.cpp)
target_link_libraries(shearband PRIVATE gt_app gt_methods)
# runtime/plot/plot.py beside the executables of the build tree (shearband, gt_tests, bench_scenes),
# where the plot runner looks for it; copied again whenever it changes.
if(CMAKE_RUNTIME_OUTPUT_DIRECTORY)
  set(GT_RUNTIME_DIR ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
else()
  set(GT_RUNTIME_DIR ${CMAKE_BINARY_DIR})
endif()
add_custom_command(OUTPUT ${GT_RUNTIME_DIR}/plot.py
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_SOURCE_DIR}/runtime/plot/plot.py ${GT_RUNTIME_DIR}/plot.py
  DEPENDS ${CMAKE_SOURCE_DIR}/runtime/plot/plot.py
  COMMENT "Copying runtime/plot/plot.py beside the executables"
  VERBATIM)
add_custom_target(gt_plot_script DEPENDS ${GT_RUNTIME_DIR}/plot.py)
add_dependencies(shearband gt_plot_script)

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
  target_link_libraries(${name} PRIVATE gt_app gt_methods)
  target_compile_definitions(${name} PRIVATE GT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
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
  if(NOT GT_BUILD_GENERATOR)
    list(REMOVE_ITEM GT_TEST_SOURCES ${CMAKE_SOURCE_DIR}/tests/test_generated.cpp
                                     ${CMAKE_SOURCE_DIR}/tests/test_workflow.cpp)
  endif()
  add_executable(gt_tests ${GT_TEST_SOURCES})
  target_link_libraries(gt_tests PRIVATE gt_app gt_methods Catch2::Catch2)
  target_compile_definitions(gt_tests PRIVATE
    GT_SHEARBAND_EXE="$<TARGET_FILE:shearband>"
    GT_CXX_COMPILER="${CMAKE_CXX_COMPILER}"
    GT_METHODS_LIB="$<TARGET_FILE:gt_methods>"
    GT_CXX_FLAGS="${CMAKE_CXX_FLAGS}"
    GT_CORE_LIB="$<TARGET_FILE:gt_core>"
    GT_REFERENCE_LIB="$<TARGET_FILE:gt_reference>"
    GT_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    GT_BINARY_DIR="${CMAKE_BINARY_DIR}")
  if(GT_BUILD_GENERATOR)
    target_compile_definitions(gt_tests PRIVATE GT_GENERATOR_EXE="$<TARGET_FILE:gt_generator>")
    add_dependencies(gt_tests gt_generator)
  endif()
  add_dependencies(gt_tests shearband)
  catch_discover_tests(gt_tests)
endif()

# ---------------------------------------------------------------- the 2D finite elements
# shearband-fe (runtime/fe, FE.md) on deal.II 9.4: AUTO builds it when deal.II is found, ON
# requires it, OFF skips it (the asan and fuzz presets: CI time).
set(GT_WITH_FE AUTO CACHE STRING "Build the deal.II finite-element program shearband-fe: AUTO, ON or OFF")
set_property(CACHE GT_WITH_FE PROPERTY STRINGS AUTO ON OFF)
if(NOT GT_WITH_FE STREQUAL "OFF")
  add_subdirectory(runtime/fe)
endif()

# ---------------------------------------------------------------- bindings and the package
# The C ABI (runtime/capi, gt/material.h), the Python module (python/), cmake --install and
# find_package(gtshearband) (cmake/package.cmake). GT_SANITIZED: built with -fsanitize (the
# asan and fuzz presets), where the Python module is off by default.
include(GNUInstallDirs)
string(FIND "${CMAKE_CXX_FLAGS}" "-fsanitize" gt_sanitize_at)
if(gt_sanitize_at GREATER_EQUAL 0)
  set(GT_SANITIZED ON)
else()
  set(GT_SANITIZED OFF)
endif()
add_subdirectory(runtime/capi)
add_subdirectory(python)
include(cmake/package.cmake)
if(GT_BUILD_TESTS)
  include(cmake/bindings_tests.cmake)
  include(cmake/dem.cmake)  # after python/: it reuses Python3_EXECUTABLE
  if(GT_PYTHON_MODULE)
    include(cmake/fenicsx.cmake)  # after runtime/fe: compares with shearband-fe
  endif()
  include(cmake/docs.cmake)  # after python/: it reuses Python3_EXECUTABLE too
endif()

# ---------------------------------------------------------------- install: the program
# (The libraries' package rules are a block of their own.) shearband and the plot script it
# finds relative to itself: <prefix>/bin/shearband, <prefix>/share/gtshearband/plot.py.
install(TARGETS shearband RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${CMAKE_SOURCE_DIR}/runtime/plot/plot.py DESTINATION ${GT_PLOT_SCRIPT_INSTALL_DIR})
