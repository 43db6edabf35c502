// End-to-end: `dlmsim render`, `dlmsim run --video/--plots` and `tools/plot` on a 2 s clip of
// the shipped station-keeping scenario. The videos are checked with ffprobe (H.264, size,
// fps, frame count) and by decoding frames to raw RGB with ffmpeg (all through argument
// vectors); the figures by their PNG headers. Every invocation runs under a time guard.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "render/run_renderer.h"
#include "render/subprocess.h"
#include "render/video.h"
#include "scratch_dir.h"
#include "sim/state_log.h"
#include "test_paths.h"

namespace {

namespace fs = std::filesystem;
using dlmsim::render::ChildProcess;
using dlmsim::render::ChildStdio;
using dlmsim::render::UniqueFd;
using ::testing::HasSubstr;

constexpr double kGuardS = 60.0;
constexpr int kExitInput = 2;
constexpr int kExitRuntime = 3;
constexpr int kPlotW = 800, kPlotH = 500;

const std::string kBinary = dlmsim::testing::Binary();
const std::string kScenario = dlmsim::testing::SourceDir() + "/scenarios/station_keeping.yaml";
const std::string kPlot = dlmsim::testing::SourceDir() + "/tools/plot";
const std::vector<std::string> kClip = {"--set", "duration_s=2", "--set", "disturbance.push.t_s=1"};

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

struct Outcome {
  int code = -1;
  std::string out, err;
};

// Runs argv under the guard with stdout/stderr captured.
Outcome Invoke(const std::vector<std::string>& argv, const std::string& scratch) {
  const std::string out_path = scratch + "/.stdout", err_path = scratch + "/.stderr";
  Outcome o;
  {
    UniqueFd out(::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644));
    UniqueFd err(::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644));
    ChildStdio stdio;
    stdio.stdout_fd = out.get();
    stdio.stderr_fd = err.get();
    ChildProcess child(argv, stdio);
    o.code = child.WaitOrKill(kGuardS);
  }
  o.out = ReadAll(out_path);
  o.err = ReadAll(err_path);
  fs::remove(out_path);
  fs::remove(err_path);
  return o;
}

std::vector<std::string> Cat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

int Lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

struct Probe {
  std::string codec, pix_fmt, rate;
  int width = 0, height = 0;
  long frames = -1;
};

Probe FfProbe(const std::string& video, const std::string& scratch) {
  const Outcome o = Invoke({"ffprobe", "-v", "error", "-select_streams", "v:0", "-count_frames", "-show_entries",
                            "stream=codec_name,width,height,r_frame_rate,nb_read_frames,pix_fmt", "-of", "json", video},
                           scratch);
  EXPECT_EQ(o.code, 0) << o.err;
  Probe p;
  const auto j = nlohmann::json::parse(o.out, nullptr, false);
  if (j.is_discarded() || !j.contains("streams") || j["streams"].empty()) return p;
  const auto& s = j["streams"][0];
  p.codec = s.value("codec_name", "");
  p.pix_fmt = s.value("pix_fmt", "");
  p.rate = s.value("r_frame_rate", "");
  p.width = s.value("width", 0);
  p.height = s.value("height", 0);
  p.frames = std::stol(s.value("nb_read_frames", "-1"));
  return p;
}

// All frames of a video as raw rgb24, decoded by ffmpeg.
std::vector<std::string> DecodeFrames(const std::string& video, int w, int h, const std::string& scratch) {
  const std::string raw = scratch + "/frames.rgb";
  const Outcome o = Invoke(
      {"ffmpeg", "-v", "error", "-nostdin", "-y", "-i", video, "-f", "rawvideo", "-pix_fmt", "rgb24", raw}, scratch);
  EXPECT_EQ(o.code, 0) << o.err;
  const std::string bytes = ReadAll(raw);
  fs::remove(raw);
  const std::size_t n = static_cast<std::size_t>(w) * h * 3;
  std::vector<std::string> frames;
  for (std::size_t off = 0; off + n <= bytes.size(); off += n) frames.push_back(bytes.substr(off, n));
  return frames;
}

