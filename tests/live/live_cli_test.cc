// `dlmsim live` as a user runs it, over UDP on loopback: the example client (tools/
// udp_hmi_client) streams a shipped trace at 200 Hz in real time and the session's verdict and
// robot trajectory equal those of the offline replay of its trace.csv; a barrage of 1,000 bad
// datagrams of every kind leaves the run going with each one counted; with the viewer window
// (under Xvfb) a session runs to its end and the window closes. Behaviour only: the machine
// may be loaded, so stale ticks and missed deadlines are allowed, and recorded.
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "scratch_dir.h"
#include "shell.h"
#include "test_paths.h"
#include "udp_sender.h"

namespace dlmsim::live {
namespace {

using Json = nlohmann::json;
using dlmsim::testing::Q;
using dlmsim::testing::Shell;
using dlmsim::testing::Slurp;
using Sender = dlmsim::testing::UdpSender;

// `dlmsim live ... --hmi udp:0`, started through a pipe so the test reads the port it bound.
class LiveProcess {
 public:
  // `args` after `dlmsim live`, or with `command` set, the whole command line.
  explicit LiveProcess(const std::string& args, bool command = false) {
    std::ostringstream c;
    if (command) {
      c << args << " 2>&1";
    } else {
      c << "'" << dlmsim::testing::Binary() << "' live " << args << " --hmi udp:0 2>&1";
    }
    const std::string cmd = c.str();
    pipe_ = popen(cmd.c_str(), "r");
    EXPECT_NE(pipe_, nullptr);
    const std::regex waiting("send samples to udp 127\\.0\\.0\\.1:([0-9]+)");
    char line[512];
    while (port_ == 0 && pipe_ && std::fgets(line, sizeof(line), pipe_)) {
      output_ += line;
      std::cmatch m;
      if (std::regex_search(line, m, waiting)) port_ = std::stoi(m[1]);
    }
    EXPECT_GT(port_, 0) << output_;
  }
  // Waits for the session to end; its exit code.
  int Wait() {
    char line[512];
    while (std::fgets(line, sizeof(line), pipe_)) output_ += line;
    const int status = pclose(pipe_);
    pipe_ = nullptr;
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
  }
  ~LiveProcess() {
    if (pipe_) pclose(pipe_);
  }
  int port() const { return port_; }
  const std::string& output() const { return output_; }

