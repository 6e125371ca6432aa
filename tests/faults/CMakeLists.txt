# Faults and bad input (issue 16; docs/faults.md). The corpus: bad_input.sh holds one case per
# bad input, each a CTest test that passes when graceloop refuses it with exit code 1, a
# message naming the file/key/dataset, and no output or temporary file left. The cases damage
# copies of a small fixture (orbit, noise, gfr of a 0.1-day scenario) made by the real stages.
# The fault cases (full disk, concurrent runs, a killed or stopped rank) are in faults.sh.
set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.sh)
set(work ${CMAKE_CURRENT_BINARY_DIR}/work)
execute_process(COMMAND ${corpus} --list OUTPUT_VARIABLE corpus_cases OUTPUT_STRIP_TRAILING_WHITESPACE)
string(REPLACE "\n" ";" corpus_cases "${corpus_cases}")
add_test(NAME faults.corpus_fixture COMMAND ${corpus} $<TARGET_FILE:graceloop> ${PROJECT_SOURCE_DIR} ${work} fixture)
set_tests_properties(faults.corpus_fixture PROPERTIES FIXTURES_SETUP faults_corpus LABELS "unit;data" TIMEOUT 300)
foreach(c ${corpus_cases})
  add_test(NAME faults.bad_input.${c} COMMAND ${corpus} $<TARGET_FILE:graceloop> ${PROJECT_SOURCE_DIR} ${work} ${c})
  set_tests_properties(faults.bad_input.${c} PROPERTIES FIXTURES_REQUIRED faults_corpus LABELS "unit;data" TIMEOUT 150)
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${corpus})

# Fault cases: a full disk (tmpfs, root only: skipped otherwise), concurrent runs, a killed
# and a stopped MPI rank (real mpiexec, 2 ranks), SIGTERM and SIGINT to running commands,
# an orbit failing mid-run, the progress of a long LUT build. They use the corpus fixture.
add_executable(disk_full_writer disk_full_writer.cpp)
target_link_libraries(disk_full_writer PRIVATE graceloop::io graceloop::parallel)
foreach(c disk_full_hdf5 writer_bad_slab disk_full_orbit disk_full_noise disk_full_stage_noise disk_full_stage_noise_2ranks
          disk_full_stage_orbit disk_full_stage_gfr_2ranks disk_full_stage_lut read_only_stage_noise_2ranks
          concurrent_orbit concurrent_run killed_rank stopped_rank signal_orbit signal_run orbit_error_no_rows progress_lut)
  add_test(NAME faults.${c}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/faults.sh $<TARGET_FILE:graceloop> $<TARGET_FILE:disk_full_writer> ${MPIEXEC_EXECUTABLE}
            ${PROJECT_SOURCE_DIR} ${work} ${c})
  set_tests_properties(faults.${c} PROPERTIES FIXTURES_REQUIRED faults_corpus LABELS "mpi;data" TIMEOUT 120 SKIP_RETURN_CODE 77
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
endforeach()
