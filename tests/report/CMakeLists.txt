# tools/report.py (the campaign report) on a synthetic run directory with known values
# (tests/report/test_report.py says what it guards). Debian python3 with h5py, matplotlib, scipy.
add_test(NAME report.synthetic_campaign
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_report.py ${PROJECT_SOURCE_DIR}/tools/report.py)
set_tests_properties(report.synthetic_campaign PROPERTIES LABELS "unit" TIMEOUT 120 COST 9)

# Maps of the recovered field's errors (tools/gfr-maps, tools/graceloop_report/maps.py):
# Gaussian weights, Legendre functions, synthesis, formal-error propagation, the netCDF file.
add_test(NAME report.maps
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_maps.py ${PROJECT_SOURCE_DIR}/tools)
set_tests_properties(report.maps PROPERTIES LABELS "unit" TIMEOUT 120)
