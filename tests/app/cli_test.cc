// End-to-end tests of the dlmsim binary: exit codes (0 pass, 1 fail, 2 input, 3 runtime),
// one-line input errors that name the file and line, the output files of a short run, and
// their determinism. Every invocation runs under a 10 s guard and is killed past it.
#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "scratch_dir.h"

namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;
using Json = nlohmann::json;

constexpr double kTimeoutS = 10.0;    // any invocation
constexpr double kInputErrorS = 2.0;  // rejecting bad input must be quick
constexpr int kExitInput = 2;

const std::string kBinary = DLMSIM_BINARY;
const std::string kSourceDir = DLMSIM_SOURCE_DIR;
const std::string kShipped = kSourceDir + "/scenarios/station_keeping.yaml";

struct Outcome {
  int code = -1;           // exit status, or 128 + signal when killed by one
  bool timed_out = false;  // killed by the guard
  double seconds = 0.0;
  std::string out;
  std::string err;
};

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

int CountLines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

// True when `text` holds "<path>:<digits>:" — the file and a line number.
bool NamesFileAndLine(const std::string& text, const std::string& path) {
  const std::string p = path + ":";
  for (std::size_t at = text.find(p); at != std::string::npos; at = text.find(p, at + 1)) {
    std::size_t i = at + p.size();
    const std::size_t digits = i;
    while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) ++i;
    if (i > digits && i < text.size() && text[i] == ':') return true;
  }
  return false;
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override { std::filesystem::create_directories(dir_ + "/io"); }

  std::string WriteFile(const std::string& name, const std::string& content) { return scratch_.Write(name, content); }

  // Runs the binary with `args` in `cwd` (the scratch dir by default), capturing stdout and
  // stderr to files; kills it after timeout_s.
  Outcome Run(const std::vector<std::string>& args, const std::string& cwd = "", double timeout_s = kTimeoutS) {
    const std::string tag = dir_ + "/io/" + std::to_string(calls_++);
    const std::string out_path = tag + ".out";
    const std::string err_path = tag + ".err";
    const std::string work = cwd.empty() ? dir_ : cwd;
    std::vector<std::string> argv_s = {kBinary};
    argv_s.insert(argv_s.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);

    std::fflush(nullptr);
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = fork();
    if (pid == 0) {
      const int in = open("/dev/null", O_RDONLY);
      const int out = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int err = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (in < 0 || out < 0 || err < 0 || dup2(in, 0) < 0 || dup2(out, 1) < 0 || dup2(err, 2) < 0 ||
          chdir(work.c_str()) != 0) {
        _exit(126);
      }
      execv(argv[0], argv.data());
      _exit(127);
    }
    Outcome r;
    if (pid < 0) {
      ADD_FAILURE() << "fork failed";
      return r;
    }
    int status = 0;
    for (;;) {
      const pid_t done = waitpid(pid, &status, WNOHANG);
      if (done == pid) break;
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (done < 0 || elapsed > timeout_s) {
        kill(pid, SIGKILL);
        waitpid(pid, &status, 0);
        r.timed_out = true;
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (WIFEXITED(status)) r.code = WEXITSTATUS(status);
    if (WIFSIGNALED(status)) r.code = 128 + WTERMSIG(status);
    r.out = ReadAll(out_path);
    r.err = ReadAll(err_path);
    EXPECT_FALSE(r.timed_out) << "dlmsim did not finish within " << timeout_s << " s: " << Describe(args);
    EXPECT_NE(r.code, 126) << "could not set up the child process";
    EXPECT_NE(r.code, 127) << "could not exec " << kBinary;
    return r;
  }

  static std::string Describe(const std::vector<std::string>& args) {
    std::string s = "dlmsim";
    for (const auto& a : args) s += " " + a;
    return s;
  }

  // `dlmsim run <scenario>` must reject the input: exit 2 quickly, without crashing, with
  // exactly one line on stderr that contains each of `expect`, and no output directory.
  void ExpectRunRejects(const std::string& scenario, const std::vector<std::string>& expect) {
    const std::string out_dir = dir_ + "/out-" + std::to_string(calls_);
    const Outcome r = Run({"run", scenario, "--out", out_dir});
    EXPECT_EQ(r.code, kExitInput) << "stderr: " << r.err;
    EXPECT_LT(r.code, 128) << "crashed";
    EXPECT_LT(r.seconds, kInputErrorS);
    EXPECT_EQ(CountLines(r.err), 1) << "stderr: " << r.err;
    EXPECT_THAT(r.err, StartsWith("dlmsim: "));
    for (const auto& e : expect) EXPECT_THAT(r.err, HasSubstr(e));
    EXPECT_TRUE(r.out.empty()) << "stdout: " << r.out;
    EXPECT_FALSE(std::filesystem::exists(out_dir)) << "output written for a rejected scenario";
  }

  dlmsim::testing::ScratchDir scratch_{"cli_test"};
  const std::string dir_ = scratch_.path();
  int calls_ = 0;
};

// --- bad scenarios: exit 2, one line naming file and line/key ------------------------------

TEST_F(CliTest, UnknownKeyExits2) {
  const std::string path = WriteFile("unknown.yaml", "name: x\nduration_s: 5\nsed: 1\n");
  ExpectRunRejects(path, {path + ":3: unknown key 'sed'"});
}

TEST_F(CliTest, WrongTypeExits2) {
  const std::string path = WriteFile("type.yaml", "name: x\nworld:\n  box:\n    mass_kg: heavy\n");
  ExpectRunRejects(path, {path + ":4: world.box.mass_kg: expected a number"});
}

TEST_F(CliTest, NaNExits2) {
  const std::string path = WriteFile("nan.yaml", "name: x\nlink:\n  loss: .nan\n");
  ExpectRunRejects(path, {path + ":3: link.loss:", "finite"});
}

TEST_F(CliTest, InfinityExits2) {
  const std::string path = WriteFile("inf.yaml", "duration_s: .inf\n");
  ExpectRunRejects(path, {path + ":1: duration_s:", "finite"});
}

TEST_F(CliTest, OutOfRangeExits2) {
  const std::string path = WriteFile("range.yaml", "name: x\nlink:\n  loss: 1.5\n");
  ExpectRunRejects(path, {path + ":3: link.loss:", "[0, 1]"});
  const std::string neg = WriteFile("neg.yaml", "duration_s: -1\n");
  ExpectRunRejects(neg, {neg + ":1: duration_s:"});
}

TEST_F(CliTest, BadEnumExits2) {
  const std::string path = WriteFile("enum.yaml", "name: x\ntask: fly\n");
  ExpectRunRejects(path, {path + ":2: task:", "station_keeping"});
}

TEST_F(CliTest, MissingFileExits2) {
  const std::string path = dir_ + "/does-not-exist.yaml";
  ExpectRunRejects(path, {path + ": cannot open"});
}

TEST_F(CliTest, YamlSyntaxErrorExits2WithLine) {
  const std::string path = WriteFile("syntax.yaml", "name: x\nduration_s: 5\nworld: scene: box\n");
  ExpectRunRejects(path, {path + ":3: YAML syntax error"});
}

TEST_F(CliTest, BinaryGarbageExits2) {
  std::mt19937 rng(12345);
  std::string bytes(8192, '\0');
  for (auto& b : bytes) b = static_cast<char>(rng() & 0xFF);
  const std::string path = WriteFile("garbage.bin", bytes);
  ExpectRunRejects(path, {path + ":"});
  const Outcome r = Run({"validate", path});
  EXPECT_TRUE(NamesFileAndLine(r.err, path)) << "stderr: " << r.err;
}

TEST_F(CliTest, NonUtf8FileExits2) {
  const std::string path = WriteFile("latin1.yaml", "name: x\ndescription: caf\xE9 cr\xE8me\n");
  ExpectRunRejects(path, {path + ":2: not valid UTF-8"});
}

TEST_F(CliTest, NulByteExits2) {
  const std::string path = WriteFile("nul.yaml", std::string("name: x\0\n", 9));
  ExpectRunRejects(path, {path + ":1: NUL byte"});
}

TEST_F(CliTest, TabIndentationExits2) {
  const std::string path = WriteFile("tabs.yaml", "name: x\nworld:\n\tscene: box\n");
  ExpectRunRejects(path, {path + ":3: tab in indentation"});
}

TEST_F(CliTest, EmptyFileExits2) {
  const std::string path = WriteFile("empty.yaml", "");
  ExpectRunRejects(path, {path + ": empty scenario file"});
}

TEST_F(CliTest, TopLevelListExits2) {
  const std::string path = WriteFile("list.yaml", "- name: x\n- duration_s: 5\n");
  ExpectRunRejects(path, {path + ":1: expected a YAML mapping"});
}

TEST_F(CliTest, FiftyMegabyteFileExits2) {
  const std::string path = dir_ + "/huge.yaml";
  {
    std::ofstream out(path, std::ios::binary);
    const std::string line = "# " + std::string(1021, 'x') + "\n";  // 1 KiB
    for (int i = 0; i < 50 * 1024; ++i) out << line;
    ASSERT_TRUE(out.good());
  }
  ASSERT_EQ(std::filesystem::file_size(path), 50u * 1024u * 1024u);
  ExpectRunRejects(path, {path + ": file is 52428800 bytes", "1 MiB"});
}

TEST_F(CliTest, DeeplyNestedFileExits2) {
  const std::string path = WriteFile("deep.yaml", "name: " + std::string(500000, '['));
  ExpectRunRejects(path, {path + ":"});
}

TEST_F(CliTest, DirectoryAsScenarioExits2) {
  std::filesystem::create_directories(dir_ + "/adir");
  ExpectRunRejects(dir_ + "/adir", {dir_ + "/adir:"});
}

// --- overrides and output -----------------------------------------------------------------

TEST_F(CliTest, UnknownOverrideKeyExits2NamingIt) {
  const std::string out_dir = dir_ + "/out";
  const Outcome r = Run({"run", kShipped, "--set", "nosuch.key=1", "--out", out_dir});
  EXPECT_EQ(r.code, kExitInput);
  EXPECT_LT(r.seconds, kInputErrorS);
  EXPECT_EQ(CountLines(r.err), 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("nosuch.key"));
  EXPECT_FALSE(std::filesystem::exists(out_dir));
}

TEST_F(CliTest, AMissingPilotFileNamesTheOptionAndNeutralNeedsNoFile) {
  const std::string out_dir = dir_ + "/out";
  const Outcome r = Run({"run", kShipped, "--pilot", dir_ + "/nope.yaml", "--out", out_dir});
  EXPECT_EQ(r.code, kExitInput);
  EXPECT_EQ(CountLines(r.err), 1) << r.err;
  EXPECT_THAT(r.err, StartsWith("dlmsim: --pilot: no pilot file '" + dir_ + "/nope.yaml'"));
  EXPECT_FALSE(std::filesystem::exists(out_dir));
  const Outcome neutral = Run({"run", kShipped, "--pilot", "neutral", "--set", "duration_s=0.05", "--set",
                               "disturbance.push.t_s=-1", "--out", out_dir});
  EXPECT_TRUE(neutral.code == 0 || neutral.code == 1) << neutral.err;  // a verdict, not an input error
}

TEST_F(CliTest, BadOverrideValueExits2NamingTheKey) {
  const Outcome r = Run({"run", kShipped, "--set", "link.loss=1.5", "--out", dir_ + "/out"});
  EXPECT_EQ(r.code, kExitInput);
  EXPECT_EQ(CountLines(r.err), 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("link.loss"));
  const Outcome no_eq = Run({"run", kShipped, "--set", "seed", "--out", dir_ + "/out"});
  EXPECT_EQ(no_eq.code, kExitInput);
  EXPECT_THAT(no_eq.err, HasSubstr("key=value"));
}

// A run of 3600 s would take far longer than the guard: exiting 2 in time shows the output
// directory is checked before the simulation starts.
TEST_F(CliTest, UnwritableOutputExits2BeforeSimulating) {
  const Outcome r = Run({"run", kShipped, "--set", "duration_s=3600", "--out", "/proc/forbidden-dir"});
  EXPECT_EQ(r.code, kExitInput) << r.err;
  EXPECT_LT(r.seconds, kInputErrorS);
  EXPECT_EQ(CountLines(r.err), 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("/proc/forbidden-dir"));
  EXPECT_THAT(r.out, Not(HasSubstr("verdict")));
}

TEST_F(CliTest, OutputPathThatIsAFileExits2) {
  const std::string file = WriteFile("not-a-dir", "x");
  const Outcome r = Run({"run", kShipped, "--set", "duration_s=3600", "--out", file});
  EXPECT_EQ(r.code, kExitInput) << r.err;
  EXPECT_LT(r.seconds, kInputErrorS);
  EXPECT_THAT(r.err, HasSubstr(file));
  EXPECT_EQ(ReadAll(file), "x");
}

// --- validate ----------------------------------------------------------------------------

TEST_F(CliTest, ValidateShippedScenarioExits0) {
  const Outcome r = Run({"validate", "scenarios/station_keeping.yaml"}, kSourceDir);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("scenarios/station_keeping.yaml: ok"));
  EXPECT_TRUE(r.err.empty()) << r.err;
}

