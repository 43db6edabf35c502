// Base state from the robot's own sensors: wheel odometry and IMU (no simulator truth).
#ifndef DLMSIM_CONTROL_ESTIMATOR_H_
#define DLMSIM_CONTROL_ESTIMATOR_H_

#include "core/types.h"

namespace dlmsim::control {

class BaseEstimator {
 public:
  explicit BaseEstimator(double wheel_radius_m) : wheel_radius_m_(wheel_radius_m) {}

  // Starts odometry at the current sensor reading (x = 0, yaw from the IMU).
  void Reset(const RobotSensors& s);
  // Integrates odometry over dt and returns the base state. `lean_offset_rad` is the IMU
  // pitch at which the body CoM is above the axle: θ in BaseState is the CoM lean (Eq. 1).
  void Update(const RobotSensors& s, double lean_offset_rad, BaseState* out);

 private:
  double wheel_radius_m_;
  bool initialised_ = false;
  double x_origin_m_ = 0.0;
  double last_x_m_ = 0.0;
  double yaw_unwrapped_rad_ = 0.0;
  double last_yaw_wrapped_rad_ = 0.0;
  double world_x_m_ = 0.0, world_y_m_ = 0.0;
  double WheelTravel(const RobotSensors& s) const;
};

}  // namespace dlmsim::control

#endif  // DLMSIM_CONTROL_ESTIMATOR_H_
