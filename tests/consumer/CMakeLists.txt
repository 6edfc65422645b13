# A project outside this tree that uses the installed package: the README's C++ and C examples
# (examples/model.cpp, examples/model.c) built against find_package(gtshearband).
cmake_minimum_required(VERSION 3.25)
project(gt_consumer LANGUAGES C CXX)

find_package(gtshearband 0.1 REQUIRED)

# The targets are what the README says: the C++ core static, the C library shared.
get_target_property(model_type gtshearband::model TYPE)
get_target_property(capi_type gtshearband::capi TYPE)
if(NOT model_type STREQUAL "STATIC_LIBRARY" OR NOT capi_type STREQUAL "SHARED_LIBRARY")
  message(FATAL_ERROR "gtshearband::model is ${model_type}, gtshearband::capi is ${capi_type}")
endif()

if(NOT GT_EXAMPLES_DIR)
  message(FATAL_ERROR "give -DGT_EXAMPLES_DIR=<source>/examples")
endif()
add_compile_options(-Wall -Wextra -Wpedantic -Werror)

add_executable(model_cpp ${GT_EXAMPLES_DIR}/model.cpp)
target_link_libraries(model_cpp PRIVATE gtshearband::model)  # C++20 comes with the target

add_executable(model_c ${GT_EXAMPLES_DIR}/model.c)
target_link_libraries(model_c PRIVATE gtshearband::capi)
set_target_properties(model_c PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)

# Each installed header compiles alone, first in its translation unit: it includes what it
# uses and needs nothing of the source tree (C++ for every header, C too for the C one).
get_target_property(gt_include_dirs gtshearband::model INTERFACE_INCLUDE_DIRECTORIES)
list(GET gt_include_dirs 0 gt_include)
file(GLOB gt_headers RELATIVE "${gt_include}" "${gt_include}/gt/*.hpp" "${gt_include}/gt/*.h")
if(NOT gt_headers)
  message(FATAL_ERROR "no installed header under ${gt_include}/gt")
endif()
set(alone_sources "")
foreach(h ${gt_headers})
  string(MAKE_C_IDENTIFIER "${h}" id)
  file(WRITE "${CMAKE_BINARY_DIR}/alone/${id}.cpp" "#include \"${h}\"\n")
  list(APPEND alone_sources "${CMAKE_BINARY_DIR}/alone/${id}.cpp")
  if(h MATCHES "\\.h$")
    file(WRITE "${CMAKE_BINARY_DIR}/alone/${id}.c" "#include \"${h}\"\n")
    list(APPEND alone_sources "${CMAKE_BINARY_DIR}/alone/${id}.c")
  endif()
endforeach()
add_library(headers_alone OBJECT ${alone_sources})
target_link_libraries(headers_alone PRIVATE gtshearband::model)
set_target_properties(headers_alone PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
