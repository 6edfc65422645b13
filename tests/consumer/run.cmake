# ctest "consumer": cmake --install into a temporary prefix, configure and build tests/consumer
# against it, run the C++ and C examples (and examples/model.py against the installed module),
# and check that the three print the same numbers (they evaluate the same states).
# cmake -DBUILD_DIR= -DSOURCE_DIR= -DWORK_DIR= -DGENERATOR= -DC_COMPILER= -DCXX_COMPILER=
#       [-DPYTHON= -DPYTHON_DIR=<relative install dir of the module>] -P run.cmake
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
run("cmake --install" ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
foreach(f include/gt/material.h include/gt/model.hpp include/gt/params.hpp include/gt/contact_params.hpp include/gt/types.hpp)
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
file(GLOB_RECURSE private RELATIVE "${prefix}" "${prefix}/include/*law_kernels*" "${prefix}/include/*trig_roots*")
if(private)
  message(FATAL_ERROR "private headers installed: ${private}")
endif()
# No internal symbol in an installed header: the text helpers, the law kernels (an installed
# header names them only as the opaque LawHandle), the internals' access, the pointwise
# integrand and the failure detail stay behind runtime/core's internal headers.
file(GLOB installed_headers "${prefix}/include/gt/*")
foreach(h ${installed_headers})
  file(STRINGS "${h}" hits REGEX "format_double|parse_double|double_range_rule|closest_name|did_you_mean|find_law|LawKernels|ModelInternals|Pointwise|detail::|#include \"(runtime|generated)/")
  if(hits)
    message(FATAL_ERROR "internal symbols in the installed ${h}:\n${hits}")
  endif()
endforeach()

run("configure the consumer" ${CMAKE_COMMAND} -S "${SOURCE_DIR}/tests/consumer" -B "${WORK_DIR}/build"
    -G "${GENERATOR}" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_C_COMPILER=${C_COMPILER} -DCMAKE_CXX_COMPILER=${CXX_COMPILER}
    -DGT_EXAMPLES_DIR=${SOURCE_DIR}/examples)
run("build the consumer" ${CMAKE_COMMAND} --build "${WORK_DIR}/build")

run("examples/model.cpp" "${WORK_DIR}/build/model_cpp")
set(out_cpp "${out}")
run("examples/model.c" "${WORK_DIR}/build/model_c")
set(out_c "${out}")
message(STATUS "C++ example:\n${out_cpp}")
if(NOT out_cpp MATCHES "^s = [^\n]+\ndsigma11/deps11 = [^\n]+\npath sigma11: [^\n]+\n$")
  message(FATAL_ERROR "unexpected output of examples/model.cpp:\n${out_cpp}")
endif()
if(NOT out_c STREQUAL out_cpp)
  message(FATAL_ERROR "examples/model.c prints\n${out_c}\nexamples/model.cpp prints\n${out_cpp}")
endif()
if(PYTHON)
  set(ENV{PYTHONPATH} "${prefix}/${PYTHON_DIR}")
  run("examples/model.py" "${PYTHON}" "${SOURCE_DIR}/examples/model.py")
  if(NOT out STREQUAL out_cpp)
    message(FATAL_ERROR "examples/model.py prints\n${out}\nexamples/model.cpp prints\n${out_cpp}")
  endif()
endif()
file(REMOVE_RECURSE "${WORK_DIR}")
