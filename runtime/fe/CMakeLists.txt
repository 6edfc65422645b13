# shearband-fe (FE.md): the biaxial specimen by Cosserat finite elements on deal.II 9.4.
# GT_WITH_FE (top level): AUTO builds this when deal.II is found, ON requires it.
if(GT_WITH_FE STREQUAL "ON")
  find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
else()
  find_package(deal.II 9.4 QUIET HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
endif()
if(NOT deal.II_FOUND)
  message(STATUS "shearband-fe: deal.II 9.4 not found, the FE program and its tests are off (./scripts/setup.sh --profile fe)")
  return()
endif()
if(NOT DEAL_II_WITH_PETSC OR NOT DEAL_II_WITH_P4EST OR NOT DEAL_II_WITH_MPI)
  message(STATUS "shearband-fe: deal.II lacks PETSc, p4est or MPI, the FE program is off")
  return()
endif()
message(STATUS "shearband-fe: deal.II ${DEAL_II_PACKAGE_VERSION} (${DEAL_II_PATH})")

# deal_ii_setup_target adds deal.II's Release flags (-std=c++17 -O2 ...); CXX_STANDARD 20 appends
# -std=gnu++20, which wins; -O3 is appended after deal.II's -O2 for the same reason.
function(gt_fe_setup t)
  deal_ii_setup_target(${t} RELEASE)
  set_target_properties(${t} PROPERTIES CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON)
  target_compile_options(${t} PRIVATE -O3 -Wno-missing-braces)
  target_include_directories(${t} PRIVATE ${CMAKE_SOURCE_DIR})
endfunction()

# deal_ii_setup_target links with the plain signature, so these targets use it too.
# The solver (the only deal.II translation units) and the scene/summary code (no deal.II).
add_library(gt_fe STATIC cosserat_fe.cpp)
gt_fe_setup(gt_fe)
target_link_libraries(gt_fe gt_core gt_io)  # gt_io: write_file_atomic (VTU)

file(READ ${CMAKE_SOURCE_DIR}/scenes/fe_default.toml GT_FE_DEFAULT_SCENE)
configure_file(fe_default_scene.hpp.in ${CMAKE_BINARY_DIR}/configured/fe_default_scene.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/scenes/fe_default.toml)
add_library(gt_fe_app STATIC fe_scene.cpp biaxial_fe.cpp band_measure.cpp checkpoint.cpp)
target_include_directories(gt_fe_app PUBLIC ${CMAKE_SOURCE_DIR} PRIVATE ${CMAKE_BINARY_DIR}/configured)
target_link_libraries(gt_fe_app gt_fe gt_io gt_scene tomlplusplus::tomlplusplus)
gt_fe_setup(gt_fe_app)

add_executable(shearband-fe fe_main.cpp)
gt_fe_setup(shearband-fe)
target_link_libraries(shearband-fe gt_fe_app CLI11::CLI11)
add_custom_command(TARGET shearband-fe POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_SOURCE_DIR}/runtime/plot/plot_fe.py $<TARGET_FILE_DIR:shearband-fe>/plot_fe.py
  VERBATIM)
install(TARGETS shearband-fe RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The benchmark (bench/fe: not in bench/*.cpp, which the top level builds without deal.II).
add_executable(bench_fe ${CMAKE_SOURCE_DIR}/bench/fe/bench_fe.cpp)
gt_fe_setup(bench_fe)
target_link_libraries(bench_fe gt_fe_app)

if(GT_BUILD_TESTS)
  # The gates of FE.md §4, each its own ctest test; those that compare ranks run under mpirun.
  file(GLOB GT_FE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/fe/*.cpp)
  add_executable(gt_fe_tests ${GT_FE_TEST_SOURCES})
  gt_fe_setup(gt_fe_tests)
  target_link_libraries(gt_fe_tests gt_fe_app gt_analysis Catch2::Catch2)
  find_program(GT_MPIEXEC NAMES mpirun mpiexec REQUIRED)
  target_compile_definitions(gt_fe_tests PRIVATE GT_SHEARBAND_FE_EXE="$<TARGET_FILE:shearband-fe>"
                             GT_MPIEXEC="${GT_MPIEXEC}" GT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(gt_fe_tests shearband-fe)
  # yield_when_idle: ranks that wait yield the core (busy polling on a loaded 2-core machine made a
  # 2-rank run 7x slower than with it, measured).
  set(gt_mpi_env "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_mpi_yield_when_idle=1")
  function(gt_fe_test name tag ranks)
    if(ranks GREATER 1)
      add_test(NAME ${name} COMMAND ${GT_MPIEXEC} -np ${ranks} $<TARGET_FILE:gt_fe_tests> ${tag})
    else()
      add_test(NAME ${name} COMMAND $<TARGET_FILE:gt_fe_tests> ${tag})
    endif()
    # PROCESSORS: ctest -j2 then runs a 2-rank test alone instead of beside another test
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "${gt_mpi_env}" LABELS fe TIMEOUT 600 PROCESSORS ${ranks})
  endfunction()
  gt_fe_test(fe_glide_layer "[glide]" 2)
  gt_fe_test(fe_homogeneous "[homogeneous]" 2)
  gt_fe_test(fe_ranks_agree "[ranks]" 1)  # starts shearband-fe on 1 and on 2 ranks itself
  gt_fe_test(fe_band "[band]" 2)
  gt_fe_test(fe_cli "[cli]" 1)
  gt_fe_test(fe_band_measure "[measure]" 1)
  gt_fe_test(fe_plate_hole "[hole]" 2)
  gt_fe_test(fe_arc_length "[arc]" 2)
  gt_fe_test(fe_gamg "[gamg]" 2)
  gt_fe_test(fe_interrupt "[interrupt]" 1)  # starts shearband-fe on 2 ranks itself
  gt_fe_test(fe_restart "[restart]" 1)      # starts shearband-fe on 2 and on 1 rank itself
  gt_fe_test(fe_eigen "[eigen]" 1)
endif()
