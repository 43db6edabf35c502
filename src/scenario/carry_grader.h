// Collaborative-carry graders (paper §V-B): hrc_follower (the collaborator leads, the robot
// follows compliantly) and hrc_leader (the robot leads the collaborator along an arc). World
// truth only: the latches from m->eq_active, the interaction force from the wrench the
// collaborator's hand applies to the bar (its xfrc_applied: nothing else pushes on the bar),
// poses from mjData. Accumulates per step without allocating.
#ifndef DLMSIM_SCENARIO_CARRY_GRADER_H_
#define DLMSIM_SCENARIO_CARRY_GRADER_H_

#include "scenario/correlation.h"
#include "scenario/grader.h"

namespace dlmsim::scenario {

class CarryGrader final : public Grader {
 public:
  CarryGrader(const GradingConfig& g, bool leader) : g_(g), leader_(leader) {}
  void Observe(const StepView& v) override;
  void Finish(const control::RobotController& ctrl, GradeReport* report) override;

 private:
  void OnLatch(const StepView& v);

  GradingConfig g_;
  bool leader_ = false;
  double max_pitch_ = 0.0;
  FallContactDetector fall_;
  bool started_ = false, latched_ = false, released_ = false;
  double latch_t_ = -1.0, release_t_ = -1.0;
  double bar_z0_ = 0.0, min_bar_z_ = 0.0, max_stretch_m_ = 0.0;
  // Interaction force (horizontal, at the collaborator's hand) after the latch.
  long n_ = 0;
  double peak_n_ = 0.0, peak_t_ = 0.0, sum_f2_ = 0.0, sum_lift_n_ = 0.0;
  // Follower: displacements along the bar's axis at the latch, of the collaborator's hand
  // (a) and the robot base (b), for their correlation.
  double axis_[2] = {1.0, 0.0}, hand0_[2] = {0.0, 0.0}, base0_[2] = {0.0, 0.0};
  Correlation follow_;
  double max_hand_travel_m_ = 0.0, max_base_travel_m_ = 0.0;
  // Leader: the intended arc of the bar's centre, fixed at the latch.
  double centre_[2] = {0.0, 0.0}, psi0_ = 0.0, last_psi_ = 0.0, swept_rad_ = 0.0, max_swept_rad_ = 0.0;
  long path_n_ = 0;
  double path_e2_ = 0.0, path_max_m_ = 0.0;
};

}  // namespace dlmsim::scenario

#endif  // DLMSIM_SCENARIO_CARRY_GRADER_H_
