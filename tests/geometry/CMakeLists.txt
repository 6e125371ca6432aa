graceloop_test(test_geometry SOURCES test_shape.cpp test_forces.cpp test_lut.cpp
  DEPS graceloop::geometry GTest::gtest_main)

# `graceloop lut build` with two shapes on two MPI ranks: each rank builds one shape and
# writes its own file (coarse grid, seconds); then `lut check` reads one back and its
# interpolated forces must match direct ray tracing (lut_check_values.sh). A malformed shape
# file ends the run with the facet index.
set(expect ${PROJECT_SOURCE_DIR}/tests/parallel/expect.sh)
set(mpirun ${MPIEXEC_EXECUTABLE} -n 2 --oversubscribe --allow-run-as-root -x OPENBLAS_NUM_THREADS=1)
set(lut_dir ${CMAKE_CURRENT_BINARY_DIR}/lut_mpi)
set(shapes ${PROJECT_SOURCE_DIR}/configs/shapes)
add_test(NAME geometry.lut_build_2ranks
  COMMAND ${expect} 0 "rank 1\\] \\[info\\] lut single_top: 13 x 24 directions" ${mpirun} $<TARGET_FILE:graceloop>
          lut build ${shapes}/standard.yaml ${shapes}/single_top.yaml -o ${lut_dir} --resolution-deg 15 --spacing-m 0.2)
find_program(GRACELOOP_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT GRACELOOP_SYSTEM_PYTHON)
  find_program(GRACELOOP_SYSTEM_PYTHON python3)
endif()
add_test(NAME geometry.lut_files_readable
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lut_check_values.sh $<TARGET_FILE:graceloop> ${GRACELOOP_SYSTEM_PYTHON}
          ${lut_dir}/single_top.h5 ${shapes}/single_top.yaml 20)
set_tests_properties(geometry.lut_files_readable PROPERTIES DEPENDS geometry.lut_build_2ranks)
add_test(NAME geometry.shape_info_json
  COMMAND ${expect} 0 "\"projected_area_m2\": 0.955156" $<TARGET_FILE:graceloop> shape info ${shapes}/standard.yaml --dir 1,0,0)
set_tests_properties(geometry.lut_build_2ranks geometry.lut_files_readable geometry.shape_info_json
  PROPERTIES LABELS "mpi;unit" TIMEOUT 120)