TEST_F(CliTest, ValidateBadFileExits2) {
  const std::string bad = WriteFile("bad.yaml", "name: x\nduration_s: soon\n");
  const Outcome r = Run({"validate", bad});
  EXPECT_EQ(r.code, kExitInput);
  EXPECT_EQ(CountLines(r.err), 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr(bad + ":2: duration_s"));
}

TEST_F(CliTest, ValidateChecksEveryFile) {
  const std::string bad = WriteFile("bad.yaml", "nme: x\n");
  const Outcome r = Run({"validate", kShipped, bad, dir_ + "/missing.yaml"});
  EXPECT_EQ(r.code, kExitInput);
  EXPECT_THAT(r.out, HasSubstr(kShipped + ": ok"));
  EXPECT_EQ(CountLines(r.err), 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr(bad + ":1: unknown key 'nme'"));
  EXPECT_THAT(r.err, HasSubstr(dir_ + "/missing.yaml: cannot open"));
}

TEST_F(CliTest, ValidateExpandsBatchFiles) {
  const Outcome ok = Run({"validate", "scenarios/batches/box_sweep.yaml"}, kSourceDir);
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_THAT(ok.out, HasSubstr("scenarios/batches/box_sweep.yaml: ok (batch, 120 runs)"));
  // A grid value out of its key's range is caught without running anything.
  const std::string bad =
      WriteFile("bad_batch.yaml", "scenarios: [" + kShipped + "]\ngrid:\n  world.box.mass_kg: [5.0, -1.0]\n");
  const Outcome r = Run({"validate", bad});
  EXPECT_EQ(r.code, kExitInput);
  EXPECT_EQ(CountLines(r.err), 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("world.box.mass_kg"));
}

