#include "pilot/behaviours.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <set>
#include <string>

#include "core/error.h"
#include "core/schema.h"
#include "pilot/box_behaviours.h"
#include "pilot/box_plan.h"
#include "pilot/carry_behaviours.h"
#include "pilot/steering.h"

namespace dlmsim::pilot {

double WrapAngle(double a) {
  a = std::fmod(a + std::numbers::pi, 2.0 * std::numbers::pi);
  if (a < 0.0) a += 2.0 * std::numbers::pi;
  return a - std::numbers::pi;
}

namespace {

// Stands upright and still, facing forward (or, with keep_yaw, keeping the torso yaw it
// came in with: squaring the torso would turn the robot in π_y(P)), arms as they were.
class Hold final : public Behaviour {
 public:
  static void Declare(Schema* k, Hold* b) { k->Bool("params.keep_yaw", &b->keep_yaw_); }
  void Start(const Observation& o) override { yaw_rad_ = keep_yaw_ ? o.self.phi_h_rad : 0.0; }
  void Act(const Observation&, double, Intent* in) override {
    in->lean_rad = 0.0;
    in->yaw_rad = yaw_rad_;
  }

 private:
  bool keep_yaw_ = false;
  double yaw_rad_ = 0.0;
};

// Leans to a fixed angle (ramped), e.g. to command a speed in π_s(P) or a lean in π_s(D).
// A person leaning on purpose holds the lean against the haptic push: the posture target
// adapts (at adapt_per_s) until the body is where they want it.
class Lean final : public Behaviour {
 public:
  static void Declare(Schema* k, Lean* b) {
    k->Number("params.lean_rad", &b->lean_rad_, -0.5, 0.5);
    k->Number("params.ramp_s", &b->ramp_s_, 0.0, 10.0);
    k->Number("params.yaw_rad", &b->yaw_rad_, -kYawLimitRad, kYawLimitRad);
    k->Number("params.adapt_per_s", &b->adapt_per_s_, 0.0, 10.0);
  }
  void Start(const Observation&) override { bias_rad_ = 0.0; }
  void Act(const Observation& o, double t, Intent* in) override {
    const double f = ramp_s_ > 0.0 ? std::min(1.0, t / ramp_s_) : 1.0;
    const double want = f * lean_rad_;
    bias_rad_ = std::clamp(bias_rad_ + adapt_per_s_ * (want - o.self.theta_h_rad) * 0.001, -0.3, 0.3);
    in->lean_rad = want + bias_rad_;
    in->yaw_rad = yaw_rad_;
  }

 private:
  double lean_rad_ = 0.1, ramp_s_ = 0.5, yaw_rad_ = 0.0, adapt_per_s_ = 1.0;
  double bias_rad_ = 0.0;
};

// Keeps the robot where it was when the phase began: watches it drift and leans against the
// drift (velocity mode), as an operator asked to stay put would.
class StationHold final : public Behaviour {
 public:
  static void Declare(Schema* k, StationHold* b) {
    k->Number("params.gain_rad_per_m", &b->gain_, 0.0, 5.0);
    k->Number("params.damping_rad_s_per_m", &b->damping_, 0.0, 5.0);
    k->Number("params.max_lean_rad", &b->max_lean_, 0.0, 0.3);
  }
  void Start(const Observation& o) override {
    x0_ = o.robot.x_m;
    y0_ = o.robot.y_m;
  }
  void Act(const Observation& o, double, Intent* in) override {
    const double c = std::cos(o.robot.yaw_rad), s = std::sin(o.robot.yaw_rad);
    const double ahead = c * (o.robot.x_m - x0_) + s * (o.robot.y_m - y0_);
    in->lean_rad = std::clamp(-gain_ * ahead - damping_ * o.robot_speed_m_s, -max_lean_, max_lean_);
    in->yaw_rad = 0.0;
  }

 private:
  double gain_ = 0.3, damping_ = 0.1, max_lean_ = 0.08;
  double x0_ = 0.0, y0_ = 0.0;
};

// Turns the torso to a yaw target (π_y(P): the robot's heading follows k_y φ_H + offset).
class YawTo final : public Behaviour {
 public:
  static void Declare(Schema* k, YawTo* b) {
    k->Number("params.yaw_rad", &b->yaw_rad_, -kYawLimitRad, kYawLimitRad);
    k->Number("params.ramp_s", &b->ramp_s_, 0.0, 10.0);
  }
  void Act(const Observation&, double t, Intent* in) override {
    const double f = ramp_s_ > 0.0 ? std::min(1.0, t / ramp_s_) : 1.0;
    in->lean_rad = 0.0;
    in->yaw_rad = f * yaw_rad_;
  }

