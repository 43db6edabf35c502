#include "render/video.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/build_info.h"
#include "core/error.h"
#include "core/output.h"
#include "core/progress_line.h"
#include "render/subprocess.h"
#include "scenario/scenario.h"
#include "sim/state_log.h"

namespace dlmsim::render {
namespace {

constexpr int kMinSide = 16;
constexpr int kMaxSide = 4096;
constexpr int kMaxFps = 240;
constexpr char kPython[] = "/usr/bin/python3";  // Debian's, with python3-matplotlib

bool ParseSide(const std::string& s, int* out) {
  if (s.empty() || s.size() > 5 || !std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); }))
    return false;
  *out = std::stoi(s);
  return true;
}

}  // namespace

std::string DefaultModelDir() { return ThisBuild().model_dir; }

std::string DescribeVideo(const VideoOptions& o, const VideoStats& s) {
  char line[512];
  std::snprintf(line, sizeof(line), "video: %s (%lld frames, %dx%d at %d fps, %s, %s camera; %.1f s, %.1f fps)",
                o.out_path.c_str(), static_cast<long long>(s.frames), s.width, s.height, s.fps, o.preset.c_str(),
                o.camera.c_str(), s.wall_s, s.wall_s > 0 ? s.frames / s.wall_s : 0.0);
  return line;
}

std::string DefaultRunDir(const std::string& scenario_path, const std::vector<std::string>& overrides) {
  const scenario::Scenario s = scenario::LoadScenario(scenario_path, overrides);
  return ThisBuild().source_dir + "/results/" + scenario::ScenarioName(s) + "-" + UtcStamp();
}

void ParseSize(const std::string& text, int* width, int* height, const std::string& option) {
  const std::size_t x = text.find_first_of("xX");
  int w = 0, h = 0;
  if (x == std::string::npos || !ParseSide(text.substr(0, x), &w) || !ParseSide(text.substr(x + 1), &h) ||
      w < kMinSide || h < kMinSide || w > kMaxSide || h > kMaxSide || w % 2 || h % 2) {
    throw InputError(option + ": expected WxH with even W and H in [" + std::to_string(kMinSide) + ", " +
                     std::to_string(kMaxSide) + "], got " + Quoted(text));
  }
  *width = w;
  *height = h;
}

Preset ParsePreset(const std::string& text, const std::string& option) {
  if (text == "quality") return Preset::kQuality;
  if (text == "preview") return Preset::kPreview;
  throw InputError(option + ": expected quality or preview, got " + Quoted(text));
}

void CheckVideoOptions(const VideoOptions& o) {
  int w = 0, h = 0;
  if (!o.size.empty()) ParseSize(o.size, &w, &h, o.option_prefix + "size");
  ParsePreset(o.preset, o.option_prefix + "preset");
  if (o.from_s != -1.0 && !(std::isfinite(o.from_s) && o.from_s >= 0.0)) {
    throw InputError("--from: expected a simulated time in seconds >= 0, got " + std::to_string(o.from_s));
  }
  if (o.to_s != -1.0 && !(std::isfinite(o.to_s) && o.to_s > 0.0 && o.to_s > o.from_s)) {
    throw InputError("--to: expected a simulated time in seconds after --from (or after 0), got " +
                     std::to_string(o.to_s));
  }
  if (o.fps < 0 || o.fps > kMaxFps) {
    throw InputError("--fps: expected an integer in [1, " + std::to_string(kMaxFps) + "], got " +
                     std::to_string(o.fps));
  }
  namespace fs = std::filesystem;
  const fs::path out(o.out_path);
  std::string ext = out.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (o.out_path.empty() || ext != ".mp4") {
    throw InputError(o.out_path + ": expected a video file name ending in .mp4");
  }
  std::error_code ec;
  if (fs::is_directory(out, ec)) throw InputError(o.out_path + ": is a directory, expected FILE.mp4");
  const fs::path dir = out.has_parent_path() ? out.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec)) throw InputError(o.out_path + ": directory " + dir.string() + " does not exist");
  // Probe by creating the temp file: access(W_OK) says yes to root on a read-only mount.
  const std::string probe = TempVideoPath(o.out_path);
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0 && errno != EEXIST) {
    throw InputError(o.out_path + ": cannot write the video (" + std::strerror(errno) + ")");
  }
  if (fd >= 0) {
    ::close(fd);
    ::unlink(probe.c_str());
  }
}

std::int64_t VideoFrameCount(double t0_s, double t_last_s, int fps) {
  if (!(t_last_s >= t0_s) || fps <= 0) return 1;
  return static_cast<std::int64_t>(std::floor((t_last_s - t0_s) * fps + 1e-6)) + 1;
}

std::vector<std::size_t> VideoFrameStates(const sim::StateFile& states, int fps, double from_s, double to_s) {
  const std::size_t n = states.header.frame_count;
  std::vector<std::size_t> out;
  if (n == 0) return out;
  const double first = states.Frame(0)[0];
  const double last = states.Frame(n - 1)[0];
  const double t0 = from_s >= 0.0 ? std::clamp(from_s, first, last) : first;
  const double t_end = to_s >= 0.0 ? std::clamp(to_s, t0, last) : last;
  const std::int64_t frames = VideoFrameCount(t0, t_end, fps);
  out.reserve(static_cast<std::size_t>(frames));
  std::size_t j = 0;
  for (std::int64_t k = 0; k < frames; ++k) {
    const double t = t0 + static_cast<double>(k) / fps;
    while (j + 1 < n && states.Frame(j + 1)[0] <= t + 1e-9) ++j;
    out.push_back(j);
  }
  return out;
}

