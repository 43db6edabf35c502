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

class Grader {
 public:
  virtual ~Grader() = default;
  virtual void Observe(const StepView& v) = 0;
  virtual void Finish(GradeReport* report) = 0;
};

// Metrics every run reports: mode time shares and switches per mapping, peak haptics.
class CommonMetrics {
 public:
  void Observe(const StepView& v, double dt_s);
  void Finish(const control::RobotController& ctrl, GradeReport* report) const;

 private:
  double time_s_ = 0.0;
  double time_d_s_[3] = {0.0, 0.0, 0.0};  // time spent in D per mapping
  double peak_force_n_ = 0.0, peak_moment_nm_ = 0.0;
  double path_m_ = 0.0;
  double last_x_ = 0.0, last_y_ = 0.0;
  bool has_last_ = false;
};

// Station keeping (foundation issue): stays upright, stays put, rejects a push.
class StationKeepingGrader final : public Grader {
 public:
  StationKeepingGrader(const GradingConfig& g, const Push& push) : g_(g), push_(push) {}
  void Observe(const StepView& v) override;
  void Finish(GradeReport* report) override;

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