 private:
  double yaw_rad_ = 0.2, ramp_s_ = 1.0;
};

// Spins the robot in place with π_y(D) (angular acceleration ∝ φ_H, Eq. 8): speeds up to a
// cruise rate, then brakes so the rate is near zero when the turn is done. Closed loop on
// the robot's observed heading and yaw rate, so it copes with the reaction delay. The turn
// is a fixed angle, or (to: box_face) whatever brings the robot to face the box's push
// heading as it sees it when the turn begins — a turn beyond π_y(P)'s reach (Fig. 5C).
class Turn final : public Behaviour {
 public:
  static void Declare(Schema* k, Turn* b) {
    k->Number("params.angle_deg", &b->angle_deg_, -3600.0, 3600.0);
    k->Enum("params.to", &b->to_, {"angle", "box_face"});
    k->Number("params.rate_rad_s", &b->rate_, 0.1, 6.0);
    k->Number("params.brake_rad_s2", &b->brake_, 0.1, 20.0);
    k->Number("params.gain", &b->gain_, 0.01, 2.0);
    k->Number("params.max_yaw_rad", &b->max_yaw_, 0.0, kYawLimitRad);
    k->Number("params.done_tol_deg", &b->done_tol_deg_, 0.1, 90.0);
    k->Number("params.done_rate_rad_s", &b->done_rate_rad_s_, 0.01, 6.0);
  }
  void Start(const Observation& o) override {
    last_ = o.robot.yaw_rad;
    turned_ = 0.0;
    target_rad_ =
        to_ == "box_face" ? WrapAngle(BoxPushHeading(o) - o.robot.yaw_rad) : angle_deg_ * std::numbers::pi / 180.0;
    done_ = false;
  }
  void Act(const Observation& o, double, Intent* in) override {
    turned_ += WrapAngle(o.robot.yaw_rad - last_);
    last_ = o.robot.yaw_rad;
    const double rem = target_rad_ - turned_;
    // Rate that can still be braked to zero over the remaining angle.
    const double rate = std::copysign(std::min(rate_, std::sqrt(2.0 * brake_ * std::abs(rem))), rem);
    in->lean_rad = 0.0;
    in->yaw_rad = std::clamp(gain_ * (rate - o.robot_yaw_rate_rad_s), -max_yaw_, max_yaw_);
    done_ =
        std::abs(rem) * 180.0 / std::numbers::pi < done_tol_deg_ && std::abs(o.robot_yaw_rate_rad_s) < done_rate_rad_s_;
  }
  // Within done_tol_deg of the target, turning slower than done_rate_rad_s: time for the D→P
  // switch, which stops the turn where it is (Eq. 12). Braking to a stop in π_y(D) itself,
  // through the reaction delay, overshoots and swings about the target.
  bool Done() const override { return done_; }

 private:
  double angle_deg_ = 360.0, rate_ = 2.0, brake_ = 2.0, gain_ = 0.12, max_yaw_ = 0.6, done_tol_deg_ = 3.0,
         done_rate_rad_s_ = 0.1;
  std::string to_ = "angle";
  double last_ = 0.0, turned_ = 0.0, target_rad_ = 0.0;
  bool done_ = false;
};

// Drives to a point in π_s(P)/π_y(P): steers by turning the torso (the heading follows
// it), leans for speed, slows down near the goal.
class DriveTo final : public Behaviour {
 public:
  static void Declare(Schema* k, DriveTo* b) {
    k->Number("params.x_m", &b->x_, -1e3, 1e3);
    k->Number("params.y_m", &b->y_, -1e3, 1e3);
    k->Number("params.speed_m_s", &b->speed_, 0.0, 1.5);
    k->Number("params.k_v", &b->k_v_, 0.1, 10.0);
    k->Number("params.k_y", &b->k_y_, 0.1, 10.0);
  }
  void Start(const Observation& o) override { yaw_cmd_ = o.self.phi_h_rad; }
  void Act(const Observation& o, double, Intent* in) override {
    const double dx = x_ - o.robot.x_m, dy = y_ - o.robot.y_m;
    const double dist = std::hypot(dx, dy);
    const double heading_err = dist > 0.05 ? WrapAngle(std::atan2(dy, dx) - o.robot.yaw_rad) : 0.0;
    // Heading follows k_y·φ_H: move the torso by the heading error over k_y, a little at a time.
    yaw_cmd_ = std::clamp(yaw_cmd_ + 0.02 * heading_err / k_y_, -kYawLimitRad, kYawLimitRad);
    const double v = std::min(speed_, 0.8 * dist) * std::max(0.0, std::cos(heading_err));
    in->yaw_rad = yaw_cmd_;
    in->lean_rad = std::clamp(v / k_v_, -0.15, 0.15);
  }

