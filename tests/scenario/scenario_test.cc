// Tests of dlmsim::scenario::LoadScenario: the shipped scenario loads with its values,
// `--set` overrides reach the keys, and every class of bad input is an InputError that names
// the file, the line and the key.
#include "scenario/scenario.h"

#include <stdlib.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "core/schema.h"
#include "scratch_dir.h"
#include "tasks/registry.h"
#include "tasks/station_keeping/station_keeping.h"

namespace dlmsim::scenario {
namespace {

using ::testing::EndsWith;
using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kShipped = std::string(DLMSIM_SOURCE_DIR) + "/scenarios/station_keeping.yaml";

std::string InputErrorOf(const std::function<void()>& fn) {
  try {
    fn();
  } catch (const InputError& e) {
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected InputError, got another exception: " << e.what();
    return "";
  }
  ADD_FAILURE() << "expected InputError, nothing was thrown";
  return "";
}

// A valid scenario whose third line is the one the tests below replace. Lines:
//   1 name, 2 duration_s, 3 <probe>, 4 world:, 5 scene, 6 box:, 7 mass_kg, 8 link:, 9 loss
constexpr char kHeader[] = "name: probe\nduration_s: 30\n";
constexpr char kTail[] =
    "world:\n"
    "  scene: box\n"
    "  box:\n"
    "    mass_kg: 10.5\n"
    "link:\n"
    "  loss: 0.0\n";

class ScenarioTest : public ::testing::Test {
 protected:
  std::string WriteFile(const std::string& name, const std::string& content) { return scratch_.Write(name, content); }
  // The message of loading a file whose content is `content` (which must fail).
  std::string LoadError(const std::string& content, const std::vector<std::string>& overrides = {}) {
    const std::string path = WriteFile("bad.yaml", content);
    return InputErrorOf([&] { LoadScenario(path, overrides); });
  }
  std::string At(int line, const std::string& key) const {
    return dir_ + "/bad.yaml:" + std::to_string(line) + ": " + key + ": ";
  }
  dlmsim::testing::ScratchDir scratch_{"scenario_test"};
  const std::string dir_ = scratch_.path();
};

// --- the shipped scenario ----------------------------------------------------------------

TEST_F(ScenarioTest, ShippedStationKeepingLoadsWithItsValues) {
  const Scenario s = LoadScenario(kShipped, {});
  EXPECT_EQ(s.file, kShipped);
  EXPECT_EQ(s.name, "station_keeping");
  EXPECT_FALSE(s.description.empty());
  EXPECT_EQ(s.task, "station_keeping");
  EXPECT_DOUBLE_EQ(s.duration_s, 30.0);
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(s.pilot, "neutral");
  EXPECT_EQ(s.world.scene, "box");
  EXPECT_EQ(s.world.robot_pose, (std::array<double, 3>{0.0, 0.0, 0.0}));
  EXPECT_TRUE(std::isnan(s.world.robot_hand_friction));  // unset: the model's own
  EXPECT_DOUBLE_EQ(s.world.box.mass_kg, 10.5);
  EXPECT_DOUBLE_EQ(s.world.box.friction, 0.35);
  EXPECT_EQ(s.world.box.pose, (std::array<double, 3>{3.0, -2.0, 0.0}));
  EXPECT_EQ(s.world.slot_pose, (std::array<double, 3>{4.5, 2.0, 25.0}));
  EXPECT_DOUBLE_EQ(s.feedback.force_gain, 0.0);
  EXPECT_DOUBLE_EQ(s.push.t_s, 10.0);
  EXPECT_DOUBLE_EQ(s.push.duration_s, 0.2);
  EXPECT_EQ(s.push.force_n, (std::array<double, 3>{20.0, 0.0, 0.0}));
  EXPECT_DOUBLE_EQ(s.grading.upright_pitch_rad, 0.3);
  const auto* sk = TaskValues<tasks::station_keeping::Settings>(s);
  ASSERT_NE(sk, nullptr);
  EXPECT_DOUBLE_EQ(sk->drift_m, 0.02);
  EXPECT_DOUBLE_EQ(sk->recover_by_s, 20.0);
  EXPECT_DOUBLE_EQ(sk->recover_tol_m, 0.05);
  EXPECT_EQ(ScenarioName(s), "station_keeping");
}

TEST_F(ScenarioTest, ShippedScenarioKeepsDefaultsForKeysItOmits) {
  const Scenario s = LoadScenario(kShipped, {});
  const Scenario d;
  EXPECT_DOUBLE_EQ(s.feedback.moment_gain, d.feedback.moment_gain);
  EXPECT_EQ(s.feedback.moment_mode, d.feedback.moment_mode);
  EXPECT_DOUBLE_EQ(s.link.delay_ms, d.link.delay_ms);
  EXPECT_DOUBLE_EQ(s.link.loss, d.link.loss);
  EXPECT_EQ(s.world.obstacle_pose, d.world.obstacle_pose);
  EXPECT_EQ(s.feedback.moment_switch, "always");
  // The arms' π_A(D) stiffness is the controller's own unless a scenario sets it.
  const control::ImpedanceParams impedance;
  EXPECT_EQ(s.arm_stiffness_n_m,
            (std::array<double, 3>{impedance.kx_n_m.x(), impedance.kx_n_m.y(), impedance.kx_n_m.z()}));
  EXPECT_TRUE(s.expect.verdict.empty());
}

TEST_F(ScenarioTest, EmptyPathGivesTheBuiltInDefault) {
  const Scenario s = LoadScenario("", {});
  const Scenario d;
  EXPECT_TRUE(s.file.empty());
  EXPECT_DOUBLE_EQ(s.duration_s, d.duration_s);
  EXPECT_DOUBLE_EQ(s.world.box.mass_kg, d.world.box.mass_kg);
  EXPECT_EQ(s.world.slot_pose, d.world.slot_pose);
  EXPECT_EQ(ScenarioName(s), "default");
}

TEST_F(ScenarioTest, NameFallsBackToTheFileStem) {
  const std::string path = WriteFile("my_case.yaml", "duration_s: 5\n");
  EXPECT_EQ(ScenarioName(LoadScenario(path, {})), "my_case");
  const std::string named = WriteFile("other.yaml", "name: chosen\n");
  EXPECT_EQ(ScenarioName(LoadScenario(named, {})), "chosen");
}

// --- overrides ---------------------------------------------------------------------------

TEST_F(ScenarioTest, OverridesChangeValues) {
  const Scenario s =
      LoadScenario(kShipped, {"world.box.mass_kg=7.5", "world.slot.pose=[2.1,0.7,25]", "seed=42", "link.delay_ms=120",
                              "feedback.moment_mode=full", "feedback.force_contact_term=true", "expect.failing=[drift]",
                              "feedback.moment_switch=button", "controller.arm_stiffness_n_m=[80,80,180]"});
  EXPECT_DOUBLE_EQ(s.world.box.mass_kg, 7.5);
  EXPECT_EQ(s.world.slot_pose, (std::array<double, 3>{2.1, 0.7, 25.0}));
  EXPECT_EQ(s.seed, 42u);
  EXPECT_DOUBLE_EQ(s.link.delay_ms, 120.0);
  EXPECT_EQ(s.feedback.moment_mode, "full");
  EXPECT_TRUE(s.feedback.force_contact_term);
  EXPECT_EQ(s.expect.failing, (std::vector<std::string>{"drift"}));
  EXPECT_EQ(s.feedback.moment_switch, "button");
  EXPECT_EQ(s.arm_stiffness_n_m, (std::array<double, 3>{80.0, 80.0, 180.0}));
  // Keys not overridden keep the file's values.
  EXPECT_DOUBLE_EQ(s.world.box.friction, 0.35);
  EXPECT_EQ(s.world.box.pose, (std::array<double, 3>{3.0, -2.0, 0.0}));
}

TEST_F(ScenarioTest, LaterOverrideWins) {
  const Scenario s = LoadScenario(kShipped, {"seed=5", "seed=6"});
  EXPECT_EQ(s.seed, 6u);
}

TEST_F(ScenarioTest, OverridesApplyToTheBuiltInDefault) {
  const Scenario s = LoadScenario("", {"duration_s=12.5", "world.scene=carry"});
  EXPECT_DOUBLE_EQ(s.duration_s, 12.5);
  EXPECT_EQ(s.world.scene, "carry");
}

TEST_F(ScenarioTest, OverrideOfAMissingKeyThrowsNamingIt) {
  const std::string m = InputErrorOf([] { LoadScenario(kShipped, {"world.box.mass=7.5"}); });
  EXPECT_THAT(m, HasSubstr("world.box.mass"));
  EXPECT_THAT(m, HasSubstr("unknown key"));
  EXPECT_THAT(InputErrorOf([] { LoadScenario(kShipped, {"nosuch.key=1"}); }), HasSubstr("nosuch.key: unknown key"));
}

TEST_F(ScenarioTest, OverrideOfASectionThrows) {
  EXPECT_THAT(InputErrorOf([] { LoadScenario(kShipped, {"world.box={mass_kg: 2}"}); }), HasSubstr("section"));
}

TEST_F(ScenarioTest, OverrideValuesAreChecked) {
  EXPECT_THAT(InputErrorOf([] { LoadScenario(kShipped, {"link.loss=1.5"}); }), HasSubstr("link.loss: expected"));
  EXPECT_THAT(InputErrorOf([] { LoadScenario(kShipped, {"world.box.mass_kg=.nan"}); }),
              HasSubstr("world.box.mass_kg: expected a finite number"));
  EXPECT_THAT(InputErrorOf([] { LoadScenario(kShipped, {"world.slot.pose=[1,2]"}); }),
              HasSubstr("world.slot.pose: expected a list of 3 numbers"));
  EXPECT_THAT(InputErrorOf([] { LoadScenario(kShipped, {"task=fly"}); }), HasSubstr("task: expected one of"));
  EXPECT_THAT(InputErrorOf([] { LoadScenario(kShipped, {"seed=-1"}); }), HasSubstr("seed"));
  EXPECT_THAT(InputErrorOf([] { LoadScenario(kShipped, {"seed"}); }), HasSubstr("expected key=value"));
}

// Every key the schema of each task declares is reachable by `--set`, and each rejects a
// mapping value with an error that names that key.
TEST_F(ScenarioTest, EveryKeyOfEveryTaskIsReachableByOverride) {
  ASSERT_GE(tasks::Tasks().size(), 8u);
  for (const auto& task : tasks::Tasks()) {
    Scenario s;
    s.task = std::string(task.name);
    s.task_settings = tasks::SettingsPtr(task.make_settings());
    const Schema schema = ScenarioSchema(&s);
    ASSERT_GE(schema.fields().size(), 30u);
    for (const auto& f : schema.fields()) {
      EXPECT_NE(schema.Find(f.key), nullptr) << f.key;
      const std::string m = InputErrorOf([&] { schema.ApplyOverride(f.key + "={bad: 1}"); });
      EXPECT_THAT(m, HasSubstr(f.key + ": expected")) << task.name << " " << f.key;
      EXPECT_THAT(m, HasSubstr("got a mapping")) << f.key;
    }
  }
}

// --- tasks: the task decides which keys exist ------------------------------------------

TEST_F(ScenarioTest, UnknownTaskListsTheKnownOnes) {
  const std::string m = LoadError(std::string(kHeader) + "task: fly\n" + kTail);
  EXPECT_THAT(m, StartsWith(At(3, "task") + "expected one of"));
  for (const auto& t : tasks::Tasks()) EXPECT_THAT(m, HasSubstr(std::string(t.name)));
}

TEST_F(ScenarioTest, AKeyOfAnotherTaskNamesTheTaskThatOwnsIt) {
  // grading.drift_m is station keeping's; in a box_slot scenario it is an error at its line.
  const std::string m = LoadError(std::string(kHeader) + "task: box_slot\n" + kTail + "grading:\n  drift_m: 0.1\n");
  EXPECT_THAT(m, StartsWith(dir_ + "/bad.yaml:11: grading.drift_m: not a key of task box_slot"));
  EXPECT_THAT(m, HasSubstr("a key of task station_keeping"));
  // A section only the carry tasks have, and the same through --set.
  const std::string w = LoadError(std::string(kHeader) + "seed: 2\n" + kTail + "world2: 1\n");
  EXPECT_THAT(w, HasSubstr("unknown key 'world2'"));
  const std::string c = InputErrorOf([] { LoadScenario(kShipped, {"world.collaborator.mode=lead"}); });
  EXPECT_THAT(c, StartsWith("--set world.collaborator.mode: not a key of task station_keeping"));
  EXPECT_THAT(c, HasSubstr("hrc_follower, hrc_leader"));
  // Its own task takes it.
  EXPECT_NO_THROW(LoadScenario("", {"world.scene=carry", "task=hrc_leader", "world.collaborator.mode=follow"}));
}

// A pilot path with a control byte in it (tools/fuzz found one with a newline) is named on one
// line, in the quoted path and in every place tried.
TEST_F(ScenarioTest, AMissingPilotWithAControlByteIsReportedOnOneLine) {
  for (const std::string& bad : {std::string("pilots/turn_\n_place.yaml"), std::string("pilots/a\rb.yaml")}) {
    const std::string m = InputErrorOf([&] { LoadScenario(kShipped, {"pilot=" + bad}); });
    EXPECT_THAT(m, HasSubstr("no pilot file"));
    EXPECT_THAT(m, HasSubstr("tried"));
    EXPECT_EQ(m.find_first_of("\n\r"), std::string::npos) << m;
  }
}

TEST_F(ScenarioTest, ATaskInTheWrongSceneIsRefusedWhereTheSceneWasChosen) {
  const std::string m = LoadError(std::string(kHeader) + "task: box_slot\nworld:\n  scene: carry\n");
  EXPECT_THAT(m, StartsWith(At(5, "world.scene") + "task box_slot needs scene 'box', got 'carry'"));
  const std::string c = InputErrorOf([] { LoadScenario("", {"task=hrc_follower"}); });
  EXPECT_THAT(c, StartsWith("--set: world.scene: task hrc_follower needs scene 'carry'"));
}

TEST_F(ScenarioTest, UnknownOverrideListsTheKeysBesideIt) {
  const std::string m = InputErrorOf([] { LoadScenario(kShipped, {"world.box.mas_kg=1"}); });
  EXPECT_THAT(m, StartsWith("--set world.box.mas_kg: unknown key (expected under world.box: friction, mass_kg, pose)"));
  EXPECT_THAT(m, EndsWith("; did you mean 'mass_kg'?"));
  EXPECT_THAT(InputErrorOf([] { LoadScenario(kShipped, {"sed=1"}); }), HasSubstr("one of: "));
}

// --- bad files: file, line and key -------------------------------------------------------

TEST_F(ScenarioTest, UnknownKeyNamesFileLineAndKey) {
  const std::string m = LoadError(std::string(kHeader) + "sed: 3\n" + kTail);
  EXPECT_THAT(m, StartsWith(dir_ + "/bad.yaml:3: unknown key 'sed'"));
  EXPECT_THAT(m, HasSubstr("seed"));  // the valid keys are listed
}

TEST_F(ScenarioTest, UnknownNestedKeyNamesTheDottedKey) {
  const std::string m = LoadError(std::string(kHeader) + "seed: 3\n" +
                                  "world:\n"
                                  "  scene: box\n"
                                  "  box:\n"
                                  "    mass: 10.5\n");
  EXPECT_THAT(m, StartsWith(dir_ + "/bad.yaml:7: unknown key 'world.box.mass'"));
  EXPECT_THAT(m, HasSubstr("mass_kg"));
}

TEST_F(ScenarioTest, WrongTypeNamesFileLineAndKey) {
  const std::string m = LoadError(std::string(kHeader) + "seed: 3\n" +
                                  "world:\n"
                                  "  scene: box\n"
                                  "  box:\n"
                                  "    mass_kg: heavy\n");
  EXPECT_THAT(m, StartsWith(At(7, "world.box.mass_kg")));
  EXPECT_THAT(m, HasSubstr("expected a number"));
  EXPECT_THAT(m, HasSubstr("'heavy'"));
}

TEST_F(ScenarioTest, StringForNumberAtTopLevel) {
  EXPECT_THAT(LoadError("name: probe\nduration_s: thirty\n"), StartsWith(At(2, "duration_s")));
}

TEST_F(ScenarioTest, NaNNamesFileLineAndKey) {
  const std::string m = LoadError(std::string(kHeader) + "seed: 3\nlink:\n  delay_ms: .nan\n");
  EXPECT_THAT(m, StartsWith(At(5, "link.delay_ms")));
  EXPECT_THAT(m, HasSubstr("finite"));
}

TEST_F(ScenarioTest, InfinityNamesFileLineAndKey) {
  EXPECT_THAT(LoadError("name: probe\nduration_s: .inf\n"), StartsWith(At(2, "duration_s")));
  EXPECT_THAT(LoadError(std::string(kHeader) + "world:\n  slot:\n    pose: [0, -.inf, 0]\n"),
              StartsWith(At(5, "world.slot.pose[1]")));
}

TEST_F(ScenarioTest, NegativeDurationIsOutOfRange) {
  const std::string m = LoadError("name: probe\nduration_s: -1\n");
  EXPECT_THAT(m, StartsWith(At(2, "duration_s")));
  EXPECT_THAT(m, HasSubstr("'-1'"));
}

TEST_F(ScenarioTest, LossAboveOneIsOutOfRange) {
  const std::string m = LoadError(std::string(kHeader) + "seed: 3\n" +
                                  "link:\n"
                                  "  delay_ms: 10\n"
                                  "  loss: 1.5\n");
  EXPECT_THAT(m, StartsWith(At(6, "link.loss")));
  EXPECT_THAT(m, HasSubstr("[0, 1]"));
}

TEST_F(ScenarioTest, BadEnumNamesTheOptions) {
  const std::string m = LoadError("name: probe\ntask: fly\n");
  EXPECT_THAT(m, StartsWith(At(2, "task")));
  EXPECT_THAT(m, HasSubstr("station_keeping"));
  EXPECT_THAT(m, HasSubstr("'fly'"));
  EXPECT_THAT(LoadError(std::string(kHeader) + "world:\n  scene: moon\n"), StartsWith(At(4, "world.scene")));
}

TEST_F(ScenarioTest, Vec3OfWrongLengthIsRejected) {
  EXPECT_THAT(LoadError(std::string(kHeader) + "world:\n  robot:\n    pose: [0, 0]\n"),
              StartsWith(At(5, "world.robot.pose")));
}

TEST_F(ScenarioTest, ArmStiffnessAndMomentSwitchAreChecked) {
  EXPECT_THAT(LoadError(std::string(kHeader) + "controller:\n  arm_stiffness_n_m: [80, 0, 180]\n"),
              HasSubstr(":4: controller.arm_stiffness_n_m[1]: expected a finite number in [1, 2000], got '0'"));
  EXPECT_THAT(LoadError(std::string(kHeader) + "feedback:\n  moment_switch: sometimes\n"),
              StartsWith(At(4, "feedback.moment_switch")));
}

TEST_F(ScenarioTest, HandFrictionOutOfRangeIsRejected) {
  EXPECT_THAT(LoadError(std::string(kHeader) + "world:\n  robot:\n    hand_friction: 3\n"),
              StartsWith(At(5, "world.robot.hand_friction")));
}

TEST_F(ScenarioTest, SectionGivenAScalarIsRejected) {
  EXPECT_THAT(LoadError(std::string(kHeader) + "link: fast\n"),
              StartsWith(dir_ + "/bad.yaml:3: link: expected a mapping of keys"));
}

TEST_F(ScenarioTest, DuplicateKeyIsRejected) {
  EXPECT_THAT(LoadError(std::string(kHeader) + "duration_s: 20\n"),
              StartsWith(dir_ + "/bad.yaml:3: duration_s: duplicate key"));
}

TEST_F(ScenarioTest, MissingFileNamesThePath) {
  const std::string path = dir_ + "/nope.yaml";
  EXPECT_THAT(InputErrorOf([&] { LoadScenario(path, {}); }), StartsWith(path + ": cannot open scenario file"));
}

TEST_F(ScenarioTest, YamlSyntaxErrorNamesTheLine) {
  const std::string m = LoadError(std::string(kHeader) + "seed: 3\nworld: scene: box\nlink:\n  loss: 0\n");
  EXPECT_THAT(m, StartsWith(dir_ + "/bad.yaml:4: YAML syntax error"));
}

TEST_F(ScenarioTest, EmptyAndNonMappingFilesAreRejected) {
  EXPECT_THAT(LoadError(""), HasSubstr("empty scenario file"));
  EXPECT_THAT(LoadError("- name: a\n"), StartsWith(dir_ + "/bad.yaml:1: expected a YAML mapping"));
}

TEST_F(ScenarioTest, TextRulesApplyToScenarioFiles) {
  EXPECT_THAT(LoadError("world:\n\tscene: box\n"), StartsWith(dir_ + "/bad.yaml:2: tab in indentation"));
  EXPECT_THAT(LoadError("name: probe\ndescription: \xFF\xFE\n"), StartsWith(dir_ + "/bad.yaml:2: not valid UTF-8"));
}

TEST_F(ScenarioTest, PushBeyondDurationIsRejected) {
  const std::string m = LoadError(
      "name: probe\n"
      "duration_s: 5\n"
      "disturbance:\n"
      "  push:\n"
      "    t_s: 6\n");
  EXPECT_THAT(m, StartsWith(dir_ + "/bad.yaml"));
  EXPECT_THAT(m, HasSubstr("disturbance.push.t_s"));
  EXPECT_THAT(m, HasSubstr("duration_s"));
}

// The push check sees the values after the overrides: shortening the shipped scenario below
// its push time (t = 10 s) is an error, moving the push inside the run is not.
TEST_F(ScenarioTest, PushCheckUsesOverriddenValues) {
  const std::string m = InputErrorOf([] { LoadScenario(kShipped, {"duration_s=2"}); });
  EXPECT_THAT(m, HasSubstr("disturbance.push.t_s"));
  EXPECT_THAT(m, HasSubstr(kShipped));
  const Scenario s = LoadScenario(kShipped, {"duration_s=2", "disturbance.push.t_s=1"});
  EXPECT_DOUBLE_EQ(s.push.t_s, 1.0);
  const Scenario no_push = LoadScenario(kShipped, {"duration_s=2", "disturbance.push.t_s=-1"});
  EXPECT_DOUBLE_EQ(no_push.push.t_s, -1.0);
  EXPECT_THAT(InputErrorOf([] {
                LoadScenario("", {"duration_s=5", "disturbance.push.t_s=6"});
              }),
              HasSubstr("disturbance.push.t_s"));
}

TEST_F(ScenarioTest, PushAtExactlyTheEndIsAccepted) {
  const std::string path = WriteFile("edge.yaml", "duration_s: 5\ndisturbance:\n  push:\n    t_s: 5\n");
  EXPECT_DOUBLE_EQ(LoadScenario(path, {}).push.t_s, 5.0);
}

// Every bad-input error names the line, also for checks that span two keys.
TEST_F(ScenarioTest, PushBeyondDurationNamesTheLine) {
  const std::string m = LoadError("name: probe\nduration_s: 5\ndisturbance:\n  push:\n    t_s: 6\n");
  EXPECT_THAT(m, StartsWith(At(5, "disturbance.push.t_s")));
}

TEST_F(ScenarioTest, ANameThatWouldLeaveResultsIsRejected) {
  const std::string m = LoadError("name: ../../tmp/x\n");
  EXPECT_THAT(m, HasSubstr("name"));
  EXPECT_THAT(m, HasSubstr(":1:"));
}

TEST_F(ScenarioTest, ASecondYamlDocumentIsRejected) {
  const std::string m = LoadError("name: x\n---\nbogus: 1\n");
  EXPECT_THAT(m, HasSubstr("second YAML document"));
}

TEST_F(ScenarioTest, DottedKeysAreRejected) {
  const std::string m = LoadError("world.box.mass_kg: 5\n");
  EXPECT_THAT(m, HasSubstr(":1:"));
}

}  // namespace
}  // namespace dlmsim::scenario

