// Graders score a run from world truth (DESIGN.md §1: the grader alone reads it). They
// accumulate per step without allocating and report criteria and metrics at the end.
#ifndef DLMSIM_SCENARIO_GRADER_H_
#define DLMSIM_SCENARIO_GRADER_H_

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <mujoco/mujoco.h>

#include "control/robot_controller.h"
#include "plant/plant.h"
#include "scenario/contact_fidelity.h"
#include "scenario/scenario.h"
#include "scenario/world.h"

namespace dlmsim::scenario {

struct Criterion {
  std::string name;
  bool pass = false;
  double value = 0.0;
  double limit = 0.0;
  std::string unit;
  std::string reason;  // why it failed (empty when it passed)
};

struct GradeReport {
  std::vector<Criterion> criteria;
  std::vector<std::pair<std::string, double>> metrics;
};

// World-truth pose of the robot base (grader side only).
struct TruePose {
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0, pitch_rad = 0.0;
};

// Everything a grader may look at in one step.
struct StepView {
  const mjModel* m = nullptr;
  const mjData* d = nullptr;
  const plant::RobotIndex* robot = nullptr;
  const WorldIndex* world = nullptr;
  const control::ControllerStatus* controller = nullptr;
  double haptic_force_n = 0.0;  // as applied to the operator
  double haptic_moment_nm = 0.0;
  TruePose robot_pose;  // filled once per step by the loop (RobotTruePose)
};

TruePose RobotTruePose(const mjData* d, const plant::RobotIndex& robot);

// Robot geoms other than the wheels touching the floor: the body or an arm is down.
// Builds its geom mask on first use (setup, not the step loop).
class FallContactDetector {
 public:
  // Returns true (and the time) the first step a forbidden contact is present.
  bool Check(const StepView& v);
  double time_s() const { return time_s_; }
  bool detected() const { return detected_; }

 private:
  std::vector<char> forbidden_;  // per geom
  bool detected_ = false;
  double time_s_ = -1.0;
};

// Appends robot_upright: |pitch| stayed below grading.upright_pitch_rad and no torso or arm
// touched the floor. Returns max_pitch.
double UprightCriterion(double max_pitch, const GradingConfig& g, const FallContactDetector& fall, GradeReport* r);

class Grader {
 public:
  virtual ~Grader() = default;
  virtual void Observe(const StepView& v) = 0;
  // `ctrl` gives the switch log (the mode manager records every switch for graders).
  virtual void Finish(const control::RobotController& ctrl, GradeReport* report) = 0;
};

// Metrics every run reports (mode time shares and switches per mapping, peak haptics) and
// the criteria every run is held to: haptic_limits and bumpless_switches.
class CommonMetrics {
 public:
  explicit CommonMetrics(const GradingConfig& g) : g_(g) {}
  void Observe(const StepView& v, double dt_s);
  void Finish(const control::RobotController& ctrl, GradeReport* report) const;

 private:
  double time_s_ = 0.0;
  double time_d_s_[3] = {0.0, 0.0, 0.0};  // time spent in D per mapping
  double peak_force_n_ = 0.0, peak_moment_nm_ = 0.0;
  double path_m_ = 0.0;
  double last_x_ = 0.0, last_y_ = 0.0;
  bool has_last_ = false;
  GradingConfig g_;
  int watchdog_events_ = 0;
  double watchdog_hold_s_ = 0.0;
};

// Velocity tracking in π_s(P): steady speed k_v·θ_H, and a stop where the lean ended.
class VelocityTrackingGrader final : public Grader {
 public:
  explicit VelocityTrackingGrader(const GradingConfig& g) : g_(g) {}
  void Observe(const StepView& v) override;
  void Finish(const control::RobotController& ctrl, GradeReport* report) override;

