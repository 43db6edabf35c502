// Box slotting (paper §V-A): the robot pushes the heavy box into the slot bay until it sits
// against the backrest. World truth only: the box's pose and speed from mjData, the bay from
// the slot's geoms in the model, the hands' contact forces from MuJoCo's contacts.
// Accumulates per step without allocating (its buffers are sized on the first step).
#ifndef DLMSIM_SCENARIO_SLOT_GRADER_H_
#define DLMSIM_SCENARIO_SLOT_GRADER_H_

#include <string>
#include <vector>

#include "scenario/contact_fidelity.h"
#include "scenario/grader.h"

namespace dlmsim::scenario {

// The bay in the slot body's frame (x toward the backrest, opening toward −x), read from the
// geoms slot_backrest, slot_wall_left and slot_wall_right (boxes aligned with the slot frame):
// x from where both side walls begin to the backrest's inner face, y between the walls'
// inner faces.
struct SlotBay {
  bool valid = false;
  std::string error;                    // why the scene has no usable bay (when !valid)
  double x_min_m = 0.0, x_max_m = 0.0;  // x_max_m: the backrest's inner face
  double y_min_m = 0.0, y_max_m = 0.0;
};
SlotBay ReadSlotBay(const mjModel* m, const WorldIndex& w);

// Where the box is relative to the bay at one instant.
struct BoxInBay {
  double outside_m = 0.0;       // the worst footprint corner's distance outside the bay (0 inside)
  double seat_gap_m = 0.0;      // backrest inner face − centre of the box face nearest it (along slot x)
  double x_m = 0.0, y_m = 0.0;  // box centre in the slot frame
  double yaw_err_rad = 0.0;     // box yaw − slot yaw, modulo the box's half-turn symmetry: [−π/2, π/2)
};
// From the box's true pose (its free joint's qpos: exact after a step, unlike xpos) and the
// box geom's half-sizes; the four corners of the geom's bottom face make the footprint.
BoxInBay LocateBox(const mjModel* m, const mjData* d, const WorldIndex& w, const SlotBay& bay);

class BoxSlotGrader final : public Grader {
 public:
  // duration_s: the run's length, the time limit unless grading.time_limit_s is set.
  BoxSlotGrader(const GradingConfig& g, double duration_s);
  void Observe(const StepView& v) override;
  void Finish(const control::RobotController& ctrl, GradeReport* report) override;

 private:
  void Setup(const StepView& v);

  GradingConfig g_;
  double time_limit_s_ = 0.0;
  bool set_up_ = false;
  SlotBay bay_;
  double t_s_ = 0.0;  // time of the last step observed
  BoxInBay last_;
  // Completion: the start of the present unbroken stretch in the bay and seated (< 0: not now).
  double placed_since_s_ = -1.0;
  // Box speed over the last rest window (ring buffer, m/s).
  std::vector<double> speed_;
  long speed_n_ = 0;
  bool has_last_ = false;
  double box_last_[2] = {0.0, 0.0}, robot_last_[2] = {0.0, 0.0};
  double box_path_m_ = 0.0, robot_path_m_ = 0.0;
  double max_pitch_ = 0.0;
  double stuck_time_s_ = 0.0;
  bool touched_ = false;  // the hands have touched the box
  double before_contact_s_ = 0.0, before_contact_p_s_ = 0.0, in_contact_s_ = 0.0, in_contact_d_s_ = 0.0;
  ContactFidelity contact_;
  FallContactDetector fall_;
};

}  // namespace dlmsim::scenario

#endif  // DLMSIM_SCENARIO_SLOT_GRADER_H_
