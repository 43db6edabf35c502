// Option parsing, the frame schedule, the ffmpeg argument vector and the encoder's failure
// paths (missing program, an encoder that dies, an unwritable path) — each must end in an
// error naming the cause, with no hang, no child left behind and no output file.
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "render/ffmpeg_encoder.h"
#include "render/subprocess.h"
#include "render/video.h"
#include "scratch_dir.h"
#include "sim/state_log.h"

namespace dlmsim::render {
namespace {

namespace fs = std::filesystem;
using ::testing::Contains;
using ::testing::HasSubstr;

// An executable fixture script standing in for ffmpeg.
std::string WriteScript(const std::string& dir, const std::string& name, const std::string& body) {
  const std::string p = dir + "/" + name;
  std::ofstream(p) << "#!/bin/sh\n" << body << "\n";
  ::chmod(p.c_str(), 0755);
  return p;
}

std::vector<std::string> DirEntries(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(ParseSize, AcceptsEvenSizes) {
  int w = 0, h = 0;
  ParseSize("640x480", &w, &h);
  EXPECT_EQ(w, 640);
  EXPECT_EQ(h, 480);
  ParseSize("1920X1080", &w, &h);
  EXPECT_EQ(w, 1920);
  EXPECT_EQ(h, 1080);
}

TEST(ParseSize, RejectsBadSizes) {
  int w = 0, h = 0;
  for (const char* bad : {"", "640", "640x", "x480", "641x480", "640x481", "0x0", "8x8", "8192x480", "64 0x480",
                          "-640x480", "640x480x2", "abcxdef", "99999999x2"}) {
    try {
      ParseSize(bad, &w, &h);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("--size")) << bad;
    }
  }
}

TEST(ParsePreset, KnowsBoth) {
  EXPECT_EQ(ParsePreset("quality"), Preset::kQuality);
  EXPECT_EQ(ParsePreset("preview"), Preset::kPreview);
  EXPECT_THROW(ParsePreset("fast"), InputError);
}

TEST(VideoFrameCount, CoversTheLoggedSpan) {
  EXPECT_EQ(VideoFrameCount(0.0, 1.98, 30), 60);  // 2 s run logged every 33 ms
  EXPECT_EQ(VideoFrameCount(0.0, 2.0, 30), 61);
  EXPECT_EQ(VideoFrameCount(0.0, 1.98, 15), 30);
  EXPECT_EQ(VideoFrameCount(0.0, 0.0, 30), 1);
}

TEST(VideoFrameStates, PicksTheLastStateAtOrBeforeEachFrame) {
  sim::StateFile f;
  f.header.n_overlay = 0;
  f.header.rate_hz = 1.0 / 0.033;
  for (int i = 0; i < 61; ++i) f.frames.push_back(0.033 * i);  // time only: FrameDoubles() == 1
  f.header.frame_count = 61;
  const auto s = VideoFrameStates(f, 30);
  ASSERT_EQ(s.size(), 60u);
  EXPECT_EQ(s[0], 0u);
  for (std::size_t k = 0; k < s.size(); ++k) {
    EXPECT_LE(f.Frame(s[k])[0], k / 30.0 + 1e-9);
    if (s[k] + 1 < 61) {
      EXPECT_GT(f.Frame(s[k] + 1)[0], k / 30.0 + 1e-9);
    }
  }
}

TEST(FfmpegArgs, IsAnArgumentVectorForH264Mp4) {
  EncoderSettings s;
  s.width = 320;
  s.height = 240;
  s.fps = 25;
  const auto a = FfmpegArgs(s, "/tmp/x.tmp");
  EXPECT_EQ(a.front(), "ffmpeg");
  EXPECT_EQ(a.back(), "/tmp/x.tmp");
  auto after = [&](const std::string& flag) {
    const auto it = std::find(a.begin(), a.end(), flag);
    return it == a.end() || it + 1 == a.end() ? std::string() : *(it + 1);
  };
  EXPECT_EQ(after("-c:v"), "libx264");
  EXPECT_EQ(after("-pix_fmt"), "yuv420p");
  EXPECT_EQ(after("-movflags"), "+faststart");
  EXPECT_EQ(after("-vf"), "vflip");
  EXPECT_EQ(after("-video_size"), "320x240");
  EXPECT_EQ(after("-framerate"), "25");
  EXPECT_EQ(after("-f"), "rawvideo");
  EXPECT_THAT(a, Contains("mp4"));
}

TEST(CheckVideoOptions, RejectsBadOutputs) {
  const dlmsim::testing::ScratchDir dir("render_unit");
  VideoOptions o;
  o.out_path = dir.path() + "/clip.mp4";
  EXPECT_NO_THROW(CheckVideoOptions(o));
  EXPECT_TRUE(DirEntries(dir.path()).empty()) << "the probe must not leave a file";
  for (const std::string& bad :
       {dir.path() + "/clip.avi", dir.path() + "/no/such/dir/clip.mp4", std::string(""), dir.path() + "/sub.mp4"}) {
    if (bad.ends_with("sub.mp4")) fs::create_directory(bad);
    o.out_path = bad;
    EXPECT_THROW(CheckVideoOptions(o), InputError) << bad;
  }
  o.out_path = dir.path() + "/clip.mp4";
  o.fps = 1000;
  EXPECT_THROW(CheckVideoOptions(o), InputError);
  o.fps = 0;
  o.size = "13x13";
  EXPECT_THROW(CheckVideoOptions(o), InputError);
}

EncoderSettings SmallSettings(const std::string& out) {
  EncoderSettings s;
  s.width = 64;
  s.height = 48;
  s.fps = 10;
  s.preset = Preset::kPreview;
  s.out_path = out;
  return s;
}

void FeedFrames(FfmpegEncoder* enc, int n) {
  for (int k = 0; k < n; ++k) {
    unsigned char* f = enc->AcquireFrame();
    for (std::size_t i = 0; i < enc->frame_bytes(); ++i) f[i] = static_cast<unsigned char>(i * 7 + k * 13);
    enc->SubmitFrame(f);
  }
}

TEST(FfmpegEncoder, WritesTheFileOnlyWhenDone) {
  const dlmsim::testing::ScratchDir dir("render_unit");
  const std::string out = dir.path() + "/ok.mp4";
  FfmpegEncoder enc(SmallSettings(out));
  FeedFrames(&enc, 12);
  EXPECT_FALSE(fs::exists(out)) << "the final name appears only after ffmpeg succeeded";
  enc.Finish();
  EXPECT_EQ(enc.frames_written(), 12);
  EXPECT_GT(fs::file_size(out), 100u);
  EXPECT_EQ(DirEntries(dir.path()), std::vector<std::string>{"ok.mp4"});
}

TEST(FfmpegEncoder, AbandonedEncoderLeavesNothing) {
  const dlmsim::testing::ScratchDir dir("render_unit");
  {
    FfmpegEncoder enc(SmallSettings(dir.path() + "/abandoned.mp4"));
    FeedFrames(&enc, 3);
  }  // destructor: kill, reap, remove the temp file
  EXPECT_TRUE(DirEntries(dir.path()).empty());
}

TEST(FfmpegEncoder, MissingProgramIsARuntimeError) {
  const dlmsim::testing::ScratchDir dir("render_unit");
  EncoderSettings s = SmallSettings(dir.path() + "/x.mp4");
  s.program = "dlmsim-no-such-ffmpeg";
  try {
    FfmpegEncoder enc(s);
    ADD_FAILURE() << "started a program that does not exist";
  } catch (const RuntimeError& e) {
    EXPECT_THAT(e.what(), HasSubstr("dlmsim-no-such-ffmpeg"));
    EXPECT_THAT(e.what(), HasSubstr("not found on PATH"));
  }
  EXPECT_TRUE(DirEntries(dir.path()).empty());
}

TEST(FfmpegEncoder, UnwritablePathIsAnInputError) {
  const dlmsim::testing::ScratchDir dir("render_unit");
  EXPECT_THROW(FfmpegEncoder enc(SmallSettings(dir.path() + "/missing/x.mp4")), InputError);
}

// An encoder that dies at once: the writer gets EPIPE (never SIGPIPE), the next frame
// reports ffmpeg's own message, and all of it well within a second.
TEST(FfmpegEncoder, EncoderDeathIsReportedWithoutAHang) {
  const dlmsim::testing::ScratchDir dir("render_unit");
  EncoderSettings s = SmallSettings(dir.path() + "/dead.mp4");
  s.program = WriteScript(dir.path(), "fake-ffmpeg", "echo 'fake encoder: codec exploded' >&2; exit 7");
  s.width = 640;  // frames larger than the pipe buffer, so a write must notice
  s.height = 480;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    FfmpegEncoder enc(s);
    FeedFrames(&enc, 100);
    enc.Finish();
    ADD_FAILURE() << "a dead encoder was not reported";
  } catch (const RuntimeError& e) {
    EXPECT_THAT(e.what(), HasSubstr("fake encoder: codec exploded"));
    EXPECT_THAT(e.what(), HasSubstr("exit status 7"));
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line";
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 10.0);
  const auto left = DirEntries(dir.path());
  EXPECT_EQ(left, std::vector<std::string>{"fake-ffmpeg"});
}

// An encoder that reads everything and then fails: Finish() reports it, no file appears.
TEST(FfmpegEncoder, EncoderFailureAtTheEndRemovesTheTempFile) {
  const dlmsim::testing::ScratchDir dir("render_unit");
  EncoderSettings s = SmallSettings(dir.path() + "/late.mp4");
  s.program = WriteScript(dir.path(), "fake-ffmpeg", "cat >/dev/null; echo 'fake encoder: disk on fire' >&2; exit 1");
  FfmpegEncoder enc(s);
  FeedFrames(&enc, 5);
  try {
    enc.Finish();
    ADD_FAILURE() << "a failing encoder was not reported";
  } catch (const RuntimeError& e) {
    EXPECT_THAT(e.what(), HasSubstr("disk on fire"));
  }
  EXPECT_EQ(DirEntries(dir.path()), std::vector<std::string>{"fake-ffmpeg"});
}

TEST(ChildProcess, ReapsAndReportsStatus) {
  EXPECT_EQ(RunToCompletion({"/bin/true"}), 0);
  EXPECT_EQ(RunToCompletion({"/bin/false"}), 1);
  ChildStdio stdio;
  ChildProcess sleeper({"/bin/sleep", "30"}, stdio);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(sleeper.WaitOrKill(0.1), 128 + SIGKILL);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
  EXPECT_FALSE(sleeper.running());
}

}  // namespace
}  // namespace dlmsim::render