double Variance(const std::string& f) {
  double sum = 0, sq = 0;
  for (const unsigned char c : f) {
    sum += c;
    sq += static_cast<double>(c) * c;
  }
  const double mean = sum / f.size();
  return sq / f.size() - mean * mean;
}

double MeanAbsDiff(const std::string& a, const std::string& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    d += std::abs(static_cast<int>(static_cast<unsigned char>(a[i])) -
                  static_cast<int>(static_cast<unsigned char>(b[i])));
  return d / a.size();
}

// PNG signature and IHDR: width and height, or {-1, -1} when it is not a PNG.
std::pair<int, int> PngSize(const std::string& path) {
  const std::string b = ReadAll(path);
  static const unsigned char kSig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (b.size() < 33 || std::memcmp(b.data(), kSig, 8) != 0 || b.substr(12, 4) != "IHDR") return {-1, -1};
  auto be32 = [&](std::size_t at) {
    const auto* u = reinterpret_cast<const unsigned char*>(b.data() + at);
    return static_cast<int>((std::uint32_t{u[0]} << 24) | (u[1] << 16) | (u[2] << 8) | u[3]);
  };
  if (be32(8) != 13) return {-1, -1};
  return {be32(16), be32(20)};
}

long ExpectedFrames(const std::string& run_dir, int fps) {
  const dlmsim::sim::StateFile f = dlmsim::sim::ReadStateFile(run_dir + "/states.bin");
  return static_cast<long>(dlmsim::render::VideoFrameCount(f.Frame(0)[0], f.Frame(f.header.frame_count - 1)[0], fps));
}

// One 2 s run shared by the tests that only read it (a suite-level fixture).
class RenderCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scratch_ = new dlmsim::testing::ScratchDir("render_cli");
    dir_ = new std::string(scratch_->path());
    run_ = new std::string(*dir_ + "/run");
    const Outcome o = Invoke(Cat({kBinary, "run", kScenario, "--out", *run_, "--quiet"}, kClip), *dir_);
    ASSERT_TRUE(o.code == 0 || o.code == 1) << o.err;
  }
  static void TearDownTestSuite() {
    delete run_;
    delete dir_;
    delete scratch_;
  }
  static const std::string& dir() { return *dir_; }
  static const std::string& run() { return *run_; }

 private:
  static dlmsim::testing::ScratchDir* scratch_;
  static std::string* dir_;
  static std::string* run_;
};
dlmsim::testing::ScratchDir* RenderCli::scratch_ = nullptr;
std::string* RenderCli::dir_ = nullptr;
std::string* RenderCli::run_ = nullptr;

TEST_F(RenderCli, QualityClipIsH264WithTheRequestedSizeFpsAndFrames) {
  const std::string video = dir() + "/quality.mp4";
  const Outcome o = Invoke({kBinary, "render", run(), "--out", video, "--size", "320x240"}, dir());
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_THAT(o.out, HasSubstr("video: " + video));
  const Probe p = FfProbe(video, dir());
  EXPECT_EQ(p.codec, "h264");
  EXPECT_EQ(p.pix_fmt, "yuv420p");
  EXPECT_EQ(p.width, 320);
  EXPECT_EQ(p.height, 240);
  EXPECT_EQ(p.rate, "30/1");
  EXPECT_EQ(p.frames, ExpectedFrames(run(), 30));

  // The push at t = 1 s moves the robot: the middle frame is a picture and not the first one.
  const auto frames = DecodeFrames(video, 320, 240, dir());
  ASSERT_EQ(static_cast<long>(frames.size()), p.frames);
  const std::string& first = frames.front();
  const std::string& middle = frames[frames.size() / 2];
  EXPECT_GT(Variance(middle), 100.0) << "a uniform frame";
  EXPECT_GT(MeanAbsDiff(middle, first), 0.5) << "the middle frame equals the first";
}

