# The tests of the C ABI, the Python module, the installed package and the README examples.
# Under the sanitizer presets only those whose targets that build has are registered: the C
# test (the asan build preset builds it with gt_tests) and the checks that build nothing.

# test_capi: C99, against the C++ API (reference.cpp) and the CLI's messages.
add_executable(test_capi ${PROJECT_SOURCE_DIR}/tests/capi/test_capi.c ${PROJECT_SOURCE_DIR}/tests/capi/reference.cpp)
target_link_libraries(test_capi PRIVATE gt_capi gt_core)
set_target_properties(test_capi PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_definitions(test_capi PRIVATE GT_SHEARBAND_EXE="$<TARGET_FILE:shearband>")
add_dependencies(test_capi shearband)
add_test(NAME capi COMMAND test_capi)
add_test(NAME capi_symbols COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} -DLIB=$<TARGET_FILE:gt_capi>
         -DHEADER=${PROJECT_SOURCE_DIR}/runtime/include/gt/material.h
         -P ${PROJECT_SOURCE_DIR}/tests/capi/check_symbols.cmake)

add_test(NAME readme_examples COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
         -P ${PROJECT_SOURCE_DIR}/tests/consumer/check_readme.cmake)

# The Python tests need NumPy and pytest in the module's interpreter, the Python example NumPy.
set(gt_python_numpy OFF)
if(GT_PYTHON_MODULE)
  execute_process(COMMAND ${GT_PYTHON_EXECUTABLE} -c "import numpy" RESULT_VARIABLE gt_rc OUTPUT_QUIET ERROR_QUIET)
  if(gt_rc EQUAL 0)
    set(gt_python_numpy ON)
  endif()
  execute_process(COMMAND ${GT_PYTHON_EXECUTABLE} -c "import numpy, pytest" RESULT_VARIABLE gt_rc OUTPUT_QUIET ERROR_QUIET)
  if(gt_rc EQUAL 0)
    add_test(NAME python COMMAND ${GT_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
             ${PROJECT_SOURCE_DIR}/tests/python/test_gtshearband.py)
    set_tests_properties(python PROPERTIES ENVIRONMENT
      "PYTHONPATH=$<TARGET_FILE_DIR:gt_python>;GT_CAPI_LIB=$<TARGET_FILE:gt_capi>;GT_SHEARBAND_EXE=$<TARGET_FILE:shearband>")
  else()
    message(STATUS "Python tests: off (${GT_PYTHON_EXECUTABLE} lacks numpy or pytest; see scripts/setup.sh)")
  endif()
endif()

# consumer: install, then build and run the examples against the package (not under the
# sanitizers, whose build preset builds neither the whole install set nor the module).
if(NOT GT_SANITIZED)
  set(gt_python_args "")
  if(gt_python_numpy)
    set(gt_python_args -DPYTHON=${GT_PYTHON_EXECUTABLE} -DPYTHON_DIR=${GT_PYTHON_INSTALL_DIR})
  endif()
  add_test(NAME consumer COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
           -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${PROJECT_BINARY_DIR}/consumer_test
           -DGENERATOR=${CMAKE_GENERATOR} -DC_COMPILER=${CMAKE_C_COMPILER} -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
           ${gt_python_args} -P ${PROJECT_SOURCE_DIR}/tests/consumer/run.cmake)
endif()