 private:
  FILE* pipe_ = nullptr;
  int port_ = 0;
  std::string output_;
};

// log.csv as rows of fields (text, so equality is exact).
std::vector<std::vector<std::string>> Csv(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(Slurp(path));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
    rows.push_back(f);
  }
  return rows;
}

TEST(LiveCliTest, TheExampleClientStreamsATraceAndTheReplayAgrees) {
  const dlmsim::testing::ScratchDir dir("live_client");
  const std::string src = dlmsim::testing::SourceDir();
  const std::string live_dir = dir / "live", replay_dir = dir / "replay";
  LiveProcess live(src + "/scenarios/dcm_push.yaml --headless --out " + Q(live_dir));
  ASSERT_GT(live.port(), 0);
  // Waiting for the HMI, the session already streams its record (memory stays flat however
  // long a person drives), under the temporary names until it ends.
  for (const char* f : {"log.csv", "states.bin", "trace.csv"}) {
    EXPECT_TRUE(std::filesystem::exists(live_dir + "/" + f + ".partial")) << f;
  }
  ASSERT_EQ(Shell(src + "/tools/udp_hmi_client " + src + "/pilots/traces/dcm_push.csv --quiet --port " +
                  std::to_string(live.port()) + " > " + Q(dir / "client.txt")),
            0);
  const int live_code = live.Wait();
  ASSERT_NE(live_code, 2) << live.output();
  ASSERT_NE(live_code, 3) << live.output();
  const Json a = Json::parse(Slurp(live_dir + "/summary.json"));
  for (const auto& e : std::filesystem::directory_iterator(live_dir)) {
    EXPECT_NE(e.path().extension(), ".partial") << e.path() << " left behind";
  }
  const Json& udp = a["live"]["udp"];
  EXPECT_EQ(a["live"]["end"], "duration");
  EXPECT_EQ(udp["datagrams"], 2000);
  EXPECT_EQ(udp["accepted"], 2000) << "every row of the trace is a valid sample";
  EXPECT_EQ(udp["rejected"], 0);
  EXPECT_EQ(udp["used"].get<int>() + udp["superseded"].get<int>() + udp["unused_at_end"].get<int>(), 2000);
  EXPECT_EQ(udp["replies"], udp["used"]);
  EXPECT_EQ(a["live"]["link"]["samples_sent"], udp["used"]);
  RecordProperty("stale_ticks", a["live"]["link"]["stale_ticks"].dump());
  RecordProperty("misses", a["live"]["realtime"]["misses"].dump());
  RecordProperty("worst_late_ms", a["live"]["realtime"]["worst_late_ms"].dump());
  RecordProperty("live_verdict", a["verdict"].get<std::string>());

  // The offline replay the summary names: the same verdict, the same robot, bit for bit.
  std::vector<std::string> replay = a["live"]["replay"];
  ASSERT_GE(replay.size(), 5u);
  EXPECT_EQ(replay[4], live_dir + "/trace.csv");
  const int replay_code = Shell(Q(dlmsim::testing::Binary()) + " run " + Q(replay[2]) + " --pilot " + Q(replay[4]) +
                                " --quiet --out " + Q(replay_dir));
  EXPECT_EQ(replay_code, live_code);
  const Json b = Json::parse(Slurp(replay_dir + "/summary.json"));
  EXPECT_EQ(b["verdict"], a["verdict"]);
  ASSERT_EQ(b["criteria"].size(), a["criteria"].size());
  for (std::size_t i = 0; i < a["criteria"].size(); ++i) {
    EXPECT_EQ(b["criteria"][i]["pass"], a["criteria"][i]["pass"]) << a["criteria"][i]["name"];
    EXPECT_EQ(b["criteria"][i]["value"], a["criteria"][i]["value"]) << a["criteria"][i]["name"];
  }
  const auto la = Csv(live_dir + "/log.csv"), lb = Csv(replay_dir + "/log.csv");
  ASSERT_EQ(la.size(), lb.size());
  ASSERT_EQ(la.size(), 2001u);
  for (std::size_t c = 0; c < la[0].size(); ++c) {
    const std::string& name = la[0][c];
    // The operator's HMI columns between ticks are the replay's interpolation; everything the
    // robot side did is identical.
    if (name == "theta_h_rad" || name == "dtheta_h_rad_s" || name == "phi_h_rad" || name == "mz_h_nm") continue;
    for (std::size_t r = 1; r < la.size(); ++r) ASSERT_EQ(la[r][c], lb[r][c]) << name << " row " << r;
  }
}

std::string Row(double t, const std::string& theta = "0.05") {
  char head[64];
  std::snprintf(head, sizeof(head), "%.3f", t);
  return std::string(head) + "," + theta + ",0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,0,1";
}

TEST(LiveCliTest, ABarrageOfBadDatagramsIsCountedAndTheRunGoesOn) {
  const dlmsim::testing::ScratchDir dir("live_barrage");
  const std::string out = dir / "run";
  LiveProcess live(dlmsim::testing::SourceDir() +
                   "/scenarios/station_keeping_P.yaml --headless --set duration_s=4 --out " + Q(out));
  ASSERT_GT(live.port(), 0);
  Sender hmi(live.port()), intruder(live.port());
  // A valid stream at 200 Hz for 3 s; between its samples, 1,000 bad ones of five kinds.
  const std::vector<std::string> kinds = {"malformed", "non_finite", "out_of_range", "out_of_order", "foreign_sender"};
  const auto start = std::chrono::steady_clock::now();
  int bad = 0, valid = 0;
  for (int i = 0; i < 600; ++i) {
    const double t = 0.005 * i;
    hmi.Send(Row(t));
    ++valid;
    if (i == 0) std::this_thread::sleep_for(std::chrono::milliseconds(50));  // the first starts the clock
    for (int k = 0; k < 2 && bad < 1000 && i > 0; ++k, ++bad) {
      switch (bad % 5) {
        case 0:
          hmi.Send(bad % 10 == 0 ? "not a sample" : Row(t).substr(0, 20));
          break;
        case 1:
          hmi.Send(Row(t + 0.001, bad % 10 == 1 ? "nan" : "inf"));
          break;
        case 2:
          hmi.Send(Row(t + 0.001, "0.9"));  // beyond the HMI's 0.6 rad
          break;
        case 3:
          hmi.Send(Row(t - 0.002));  // older than the last valid sample
          break;
        case 4:
          intruder.Send(Row(t + 0.001));
          break;
      }
    }
    std::this_thread::sleep_until(start + std::chrono::microseconds(5000 * (i + 1)));
  }
  ASSERT_EQ(bad, 1000);
  const int code = live.Wait();
  ASSERT_TRUE(code == 0 || code == 1) << live.output();
  const Json s = Json::parse(Slurp(out + "/summary.json"));
  const Json& udp = s["live"]["udp"];
  EXPECT_EQ(s["live"]["end"], "duration") << "the run went on to its end";
  EXPECT_DOUBLE_EQ(s["sim_time_s"].get<double>(), 4.0);
  EXPECT_EQ(udp["lost_in_socket"], 0) << "nothing overflowed the socket: all were read";
  EXPECT_EQ(udp["datagrams"], bad + valid);
  for (const std::string& k : kinds) EXPECT_EQ(udp[k], 200) << k;
  EXPECT_EQ(udp["rejected"], 1000);
  EXPECT_EQ(udp["accepted"], valid);
  // The stream stopped at 3 s: the watchdog held the robot for the last second.
  EXPECT_GE(s["live"]["link"]["watchdog_events"].get<int>(), 1);
  EXPECT_GT(s["live"]["link"]["watchdog_hold_s"].get<double>(), 0.5);
}

TEST(LiveCliTest, WithTheViewerWindowASessionRunsToItsEnd) {
  const dlmsim::testing::ScratchDir dir("live_viewer");
  const std::string out = dir / "run";
  const std::string src = dlmsim::testing::SourceDir();
  // xvfb-run's own exit code can be its clean-up's: the session's goes to a file.
  const std::string script = dir.Write("live.sh", Q(dlmsim::testing::Binary()) + " live " + src +
                                                      "/scenarios/dcm_push.yaml --set duration_s=2 --hmi udp:0 --out " +
                                                      Q(out) + "\necho $? > " + Q(dir / "code.txt") + "\n");
  LiveProcess live("xvfb-run -a -n $(($$ % 500 + 100)) -s '-screen 0 1280x1024x24' sh " + Q(script), true);
  ASSERT_GT(live.port(), 0) << live.output();
  Shell("timeout 3 " + src + "/tools/udp_hmi_client " + src + "/pilots/traces/dcm_push.csv --quiet --port " +
        std::to_string(live.port()) + " > /dev/null");
  live.Wait();
  const std::string code = Slurp(dir / "code.txt");
  EXPECT_TRUE(code == "0\n" || code == "1\n") << code << live.output();
  const Json s = Json::parse(Slurp(out + "/summary.json"));
  EXPECT_EQ(s["live"]["end"], "duration");
  EXPECT_GT(s["live"]["udp"]["used"].get<int>(), 100);
}

// The replay of a quit session: `run --until` stops where the session did, and what it ran is
// the full run's beginning.
TEST(LiveCliTest, RunUntilStopsWhereAQuitSessionDid) {
  const dlmsim::testing::ScratchDir dir("run_until");
  const std::string bin = Q(dlmsim::testing::Binary());
  const std::string scen = dlmsim::testing::SourceDir() + "/scenarios/dcm_push.yaml";
  ASSERT_EQ(Shell(bin + " run " + scen + " --quiet --out " + Q(dir / "full")), 0);
  ASSERT_NE(Shell(bin + " run " + scen + " --quiet --until 1.5 --out " + Q(dir / "until")), 3);
  const Json s = Json::parse(Slurp(dir / "until/summary.json"));
  EXPECT_DOUBLE_EQ(s["sim_time_s"].get<double>(), 1.5);
  const auto full = Csv(dir / "full/log.csv"), until = Csv(dir / "until/log.csv");
  ASSERT_EQ(until.size(), 301u);  // header + 1.5 s at 200 Hz
  for (std::size_t r = 0; r < until.size(); ++r) ASSERT_EQ(until[r], full[r]) << "row " << r;
  EXPECT_EQ(Shell(bin + " run " + scen + " --quiet --until 0 --out " + Q(dir / "bad") + " 2>/dev/null"), 2);
}

}  // namespace
}  // namespace dlmsim::live
