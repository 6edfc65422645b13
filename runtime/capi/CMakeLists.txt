# The C ABI (gt/material.h): a shared library with only the gt_* functions exported. gt_core
# is linked in privately; --exclude-libs keeps its (default-visibility) symbols out of the
# dynamic symbol table, so a program may also link another gt_core without clashes; the version
# script gtshearband.map exports gt_* only (it also hides libstdc++'s GNU unique symbols).
add_library(gt_capi SHARED material_c.cpp)
add_library(gtshearband::capi ALIAS gt_capi)
target_link_libraries(gt_capi PRIVATE gt_internal)  # gt/ and runtime/core/text.hpp
target_compile_definitions(gt_capi PRIVATE GT_CAPI_BUILDING)
target_include_directories(gt_capi PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/runtime/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(gt_capi PROPERTIES
  OUTPUT_NAME gtshearband
  EXPORT_NAME capi
  C_VISIBILITY_PRESET hidden
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  VERSION ${PROJECT_VERSION}
  SOVERSION 1)  # = GT_ABI_VERSION of gt/material.h
target_link_options(gt_capi PRIVATE "LINKER:--exclude-libs,ALL"
  "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/gtshearband.map")
set_property(TARGET gt_capi APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gtshearband.map)