 private:
  double x_ = 0.0, y_ = 0.0, speed_ = 0.3, k_v_ = 3.0, k_y_ = 1.5;
  double yaw_cmd_ = 0.0;
};

using Factory = std::function<std::unique_ptr<Behaviour>(const YAML::Node&, const std::string&, const std::string&)>;

template <typename B>
Factory MakeFactory() {
  return [](const YAML::Node& params, const std::string& file, const std::string& where) {
    auto b = std::make_unique<B>();
    Schema k;
    B::Declare(&k, b.get());
    if (params && !params.IsNull()) {
      if (!params.IsMap()) throw InputError(where + ": params: expected a mapping of parameters");
      // Errors name the file and the parameter's own line. yaml-cpp keeps both entries of a
      // key given twice (in flow style too), so a repeat is caught here, not left to win.
      std::set<std::string> seen;
      for (const auto& kv : params) {
        const std::string key = "params." + kv.first.Scalar();
        if (!seen.insert(key).second) {
          throw InputError(Where(file, kv.first) + ": parameter " + Quoted(kv.first.Scalar()) + " given twice");
        }
        const SchemaField* f = k.Find(key);
        if (!f) {
          std::string known;
          for (const auto& fld : k.fields()) known += (known.empty() ? "" : ", ") + fld.key.substr(7);
          throw InputError(
              Where(file, kv.first) + ": unknown parameter " + Quoted(kv.first.Scalar()) +
              (known.empty() ? std::string(" (this behaviour takes none)") : " (expected one of: " + known + ")"));
        }
        f->apply(kv.second, Where(file, kv.second));
      }
    }
    return b;
  };
}

struct Entry {
  BehaviourInfo info;
  Factory make;
};

const std::vector<Entry>& Registry() {
  // The one place behaviours are added.
  static const std::vector<Entry> kRegistry = {
      {{"hold", "stand upright and still, facing forward"}, MakeFactory<Hold>()},
      {{"lean", "lean to a fixed angle (speed in P, lean in D)"}, MakeFactory<Lean>()},
      {{"station_hold", "lean against the robot's drift to keep it in place"}, MakeFactory<StationHold>()},
      {{"yaw_to", "turn the torso to a yaw angle"}, MakeFactory<YawTo>()},
      {{"turn", "spin the robot in place with yaw acceleration, braking to a stop"}, MakeFactory<Turn>()},
      {{"drive_to", "drive to a point, steering with the torso"}, MakeFactory<DriveTo>()},
      {{"approach_box", "drive behind the box, off-centre for the turn ahead, until the hands touch"},
       MakeFactory<ApproachBox>()},
      {{"push_box", "push the box into the slot in D, steering by heading and hand shift"}, MakeFactory<PushBox>()},
      {{"line_up", "turn, drive and turn to a stance square behind the box, then creep in"}, MakeFactory<LineUp>()},
      {{"push_stroke", "one push of the box in D, square to the face; ends to re-plan"}, MakeFactory<PushStroke>()},
      {{"back_off", "back away from the box in P, heading held, arms out"}, MakeFactory<BackOff>()},
      {{"lift_box", "raise the hands while pushing to break the box's stiction"}, MakeFactory<LiftBox>()},
      {{"probe_push", "reach one hand further into a box that will not move, holding the lean"},
       MakeFactory<ProbePush>()},
      {{"nudge", "a short sideways push on the face the line-up chose (a caught box off its obstacle)"},
       MakeFactory<Nudge>()},
      {{"latch_bar", "drive up to the bar and reach both hands to its handles (P/P) until latched"},
       MakeFactory<LatchBar>()},
      {{"follow_bar", "follow the collaborator: yield to the haptic force (D/D) or track them by eye (P/P)"},
       MakeFactory<FollowBar>()},
      {{"lead_arc", "lead the collaborator along an arc, turning the bar with the hands (P/P)"},
       MakeFactory<LeadArc>()},
  };
  return kRegistry;
}

}  // namespace

const std::vector<BehaviourInfo>& Behaviours() {
  static const std::vector<BehaviourInfo> kInfo = [] {
    std::vector<BehaviourInfo> v;
    for (const auto& e : Registry()) v.push_back(e.info);
    return v;
  }();
  return kInfo;
}

std::unique_ptr<Behaviour> MakeBehaviour(const std::string& name, const YAML::Node& params, const std::string& file,
                                         const std::string& where, const PilotSettings& /*settings*/) {
  for (const auto& e : Registry()) {
    if (e.info.name == name) return e.make(params, file, where);
  }
  std::string known;
  for (const auto& e : Registry()) known += (known.empty() ? "" : ", ") + e.info.name;
  throw InputError(where + ": behaviour: unknown behaviour " + Quoted(name) + " (expected one of: " + known + ")");
}

}  // namespace dlmsim::pilot