TEST_F(CliTest, ValidateWithoutFilesExits2) { EXPECT_EQ(Run({"validate"}).code, kExitInput); }

// A run directory is self-contained: scenario.resolved.yaml (named in summary.json) and its
// copy of the pilot file repeat the run bit for bit, from any directory, after the original
// scenario and pilot files are gone.
TEST_F(CliTest, TheResolvedScenarioRepeatsTheRunBitForBitFromAnyDirectory) {
  std::filesystem::create_directories(dir_ + "/src/pilots");
  std::filesystem::copy_file(kSourceDir + "/pilots/lean_forward_P.yaml", dir_ + "/src/pilots/lean_forward_P.yaml",
                             std::filesystem::copy_options::overwrite_existing);
  const std::string scenario = dir_ + "/src/scenarios/velocity_tracking.yaml";
  std::filesystem::create_directories(dir_ + "/src/scenarios");
  std::filesystem::copy_file(kSourceDir + "/scenarios/velocity_tracking.yaml", scenario,
                             std::filesystem::copy_options::overwrite_existing);
  const std::string first = dir_ + "/first";
  const Outcome a = Run({"run", scenario, "--set", "duration_s=3", "--set", "link.delay_ms=20", "--set",
                         "operator.motor_noise_rad=0.002", "--quiet", "--out", first});
  ASSERT_TRUE(a.code == 0 || a.code == 1) << a.err;
  const nlohmann::json summary = nlohmann::json::parse(ReadAll(first + "/summary.json"));
  EXPECT_EQ(summary["scenario_resolved"], "scenario.resolved.yaml");
  const std::string resolved = ReadAll(first + "/scenario.resolved.yaml");
  EXPECT_THAT(resolved, HasSubstr("pilot: pilot.yaml\n"));
  EXPECT_THAT(resolved, HasSubstr("delay_ms: 20\n"));
  EXPECT_EQ(ReadAll(first + "/pilot.yaml"), ReadAll(kSourceDir + "/pilots/lean_forward_P.yaml"));
  std::filesystem::remove_all(dir_ + "/src");
  const std::string second = dir_ + "/second";
  const Outcome b = Run({"run", first + "/scenario.resolved.yaml", "--quiet", "--out", second}, "/");
  ASSERT_EQ(b.code, a.code) << b.err;
  EXPECT_EQ(ReadAll(second + "/log.csv"), ReadAll(first + "/log.csv"));
  EXPECT_EQ(ReadAll(second + "/states.bin"), ReadAll(first + "/states.bin"));
  // The same settings again (the comment on top names the file each came from).
  const std::string again = ReadAll(second + "/scenario.resolved.yaml");
  EXPECT_EQ(again.substr(again.find("\nname:")), resolved.substr(resolved.find("\nname:")));
}

