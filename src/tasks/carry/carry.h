// Collaborative carry (paper §V-B, Fig. 6): the robot and a human collaborator carry a light
// bar. hrc_follower: the collaborator leads and the robot yields (Fig. 6A-C); hrc_leader: the
// robot leads the collaborator along an arc (Fig. 6D). The task sets up the bar, runs the
// collaborator (collaborator.h) and grades from world truth: the latches from the model's
// constraints, the interaction force from the wrench the collaborator's hand applies to the
// bar (its xfrc_applied: nothing else pushes on the bar), poses from mjData.
#ifndef DLMSIM_TASKS_CARRY_CARRY_H_
#define DLMSIM_TASKS_CARRY_CARRY_H_

#include <cstdint>
#include <memory>
#include <optional>

#include "grading/correlation.h"
#include "tasks/carry/collaborator.h"
#include "tasks/task.h"

namespace dlmsim::tasks::carry {

// Limits both roles share: the horizontal force at the collaborator's hand after the latch.
struct InteractionLimits {
  double peak_n = 15.0;
  double rms_n = 6.0;
  double latch_by_s = 10.0;  // both hands latched by this time
  void Declare(Schema* k);
};

struct FollowerSettings {
  CarryWorldSettings world;
  InteractionLimits interaction;
  double follow_corr = 0.9;  // robot base vs collaborator hand displacement correlation
  // Fig. 6B, from the true forces at the two grips (x in the torso frame): opposed while the
  // bar rotates, synchronized while it translates. (That the base stays still while the bar
  // rotates is measured, base_travel_rotating_m, not yet graded: docs/carry_notes.md.)
  double rotate_force_corr_max = -0.7;
  double translate_force_corr_min = 0.7;
  void Declare(Schema* k);
};

struct LeaderSettings {
  CarryWorldSettings world;
  InteractionLimits interaction;
  double arc_radius_m = 1.5;  // the bar centre's intended arc (turning left for arc_deg > 0)
  double arc_deg = 60.0;      // ... swept at least this far
  double path_rms_m = 0.15;   // ... with this RMS distance from the arc
  // §V-B: the leader is mostly in π_s(P) (this share of the time after the latch), and when
  // the collaborator resists (world.collaborator.resist_at_s) it resets in π_s(D) — at least
  // resets_min times back to P — rather than pushing through: the collaborator's force while
  // they resist stays at most resisted_peak_n.
  double lead_p_share = 0.8;
  std::int64_t resets_min = 1;
  double resisted_peak_n = 30.0;
  // §V-B, Fig. 6D: the leader turns the bar by pulling one hand back and pushing the other
  // forward — the right hand's x minus the left's (torso frame) correlates with the bar's yaw
  // rate at least this well.
  double hands_turn_corr_min = 0.7;
  void Declare(Schema* k);
};

std::unique_ptr<TaskSettings> MakeFollowerSettings();
std::unique_ptr<TaskSettings> MakeLeaderSettings();

class CarryTask final : public Task {
 public:
  CarryTask(const FollowerSettings& s, const TaskContext& c);
  CarryTask(const LeaderSettings& s, const TaskContext& c);

  void EditModel(mjModel* m, const world::SceneIndex& scene) override;
  void PlaceState(const mjModel* m, mjData* d, const world::SceneIndex& scene) override;
  void Reset(const mjModel* m, const grading::RunIndices& ids) override;
  void Act(mjModel* m, mjData* d, double dt_s) override;
  void Observe(const grading::StepView& v) override;
  void Finish(const control::RobotController& ctrl, grading::GradeReport* report) override;

  const Collaborator* collaborator() const { return collaborator_ ? &*collaborator_ : nullptr; }

 private:
  void OnLatch(const grading::StepView& v);
  // The leader's modes after the latch and how its hands turn the bar.
  void ObserveLead(const grading::StepView& v);
  // The x components, in the torso frame, of the latches' true forces on the robot's hands.
  void GripForcesX(const grading::StepView& v, double out_n[2]) const;

  CarryWorldSettings world_;
  InteractionLimits interaction_;
  bool leader_ = false;
  double follow_corr_ = 0.9, arc_radius_m_ = 1.5, arc_deg_ = 60.0, path_rms_m_ = 0.15;
  double lead_p_share_ = 0.8, resisted_peak_n_ = 30.0, hands_turn_corr_min_ = 0.7;
  std::int64_t resets_min_ = 1;
  double rotate_force_corr_max_ = -0.7, translate_force_corr_min_ = 0.7;
  grading::CommonGrading common_;
  std::string source_;
  std::optional<Collaborator> collaborator_;  // built in Reset

  grading::UprightWatch upright_;
  bool started_ = false, latched_ = false, released_ = false;
  double latch_t_ = -1.0, release_t_ = -1.0;
  double bar_z0_ = 0.0, min_bar_z_ = 0.0, max_stretch_m_ = 0.0;
  // Interaction force (horizontal, at the collaborator's hand) after the latch, while the
  // collaborator cooperates; and its peak while they resist (Collaborator::Resisting, grown
  // by the arm's RelaxTime).
  long n_ = 0;
  double peak_n_ = 0.0, peak_t_ = 0.0, sum_f2_ = 0.0, sum_lift_n_ = 0.0;
  bool resists_ = false;  // the collaborator has a resistance window
  long resist_n_ = 0;
  double resist_peak_n_ = 0.0, resist_peak_t_ = 0.0;
  // Leader: time after the latch, and in π_s(P); π_s(D) episodes after the latch that ended in P.
  double latched_s_ = 0.0, latched_p_s_ = 0.0;
  bool in_d_ = false;
  int resets_ = 0;
  // Leader: how the hands turn the bar — the right hand's x minus the left's (torso frame)
  // against the bar's yaw rate, sampled every kTurnSampleSteps steps.
  grading::Correlation hands_turn_;
  long turn_step_ = 0;
  double last_bar_yaw_ = 0.0, last_bar_t_ = -1.0;
  // Follower: displacements along the bar's axis at the latch, of the collaborator's hand
  // (a) and the robot base (b), for their correlation.
  double axis_[2] = {1.0, 0.0}, hand0_[2] = {0.0, 0.0}, base0_[2] = {0.0, 0.0};
  grading::Correlation follow_;
  double max_hand_travel_m_ = 0.0, max_base_travel_m_ = 0.0;
  // Fig. 6B: the grip forces' correlation in the collaborator's translate and rotate windows,
  // and the base's largest distance from where it stood when the first rotation began.
  grading::Correlation rotate_forces_, translate_forces_;
  bool rotation_started_ = false;
  double rot_base0_[2] = {0.0, 0.0}, rotate_base_travel_ = 0.0;
  // Leader: the intended arc of the bar's centre, fixed at the latch.
  double centre_[2] = {0.0, 0.0}, psi0_ = 0.0, last_psi_ = 0.0, swept_rad_ = 0.0, max_swept_rad_ = 0.0;
  long path_n_ = 0;
  double path_e2_ = 0.0, path_max_m_ = 0.0;
};

}  // namespace dlmsim::tasks::carry

#endif  // DLMSIM_TASKS_CARRY_CARRY_H_
