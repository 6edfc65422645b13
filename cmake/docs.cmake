# The documentation link check (issue 21): every relative link and image of README.md and
# verification/*.md resolves to a file tracked by git. Standard-library python and git; no build
# dependency. A source tree without git (a tarball) has nothing tracked to check against: skipped.
find_package(Git QUIET)
if(NOT Python3_EXECUTABLE)
  find_package(Python3 QUIET COMPONENTS Interpreter)
endif()
if(NOT Python3_EXECUTABLE OR NOT GIT_FOUND OR NOT EXISTS ${CMAKE_SOURCE_DIR}/.git)
  message(STATUS "Documentation link check: off (needs python3, git and a git work tree)")
  return()
endif()
add_test(NAME doc_links COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/docs/check_doc_links.py
         ${CMAKE_SOURCE_DIR})
add_test(NAME doc_links_self_test COMMAND ${Python3_EXECUTABLE}
         ${CMAKE_SOURCE_DIR}/tests/docs/check_doc_links.py --self-test)
set_tests_properties(doc_links doc_links_self_test PROPERTIES LABELS docs TIMEOUT 60)
# The FE width study's section of verification/FE.md equals what its committed run records give
# (verification/fe/width/; no run, about 10 s): the section cannot go stale.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy" RESULT_VARIABLE gt_width_rc OUTPUT_QUIET ERROR_QUIET)
if(gt_width_rc EQUAL 0)
  add_test(NAME fe_width_report COMMAND ${Python3_EXECUTABLE} -m verification.reports.fe_width_study report --check
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(fe_width_report PROPERTIES LABELS docs TIMEOUT 300)
else()
  message(STATUS "FE width report check: off (${Python3_EXECUTABLE} lacks numpy)")
endif()
