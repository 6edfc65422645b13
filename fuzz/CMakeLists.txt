# libFuzzer targets (GT_BUILD_FUZZERS=ON, clang only; the fuzz preset, see README.md "Sanitizers
# and fuzzing"). The sanitizers (address, undefined) come from the preset's CMAKE_CXX_FLAGS.
# The targets link gt_fuzz_runtime: the runtime sources they exercise (parameters, model, root
# finder, scenes), with coverage instrumentation and toml++ compiled header-only, so that the
# TOML parser is instrumented (coverage, ASan) as well.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "GT_BUILD_FUZZERS needs clang (libFuzzer); CMAKE_CXX_COMPILER is "
                      "${CMAKE_CXX_COMPILER} (${CMAKE_CXX_COMPILER_ID}). Use the fuzz preset.")
endif()

file(GLOB GT_FUZZ_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/runtime/core/*.cpp)
# scene.cpp reads its keys from the schema tables (scene/schema.cpp, analysis/option_fields.cpp,
# layer/layer_fields.cpp) through the scene room's one table reader (scene/table_reader.cpp).
add_library(gt_fuzz_runtime STATIC ${GT_FUZZ_CORE_SOURCES} ${CMAKE_SOURCE_DIR}/runtime/scene/scene.cpp
            ${CMAKE_SOURCE_DIR}/runtime/scene/table_reader.cpp ${CMAKE_SOURCE_DIR}/runtime/scene/schema.cpp ${CMAKE_SOURCE_DIR}/runtime/analysis/option_fields.cpp
            ${CMAKE_SOURCE_DIR}/runtime/layer/layer_fields.cpp)
get_target_property(GT_TOML_INCLUDE tomlplusplus::tomlplusplus INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(gt_fuzz_runtime PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/runtime/include PRIVATE ${CMAKE_BINARY_DIR}/configured)
target_include_directories(gt_fuzz_runtime SYSTEM PRIVATE ${GT_TOML_INCLUDE})
target_compile_definitions(gt_fuzz_runtime PRIVATE TOML_HEADER_ONLY=1)
# toml++'s assertions on, but one known toml++ 3.3.0 bug tolerated (see the header).
target_compile_options(gt_fuzz_runtime PRIVATE -include ${CMAKE_CURRENT_SOURCE_DIR}/toml_assert.hpp)
target_link_libraries(gt_fuzz_runtime PUBLIC Eigen3::Eigen)
target_compile_options(gt_fuzz_runtime PRIVATE -fsanitize=fuzzer-no-link)

foreach(name fuzz_scene fuzz_evaluate fuzz_regions)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE gt_fuzz_runtime)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endforeach()
