# ctest "readme_examples": README.md shows examples/model.cpp, model.c and model.py verbatim,
# each after a marker line "<!-- example: examples/NAME -->" in a fenced block of its language.
# cmake -DSOURCE_DIR=<source> -P check_readme.cmake
file(READ "${SOURCE_DIR}/README.md" readme)
foreach(pair "model.cpp;cpp" "model.c;c" "model.py;python")
  list(GET pair 0 name)
  list(GET pair 1 lang)
  file(READ "${SOURCE_DIR}/examples/${name}" body)
  set(marker "<!-- example: examples/${name} -->\n")
  string(FIND "${readme}" "${marker}" at)
  if(at LESS 0)
    message(FATAL_ERROR "README.md has no line '<!-- example: examples/${name} -->'")
  endif()
  string(FIND "${readme}" "${marker}```${lang}\n${body}```\n" found)
  if(NOT found EQUAL at)
    message(FATAL_ERROR "README.md: the block after '<!-- example: examples/${name} -->' is not "
                        "```${lang} + examples/${name} verbatim + ```")
  endif()
endforeach()
message(STATUS "README.md shows examples/model.cpp, model.c and model.py verbatim")