namespace dlmsim::scenario {
namespace {

// The document without its comment lines (the first names the file it came from).
std::string Body(const std::string& yaml) {
  std::string out, line;
  std::istringstream in(yaml);
  while (std::getline(in, line)) {
    if (line.rfind("#", 0) != 0) out += line + "\n";
  }
  return out;
}

// Every shipped scenario, written out resolved and loaded again, resolves to the same document:
// every key round-trips (doubles to the last bit) and no default is outside its key's range.
TEST(ResolvedScenarioTest, EveryShippedScenarioRoundTripsThroughItsResolvedDocument) {
  dlmsim::testing::ScratchDir scratch("resolved_scenario");
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(DLMSIM_SOURCE_DIR) + "/scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    const Scenario s = LoadScenario(e.path().string(), {});
    const std::string text = ResolvedScenarioYaml(s, s.pilot);
    const std::string path = scratch.Write(e.path().filename().string(), text);
    const Scenario again = LoadScenario(path, {});
    EXPECT_EQ(Body(ResolvedScenarioYaml(again, again.pilot)), Body(text)) << e.path();
    EXPECT_EQ(ScenarioName(again), ScenarioName(s));
    EXPECT_EQ(again.duration_s, s.duration_s);
    EXPECT_EQ(again.pilot, s.pilot);
    ++n;
  }
  EXPECT_GE(n, 19);
}

// The overrides are applied, a double keeps its last bit, and the operator settings the pilot
// file decides (NaN in the scenario) are not written.
TEST(ResolvedScenarioTest, OverridesAreAppliedAndPilotSettingsStayUnset) {
  const Scenario s = LoadScenario(kShipped, {"link.delay_ms=40", "world.box.mass_kg=0.1", "operator.sway_rad=0.01"});
  const std::string text = ResolvedScenarioYaml(s, "pilot.yaml");
  EXPECT_THAT(text, HasSubstr("delay_ms: 40\n"));
  EXPECT_THAT(text, HasSubstr("mass_kg: 0.1\n"));
  EXPECT_THAT(text, HasSubstr("sway_rad: 0.01\n"));
  EXPECT_THAT(text, ::testing::Not(HasSubstr("motor_noise_rad")));
  EXPECT_THAT(text, HasSubstr("pilot: pilot.yaml\n"));
  EXPECT_THAT(text, HasSubstr("name: station_keeping\n"));
  const Scenario third = LoadScenario(kShipped, {"world.box.mass_kg=0.30000000000000004"});
  EXPECT_THAT(ResolvedScenarioYaml(third, "neutral"), HasSubstr("mass_kg: 0.30000000000000004\n"));
}

}  // namespace
}  // namespace dlmsim::scenario