TEST_F(RenderCli, PreviewClipHonoursFpsAndCamera) {
  const std::string video = dir() + "/preview.mp4";
  const Outcome o = Invoke({kBinary, "render", run(), "--out", video, "--size", "256x144", "--fps", "15", "--preset",
                            "preview", "--camera", "overview"},
                           dir());
  ASSERT_EQ(o.code, 0) << o.err;
  const Probe p = FfProbe(video, dir());
  EXPECT_EQ(p.codec, "h264");
  EXPECT_EQ(p.width, 256);
  EXPECT_EQ(p.height, 144);
  EXPECT_EQ(p.rate, "15/1");
  EXPECT_EQ(p.frames, ExpectedFrames(run(), 15));
  const auto frames = DecodeFrames(video, 256, 144, dir());
  ASSERT_FALSE(frames.empty());
  EXPECT_GT(Variance(frames[frames.size() / 2]), 100.0);
}

// A frame larger than the scene's 1280x720 offscreen buffer: the renderer grows the buffer
// on its model copy before mjr_makeContext.
TEST_F(RenderCli, SizeBeyondTheOffscreenBufferWorks) {
  const std::string video = dir() + "/big.mp4";
  const Outcome o = Invoke(
      {kBinary, "render", run(), "--out", video, "--size", "1600x900", "--fps", "2", "--preset", "preview"}, dir());
  ASSERT_EQ(o.code, 0) << o.err;
  const Probe p = FfProbe(video, dir());
  EXPECT_EQ(p.width, 1600);
  EXPECT_EQ(p.height, 900);
  EXPECT_EQ(p.frames, ExpectedFrames(run(), 2));
}

// glReadPixels must honour the exact row size: a width whose RGB rows are not 4-byte
// multiples must not write past the frame (the encoder's buffers are exactly W*H*3).
TEST_F(RenderCli, ReadPixelsStaysInsideTheFrameAtOddRowSizes) {
  const dlmsim::sim::StateFile states = dlmsim::sim::ReadStateFile(run() + "/states.bin");
  dlmsim::render::RenderSettings rs;
  rs.width = 166;  // 498-byte rows
  rs.height = 120;
  rs.preset = dlmsim::render::Preset::kPreview;
  dlmsim::render::RunRenderer r(run() + "/model.xml", dlmsim::render::DefaultModelDir() + "/hmi.xml", states.header,
                                rs);
  const std::size_t n = 166 * 120 * 3;
  std::vector<unsigned char> buf(n + 4096, 0xAB);
  r.Draw(states, states.header.frame_count / 2, 0.0);
  r.ReadPixels(buf.data());
  EXPECT_TRUE(std::all_of(buf.begin() + n, buf.end(), [](unsigned char c) { return c == 0xAB; }));
  EXPECT_GT(Variance(std::string(buf.begin(), buf.begin() + n)), 100.0);
}

TEST_F(RenderCli, BadInputIsExit2WithOneLine) {
  const std::string empty = dir() + "/not-a-run";
  fs::create_directories(empty);
  struct Case {
    std::vector<std::string> args;
    std::string says;
  };
  const std::vector<Case> cases = {
      {{"render", empty, "--out", dir() + "/a.mp4"}, "states.bin"},
      {{"render", dir() + "/no-such-run", "--out", dir() + "/a.mp4"}, "does not exist"},
      {{"render", run(), "--out", dir() + "/a.mp4", "--size", "641x480"}, "--size"},
      {{"render", run(), "--out", dir() + "/a.mp4", "--size", "huge"}, "--size"},
      {{"render", run(), "--out", dir() + "/a.mp4", "--preset", "ultra"}, "--preset"},
      {{"render", run(), "--out", dir() + "/a.mp4", "--camera", "nope"}, "overview"},
      {{"render", run(), "--out", dir() + "/no/such/dir/a.mp4"}, "does not exist"},
      {{"render", run(), "--out", dir() + "/a.mkv"}, ".mp4"},
      {{"render", run(), "--out", dir() + "/a.mp4", "--fps", "1000"}, "--fps"},
      {{"render", run(), "--out", dir() + "/a.mp4", "--from", "-2"}, "--from"},
      {{"render", run(), "--out", dir() + "/a.mp4", "--from", "1.5", "--to", "1"}, "--to"},
      {{"render", run(), "--out", dir() + "/a.mp4", "--from", "30"}, "--from: expected a time within the run's"},
      {{"render", run(), "--out", dir() + "/a.mp4", "--to", "nan"}, "--to"},
      // run --video's options are named as run spells them, before anything is simulated.
      {{"run", kScenario, "--out", dir() + "/v", "--video", dir() + "/a.mp4", "--video-size", "huge"}, "--video-size:"},
      {{"run", kScenario, "--out", dir() + "/v", "--video", dir() + "/a.mp4", "--video-preset", "ultra"},
       "--video-preset:"},
  };
  for (const auto& c : cases) {
    const Outcome o = Invoke(Cat({kBinary}, c.args), dir());
    EXPECT_EQ(o.code, kExitInput) << c.args[1] << " " << c.says << ": " << o.err;
    EXPECT_EQ(Lines(o.err), 1) << o.err;
    EXPECT_THAT(o.err, HasSubstr(c.says));
  }
  EXPECT_FALSE(fs::exists(dir() + "/a.mp4"));
}

