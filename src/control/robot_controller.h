// The robot-side controller of one run: estimator, mode manager, π_s / π_y / π_A and the
// haptic feedback. Inputs are RobotSensors and the HmiSample held from the link; outputs are
// a Command and the HapticFeedback sent back. It never sees the simulator (docs/design.md, "Data flow").
#ifndef DLMSIM_CONTROL_ROBOT_CONTROLLER_H_
#define DLMSIM_CONTROL_ROBOT_CONTROLLER_H_

#include <array>
#include <cstdint>

#include "control/contact_state.h"
#include "control/estimator.h"
#include "control/feedback.h"
#include "control/locomotion.h"
#include "control/manipulation.h"
#include "control/robot_model.h"
#include "control/wrench_estimator.h"
#include "core/types.h"

namespace dlmsim::control {

struct ControllerConfig {
  double dt_s = 0.001;
  LocomotionParams loco;
  LqrWeights vel_weights = DefaultVelocityWeights();
  Eigen::Vector2d dcm_q_diag = Eigen::Vector2d(4.0e4, 1.0e2);
  double dcm_r = 1.0;
  ArmParams arm;
  ArmManipulationParams manipulation;
  ContactParams contact;
  FeedbackParams feedback;
  MomentFeedbackParams moment;        // Eq. 23, 26: K_fb, mode, limit
  double watchdog_s = 0.1;            // no fresh operator sample for longer: safe hold
  bool apply_switch_resets = true;    // Eq. 6 / Eq. 12 (off only for the bumpless ablation)
  double fall_pitch_rad = 0.8;        // beyond this the robot cannot recover: safe state
  double fallen_wheel_damping = 0.3;  // N·m·s/rad on each wheel in the safe state
};

// Builds the config's model-derived defaults (I_zR, r_w, d, ω_R) from the URDF model.
ControllerConfig DefaultControllerConfig(const RobotModel& model);

enum class Mapping : std::uint8_t { kSagittal = 0, kYaw = 1, kArms = 2 };

struct SwitchEvent {
  double time_s = 0.0;
  Mapping mapping = Mapping::kSagittal;
  Mode from = Mode::kP;
  Mode to = Mode::kP;
  double torque_before_nm = 0.0;   // the mapping's wheel torque in the last step before
  double torque_after_nm = 0.0;    // ... and in the first step after the switch
  double torque_old_law_nm = 0.0;  // what the old law would have commanded at the switch step
  // What the new law commands at the switch step with its references reset from the state
  // (Eq. 6, Eq. 12): the torque a bumpless switch is allowed to jump to.
  double torque_reset_law_nm = 0.0;
  double ref_before = 0.0;  // x_des (m) or φ_des (rad) before / after the switch
  double ref_after = 0.0;
};

// The operator's moment-feedback button changing state, as the controller received it.
struct FeedbackToggle {
  double time_s = 0.0;
  bool on = false;
};

// What the controller did this step (for the log and the graders).
struct ControllerStatus {
  BaseState base;
  Mode u_s = Mode::kP, u_y = Mode::kP, u_a = Mode::kP;
  double x_des_m = 0.0, dx_des_m_s = 0.0, yaw_des_rad = 0.0, theta_des_rad = 0.0;
  double xi_r = 0.0, xi_h = 0.0;
  double theta_h_rad = 0.0, phi_h_rad = 0.0;  // the operator sample the controller acted on
  double wheel_force_n = 0.0;                 // sagittal (π_s) output
  double sagittal_torque_nm = 0.0;            // F·r_w, both wheels together
  double yaw_torque_nm = 0.0;                 // τ_y, added differentially
  bool fallen = false;
  double fall_time_s = -1.0;
  // Telemanipulation: contact state, estimated hand forces and moment (Eq. 25), feedback.
  ContactMode contact = ContactMode::kNone;
  std::array<Eigen::Vector3d, kArms> hand_force_n{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};  // heading frame
  std::array<Eigen::Vector3d, kArms> hand_pos_m{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};    // torso frame
  double moment_ext_z_nm = 0.0;  // M̂_zR^ext before K_fb
  double moment_fb_nm = 0.0;     // M_zH^fb sent to the operator
  bool fb_button = false;        // the moment-feedback button as received (HmiSample::u_fb)
  double force_ext_x_n = 0.0;    // F_xR^ext (Eq. 4's contact term)
  std::array<double, kArms> arm_alpha{};
  bool watchdog_hold = false;  // link silent for > watchdog_s: holding in place
  int watchdog_events = 0;
  double watchdog_hold_s = 0.0;  // total time spent holding
};

class RobotController {
 public:
  static constexpr int kMaxSwitches = 1024;  // preallocated switch log
  static constexpr int kMaxToggles = 1024;   // preallocated feedback-button log

  RobotController(const RobotModel& model, const ControllerConfig& config);

  // Starts odometry and references from the present sensors.
  void Reset(const RobotSensors& s);
  void Update(const RobotSensors& s, const HmiSample& h, Command* cmd, HapticFeedback* fb);

  const ControllerStatus& status() const { return status_; }
  const SagittalDesign& sagittal_design() const { return design_; }
  const ControllerConfig& config() const { return config_; }
  int switch_count() const { return switch_count_; }
  const SwitchEvent& switch_event(int i) const { return switches_[i]; }
  bool switch_log_overflowed() const { return switches_dropped_ > 0; }
  // Switches past kMaxSwitches, not kept, and when the first of them happened.
  long switches_dropped() const { return switches_dropped_; }
  double first_dropped_switch_s() const { return first_dropped_switch_s_; }
  // Every change of the moment-feedback button received, the first kMaxToggles of them.
  int toggle_count() const { return toggle_count_; }
  const FeedbackToggle& toggle(int i) const { return toggles_[i]; }
  long toggles_dropped() const { return toggles_dropped_; }
  double first_dropped_toggle_s() const { return first_dropped_toggle_s_; }

 private:
  void RecordSwitch(const SwitchEvent& e);
  double LeanOffset(const RobotSensors& s) const;
  void ApplyModeChanges(const HmiSample& h);

  const RobotModel& model_;
  ControllerConfig config_;
  SagittalDesign design_;
  BaseEstimator estimator_;
  SagittalController sagittal_;
  YawController yaw_;
  ArmManipulation arms_;
  ContactState contact_;
  WrenchEstimator wrench_;
  ControllerStatus status_;
  std::array<SwitchEvent, kMaxSwitches> switches_{};
  int switch_count_ = 0;
  long switches_dropped_ = 0;
  double first_dropped_switch_s_ = 0.0;
  std::array<FeedbackToggle, kMaxToggles> toggles_{};
  int toggle_count_ = 0;
  long toggles_dropped_ = 0;
  double first_dropped_toggle_s_ = 0.0;
  int pending_s_ = -1, pending_y_ = -1;  // index of a switch awaiting its torque_after
  double last_sagittal_torque_nm_ = 0.0, last_yaw_torque_nm_ = 0.0;
  std::uint32_t last_seq_ = 0;
  double last_fresh_s_ = 0.0;
  std::array<std::array<double, kArmJoints>, kArms> hold_arm_q_{};
  bool started_ = false;
};

}  // namespace dlmsim::control

#endif  // DLMSIM_CONTROL_ROBOT_CONTROLLER_H_
