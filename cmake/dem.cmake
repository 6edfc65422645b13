# The DEM validation (verification/dem, issue 13): YADE scripts run as `yade -n -x`. GT_WITH_DEM:
# AUTO registers the DEM tests (label dem) when yade is found, ON requires yade, OFF skips them
# (the asan and fuzz presets: nothing of ours is compiled there, only CI time would be spent).
set(GT_WITH_DEM AUTO CACHE STRING "Register the YADE discrete-element tests (label dem): AUTO, ON or OFF")
set_property(CACHE GT_WITH_DEM PROPERTY STRINGS AUTO ON OFF)
if(GT_WITH_DEM STREQUAL "OFF")
  message(STATUS "DEM tests: off (GT_WITH_DEM=OFF)")
  return()
endif()
find_program(GT_YADE yade)
if(NOT GT_YADE)
  if(GT_WITH_DEM STREQUAL "ON")
    message(FATAL_ERROR "GT_WITH_DEM=ON but yade was not found (./scripts/setup.sh --profile dem)")
  endif()
  message(STATUS "DEM tests: yade not found, the DEM tests are off (./scripts/setup.sh --profile dem)")
  return()
endif()
# The checker is standard-library python; yade's own interpreter is /usr/bin/python3 (Debian).
if(Python3_EXECUTABLE)
  set(GT_DEM_PYTHON ${Python3_EXECUTABLE})
else()
  find_program(GT_DEM_PYTHON NAMES python3 REQUIRED)
endif()
message(STATUS "DEM tests: on, yade ${GT_YADE} (label dem)")
# dem_contact_law: what YADE applies at one contact built by dem_common.py (force, shear force
# and rolling moment from prescribed kinematics, to 1e-12), and that it catches the moment law off;
# a few hundred steps of two discs, ~4 s (mostly yade's start-up).
add_test(NAME dem_contact_law
  COMMAND ${GT_YADE} -n -x ${CMAKE_SOURCE_DIR}/tests/dem/contact_law.py ${CMAKE_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(dem_contact_law PROPERTIES LABELS dem TIMEOUT 60)
# the same for the other laws of LAWS.md (issue 22): rolling_limit (the cap, its radius, the
# incremental moment) and hertz_mindlin (Hertz force, Mindlin stiffness, the incremental tangential
# force against the secant form, the moment); ~4 s each, mostly yade's start-up.
foreach(_gt_law rolling_limit hertz_mindlin)
  add_test(NAME dem_contact_law_${_gt_law}
    COMMAND ${GT_YADE} -n -x ${CMAKE_SOURCE_DIR}/tests/dem/contact_law_${_gt_law}.py ${CMAKE_SOURCE_DIR}
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(dem_contact_law_${_gt_law} PROPERTIES LABELS dem TIMEOUT 60)
endforeach()
# dem_rules: the onset and critical-state rules of issue 20 on hand-made inputs (standard library).
add_test(NAME dem_rules COMMAND ${GT_DEM_PYTHON} ${CMAKE_SOURCE_DIR}/tests/dem/test_dem_rules.py)
set_tests_properties(dem_rules PROPERTIES LABELS dem TIMEOUT 30 ENVIRONMENT PYTHONPATH=${CMAKE_SOURCE_DIR})
# dem_smoke: 200 discs, ~20k preparation + ~6k test steps; measured 12 s at load 3 and 38 s at
# load 8 on the 2-core development machine.
add_test(NAME dem_smoke
  COMMAND ${GT_DEM_PYTHON} ${CMAKE_SOURCE_DIR}/tests/dem/smoke.py
          --yade ${GT_YADE} --script ${CMAKE_SOURCE_DIR}/verification/dem/periodic_biaxial.py
          --out ${CMAKE_BINARY_DIR}/dem_smoke)
set_tests_properties(dem_smoke PROPERTIES LABELS dem TIMEOUT 300)
# the same run under the other laws (issue 22); measured 11 s (rolling_limit) and 15 s
# (hertz_mindlin, more steps: dt of the Hertz stiffness) at load 3.
foreach(_gt_law rolling_limit hertz_mindlin)
  add_test(NAME dem_smoke_${_gt_law}
    COMMAND ${GT_DEM_PYTHON} ${CMAKE_SOURCE_DIR}/tests/dem/smoke.py --law ${_gt_law}
            --yade ${GT_YADE} --script ${CMAKE_SOURCE_DIR}/verification/dem/periodic_biaxial.py
            --out ${CMAKE_BINARY_DIR}/dem_smoke_${_gt_law})
  set_tests_properties(dem_smoke_${_gt_law} PROPERTIES LABELS dem TIMEOUT 300)
endforeach()
# dem_walled_smoke: the walled specimen (300 discs, ~25k preparation + 5k test steps), the same
# run interrupted and resumed (the restart), and the band measure on its snapshots; measured 49 s
# at load 15. dem_band_measure: the band measure on synthetic fields, no YADE (numpy; ~3 s). Both
# need numpy in GT_DEM_PYTHON (yade depends on it).
execute_process(COMMAND ${GT_DEM_PYTHON} -c "import numpy" RESULT_VARIABLE _gt_dem_numpy OUTPUT_QUIET ERROR_QUIET)
if(_gt_dem_numpy EQUAL 0)
  add_test(NAME dem_walled_smoke
    COMMAND ${GT_DEM_PYTHON} ${CMAKE_SOURCE_DIR}/tests/dem/walled_smoke.py --yade ${GT_YADE}
            --python ${GT_DEM_PYTHON} --root ${CMAKE_SOURCE_DIR} --out ${CMAKE_BINARY_DIR}/dem_walled_smoke)
  set_tests_properties(dem_walled_smoke PROPERTIES LABELS dem TIMEOUT 300)
  add_test(NAME dem_band_measure COMMAND ${GT_DEM_PYTHON} ${CMAKE_SOURCE_DIR}/tests/dem/test_dem_band.py)
  set_tests_properties(dem_band_measure PROPERTIES LABELS dem TIMEOUT 120 ENVIRONMENT PYTHONPATH=${CMAKE_SOURCE_DIR})
else()
  message(STATUS "DEM tests: ${GT_DEM_PYTHON} has no numpy: dem_walled_smoke and dem_band_measure are off")
endif()
