add_library(dlmsim_sim STATIC simulation.cc state_log.cc)
target_link_libraries(dlmsim_sim PUBLIC dlmsim_scenario dlmsim_hmi dlmsim_pilot dlmsim_control dlmsim_plant)
target_compile_definitions(dlmsim_sim PRIVATE DLMSIM_MODEL_DIR="${DLMSIM_MODEL_DIR}" DLMSIM_URDF_PATH="${DLMSIM_URDF}")