// A scenario's relative pilot path resolves next to the scenario, then in the folder above it,
// never from the current directory: a shipped scenario validates from /, and a copy of it in
// another folder is refused from the repository root as from anywhere, naming where it looked.
TEST_F(CliTest, APilotPathResolvesFromTheScenarioNotTheCurrentDirectory) {
  const std::string shipped = kSourceDir + "/scenarios/box_slot_d2_5kg.yaml";
  const Outcome from_root = Run({"validate", shipped}, "/");
  EXPECT_EQ(from_root.code, 0) << from_root.err;
  const Outcome run_from_root =
      Run({"run", shipped, "--set", "duration_s=0.05", "--quiet", "--out", dir_ + "/from_root"}, "/");
  EXPECT_TRUE(run_from_root.code == 0 || run_from_root.code == 1) << run_from_root.err;
  std::filesystem::create_directories(dir_ + "/elsewhere");
  const std::string copy = dir_ + "/elsewhere/copy.yaml";
  std::filesystem::copy_file(shipped, copy, std::filesystem::copy_options::overwrite_existing);
  for (const std::string& cwd : {kSourceDir, std::string("/")}) {
    const Outcome r = Run({"validate", copy}, cwd);
    EXPECT_EQ(r.code, kExitInput) << cwd << ": " << r.out;
    EXPECT_EQ(CountLines(r.err), 1) << r.err;
    EXPECT_THAT(r.err, HasSubstr("pilot: no pilot file 'pilots/box_slot_push.yaml' (tried " + dir_ +
                                 "/elsewhere/pilots/box_slot_push.yaml, " + dir_ + "/pilots/box_slot_push.yaml;"));
  }
  // On the command line a relative path is the current directory's.
  const Outcome set = Run({"run", copy, "--set", "pilot=pilots/box_slot_push.yaml", "--set", "duration_s=0.05",
                           "--quiet", "--out", dir_ + "/set_pilot"},
                          kSourceDir);
  EXPECT_TRUE(set.code == 0 || set.code == 1) << set.err;
}

