add_library(dlmsim_sim STATIC simulation.cc state_log.cc)
target_link_libraries(dlmsim_sim PUBLIC dlmsim_scenario dlmsim_hmi dlmsim_pilot dlmsim_control dlmsim_plant)
