// Scripted pilots as data (pilots/*.yaml): a sequence of phases, each naming a behaviour
// with parameters, the modes it wants for π_s, π_y, π_A and the condition that ends it.
// Behaviours are C++ (behaviours.cc), looked up by name; an unknown name is an input error
// that lists the known ones.
//
//   name: turn_in_place
//   settings: {reaction_delay_s: 0.15, sway_rad: 0.0}
//   phases:
//     - behaviour: hold
//       until: {elapsed_s: 2}
//     - behaviour: turn
//       modes: {y: D}
//       params: {angle_deg: 360}
//       until: {turned_deg: 355, yaw_rate_below: 0.15}
#ifndef DLMSIM_PILOT_SCRIPTED_H_
#define DLMSIM_PILOT_SCRIPTED_H_

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "pilot/box_plan.h"
#include "pilot/pilot.h"
#include "pilot/settings.h"

namespace dlmsim::pilot {

// A phase ends when every condition that is set holds (AND), or at its timeout.
struct Until {
  double time_s = -1.0;                // absolute run time reached
  double elapsed_s = -1.0;             // time in this phase
  double turned_deg = -1.0;            // |robot yaw change| since the phase began
  double yaw_rate_below = -1.0;        // |robot yaw rate| below, rad/s
  double distance_m = -1.0;            // robot travel since the phase began
  double speed_below = -1.0;           // |robot speed| below, m/s
  double pitch_below_rad = -1.0;       // |robot pitch| below, as seen, rad
  double force_below_n = -1.0;         // |haptic force| felt below, N
  double pitch_above_rad = -1.0;       // |robot pitch| above, as seen, rad (leaning too far)
  double force_above_n = -1.0;         // |haptic force| felt above, N (pushed or pulled hard)
  double push_felt_above_n = -1e9;     // haptic force felt pushing forward above, N (signed; set: > −1e9)
  double box_gap_below_m = -1e9;       // a robot hand is closer than this to the pushed face (set: > −1e9)
  double box_seated_m = -1.0;          // the box looks home: centre within this of the seat, heading within
  double box_seated_yaw_rad = 0.15;    // ... this of the slot's
  double box_seated_lateral_m = -1.0;  // ... and across the axis within this (set: box_seated_m is along it)
  double box_still_s = -1.0;           // the box has not moved (speed < 0.01 m/s) for this long
  double moment_above_nm = -1.0;       // |haptic moment| felt above this
  double box_moved_m = -1.0;           // the box has moved this far since the phase began
  double box_off_seat_m = -1.0;        // the box's centre is further than this from the seat (not yet in the bay)
  // The box's push heading (BoxPushHeading, as seen) is more than this from the heading the
  // robot has with the torso square (robot yaw − k_y·φ_H, the centre of π_y(P)'s reach after
  // the last Eq. 12 reset), deg. Above k_y·60° (90° at k_y 1.5) π_y(P) cannot face the push
  // at all: the pilot must turn in π_y(D) first.
  double face_off_centre_deg = -1.0;
  double k_y = 1.5;               // the π_y(P) gain the operator has learnt (Eq. 7; ControllerConfig's default)
  int latched = -1;               // the grip on the bar is closed (1) or open (0); −1: not set
  bool latched_value = false;     // as read (latched is set from it when the key is present)
  double box_gap_above_m = -1.0;  // both hands are farther than this from the pushed face
  double box_clear_m = -1.0;      // ... from the box, whichever face is nearest (after a side nudge)
  bool behaviour_done = false;    // the behaviour says its job is done (e.g. a push stroke ended)
  bool behaviour_jammed = false;  // the behaviour feels its push blocked (a push stroke's jam)
  double timeout_s = -1.0;        // ends the phase whatever the rest say
  // With the behaviour jammed: this jam is at least the N-th in a row with the box where it was
  // at the last one (within ScriptedPilot::kSameJamM) — the pilot remembers that the same
  // push has already failed there.
  std::int64_t jams_here_at_least = -1;
  // The box is caught at the bay's mouth on this side ("left" or "right" of the slot's axis;
  // empty: not asked): that side wall's open end is within caught_within_m of the box
  // (CaughtAtMouth; the bay as `bay_half_width_m` and `bay_mouth_m` give it, defaults those
  // of models/scene_box.xml).
  std::string box_caught;
  int box_caught_side = 0;  // resolved from box_caught: +1 left, −1 right, 0 not set
  double caught_within_m = 0.02;
  BayView bay;
  // The box is beside the bay's mouth on this side ("left" or "right"; empty: not asked):
  // its centre more than beside_lateral_m off the slot's axis, from beside_within_m before
  // the mouth to the backrest's line (bay.mouth_m past the seat) — it would miss the bay.
  std::string box_beside_mouth;
  int box_beside_side = 0;  // resolved from box_beside_mouth: +1 left, −1 right, 0 not set
  double beside_lateral_m = 0.3, beside_within_m = 0.5;
};

// The behaviour interface: targets for the operator's lean, torso yaw and arms.
class Behaviour {
 public:
  virtual ~Behaviour() = default;
  virtual void Start(const Observation& /*o*/) {}
  virtual void Act(const Observation& o, double phase_time_s, Intent* intent) = 0;
  // For `until: {behaviour_done: true}`: behaviours that end themselves say so here.
  virtual bool Done() const { return false; }
  // For `behaviour_jammed: true`: a pushing behaviour that feels its push blocked says so.
  virtual bool Jammed() const { return false; }
};

// A conditional exit from a phase: when `when` holds, go to phase `next` (checked in order,
// before `until`). Lets a pilot loop (push, back off, re-approach) as a small state machine.
struct Branch {
  Until when;
  std::string next;
  int next_index = -1;  // resolved after the whole file is read
};

struct PhaseSpec {
  std::string name;
  std::string behaviour;
  char s = '-', y = '-', a = '-';  // 'P', 'D', or '-' to keep the previous phase's mode
  char fb = '-';                   // the moment-feedback button: '1' on, '0' off, '-' as it was
  Until until;
  std::string next;     // phase to go to when `until` holds (default: the following one)
  int next_index = -1;  // resolved: −1 the following phase
  std::vector<Branch> branches;
  std::string where;  // file:line of the phase, for messages
};

struct PilotSpec {
  std::string file;
  std::string name;
  PilotSettings settings;
  std::vector<PhaseSpec> phases;
  std::vector<YAML::Node> params;  // per phase, validated when the pilot is built
};

// Names of the behaviours, as listed in errors and `dlmsim validate`.
std::vector<std::string> BehaviourNames();

// Parses and validates a pilot file (behaviour names and their params included).
PilotSpec LoadPilotFile(const std::string& path);

class ScriptedPilot final : public Pilot {
 public:
  ScriptedPilot(const PilotSpec& spec, const PilotSettings& settings, std::uint64_t seed);
  void Act(const Observation& obs, Intent* intent) override;
  double reaction_delay_s() const override { return settings_.reaction_delay_s; }
  BalanceParams balance() const override { return settings_.balance; }

