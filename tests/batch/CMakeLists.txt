# dlmsim batch (issue 7). Label `batch`; the Slurm cluster test is label `slurm`.
dlmsim_test(batch_plan_test SOURCES plan_test.cc LIBS dlmsim_batch GTest::gmock LABELS batch TIMEOUT 60)
dlmsim_test(batch_cli_test SOURCES batch_cli_test.cc LIBS nlohmann_json::nlohmann_json GTest::gmock
  LABELS batch TIMEOUT 60)

# A real single-node Slurm cluster on localhost (slurmctld + slurmd from Debian's slurm-wlm):
# a 2-shard job array plus the dependent merge job, checked against a local --jobs 2 batch,
# and the merge's HTML pages (batch merge --report) written.
add_test(NAME batch_slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh
  $<TARGET_FILE:dlmsim> ${CMAKE_SOURCE_DIR})
set_tests_properties(batch_slurm PROPERTIES LABELS slurm TIMEOUT 300 SKIP_RETURN_CODE 77 COST 15)

# The regression baseline's comparison logic (src/batch/baseline.h); the catalogue run against
# results/baseline.json is baseline_catalogue in tests/CMakeLists.txt.
dlmsim_test(baseline_test SOURCES baseline_test.cc LIBS dlmsim_batch GTest::gmock LABELS unit batch TIMEOUT 60)
dlmsim_test(batch_results_test SOURCES results_test.cc LIBS dlmsim_batch GTest::gmock LABELS unit batch TIMEOUT 60)
