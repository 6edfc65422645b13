# The Python module gtshearband (pybind11, NumPy arrays). AUTO: built when pybind11 and a
# Python 3 with NumPy are found, and not under the sanitizer presets (an instrumented module
# cannot be loaded by an uninstrumented interpreter).
set(GT_BUILD_PYTHON AUTO CACHE STRING "Build the Python module gtshearband: AUTO, ON or OFF")
set_property(CACHE GT_BUILD_PYTHON PROPERTY STRINGS AUTO ON OFF)
set(GT_PYTHON_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages" CACHE STRING
    "Where cmake --install puts the module, relative to the prefix")

set(GT_PYTHON_MODULE OFF PARENT_SCOPE)
if(GT_BUILD_PYTHON STREQUAL "OFF" OR (GT_BUILD_PYTHON STREQUAL "AUTO" AND GT_SANITIZED))
  message(STATUS "Python module gtshearband: off (GT_BUILD_PYTHON=${GT_BUILD_PYTHON}, sanitized build: ${GT_SANITIZED})")
  return()
endif()

# The interpreter: the first python3 on PATH that imports numpy (a pyenv or venv python3 without
# it is passed over for, say, Debian's /usr/bin/python3 that scripts/setup.sh provisions).
function(gt_python_imports_numpy result candidate)
  execute_process(COMMAND "${candidate}" -c "import numpy" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT rc EQUAL 0)
    set(${result} FALSE PARENT_SCOPE)
  endif()
endfunction()
if(NOT Python3_EXECUTABLE)
  find_program(GT_PYTHON3_WITH_NUMPY NAMES python3 VALIDATOR gt_python_imports_numpy)
  if(GT_PYTHON3_WITH_NUMPY)
    set(Python3_EXECUTABLE "${GT_PYTHON3_WITH_NUMPY}" CACHE FILEPATH "Python 3 interpreter")
  endif()
endif()

set(req "")
if(GT_BUILD_PYTHON STREQUAL "ON")
  set(req REQUIRED)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module ${req})
find_package(pybind11 CONFIG ${req})
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "Python module gtshearband: off (Python 3 development files or pybind11 not found)")
  return()
endif()

# NO_EXTRAS: no LTO (GCC's LTO link warns falsely in libstdc++ and compiles serially), the
# hidden visibility that pybind11 needs is set below.
# validity.cpp compiled into the module (gt_analysis is not position-independent): it needs only
# gt_core and inline code of the analysis headers (Eigen among them).
pybind11_add_module(gt_python MODULE NO_EXTRAS gtshearband.cpp ${CMAKE_SOURCE_DIR}/runtime/analysis/validity.cpp)
target_link_libraries(gt_python PRIVATE gt_internal Eigen3::Eigen)  # gt/, runtime/core/text.hpp, validity
target_compile_definitions(gt_python PRIVATE GT_VERSION="${PROJECT_VERSION}")
set_target_properties(gt_python PROPERTIES
  OUTPUT_NAME gtshearband
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
install(TARGETS gt_python LIBRARY DESTINATION ${GT_PYTHON_INSTALL_DIR} COMPONENT python)
set(GT_PYTHON_MODULE ON PARENT_SCOPE)
set(GT_PYTHON_EXECUTABLE "${Python3_EXECUTABLE}" PARENT_SCOPE)  # for the tests
message(STATUS "Python module gtshearband: on (${Python3_EXECUTABLE}, installed to <prefix>/${GT_PYTHON_INSTALL_DIR})")
