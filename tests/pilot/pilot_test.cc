// Pilots: strict pilot files, behaviours by name, human-like variability that is seeded,
// and closed-loop success across seeds.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <string>
#include <tuple>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "pilot/behaviours.h"
#include "pilot/scripted.h"
#include "scenario/scenario.h"
#include "scratch_dir.h"
#include "sim/simulation.h"
#include "test_paths.h"

namespace dlmsim::pilot {
namespace {

using ::testing::HasSubstr;

constexpr double kPi = std::numbers::pi;

class PilotFileTest : public ::testing::Test {
 protected:
  std::string Write(const std::string& text) { return dir_.Write("p" + std::to_string(n_++) + ".yaml", text); }
  std::string Error(const std::string& text) {
    try {
      LoadPilotFile(Write(text));
    } catch (const InputError& e) {
      return e.what();
    }
    ADD_FAILURE() << "expected an InputError";
    return "";
  }
  // A scripted pilot from the file text, with the file's own settings.
  std::unique_ptr<ScriptedPilot> Scripted(const std::string& text) {
    const PilotSpec spec = LoadPilotFile(Write(text));
    return std::make_unique<ScriptedPilot>(spec, spec.settings, 1);
  }
  dlmsim::testing::ScratchDir dir_{"pilot_test"};
  int n_ = 0;
};

TEST_F(PilotFileTest, ShippedPilotsLoad) {
  for (const auto& e : std::filesystem::directory_iterator(dlmsim::testing::SourceDir() + "/pilots")) {
    if (e.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(LoadPilotFile(e.path().string())) << e.path();
  }
}

TEST_F(PilotFileTest, UnknownBehaviourListsTheKnownOnes) {
  const std::string m = Error("phases:\n  - behaviour: moonwalk\n");
  EXPECT_THAT(m, HasSubstr(":2:"));
  EXPECT_THAT(m, HasSubstr("moonwalk"));
  for (const auto& name : BehaviourNames()) EXPECT_THAT(m, HasSubstr(name));
}

// Phases as a small state machine: `next` and `branches` loop back, and a name that is not
// a phase is an error naming the phases there are.
TEST_F(PilotFileTest, NextAndBranchesNameExistingPhases) {
  const std::string loop =
      "phases:\n"
      "  - {name: a, behaviour: hold, until: {elapsed_s: 1}}\n"
      "  - name: b\n"
      "    behaviour: hold\n"
      "    branches:\n"
      "      - {when: {time_s: 10}, next: c}\n"
      "    until: {elapsed_s: 2}\n"
      "    next: a\n"
      "  - {name: c, behaviour: hold}\n";
  const PilotSpec spec = LoadPilotFile(Write(loop));
  ASSERT_EQ(spec.phases.size(), 3u);
  EXPECT_EQ(spec.phases[0].next_index, -1);  // the following phase
  EXPECT_EQ(spec.phases[1].next_index, 0);
  ASSERT_EQ(spec.phases[1].branches.size(), 1u);
  EXPECT_EQ(spec.phases[1].branches[0].next_index, 2);
  const std::string m = Error("phases:\n  - {name: a, behaviour: hold, next: z}\n  - {name: b, behaviour: hold}\n");
  EXPECT_THAT(m, HasSubstr(":2:"));
  EXPECT_THAT(m, HasSubstr("no phase named 'z'"));
  EXPECT_THAT(m, HasSubstr("a, b"));
  EXPECT_THAT(Error("phases:\n  - {name: a, behaviour: hold, branches: {when: {time_s: 1}}}\n"),
              HasSubstr("branches: expected a list"));
  EXPECT_THAT(Error("phases:\n  - {name: a, behaviour: hold, branches: [{when: {time_s: 1}}]}\n"),
              HasSubstr("next: missing"));
  EXPECT_THAT(Error("phases:\n  - {name: a, behaviour: hold, branches: [{when: {soon: 1}, next: a}]}\n"),
              HasSubstr("when.soon"));
}

// The loop runs: a (1 s) → b (2 s) → a → b … until the branch at t = 10 s takes it to c.
TEST_F(PilotFileTest, PhasesLoopUntilABranchLeaves) {
  const std::string loop =
      "phases:\n"
      "  - {name: a, behaviour: hold, until: {elapsed_s: 1}}\n"
      "  - name: b\n"
      "    behaviour: hold\n"
      "    branches:\n"
      "      - {when: {time_s: 10}, next: c}\n"
      "    until: {elapsed_s: 2}\n"
      "    next: a\n"
      "  - {name: c, behaviour: hold}\n";
  ScriptedPilot pilot(LoadPilotFile(Write(loop)), PilotSettings{}, 1);
  Observation o;
  Intent in;
  std::string seen;
  for (int i = 0; i <= 12000; ++i) {
    o.time_s = 0.001 * i;
    pilot.Act(o, &in);
    if (seen.empty() || seen.back() != pilot.phase_name()[0]) seen += pilot.phase_name()[0];
  }
  // a 0–1, b 1–3, a 3–4, b 4–6, a 6–7, b 7–9, a 9–10; at 10 s a ends and b's branch holds at
  // once, so the same step goes on to c.
  EXPECT_EQ(seen, "abababac");
}

// The moment-feedback button is a trigger like the modes: pressed when a phase says `fb: on`,
// held through phases that do not say, released at `fb: off`, each after the pilot's trigger
// latency.
TEST_F(PilotFileTest, TheFeedbackButtonIsPressedAndReleasedByPhase) {
  const std::string file =
      "settings: {trigger_latency_s: 0.1}\n"
      "phases:\n"
      "  - {name: a, behaviour: hold, until: {elapsed_s: 1}}\n"
      "  - {name: b, behaviour: hold, modes: {fb: on}, until: {elapsed_s: 1}}\n"
      "  - {name: c, behaviour: hold, modes: {s: D}, until: {elapsed_s: 1}}\n"
      "  - {name: d, behaviour: hold, modes: {fb: off}}\n";
  const PilotSpec spec = LoadPilotFile(Write(file));
  ScriptedPilot pilot(spec, spec.settings, 1);
  Observation o;
  Intent in;
  std::vector<double> edges;  // when u_fb changed
  bool last = false;
  for (int i = 0; i <= 4000; ++i) {
    o.time_s = 0.001 * i;
    pilot.Act(o, &in);
    if (in.u_fb != last) edges.push_back(o.time_s);
    last = in.u_fb;
  }
  ASSERT_EQ(edges.size(), 2u);
  EXPECT_NEAR(edges[0], 1.1, 0.0015);  // b starts at 1 s, pressed 0.1 s later
  EXPECT_NEAR(edges[1], 3.1, 0.0015);  // held through c, released 0.1 s into d
  EXPECT_FALSE(in.u_fb);
}

// The pilot remembers its jams: a push that stalls a second time with the box where the
// first stall left it takes the `jams_here_at_least: 2` branch; a box that moved 5 cm in
// between starts the count again, so the push is tried once more.
TEST_F(PilotFileTest, ASecondJamInThePlaceOfTheFirstTakesTheJamsHereBranch) {
  const std::string file =
      "phases:\n"
      "  - name: push\n"
      "    behaviour: push_stroke\n"
      "    modes: {s: D}\n"
      "    params: {stall_pitch_rad: 0.2, stall_s: 0.3, stuck_s: 0}\n"
      "    branches:\n"
      "      - {when: {jams_here_at_least: 2}, next: other_way}\n"
      "      - {when: {behaviour_jammed: true}, next: back}\n"
      "    until: {behaviour_done: true}\n"
      "  - {name: back, behaviour: hold, until: {elapsed_s: 0.5}, next: push}\n"
      "  - {name: other_way, behaviour: hold}\n";
  for (const double moved_m : {0.0, 0.05}) {
    ScriptedPilot pilot(LoadPilotFile(Write(file)), PilotSettings{}, 1);
    // The robot pitched 0.25 rad on a box that does not move, both hands on its back face.
    Observation o;
    o.box = {0.7, 0.0, 0.0};
    o.box_half_x_m = 0.2;
    o.box_half_y_m = 0.15;
    o.slot = {3.0, 0.0, 0.0};
    o.robot_pitch_rad = 0.25;
    o.hand_m[0] = {0.48, 0.1, 0.25};
    o.hand_m[1] = {0.48, -0.1, 0.25};
    Intent in;
    std::string seen;
    for (int i = 0; i <= 3000; ++i) {
      o.time_s = 0.001 * i;
      if (pilot.phase_name() == "back") o.box.x_m = 0.7 + moved_m;  // moved (or not) in between
      pilot.Act(o, &in);
      if (seen.empty() || seen.substr(seen.rfind(' ') + 1) != pilot.phase_name()) seen += " " + pilot.phase_name();
    }
    if (moved_m == 0.0) {
      EXPECT_EQ(seen, " push back push other_way");
    } else {
      EXPECT_EQ(seen, " push back push back push other_way") << "moved " << moved_m;
    }
  }
  EXPECT_THAT(Error("phases:\n  - behaviour: hold\n    until: {jams_here_at_least: 0}\n"),
              HasSubstr("jams_here_at_least"));
}

TEST_F(PilotFileTest, APushBeyondTheTorsosReachTakesTheTurnBranch) {
  // face_off_centre_deg compares the box's push heading with the heading the robot has with
  // the torso square (its yaw − k_y·φ_H): π_y(P) reaches k_y·60° = 90° either side of it.
  const std::string file =
      "phases:\n"
      "  - name: approach\n"
      "    behaviour: hold\n"
      "    branches:\n"
      "      - {when: {face_off_centre_deg: 80}, next: turn_round}\n"
      "    until: {elapsed_s: 0.5}\n"
      "    next: pushed\n"
      "  - {name: pushed, behaviour: hold}\n"
      "  - {name: turn_round, behaviour: hold}\n";
  struct Case {
    double robot_yaw_rad, phi_h_rad, slot_yaw_rad;
    const char* ends_in;
  };
  // The slot behind the robot (push heading π); the slot ahead; the robot already facing
  // 1.2 rad but with its torso turned 0.8 rad (centre 0), a push at 1.5 rad (86° off).
  for (const Case& c : {Case{0.0, 0.0, kPi, "turn_round"}, Case{0.0, 0.0, 0.0, "pushed"},
                        Case{1.2, 0.8, 1.5, "turn_round"}, Case{1.2, 0.0, 1.5, "pushed"}}) {
    auto pilot = Scripted(file);
    Observation o;
    o.box = {-0.2, -1.1, c.slot_yaw_rad};  // the box turned as its slot: the push heading is the slot's
    o.box_half_x_m = 0.2;
    o.box_half_y_m = 0.15;
    o.slot = {-0.2 + 2.0 * std::cos(c.slot_yaw_rad), -1.1 + 2.0 * std::sin(c.slot_yaw_rad), c.slot_yaw_rad};
    o.robot.yaw_rad = c.robot_yaw_rad;
    o.self.phi_h_rad = c.phi_h_rad;
    Intent in;
    for (int i = 0; i <= 1000; ++i) {
      o.time_s = 0.001 * i;
      pilot->Act(o, &in);
    }
    EXPECT_EQ(pilot->phase_name(), c.ends_in) << "robot yaw " << c.robot_yaw_rad << ", φ_H " << c.phi_h_rad;
  }
  EXPECT_THAT(Error("phases:\n  - behaviour: hold\n    until: {face_off_centre_deg: 200}\n"),
              HasSubstr("face_off_centre_deg"));
}

TEST_F(PilotFileTest, ParametersAreCheckedWithTheirLines) {
  EXPECT_THAT(Error("phases:\n  - behaviour: lean\n    params:\n      tilt: 0.1\n"),
              HasSubstr(":4: unknown parameter 'tilt'"));
  EXPECT_THAT(Error("phases:\n  - behaviour: lean\n    params:\n      lean_rad: 3\n"),
              HasSubstr(":4: params.lean_rad"));
  // A parameter given twice is an error in block and flow style alike (yaml-cpp keeps both).
  EXPECT_THAT(Error("phases:\n  - behaviour: lean\n    params: {lean_rad: 0.1, lean_rad: 0.2}\n"),
              HasSubstr(":3: parameter 'lean_rad' given twice"));
  EXPECT_THAT(Error("phases:\n  - behaviour: lean\n    params:\n      lean_rad: 0.1\n      lean_rad: 0.2\n"),
              HasSubstr(":5: parameter 'lean_rad' given twice"));
  EXPECT_THAT(Error("phases:\n  - behaviour: hold\n    modes: {s: P, s: D}\n"),
              HasSubstr(":3: modes.s: duplicate key"));
  EXPECT_THAT(Error("phases:\n  - behaviour: hold\n    modes: {s: X}\n"), HasSubstr("modes.s"));
  EXPECT_THAT(Error("phases:\n  - behaviour: hold\n    modes: {fb: maybe}\n"), HasSubstr(":3: modes.fb"));
  EXPECT_THAT(Error("phases:\n  - behaviour: hold\n    until: {forever: 1}\n"), HasSubstr("until.forever"));
  EXPECT_THAT(Error("settings:\n  reaction_delay_s: .nan\nphases:\n  - behaviour: hold\n"),
              HasSubstr(":2: settings.reaction_delay_s"));
  EXPECT_THAT(Error("name: x\n"), HasSubstr("phases"));
  EXPECT_THAT(Error("phases: []\n"), HasSubstr("non-empty"));
  EXPECT_THAT(Error("phases:\n  - modes: {s: P}\n"), HasSubstr("behaviour: missing"));
}

TEST_F(PilotFileTest, PhasesEndOnTheirConditionsAndTriggersWaitForTheLatency) {
  // A still operator (no sway or motor noise, which are on by default), so the lean is the
  // behaviour's to the bit.
  auto pilot = Scripted(
      "settings: {trigger_latency_s: 0.1, reaction_delay_s: 0, motor_noise_rad: 0, sway_rad: 0}\n"
      "phases:\n"
      "  - behaviour: hold\n    modes: {s: P}\n    until: {elapsed_s: 1}\n"
      "  - behaviour: lean\n    modes: {s: D}\n    params: {lean_rad: 0.05, ramp_s: 0, adapt_per_s: 0}\n");
  ScriptedPilot& p = *pilot;
  Observation o;
  Intent in;
  for (int i = 0; i <= 1000; ++i) {
    o.time_s = 0.001 * i;
    p.Act(o, &in);
  }
  EXPECT_EQ(p.phase_index(), 1);  // the hold ended at 1 s
  EXPECT_EQ(in.u_s, Mode::kP);    // ... but the trigger has not moved yet
  for (int i = 1001; i <= 1101; ++i) {
    o.time_s = 0.001 * i;
    p.Act(o, &in);
  }
  EXPECT_EQ(in.u_s, Mode::kD);
  EXPECT_DOUBLE_EQ(in.lean_rad, 0.05);
}

TEST_F(PilotFileTest, APhaseWaitsForTheRobotToSettle) {
  // The release before a D→P switch: it ends once the robot is seen upright and still and
  // the haptic force has died down, each condition holding the phase on its own.
  auto p = Scripted(
      "settings: {reaction_delay_s: 0}\n"
      "phases:\n"
      "  - behaviour: hold\n    until: {pitch_below_rad: 0.03, speed_below: 0.1, force_below_n: 10}\n"
      "  - behaviour: hold\n");
  Observation o;
  Intent in;
  auto step = [&] {
    o.time_s += 0.001;
    p->Act(o, &in);
    return p->phase_index();
  };
  o.robot_pitch_rad = 0.05;
  EXPECT_EQ(step(), 0);
  o.robot_pitch_rad = -0.02;
  o.robot_speed_m_s = -0.3;
  EXPECT_EQ(step(), 0);
  o.robot_speed_m_s = 0.05;
  o.haptic_force_n = -40.0;
  EXPECT_EQ(step(), 0);
  o.haptic_force_n = 5.0;
  EXPECT_EQ(step(), 1);
}

TEST_F(PilotFileTest, ABranchTakesTheLeaderToAResetWhenItLeansTooFarOrIsPushed) {
  // The leader's reset (§V-B): the robot seen leaning past 0.08 rad either way, the haptic
  // force felt above 60 N either way, or felt pushing the operator forward at all.
  const std::string file =
      "settings: {reaction_delay_s: 0}\n"
      "phases:\n"
      "  - name: lead\n    behaviour: hold\n    branches:\n"
      "      - {when: {pitch_above_rad: 0.08}, next: reset}\n"
      "      - {when: {force_above_n: 60}, next: reset}\n"
      "      - {when: {push_felt_above_n: 0}, next: reset}\n"
      "  - name: reset\n    behaviour: hold\n";
  struct Case {
    double pitch_rad, force_n;
    int phase;
  };
  const Case cases[] = {{-0.05, -40.0, 0}, {0.07, -40.0, 0}, {0.09, -40.0, 1}, {-0.09, -40.0, 1},
                        {0.0, -59.0, 0},   {0.0, -61.0, 1},  {0.0, -0.5, 0},   {0.0, 0.5, 1}};
  for (const Case& c : cases) {
    auto p = Scripted(file);
    Observation o;
    Intent in;
    o.robot_pitch_rad = c.pitch_rad;
    o.haptic_force_n = c.force_n;
    o.time_s = 0.001;
    p->Act(o, &in);
    EXPECT_EQ(p->phase_index(), c.phase) << "pitch " << c.pitch_rad << " rad, force " << c.force_n << " N";
  }
}

scenario::Scenario Load(const std::string& name, const std::vector<std::string>& overrides) {
  return scenario::LoadScenario(dlmsim::testing::SourceDir() + "/scenarios/" + name + ".yaml", overrides);
}

// The same pilot file passes its scenario whatever the seed (sway, motor noise): one case
// per scenario and seed, so ctest spreads the 30 runs over its jobs.
class PilotSeedTest : public ::testing::TestWithParam<std::tuple<std::string, int>> {};

TEST_P(PilotSeedTest, TheSamePilotSucceeds) {
  const auto& [name, seed] = GetParam();
  sim::Simulation s(Load(name, {"seed=" + std::to_string(seed)}), sim::DefaultPaths());
  const sim::RunResult r = s.Run();
  EXPECT_EQ(r.verdict.verdict, "pass") << name << " seed " << seed << ": " << r.verdict.reason;
}

INSTANTIATE_TEST_SUITE_P(
    TenSeeds, PilotSeedTest,
    ::testing::Combine(::testing::Values(std::string("station_keeping_P"), std::string("velocity_tracking"),
                                         std::string("turn_in_place")),
                       ::testing::Range(1, 11)),
    [](const auto& info) { return std::get<0>(info.param) + "_seed" + std::to_string(std::get<1>(info.param)); });

TEST(PilotClosedLoopTest, SeedsAndReactionDelayChangeTheRun) {
  auto run = [](const std::vector<std::string>& o, std::string* csv) {
    sim::Simulation s(Load("station_keeping_P", o), sim::DefaultPaths());
    sim::RunResult r = s.Run();
    *csv = s.log().ToCsv();
    return r;
  };
  std::string a, b, c;
  run({"seed=1", "duration_s=8"}, &a);
  run({"seed=2", "duration_s=8"}, &b);
  run({"seed=1", "duration_s=8"}, &c);
  EXPECT_NE(a, b);  // pilot variability is visible
  EXPECT_EQ(a, c);  // ... and seeded
  auto drift = [](const sim::RunResult& r) {
    for (const auto& [k, v] : r.report.metrics) {
      if (k == "final_drift_m") return v;
    }
    return std::nan("");
  };
  std::string d0, d300;
  const sim::RunResult r0 = run({"operator.reaction_delay_s=0", "duration_s=8"}, &d0);
  sim::Simulation slow(Load("turn_in_place", {"operator.reaction_delay_s=0.3"}), sim::DefaultPaths());
  sim::Simulation fast(Load("turn_in_place", {"operator.reaction_delay_s=0"}), sim::DefaultPaths());
  const sim::RunResult rs = slow.Run(), rf = fast.Run();
  double turned_slow = 0.0, turned_fast = 0.0;
  for (const auto& [k, v] : rs.report.metrics) {
    if (k == "turned_deg") turned_slow = v;
  }
  for (const auto& [k, v] : rf.report.metrics) {
    if (k == "turned_deg") turned_fast = v;
  }
  // A late pilot brakes late: the turn overshoots more.
  EXPECT_GT(turned_slow, turned_fast + 1.0);
  EXPECT_TRUE(std::isfinite(drift(r0)));
}

}  // namespace
}  // namespace dlmsim::pilot
