# The FEniCSx host (examples/fenicsx, issue 24): its checks, label fenicsx, registered when the
# module's interpreter imports dolfinx (scripts/setup.sh --profile fenicsx) and has mpi4py.
execute_process(COMMAND ${GT_PYTHON_EXECUTABLE} -c "import dolfinx, mpi4py, petsc4py"
                RESULT_VARIABLE gt_rc OUTPUT_QUIET ERROR_QUIET)
if(NOT gt_rc EQUAL 0)
  message(STATUS "FEniCSx tests: off (${GT_PYTHON_EXECUTABLE} cannot import dolfinx; scripts/setup.sh --profile fenicsx)")
  return()
endif()
find_program(GT_FENICSX_MPIEXEC NAMES mpirun mpiexec REQUIRED)
# No mpi_yield_when_idle here: on this 2-core machine under load ≈ 14 it made each MUMPS solve of
# the Python host ~20x slower (6.5 s against 0.3 s, 2583 unknowns) and shearband-fe's default scene
# 142 s against 58 s (2 ranks, measured 2026-12-22).
set(gt_fenicsx_env "PYTHONPATH=$<TARGET_FILE_DIR:gt_python>;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
set(gt_fenicsx_dir ${PROJECT_SOURCE_DIR}/tests/fenicsx)
add_test(NAME fenicsx_glide_layer COMMAND ${GT_FENICSX_MPIEXEC} -np 2 ${GT_PYTHON_EXECUTABLE} ${gt_fenicsx_dir}/test_glide.py)
add_test(NAME fenicsx_homogeneous COMMAND ${GT_FENICSX_MPIEXEC} -np 2 ${GT_PYTHON_EXECUTABLE}
         ${gt_fenicsx_dir}/test_homogeneous.py $<TARGET_FILE:shearband>)
add_test(NAME fenicsx_bad_input COMMAND ${GT_PYTHON_EXECUTABLE} ${gt_fenicsx_dir}/test_bad_input.py)
set(gt_fenicsx_tests fenicsx_glide_layer fenicsx_homogeneous fenicsx_bad_input)
if(TARGET shearband-fe)
  add_test(NAME fenicsx_fe_curve COMMAND ${GT_PYTHON_EXECUTABLE} ${gt_fenicsx_dir}/test_fe_curve.py ${GT_FENICSX_MPIEXEC}
           $<TARGET_FILE:shearband-fe>)
  list(APPEND gt_fenicsx_tests fenicsx_fe_curve)
else()
  message(STATUS "FEniCSx test fenicsx_fe_curve: off (no shearband-fe to compare with: GT_WITH_FE)")
endif()
# PROCESSORS 2: ctest -j2 runs a 2-rank test alone.
set_tests_properties(${gt_fenicsx_tests} PROPERTIES ENVIRONMENT "${gt_fenicsx_env}" LABELS fenicsx TIMEOUT 900 PROCESSORS 2)
set_tests_properties(fenicsx_bad_input PROPERTIES PROCESSORS 1)