  int phase_index() const { return phase_; }
  const std::string& phase_name() const;
  bool finished() const { return phase_ >= static_cast<int>(phases_.size()); }
  // Phase names by index (the log's pilot_phase column indexes this).
  std::vector<std::string> PhaseNames() const;

 private:
  void StartPhase(int i, const Observation& obs);
  bool Holds(const Until& u, const Observation& obs) const;
  // The jam this one would make in the pilot's count: the streak plus one if the box is
  // where the last jam left it, else the first.
  int JamCount(const Observation& obs) const;
  int NextPhase(const Observation& obs) const;  // −1: stay

  static constexpr double kSameJamM = 0.03;  // a box that moved less than this is jammed "there" again

  PilotSpec spec_;
  PilotSettings settings_;
  HumanVariability variability_;
  std::vector<std::unique_ptr<Behaviour>> behaviours_;
  std::vector<PhaseSpec> phases_;
  int phase_ = -1;
  double phase_start_s_ = 0.0;
  double start_yaw_ = 0.0, yaw_unwrapped_ = 0.0, last_yaw_ = 0.0;
  double start_x_ = 0.0, start_y_ = 0.0;
  double box_start_x_ = 0.0, box_start_y_ = 0.0;
  bool yaw_init_ = false;
  double box_moved_s_ = 0.0;  // last time the box was seen moving
  // Jams remembered: how many pushes in a row ended jammed with the box in one place, and
  // where it was at the last.
  int jam_streak_ = 0;
  double jam_box_x_ = 0.0, jam_box_y_ = 0.0;
  Mode want_s_ = Mode::kP, want_y_ = Mode::kP, want_a_ = Mode::kP;
  bool want_fb_ = false;
  double want_since_s_[4] = {0.0, 0.0, 0.0, 0.0};  // s, y, a, the feedback button
  Intent held_;                                    // last intent (modes latch through the trigger latency)
  std::string done_name_ = "done";
};

// The built-in "neutral" pilot: one phase, hold, all mappings in P.
PilotSpec NeutralPilotSpec();

// Builds the pilot a scenario names ("neutral" or a pilot file) with the scenario's
// `operator.*` overrides merged over the file's settings.
std::unique_ptr<ScriptedPilot> MakePilot(const std::string& name_or_file, const PilotSettings& overrides,
                                         std::uint64_t seed);

}  // namespace dlmsim::pilot

#endif  // DLMSIM_PILOT_SCRIPTED_H_
