# Exports in the formats other tools read (graceloop export; gfc is tested in tests/gfr).
find_program(GRACELOOP_EXPORT_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
# GRACE-FO Level-1B ASCII files of a short simulated orbit across a GPS midnight, read back by
# an independent parser (PyYAML for the header, numpy for the records).
add_test(NAME export.l1b_read_back
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/export_l1b.sh $<TARGET_FILE:graceloop> ${GRACELOOP_EXPORT_PYTHON}
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/l1b)
set_tests_properties(export.l1b_read_back PROPERTIES LABELS "unit" TIMEOUT 180)
