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
# dem_smoke: 200 discs, ~20k preparation + ~6k test steps; measured 12 s at load 3 and 38 s at
# load 8 on the 2-core development machine.
add_test(NAME dem_smoke
  COMMAND ${GT_DEM_PYTHON} ${CMAKE_SOURCE_DIR}/tests/dem/smoke.py
          --yade ${GT_YADE} --script ${CMAKE_SOURCE_DIR}/verification/dem/periodic_biaxial.py
          --out ${CMAKE_BINARY_DIR}/dem_smoke)
set_tests_properties(dem_smoke PROPERTIES LABELS dem TIMEOUT 300)