// validate makes run's checks before it simulates: a scenario whose pilot file is bad is
// refused by both, naming the pilot file's line; run leaves no output directory behind.
TEST_F(CliTest, AScenarioWithABadPilotFileIsRefusedByValidateAsByRun) {
  const std::string pilot = WriteFile("bad_pilot.yaml", "phases:\n  - name: a\n    bogus: 1\n");
  const std::string scenario = WriteFile("with_bad_pilot.yaml", "name: x\nduration_s: 1\npilot: bad_pilot.yaml\n");
  const Outcome v = Run({"validate", scenario});
  EXPECT_EQ(v.code, kExitInput) << v.out;
  EXPECT_EQ(CountLines(v.err), 1) << v.err;
  EXPECT_THAT(v.err, HasSubstr(pilot + ":3: unknown key 'bogus'"));
  ExpectRunRejects(scenario, {pilot + ":3: unknown key 'bogus'"});
  const std::string batch = WriteFile("bad_pilot_batch.yaml", "scenarios: [" + scenario + "]\nseeds: [1, 2]\n");
  const Outcome b = Run({"validate", batch});
  EXPECT_EQ(b.code, kExitInput) << b.out;
  EXPECT_EQ(CountLines(b.err), 1) << b.err;
  EXPECT_THAT(b.err, HasSubstr(pilot + ":3: unknown key 'bogus'"));
}

