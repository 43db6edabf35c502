#include "control/estimator.h"

#include <cmath>
#include <numbers>

namespace dlmsim::control {

double BaseEstimator::WheelTravel(const RobotSensors& s) const {
  // Encoders read the wheel relative to the body; the wheel's angle in the world is that
  // plus the body pitch (both about the axle), and rolling without slip gives x = r·φ_w.
  const double mean_rel = 0.5 * (s.wheel_angle_rad[0] + s.wheel_angle_rad[1]);
  return wheel_radius_m_ * (mean_rel + s.pitch_rad);
}

void BaseEstimator::Reset(const RobotSensors& s) {
  x_origin_m_ = WheelTravel(s);
  last_x_m_ = 0.0;
  yaw_unwrapped_rad_ = s.yaw_rad;
  last_yaw_wrapped_rad_ = s.yaw_rad;
  world_x_m_ = world_y_m_ = 0.0;
  initialised_ = true;
}

void BaseEstimator::Update(const RobotSensors& s, double lean_offset_rad, BaseState* out) {
  if (!initialised_) Reset(s);
  // Unwrap the IMU yaw so full turns accumulate.
  double dyaw = s.yaw_rad - last_yaw_wrapped_rad_;
  if (dyaw > std::numbers::pi) dyaw -= 2.0 * std::numbers::pi;
  if (dyaw < -std::numbers::pi) dyaw += 2.0 * std::numbers::pi;
  yaw_unwrapped_rad_ += dyaw;
  last_yaw_wrapped_rad_ = s.yaw_rad;

  const double x = WheelTravel(s) - x_origin_m_;
  const double step = x - last_x_m_;
  last_x_m_ = x;
  world_x_m_ += step * std::cos(yaw_unwrapped_rad_);
  world_y_m_ += step * std::sin(yaw_unwrapped_rad_);

  out->x_m = x;
  out->theta_rad = s.pitch_rad - lean_offset_rad;
  out->dtheta_rad_s = s.pitch_rate_rad_s;
  const double mean_rate = 0.5 * (s.wheel_rate_rad_s[0] + s.wheel_rate_rad_s[1]);
  out->dx_m_s = wheel_radius_m_ * (mean_rate + s.pitch_rate_rad_s);
  out->yaw_rad = yaw_unwrapped_rad_;
  out->dyaw_rad_s = s.yaw_rate_rad_s;
  out->world_x_m = world_x_m_;
  out->world_y_m = world_y_m_;
}

}  // namespace dlmsim::control