// At 640x360 the overlay's chips still hold their labels: white text pixels inside the mode
// chips (top right) and the hand chips (bottom left). mjr_label draws no text that does not fit
// its rectangle, so chips sized from the frame alone lost their labels at small sizes.
TEST_F(RenderCli, OverlayLabelsStayLegibleAt640x360) {
  const std::string video = dir() + "/small.mp4";
  const Outcome o = Invoke({kBinary, "render", run(), "--out", video, "--size", "640x360", "--fps", "1"}, dir());
  ASSERT_EQ(o.code, 0) << o.err;
  const auto frames = DecodeFrames(video, 640, 360, dir());
  ASSERT_FALSE(frames.empty());
  const std::string& f = frames.front();
  const auto white_in = [&](int x0, int x1, int y0, int y1) {  // y from the top
    int n = 0;
    for (int y = y0; y < y1; ++y) {
      for (int x = x0; x < x1; ++x) {
        const auto* p = reinterpret_cast<const unsigned char*>(f.data()) + 3 * (y * 640 + x);
        if (p[0] > 200 && p[1] > 200 && p[2] > 200) ++n;
      }
    }
    return n;
  };
  EXPECT_GT(white_in(440, 640, 0, 36), 60) << "mode chips without their labels";
  EXPECT_GT(white_in(0, 140, 330, 360), 30) << "hand chips without their labels";
}

// A clip of a run: the frames of [from, to] only, the first one the state logged at `from`.
TEST_F(RenderCli, FromAndToRenderAClipOfTheRun) {
  const std::string video = dir() + "/clip.mp4";
  const Outcome o = Invoke(
      {kBinary, "render", run(), "--out", video, "--size", "64x48", "--fps", "10", "--from", "0.5", "--to", "1.5"},
      dir());
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(FfProbe(video, dir()).frames, 11);  // 0.5, 0.6, ..., 1.5 s
  const dlmsim::sim::StateFile f = dlmsim::sim::ReadStateFile(run() + "/states.bin");
  const std::vector<std::size_t> clip = dlmsim::render::VideoFrameStates(f, 10, 0.5, 1.5);
  ASSERT_EQ(clip.size(), 11u);
  EXPECT_NEAR(f.Frame(clip.front())[0], 0.5, 0.5 / f.header.rate_hz + 1e-9);
  EXPECT_NEAR(f.Frame(clip.back())[0], 1.5, 1.0 / f.header.rate_hz + 1e-9);
  // Only --to: from the run's start.
  EXPECT_EQ(dlmsim::render::VideoFrameStates(f, 10, -1.0, 1.0).size(), 11u);
}