// --- gains -------------------------------------------------------------------------------

TEST_F(CliTest, GainsJsonHasTheModelAndFiniteGains) {
  const Outcome r = Run({"gains", "--json"});
  ASSERT_EQ(r.code, 0) << r.err;
  Json j;
  ASSERT_NO_THROW(j = Json::parse(r.out)) << r.out;
  for (const char* key : {"A", "B", "Q", "R", "K_vel", "dt", "discrete"}) EXPECT_TRUE(j.contains(key)) << key;
  ASSERT_TRUE(j["K_vel"].is_array());
  std::vector<double> k;
  for (const auto& row : j["K_vel"]) {
    ASSERT_TRUE(row.is_array());
    for (const auto& v : row) {
      ASSERT_TRUE(v.is_number()) << "K_vel entry is not a number (NaN prints as null): " << v;
      k.push_back(v.get<double>());
    }
  }
  ASSERT_EQ(k.size(), 4u);
  for (double v : k) EXPECT_TRUE(std::isfinite(v)) << v;
  EXPECT_TRUE(std::any_of(k.begin(), k.end(), [](double v) { return v != 0.0; }));
  // State (x, theta, dx, dtheta), one input.
  ASSERT_EQ(j["A"].size(), 4u);
  for (const auto& row : j["A"]) EXPECT_EQ(row.size(), 4u);
  ASSERT_EQ(j["B"].size(), 4u);
  for (const auto& row : j["B"]) EXPECT_EQ(row.size(), 1u);
  EXPECT_EQ(j["Q"].size(), 4u);
  EXPECT_EQ(j["R"].size(), 1u);
  ASSERT_TRUE(j["dt"].is_number());
  EXPECT_GT(j["dt"].get<double>(), 0.0);
  EXPECT_TRUE(j["discrete"].is_boolean());
  ASSERT_TRUE(j.contains("converged"));
  EXPECT_TRUE(j["converged"].get<bool>());
}

TEST_F(CliTest, GainsRejectsBadOverride) {
  const Outcome r = Run({"gains", "--json", "--set", "nosuch.key=1"});
  EXPECT_EQ(r.code, kExitInput);
  EXPECT_THAT(r.err, HasSubstr("nosuch.key"));
  EXPECT_TRUE(r.out.empty()) << r.out;
}

// --- a short run -------------------------------------------------------------------------

// The shipped scenario pushes at t = 10 s, so shortening it to 2 s alone is rejected; the
// short runs below move the push inside the run.
TEST_F(CliTest, ShorteningBelowThePushTimeExits2) {
  const Outcome r = Run({"run", kShipped, "--set", "duration_s=2", "--out", dir_ + "/out"});
  EXPECT_EQ(r.code, kExitInput);
  EXPECT_THAT(r.err, HasSubstr("disturbance.push.t_s"));
}

// With no scenario, `dlmsim run` runs the default: box slotting, destination 1, 10.5 kg.
// The README's first command, `tools/dlmsim run` with no scenario, runs
// scenarios/box_slot_d1_10.5kg.yaml: its first 3 s log byte for byte as that file's do. That
// this scenario slots the box is asserted on the catalogue's full run (scenario_claims_test,
// DefaultScenarioTest), not simulated a second time here.
TEST_F(CliTest, DefaultRunIsTheHeavyBoxScenario) {
  const std::string by_default = dir_ + "/default", by_name = dir_ + "/named";
  const Outcome d = Run({"run", "--out", by_default, "--set", "duration_s=3"});
  const Outcome n =
      Run({"run", "scenarios/box_slot_d1_10.5kg.yaml", "--out", by_name, "--set", "duration_s=3"}, kSourceDir);
  ASSERT_TRUE(d.code == 0 || d.code == 1) << d.err;  // 3 s do not slot the box: a fail verdict
  ASSERT_EQ(d.code, n.code) << n.err;
  EXPECT_THAT(d.out, HasSubstr("box_in_slot"));
  Json j;
  ASSERT_NO_THROW(j = Json::parse(ReadAll(by_default + "/summary.json")));
  EXPECT_EQ(j["scenario"], "box_slot_d1_10.5kg");
  const std::string log = ReadAll(by_default + "/log.csv");
  EXPECT_GT(log.size(), 1000u);
  EXPECT_TRUE(log == ReadAll(by_name + "/log.csv")) << "the default run's log differs from the named scenario's";
}

