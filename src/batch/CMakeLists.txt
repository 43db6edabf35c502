# dlmsim batch (issue 7): run lists, worker processes, aggregates, shard merging; and the
# regression baseline of the scenario catalogue (baseline.cc, results/baseline.json).
add_library(dlmsim_batch STATIC plan.cc results.cc progress.cc runner.cc batch_command.cc baseline.cc)
target_link_libraries(dlmsim_batch PUBLIC dlmsim_core dlmsim_scenario nlohmann_json::nlohmann_json
  PRIVATE mujoco::mujoco)
target_compile_definitions(dlmsim_batch PRIVATE DLMSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The build a baseline was made with is recorded in it (explains differences; never compared).
string(TOUPPER "${CMAKE_BUILD_TYPE}" DLMSIM_BUILD_TYPE_UPPER)
set_source_files_properties(baseline.cc PROPERTIES COMPILE_DEFINITIONS
  "DLMSIM_VERSION=\"${PROJECT_VERSION}\";DLMSIM_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\";DLMSIM_CXX_FLAGS=\"${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${DLMSIM_BUILD_TYPE_UPPER}}\"")
