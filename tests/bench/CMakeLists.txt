add_executable(step_bench step_bench.cc)
target_link_libraries(step_bench PRIVATE dlmsim_sim benchmark::benchmark)
target_compile_definitions(step_bench PRIVATE DLMSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(step_bench dlmsim_models)
# Smoke test: the benchmark runs (figures are quoted from tools/bench, not asserted).
add_test(NAME bench_smoke COMMAND step_bench --benchmark_min_time=0.05)
set_tests_properties(bench_smoke PROPERTIES LABELS "bench;slow" TIMEOUT 120 COST 20)
# tools/bench --run RUN_DIR: a whole run against bare mj_step from its states.
add_executable(run_bench run_bench.cc)
target_link_libraries(run_bench PRIVATE dlmsim_sim)