const std::vector<std::string> kShortRun = {"--set", "duration_s=2", "--set", "disturbance.push.t_s=1",
                                            "--set", "seed=7"};

TEST_F(CliTest, ShortRunWritesSummaryAndLog) {
  const std::string out_dir = dir_ + "/run";
  std::vector<std::string> args = {"run", "scenarios/station_keeping.yaml", "--out", out_dir};
  args.insert(args.end(), kShortRun.begin(), kShortRun.end());
  const Outcome r = Run(args, kSourceDir);
  ASSERT_TRUE(r.code == 0 || r.code == 1) << "exit " << r.code << ": " << r.err;
  EXPECT_THAT(r.out, HasSubstr("verdict: "));
  EXPECT_THAT(r.out, HasSubstr(out_dir));

  // Only the run's outputs remain: no temporary or probe files.
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(out_dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  // (station_keeping's pilot is neutral: no pilot file to copy beside scenario.resolved.yaml.)
  EXPECT_EQ(names,
            (std::vector<std::string>{"log.csv", "model.xml", "scenario.resolved.yaml", "states.bin", "summary.json"}));

  Json j;
  ASSERT_NO_THROW(j = Json::parse(ReadAll(out_dir + "/summary.json")));
  for (const char* key :
       {"scenario", "verdict", "criteria", "metrics", "sim_time_s", "wall_time_s", "seed", "versions", "model_hash"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j.value("scenario", ""), "station_keeping");
  const std::string verdict = j.value("verdict", "");
  EXPECT_TRUE(verdict == "pass" || verdict == "fail") << verdict;
  EXPECT_EQ(r.code, verdict == "pass" ? 0 : 1) << "exit code disagrees with the verdict";
  ASSERT_TRUE(j["criteria"].is_array());
  EXPECT_FALSE(j["criteria"].empty());
  bool all_pass = true;
  for (const auto& c : j["criteria"]) {
    EXPECT_TRUE(c.contains("name") && c.contains("pass") && c.contains("value") && c.contains("limit")) << c;
    all_pass = all_pass && c.value("pass", false);
  }
  EXPECT_EQ(all_pass, verdict == "pass");
  EXPECT_TRUE(j["metrics"].is_object());
  EXPECT_NEAR(j.value("sim_time_s", -1.0), 2.0, 0.01);
  EXPECT_GE(j.value("wall_time_s", -1.0), 0.0);
  EXPECT_EQ(j.value("seed", 0), 7);
  ASSERT_TRUE(j["versions"].is_object());
  EXPECT_TRUE(j["versions"].contains("dlmsim"));
  EXPECT_TRUE(j["versions"].contains("mujoco"));
  const std::string hash = j.value("model_hash", "");
  EXPECT_EQ(hash.size(), 16u);
  EXPECT_TRUE(std::all_of(hash.begin(), hash.end(), [](char c) {
    return std::isxdigit(static_cast<unsigned char>(c));
  })) << hash;

  const std::string log = ReadAll(out_dir + "/log.csv");
  EXPECT_THAT(log, StartsWith("t,"));
  EXPECT_GT(CountLines(log), 10);
  // The last row's time is the end of the run.
  std::istringstream lines(log);
  std::string line, last;
  while (std::getline(lines, line)) {
    if (!line.empty()) last = line;
  }
  EXPECT_NEAR(std::stod(last.substr(0, last.find(','))), 2.0, 0.05) << last;
}

// The verdict table's columns line up whatever the criteria's names: the carry follower's
// are longer than 22 characters (grip_forces_synchronized_translating).
TEST_F(CliTest, TheVerdictTablesColumnsLineUp) {
  const Outcome r =
      Run({"run", "scenarios/hrc_follower.yaml", "--set", "duration_s=12", "--out", dir_ + "/run"}, kSourceDir);
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.err;
  std::istringstream lines(r.out);
  std::string line;
  std::size_t result_col = std::string::npos;
  int rows = 0;
  bool long_name = false;
  while (std::getline(lines, line)) {
    if (line.rfind("  criterion ", 0) == 0) {
      result_col = line.find(" result ") + 1;
      continue;
    }
    const std::size_t pass = line.find(" PASS "), fail = line.find(" FAIL ");
    if (result_col == std::string::npos || (pass == std::string::npos && fail == std::string::npos)) continue;
    ++rows;
    long_name = long_name || line.find("grip_forces_synchronized_translating") != std::string::npos;
    EXPECT_EQ(std::min(pass, fail) + 1, result_col) << line;
  }
  EXPECT_GE(rows, 5) << r.out;
  EXPECT_TRUE(long_name) << r.out;
}

TEST_F(CliTest, QuietRunPrintsNothing) {
  std::vector<std::string> args = {"run", kShipped, "--quiet", "--out", dir_ + "/run"};
  args.insert(args.end(), kShortRun.begin(), kShortRun.end());
  const Outcome r = Run(args);
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir_ + "/run/summary.json"));
}

