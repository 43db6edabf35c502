# Rendering, encoding and plots (issue 8). `ctest -L render`.
dlmsim_test(render_unit_test SOURCES render_unit_test.cc LIBS dlmsim_render LABELS render TIMEOUT 60)
dlmsim_test(render_cli_test SOURCES render_cli_test.cc LIBS dlmsim_render LABELS render TIMEOUT 120
  SLOW_CASES "^RenderCli.QualityClipIsH264WithTheRequestedSizeFpsAndFrames$")

# Throughput of both presets against the plain mjv_updateScene/mjr_render/mjr_readPixels loop:
#   build/tests/render/render_bench [--clip_s=4] [--size=640x480] [--reps=1]
add_executable(render_bench render_bench.cc)
target_link_libraries(render_bench PRIVATE dlmsim_render benchmark::benchmark)
target_compile_definitions(render_bench PRIVATE DLMSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  DLMSIM_BINARY="$<TARGET_FILE:dlmsim>")
add_dependencies(render_bench dlmsim_models dlmsim)
# Smoke test: the benchmark runs on a short clip (figures come from the full run, not asserted).
add_test(NAME render_bench_smoke COMMAND render_bench --clip_s=0.3 --size=160x120)
set_tests_properties(render_bench_smoke PROPERTIES LABELS "render;bench;slow" TIMEOUT 120 COST 10)
