add_library(dlmsim_plant STATIC plant.cc urdf_to_mjcf.cc)
target_link_libraries(dlmsim_plant PUBLIC dlmsim_core mujoco::mujoco Eigen3::Eigen urdfdom::urdfdom_model)

# Build-time tool: the robot MJCF is generated from the URDF.
add_executable(dlmsim_urdf2mjcf urdf2mjcf_main.cc)
target_link_libraries(dlmsim_urdf2mjcf PRIVATE dlmsim_plant)