// SIGTERM (as SIGINT) mid-render stops it at the next frame: exit 3, one line, no video, no
// temp file. (A background job of sh -c starts with SIGINT ignored, hence SIGTERM here.)
// A render killed outright (SIGKILL) leaves its temp file; the next render there removes it.
TEST_F(RenderCli, AnInterruptedRenderLeavesNoFileAndAKilledOnesLeftoverIsReplaced) {
  const std::string video = dir() + "/interrupted.mp4";
  const std::string script = "'" + kBinary + "' render '" + run() + "' --out '" + video + "' --fps 240 & pid=$!; " +
                             "for i in $(seq 200); do ls '" + video +
                             "'.*.tmp >/dev/null 2>&1 && break; sleep 0.02; done; " + "kill -TERM $pid; wait $pid";
  const Outcome o = Invoke({"/bin/sh", "-c", script}, dir());
  EXPECT_EQ(o.code, kExitRuntime) << o.err;
  EXPECT_EQ(Lines(o.err), 1) << o.err;
  EXPECT_THAT(o.err, HasSubstr("interrupted"));
  for (const auto& e : fs::directory_iterator(dir())) {
    EXPECT_THAT(e.path().filename().string(), ::testing::Not(HasSubstr("interrupted.mp4"))) << "left " << e.path();
  }
  // The leftover of a render whose process is gone (no pid is that large) is removed; that of
  // a live process (this one) is not.
  const std::string dead = video + ".999999999.tmp";
  const std::string live = video + "." + std::to_string(::getpid()) + ".tmp";
  std::ofstream(dead) << "partial";
  std::ofstream(live) << "partial";
  const Outcome again = Invoke({kBinary, "render", run(), "--out", video, "--size", "64x48", "--fps", "5"}, dir());
  ASSERT_EQ(again.code, 0) << again.err;
  EXPECT_TRUE(fs::exists(video));
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(live));
  fs::remove(live);
}

TEST_F(RenderCli, MissingOrFailingEncoderIsExit3AndLeavesNoFile) {
  const std::string bin = dir() + "/fakebin";
  fs::create_directories(bin);
  const std::string video = dir() + "/enc.mp4";
  // No ffmpeg on PATH at all.
  Outcome o =
      Invoke({"/usr/bin/env", "PATH=" + bin, kBinary, "render", run(), "--out", video, "--size", "64x48"}, dir());
  EXPECT_EQ(o.code, kExitRuntime) << o.err;
  EXPECT_EQ(Lines(o.err), 1) << o.err;
  EXPECT_THAT(o.err, HasSubstr("ffmpeg"));
  // An ffmpeg that dies at once, before reading a frame.
  const std::string fake = bin + "/ffmpeg";
  std::ofstream(fake) << "#!/bin/sh\necho 'fake ffmpeg: no encoder here' >&2\nexit 1\n";
  ::chmod(fake.c_str(), 0755);
  o = Invoke({"/usr/bin/env", "PATH=" + bin, kBinary, "render", run(), "--out", video, "--size", "640x480"}, dir());
  EXPECT_EQ(o.code, kExitRuntime) << o.err;
  EXPECT_EQ(Lines(o.err), 1) << o.err;
  EXPECT_THAT(o.err, HasSubstr("fake ffmpeg: no encoder here"));
  for (const auto& e : fs::directory_iterator(dir())) {
    EXPECT_THAT(e.path().filename().string(), ::testing::Not(HasSubstr("enc.mp4"))) << "left " << e.path();
  }
}