std::int64_t RenderFrames(RunRenderer* renderer, const sim::StateFile& states, int fps, FfmpegEncoder* encoder,
                          ProgressLine* progress, const FrameRange& range) {
  const std::vector<std::size_t> schedule = VideoFrameStates(states, fps, range.from_s, range.to_s);
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < schedule.size(); ++k) {
    if (range.stop_signal && range.stop_signal->load() != 0) {
      // The encoder's destructor, on the way out, stops ffmpeg and removes the partial file.
      throw RuntimeError("render interrupted by signal " + std::to_string(range.stop_signal->load()) + " at frame " +
                         std::to_string(k) + " of " + std::to_string(schedule.size()) + "; no video written");
    }
    if (progress && progress->active() && k % 10 == 0) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      char line[160];
      std::snprintf(line, sizeof(line), "rendering frame %zu / %zu  %.1f fps  ETA %s", k, schedule.size(),
                    s > 0.0 ? k / s : 0.0, k > 0 ? ClockText(s / k * (schedule.size() - k)).c_str() : "--:--");
      progress->Show(line);
    }
    renderer->Draw(states, schedule[k], k == 0 ? 0.0 : 1.0 / fps);
    unsigned char* frame = encoder->AcquireFrame();
    renderer->ReadPixels(frame);  // straight into the buffer the pipe writer sends
    encoder->SubmitFrame(frame);
  }
  return static_cast<std::int64_t>(schedule.size());
}

VideoStats RenderVideo(const VideoOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  CheckVideoOptions(o);
  RenderSettings rs;
  if (!o.size.empty()) ParseSize(o.size, &rs.width, &rs.height, o.option_prefix + "size");
  rs.preset = ParsePreset(o.preset, o.option_prefix + "preset");
  rs.camera = o.camera.empty() ? kFollowCamera : o.camera;

  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(o.run_dir, ec)) throw InputError(o.run_dir + ": run directory does not exist");
  const std::string states_path = o.run_dir + "/states.bin";
  const std::string model_path = o.run_dir + "/model.xml";
  if (!fs::exists(states_path, ec)) {
    throw InputError(states_path + ": no logged states (is " + o.run_dir + " a dlmsim run directory?)");
  }
  if (!fs::exists(model_path, ec)) throw InputError(model_path + ": no compiled model of the run");
  const sim::StateFile states = sim::ReadStateFile(states_path);
  const std::size_t n = states.header.frame_count;
  if (n == 0) throw InputError(states_path + ": holds no frames");
  const double first_s = states.Frame(0)[0], last_s = states.Frame(n - 1)[0];
  const auto span = [&] {
    char text[96];
    std::snprintf(text, sizeof(text), "the run's logged span [%.3f, %.3f] s", first_s, last_s);
    return std::string(text);
  };
  if (o.from_s >= 0.0 && o.from_s > last_s) {
    throw InputError("--from: expected a time within " + span() + ", got " + std::to_string(o.from_s));
  }
  if (o.to_s >= 0.0 && o.to_s < first_s) {
    throw InputError("--to: expected a time within " + span() + ", got " + std::to_string(o.to_s));
  }

  const std::string model_dir = o.model_dir.empty() ? DefaultModelDir() : o.model_dir;
  plant::ModelPtr model = plant::LoadModel(model_path);
  CheckCamera(model.get(), rs.camera, model_path, o.option_prefix + "camera");

  EncoderSettings es;
  es.width = rs.width > 0 ? rs.width : model->vis.global.offwidth;
  es.height = rs.height > 0 ? rs.height : model->vis.global.offheight;
  if (es.width % 2 || es.height % 2 || es.width < 16 || es.height < 16) {
    throw InputError(model_path + ": offscreen size " + std::to_string(es.width) + "x" + std::to_string(es.height) +
                     " is not an even size of at least 16x16; pass " + o.option_prefix + "size");
  }
  rs.width = es.width;
  rs.height = es.height;
  es.fps = o.fps > 0 ? o.fps : std::max(1, static_cast<int>(std::lround(states.header.rate_hz)));
  es.preset = rs.preset;
  es.out_path = o.out_path;
  es.program = o.ffmpeg;
  // ffmpeg first: its start-up (loading its libraries) overlaps our GL and model set-up.
  FfmpegEncoder encoder(es);
  RunRenderer renderer(std::move(model), model_path, model_dir + "/hmi.xml", states.header, rs);
  ProgressLine progress(stdout);
  const std::int64_t frames =
      RenderFrames(&renderer, states, es.fps, &encoder, &progress, {o.from_s, o.to_s, o.stop_signal});
  progress.Clear();
  encoder.Finish();

  VideoStats st;
  st.frames = frames;
  st.width = es.width;
  st.height = es.height;
  st.fps = es.fps;
  st.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return st;
}

void RunPlots(const std::string& run_dir) {
  const std::string script = ThisBuild().source_dir + "/tools/plot";
  const int status = RunToCompletion({kPython, script, run_dir});
  if (status != 0) {
    throw RuntimeError("tools/plot failed on " + run_dir + " (exit status " + std::to_string(status) + ")");
  }
}

}  // namespace dlmsim::render
