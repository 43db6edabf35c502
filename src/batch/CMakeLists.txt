# dlmsim batch (issue 7): run lists, worker processes, aggregates, shard merging.
add_library(dlmsim_batch STATIC plan.cc results.cc progress.cc runner.cc batch_command.cc)
target_link_libraries(dlmsim_batch PUBLIC dlmsim_core dlmsim_scenario nlohmann_json::nlohmann_json)
target_compile_definitions(dlmsim_batch PRIVATE DLMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
