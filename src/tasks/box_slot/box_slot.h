// Box slotting (paper §V-A, Fig. 5): the robot pushes the heavy box into the slot bay until
// it sits against the backrest. World truth only: the box's pose and speed from mjData, the
// bay from the slot's geoms in the model, the hands' contact forces from MuJoCo's contacts.
#ifndef DLMSIM_TASKS_BOX_SLOT_BOX_SLOT_H_
#define DLMSIM_TASKS_BOX_SLOT_BOX_SLOT_H_

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "tasks/box/contact_fidelity.h"
#include "tasks/box_slot/push_metrics.h"
#include "tasks/box_slot/slot_bay.h"
#include "tasks/task.h"

namespace dlmsim::tasks::box_slot {

// The box ends in the bay (corners outside it by at most slot_tol_m, which allows for
// contact penetration into the walls), its back face within seat_tol_m of the backrest, at
// rest (mean speed over the last 0.5 s), in place by time_limit_s (< 0: duration_s).
struct Settings {
  double slot_tol_m = 0.002;
  double seat_tol_m = 0.03;
  double rest_speed_m_s = 0.01;
  double time_limit_s = -1.0;
  // Destination 3 (a slot that needs the robot to face beyond π_y(P)'s reach): with
  // turn_beyond_deg ≥ 0, turned_beyond_reach holds one π_y(D) turn of at least this much and
  // heading_kept_at_stop every π_y D→P switch's heading-reference jump within
  // heading_jump_deg (Eq. 12).
  double turn_beyond_deg = -1.0;
  double heading_jump_deg = 1.0;
  // The stuck box (Fig. 7): the felt moment that counts as feeling the box held (the
  // operator's haptic moment, as pilots/box_slot.yaml's probe judges it), and how far the box
  // must then move to count as freed (freed_after_felt_s).
  double felt_moment_nm = 1.0;
  double freed_m = 0.05;
  // A stall: the hands push (≥ 5 N) and the box stays still for stall_s (freed_after_stall_s
  // times the box from its first stall, felt or not).
  double stall_s = 2.0;
  bool fidelity = false;  // also grade feedback_fidelity (as box_push does)
  box::FidelityLimits fidelity_limits;
  void Declare(Schema* k);
};

std::unique_ptr<TaskSettings> MakeSettings();

// A box held, then freed: started once (the first time the box is taken for held, with
// where it was then), it stops the first time the box is freed_m from there.
struct FreedClock {
  double from_s = -1.0, freed_s = -1.0;  // < 0: not yet
  double box_m[2] = {0.0, 0.0};
  void Start(double t_s, const double* box_xy) {
    if (from_s >= 0.0) return;
    from_s = t_s;
    box_m[0] = box_xy[0];
    box_m[1] = box_xy[1];
  }
  void Observe(double t_s, const double* box_xy, double freed_m);
  double after_s() const { return freed_s >= 0.0 ? freed_s - from_s : -1.0; }  // −1: not freed
};

class BoxSlot final : public TaskOf<Settings> {
 public:
  BoxSlot(const Settings& s, const TaskContext& c);
  // The scene must have a box and a usable bay (InputError otherwise).
  void EditModel(mjModel* m, const world::SceneIndex& scene) override;
  void Reset(const mjModel* m, const grading::RunIndices& ids) override;
  void Observe(const grading::StepView& v) override;
  void Finish(const control::RobotController& ctrl, grading::GradeReport* report) override;
  // Once the box has been in the bay, seated and still for 3 s, with the hands off it, the
  // robot still and the operator idle as long: every criterion holds at the end as now.
  const char* Settled() const override;

 private:
  std::string source_;
  double time_limit_s_ = 0.0;
  bool set_up_ = false;
  SlotBay bay_;
  double t_s_ = 0.0;  // time of the last step observed
  BoxInBay last_;
  // Completion: the start of the present unbroken stretch in the bay and seated (< 0: not now).
  double placed_since_s_ = -1.0;
  // The last time the box moved, a hand touched it, and the robot base moved (for Settled).
  double box_moved_s_ = 0.0, touched_s_ = 0.0, robot_moved_s_ = 0.0, operator_acted_s_ = 0.0;
  double idle_phi_h_rad_ = 0.0;                    // the operator's yaw when they last acted
  std::array<double, 3> still_at_{0.0, 0.0, 0.0};  // where the robot last stood (x, y, yaw)
  // π_y(D) turns from world truth: the robot's unwrapped yaw, where the present π_y(D)
  // stretch began, and the largest heading change within one stretch.
  bool in_yaw_d_ = false;
  double yaw_unwrapped_rad_ = 0.0, last_yaw_rad_ = 0.0, yaw_d_from_rad_ = 0.0, yaw_d_turn_max_rad_ = 0.0;
  // Box speed over the last rest window (ring buffer, m/s).
  std::vector<double> speed_;
  long speed_n_ = 0;
  bool has_last_ = false;
  double box_last_[2] = {0.0, 0.0}, robot_last_[2] = {0.0, 0.0};
  double box_path_m_ = 0.0, robot_path_m_ = 0.0;
  double stuck_time_s_ = 0.0;
  // From the first felt moment above felt_moment_nm, and from the box's first stall (the
  // present stretch of stuck steps lasting stall_s), to the box freed.
  FreedClock felt_, stall_;
  double stuck_since_s_ = -1.0;
  bool touched_ = false;  // the hands have touched the box
  double before_contact_s_ = 0.0, before_contact_p_s_ = 0.0, in_contact_s_ = 0.0, in_contact_d_s_ = 0.0;
  box::ContactFidelity contact_;
  PushMetrics push_;  // how the box was pushed (push_strokes, r_adjust_corr, ...)
};

}  // namespace dlmsim::tasks::box_slot

#endif  // DLMSIM_TASKS_BOX_SLOT_BOX_SLOT_H_
