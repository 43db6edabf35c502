// What every task's grader shares: fall detection, the robot_upright criterion, and the
// metrics and criteria every run is held to whatever its task (mode shares and switches,
// haptic_limits, bumpless_switches), with the grading.* keys they read.
#ifndef DLMSIM_GRADING_CRITERIA_H_
#define DLMSIM_GRADING_CRITERIA_H_

#include <array>
#include <vector>

#include "control/robot_controller.h"
#include "core/schema.h"
#include "grading/report.h"
#include "grading/step_view.h"

namespace dlmsim::grading {

// The grading.* keys of every task.
struct CommonGrading {
  double upright_pitch_rad = 0.3;
  double bumpless_nm = 1.0;       // torque jump allowed beyond the new law's own demand
  double haptic_force_n = 400.0;  // HMI limits the run is held to
  double haptic_moment_nm = 20.0;

  void Declare(Schema* k);
};

// Robot geoms other than the wheels touching the floor: the body or an arm is down.
class FallContactDetector {
 public:
  // Builds the geom mask (allocates: before step 0).
  void Reset(const mjModel* m, const plant::RobotIndex& robot, const world::SceneIndex& scene);
  // Returns true (and the time) from the first step a forbidden contact is present.
  bool Check(const StepView& v);
  double time_s() const { return time_s_; }
  bool detected() const { return detected_; }

 private:
  std::vector<char> forbidden_;  // per geom
  int floor_geom_ = -1;
  bool detected_ = false;
  double time_s_ = -1.0;
};

// robot_upright, the criterion every task starts with: |pitch| stayed below
// upright_pitch_rad and no torso or arm touched the floor.
class UprightWatch {
 public:
  void Reset(const mjModel* m, const RunIndices& ids) { fall_.Reset(m, *ids.robot, *ids.scene); }
  void Observe(const StepView& v);
  double max_pitch_rad() const { return max_pitch_rad_; }
  // Appends robot_upright; `with_time` names when the worst pitch was, in the reason.
  void AddCriterion(const CommonGrading& g, GradeReport* r, bool with_time = false) const;

 private:
  FallContactDetector fall_;
  double max_pitch_rad_ = 0.0, max_pitch_t_s_ = 0.0;
};

// Metrics every run reports (mode time shares and switches per mapping, peak haptics) and
// the criteria every run is held to: haptic_limits and bumpless_switches.
class CommonMetrics {
 public:
  explicit CommonMetrics(const CommonGrading& g) : g_(g) {}
  // Resolves the wheels (bodies, floor geoms, radii, axles) from the model, before step 0.
  void Reset(const mjModel* m, const RunIndices& ids);
  void Observe(const StepView& v, double dt_s);
  void Finish(const control::RobotController& ctrl, GradeReport* report) const;

 private:
  CommonGrading g_;
  double time_s_ = 0.0;
  double time_d_s_[3] = {0.0, 0.0, 0.0};  // time spent in D per mapping
  double peak_force_n_ = 0.0, peak_moment_nm_ = 0.0;
  double path_m_ = 0.0;
  double last_x_ = 0.0, last_y_ = 0.0;
  bool has_last_ = false;
  int watchdog_events_ = 0;
  double watchdog_hold_s_ = 0.0;
  // Wheel slip from world truth: the speed of a wheel's rim at the floor, the axle's speed
  // along the rolling direction less r·ω about the axle, while that wheel touches the floor.
  struct Wheel {
    int body = -1, geom = -1;
    double radius_m = 0.0;
    mjtNum axle_local[3] = {0.0, 1.0, 0.0};
  };
  std::array<Wheel, 2> wheels_{};
  int floor_geom_ = -1;
  double slip_peak_m_s_ = 0.0, slip_time_s_ = 0.0;
  double feedback_on_s_ = 0.0;  // the moment-feedback button held on
};

}  // namespace dlmsim::grading

#endif  // DLMSIM_GRADING_CRITERIA_H_