TEST_F(RenderCli, PlotPicksUpHandColumnsAndBatches) {
  // A log with the hand columns a later issue will add.
  const std::string hands = dir() + "/hands-run";
  fs::create_directories(hands);
  {
    std::ofstream f(hands + "/log.csv");
    f << "t,robot_x_m,robot_y_m,u_s,u_y,u_a,hand_l_x_m,hand_l_y_m,hand_r_x_m,hand_r_y_m,force_l_n,force_r_n,"
         "contact_l,contact_r,spring_l_n,spring_r_n,haptic_force_n\n";
    for (int i = 0; i < 50; ++i) {
      const double t = 0.02 * i;
      f << t << "," << t << ",0," << (i > 25) << ",0," << (i > 10) << ",0.3,0.1,0.3,-0.1," << 10 * t << "," << 5 * t
        << "," << (i % 7 < 4) << "," << (i % 5 < 2) << "," << t << "," << -t << "," << 2 * t << "\n";
    }
  }
  Outcome o = Invoke({"/usr/bin/python3", kPlot, hands}, dir());
  ASSERT_EQ(o.code, 0) << o.err;
  for (const char* name : {"odometry.png", "hands.png", "contact.png", "carry.png"}) {
    EXPECT_EQ(PngSize(hands + "/plots/" + name), std::make_pair(kPlotW, kPlotH)) << name;
  }
  // A batch directory in the format `dlmsim batch` writes.
  const std::string batch = dir() + "/batch";
  fs::create_directories(batch);
  std::ofstream(batch + "/batch.json") << R"({"batch": "demo", "runs": [
    {"scenario": "a", "group": {"scenario": "a"}, "verdict": "pass", "metrics": {"drift_m": 0.01}},
    {"scenario": "a", "group": {"scenario": "a"}, "verdict": "fail", "metrics": {"drift_m": 0.05}},
    {"scenario": "b", "group": {"scenario": "b"}, "verdict": "pass", "metrics": {"drift_m": 0.02}}]})";
  o = Invoke({"/usr/bin/python3", kPlot, batch}, dir());
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(PngSize(batch + "/plots/success.png"), std::make_pair(kPlotW, kPlotH));
  EXPECT_EQ(PngSize(batch + "/plots/metrics.png"), std::make_pair(kPlotW, kPlotH));
  // Not a run directory: exit 2 and one line.
  o = Invoke({"/usr/bin/python3", kPlot, dir() + "/fakebin-none"}, dir());
  EXPECT_EQ(o.code, kExitInput);
  EXPECT_EQ(Lines(o.err), 1) << o.err;
}

// Rendering reads the finished run directory only: the run's outputs are byte-identical with
// and without --video, and `run --video --plots` delivers the video and the figures.
TEST(RunVideo, LogIsByteIdenticalWithAndWithoutVideo) {
  const dlmsim::testing::ScratchDir scratch("render_run");
  const std::string& dir = scratch.path();
  const Outcome plain = Invoke(Cat({kBinary, "run", kScenario, "--out", dir + "/plain", "--quiet"}, kClip), dir);
  ASSERT_TRUE(plain.code == 0 || plain.code == 1) << plain.err;
  const std::string video = dir + "/run.mp4";
  const Outcome with = Invoke(Cat({kBinary, "run", kScenario, "--out", dir + "/video", "--video", video, "--video-size",
                                   "160x120", "--video-preset", "preview", "--plots"},
                                  kClip),
                              dir);
  EXPECT_EQ(with.code, plain.code) << with.err;
  EXPECT_THAT(with.out, HasSubstr("video: " + video));
  const std::string a = ReadAll(dir + "/plain/log.csv"), b = ReadAll(dir + "/video/log.csv");
  ASSERT_FALSE(a.empty());
  EXPECT_TRUE(a == b) << "log.csv differs with --video";
  EXPECT_TRUE(ReadAll(dir + "/plain/states.bin") == ReadAll(dir + "/video/states.bin"));
  const Probe p = FfProbe(video, dir);
  EXPECT_EQ(p.codec, "h264");
  EXPECT_EQ(p.width, 160);
  EXPECT_EQ(p.frames, ExpectedFrames(dir + "/video", 30));
  // --plots ran tools/plot on the run: the figures whose columns exist (the log has the
  // hands and their contact state), the carry figure skipped and noted.
  for (const char* name : {"odometry.png", "sagittal.png", "yaw.png", "haptic.png", "hands.png", "contact.png"}) {
    EXPECT_EQ(PngSize(dir + "/video/plots/" + name), std::make_pair(kPlotW, kPlotH)) << name;
  }
  EXPECT_THAT(with.out, HasSubstr("wrote 6 figures"));

  // A bad --video path is rejected before the simulation runs (no run directory content).
  const Outcome bad =
      Invoke(Cat({kBinary, "run", kScenario, "--out", dir + "/bad", "--video", dir + "/nope/x.mp4"}, kClip), dir);
  EXPECT_EQ(bad.code, kExitInput) << bad.err;
  EXPECT_EQ(Lines(bad.err), 1) << bad.err;
  EXPECT_FALSE(fs::exists(dir + "/bad/log.csv"));
}

}  // namespace