 private:
  GradingConfig g_;
  double speed_sum_ = 0.0, theta_sum_ = 0.0;
  long steady_n_ = 0;
  bool lean_ended_ = false;
  double end_x_ = 0.0, end_y_ = 0.0, end_t_ = -1.0, end_remaining_m_ = 0.0, end_yaw_ = 0.0;
  double final_x_ = 0.0, final_y_ = 0.0, final_speed_ = 0.0;
  double max_pitch_ = 0.0;
  FallContactDetector fall_;
};

// Turn in place: π_y(D) through a full turn, D→P stops it without a heading jump, and
// π_y(P) then tracks k_y φ_H + φ_offset.
class TurnInPlaceGrader final : public Grader {
 public:
  explicit TurnInPlaceGrader(const GradingConfig& g) : g_(g) {}
  void Observe(const StepView& v) override;
  void Finish(const control::RobotController& ctrl, GradeReport* report) override;

 private:
  GradingConfig g_;
  bool started_ = false;
  double yaw0_ = 0.0, last_yaw_ = 0.0, yaw_ = 0.0, max_turned_ = 0.0;
  double max_track_err_ = 0.0;
  long track_n_ = 0;
  // The robot's yaw rate over time (200 Hz) for the settle time after the D→P switch.
  std::vector<float> rate_;
  double max_pitch_ = 0.0;
  FallContactDetector fall_;
};

// DCM push: in π_s(D) the robot accelerates with the lean, and when an obstacle holds it
// back the haptic force opposes the operator's lean.
class DcmPushGrader final : public Grader {
 public:
  explicit DcmPushGrader(const GradingConfig& g) : g_(g) {}
  void Observe(const StepView& v) override;
  void Finish(const control::RobotController& ctrl, GradeReport* report) override;

 private:
  GradingConfig g_;
  std::vector<char> wall_geom_;
  bool contact_ = false;
  double contact_t_ = -1.0;
  long leaning_contact_n_ = 0, opposing_n_ = 0;
  double free_v0_ = 0.0, free_v1_ = 0.0, free_t0_ = -1.0, free_t1_ = -1.0;
  double max_pitch_ = 0.0;
  FallContactDetector fall_;
};

// Box push (telemanipulation issue): the robot pushes the box with both hands and turns it;
// graded on the push itself and on feedback_fidelity, the wrench estimate (Eq. 25) against
// the true contact wrench from MuJoCo's contact forces (world truth, grader side only).
class BoxPushGrader final : public Grader {
 public:
  explicit BoxPushGrader(const GradingConfig& g) : g_(g) {}
  void Observe(const StepView& v) override;
  void Finish(const control::RobotController& ctrl, GradeReport* report) override;

 private:
  GradingConfig g_;
  bool started_ = false;
  double box_x0_ = 0.0, box_y0_ = 0.0, box_yaw0_ = 0.0, box_yaw_ = 0.0, last_box_yaw_ = 0.0;
  double box_travel_m_ = 0.0, max_box_turn_rad_ = 0.0;
  double max_pitch_ = 0.0;
  ContactFidelity fidelity_;
  FallContactDetector fall_;
};

// Station keeping (foundation issue): stays upright, stays put, rejects a push.
class StationKeepingGrader final : public Grader {
 public:
  StationKeepingGrader(const GradingConfig& g, const Push& push) : g_(g), push_(push) {}
  void Observe(const StepView& v) override;
  void Finish(const control::RobotController& ctrl, GradeReport* report) override;

 private:
  GradingConfig g_;
  Push push_;
  bool started_ = false;
  double x0_ = 0.0, y0_ = 0.0;
  double max_pitch_ = 0.0, max_pitch_t_ = 0.0;
  double final_drift_ = 0.0, max_drift_ = 0.0, final_time_ = 0.0;
  double drift_at_recover_ = -1.0;
  double max_push_excursion_ = 0.0;
  FallContactDetector fall_;
};

std::unique_ptr<Grader> MakeGrader(const Scenario& s);

// Verdict from criteria and the scenario's expectation: "pass", "fail".
struct Verdict {
  std::string verdict;
  std::string reason;
  bool expectation_met = true;  // meaningful when the scenario declares an expectation
};
Verdict Decide(const Scenario& s, const GradeReport& report);

}  // namespace dlmsim::scenario

#endif  // DLMSIM_SCENARIO_GRADER_H_
