graceloop_test(test_campaign SOURCES test_campaign.cpp DEPS graceloop::campaign GTest::gtest_main)

# `graceloop run` end to end with 2 real MPI ranks: skip on rerun, kill -9 mid-orbit and
# mid-gfr then rerun to bit-identical results, the report stage.
add_test(NAME campaign.run_kill_rerun_2ranks
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_kill_rerun.sh $<TARGET_FILE:graceloop> ${MPIEXEC_EXECUTABLE} ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/run)
set_tests_properties(campaign.run_kill_rerun_2ranks PROPERTIES LABELS "mpi" TIMEOUT 600 COST 15)
# Every campaign of jobs/ passes its up-front checks (`graceloop run JOB --check`: every
# scenario read for every stage, nothing written): a job whose scenarios name a missing
# instrument or thruster file, an unknown key or a bad value fails here, not an hour into a run.
file(GLOB graceloop_jobs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/jobs/*.yaml)
foreach(job ${graceloop_jobs})
  get_filename_component(job_name ${job} NAME_WE)
  add_test(NAME campaign.job_checks.${job_name}
    COMMAND sh -c "\"$0\" run \"$1\" --check -o \"$2\" && test ! -e \"$2\"" $<TARGET_FILE:graceloop> ${job}
            ${CMAKE_CURRENT_BINARY_DIR}/job_checks_${job_name})
  set_tests_properties(campaign.job_checks.${job_name} PROPERTIES LABELS "data" TIMEOUT 120)
endforeach()
