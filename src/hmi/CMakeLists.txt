add_library(dlmsim_hmi STATIC operator_pendulum.cc link.cc)
target_link_libraries(dlmsim_hmi PUBLIC dlmsim_plant dlmsim_control)