TEST_F(CliTest, IdenticalRunsAreByteIdentical) {
  for (const char* name : {"/a", "/b"}) {
    std::vector<std::string> args = {"run", kShipped, "--quiet", "--out", dir_ + name};
    args.insert(args.end(), kShortRun.begin(), kShortRun.end());
    const Outcome r = Run(args);
    ASSERT_TRUE(r.code == 0 || r.code == 1) << r.err;
  }
  const std::string a = ReadAll(dir_ + "/a/log.csv");
  const std::string b = ReadAll(dir_ + "/b/log.csv");
  ASSERT_FALSE(a.empty());
  EXPECT_TRUE(a == b) << "log.csv differs between identical runs";
  // The summaries agree too, apart from the wall-clock time.
  Json sa = Json::parse(ReadAll(dir_ + "/a/summary.json"));
  Json sb = Json::parse(ReadAll(dir_ + "/b/summary.json"));
  sa.erase("wall_time_s");
  sb.erase("wall_time_s");
  EXPECT_EQ(sa, sb);
}

TEST_F(CliTest, DifferentPushGivesADifferentLog) {
  // Guards the determinism test against a log that is identical merely because it ignores
  // its inputs: moving the push must change the trajectory.
  std::vector<std::string> base = {"run", kShipped, "--quiet", "--set", "duration_s=2"};
  std::vector<std::string> a = base, b = base;
  a.insert(a.end(), {"--set", "disturbance.push.t_s=1", "--out", dir_ + "/a"});
  b.insert(b.end(), {"--set", "disturbance.push.t_s=-1", "--out", dir_ + "/b"});
  ASSERT_LT(Run(a).code, 2);
  ASSERT_LT(Run(b).code, 2);
  EXPECT_NE(ReadAll(dir_ + "/a/log.csv"), ReadAll(dir_ + "/b/log.csv"));
}

// --- the command line itself -------------------------------------------------------------

TEST_F(CliTest, UnknownSubcommandExits2) {
  const Outcome r = Run({"frobnicate"});
  EXPECT_EQ(r.code, kExitInput);
  EXPECT_FALSE(r.err.empty());
}

TEST_F(CliTest, UnknownFlagExits2) {
  const Outcome r = Run({"run", kShipped, "--bogus", "--out", dir_ + "/out"});
  EXPECT_EQ(r.code, kExitInput);
  EXPECT_THAT(r.err, HasSubstr("--bogus"));
  EXPECT_FALSE(std::filesystem::exists(dir_ + "/out"));
}

TEST_F(CliTest, NoSubcommandExits2) { EXPECT_EQ(Run({}).code, kExitInput); }

TEST_F(CliTest, HelpExits0) {
  const Outcome r = Run({"--help"});
  EXPECT_EQ(r.code, 0);
  EXPECT_THAT(r.out, HasSubstr("run"));
  EXPECT_THAT(r.out, HasSubstr("validate"));
  EXPECT_THAT(r.out, HasSubstr("gains"));
}

}  // namespace
