# A real single-node Slurm on localhost (tools/slurm-local): a job array with a failing task
# cancels its afterok dependant, and srun starts a 2-rank graceloop under PMIx.
add_test(NAME slurm.local_array_dependency_and_srun
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm_local.sh ${PROJECT_SOURCE_DIR}/tools/slurm-local $<TARGET_FILE:graceloop>)
set_tests_properties(slurm.local_array_dependency_and_srun PROPERTIES LABELS "slurm" TIMEOUT 300 COST 28 SKIP_RETURN_CODE 77)

# The quick campaign (jobs/quick.yaml, one day at d/o 8) through `graceloop slurm` on the local
# Slurm equals the mpirun run to 1e-10; a failing prepare task cancels its gfr task and the report.
add_test(NAME slurm.quick_campaign_equals_mpirun
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_campaign_slurm.sh ${PROJECT_SOURCE_DIR}/tools/slurm-local $<TARGET_FILE:graceloop>
          ${MPIEXEC_EXECUTABLE} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/campaign)
set_tests_properties(slurm.quick_campaign_equals_mpirun PROPERTIES LABELS "slurm" TIMEOUT 1800 COST 60 SKIP_RETURN_CODE 77)

# The generated scripts cannot be hijacked: hostile paths (quotes, $(...), backticks, ;, %,
# #SBATCH) reach the program as one argument each, with stubbed sbatch/srun/mpirun (no Slurm
# needed), and nothing else executes.
add_test(NAME slurm.scripts_pass_hostile_paths_as_one_argument
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm_scripts.sh $<TARGET_FILE:graceloop> ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/scripts)
set_tests_properties(slurm.scripts_pass_hostile_paths_as_one_argument PROPERTIES LABELS "unit" TIMEOUT 120 COST 10)
