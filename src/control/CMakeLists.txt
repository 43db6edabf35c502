# Controllers depend on Eigen and the robot description only — never on MuJoCo.
add_library(dlmsim_control STATIC
  lqr.cc robot_model.cc cart_pole.cc estimator.cc locomotion.cc manipulation.cc feedback.cc
  robot_controller.cc arm_math.cc arm_ik.cc impedance.cc arm_blend.cc contact_state.cc wrench_estimator.cc)
target_link_libraries(dlmsim_control PUBLIC dlmsim_core Eigen3::Eigen urdfdom::urdfdom_model)
