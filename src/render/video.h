// `dlmsim render` and `dlmsim run --video/--plots`: a finished run's logged states
// (RUN_DIR/states.bin) replayed on its compiled model (RUN_DIR/model.xml) into an H.264
// MP4, and the run's figures through tools/plot. Reads the run directory only, so
// rendering can never change a run's results.
#ifndef DLMSIM_RENDER_VIDEO_H_
#define DLMSIM_RENDER_VIDEO_H_

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "render/ffmpeg_encoder.h"
#include "render/run_renderer.h"
#include "sim/state_log.h"

namespace dlmsim {
class ProgressLine;
}  // namespace dlmsim

namespace dlmsim::render {

struct VideoOptions {
  std::string run_dir;
  std::string out_path;            // FILE.mp4
  std::string camera = "follow";   // follow | a camera of the scene (overview, top)
  std::string size;                // "WxH"; empty: the model's offscreen size (1280x720)
  int fps = 0;                     // 0: the logged state rate, rounded
  std::string preset = "quality";  // quality | preview
  std::string model_dir;           // holds hmi.xml; empty: the build's models/
  std::string ffmpeg = "ffmpeg";   // program, searched on PATH
  double from_s = -1.0;            // the clip's first and last simulated times (-1: the run's)
  double to_s = -1.0;
  // Set by SIGINT/SIGTERM (app::InterruptWatch::flag): the render stops at its next frame,
  // removes its partial file and throws RuntimeError. Null: not watched.
  const std::atomic<int>* stop_signal = nullptr;
  // How the command line spells these options, for errors: "--" (render's --size, --preset,
  // --camera) or "--video-" (run's --video-size, ...).
  std::string option_prefix = "--";
};

struct VideoStats {
  std::int64_t frames = 0;
  int width = 0, height = 0, fps = 0;
  double wall_s = 0.0;
};

// "WxH" with even W, H in [16, 4096] (yuv420p needs even sizes). InputError naming `option`
// otherwise.
void ParseSize(const std::string& text, int* width, int* height, const std::string& option = "--size");
// "quality" | "preview". InputError naming `option` otherwise.
Preset ParsePreset(const std::string& text, const std::string& option = "--preset");
// The checks that need no run: size, preset, fps, the clip's times, and a writable FILE.mp4
// in an existing directory. `dlmsim run --video` calls it before simulating. InputError on
// bad input.
void CheckVideoOptions(const VideoOptions& o);

// Number of video frames for logged states spanning [t0_s, t_last_s] at `fps`.
std::int64_t VideoFrameCount(double t0_s, double t_last_s, int fps);
// The logged state each video frame shows: frame k, the last state at or before t0 + k / fps,
// where t0 is the first logged time, or from_s when given (>= 0); the frames end at the last
// logged time, or at to_s when given.
std::vector<std::size_t> VideoFrameStates(const sim::StateFile& states, int fps, double from_s = -1.0,
                                          double to_s = -1.0);

// The render loop: draws every video frame, reads it into an encoder buffer and queues it
// (the encoder's process encodes while the next frame renders). Returns the frame count.
// `progress`, when given, shows the frames done and the rate on a terminal. The frames are
// those of VideoFrameStates(states, fps, from_s, to_s). RuntimeError when `stop_signal` is set.
struct FrameRange {
  double from_s = -1.0;
  double to_s = -1.0;
  const std::atomic<int>* stop_signal = nullptr;
};
std::int64_t RenderFrames(RunRenderer* renderer, const sim::StateFile& states, int fps, FfmpegEncoder* encoder,
                          ProgressLine* progress = nullptr, const FrameRange& range = {});

// Renders o.run_dir to o.out_path. InputError (exit 2) for bad input, RuntimeError (exit 3)
// when the encoder fails or is missing; the output file exists only on success.
VideoStats RenderVideo(const VideoOptions& o);

// The build's model directory (hmi.xml for the operator inset).
std::string DefaultModelDir();

// One line describing a finished video, for the command line.
std::string DescribeVideo(const VideoOptions& o, const VideoStats& s);

// The run directory `dlmsim run` picks when --out is not given (results/<scenario>-<UTC>/),
// so that `run --video/--plots` knows where the run lands.
std::string DefaultRunDir(const std::string& scenario_path, const std::vector<std::string>& overrides);

// Runs `/usr/bin/python3 tools/plot RUN_DIR` (argv, no shell). RuntimeError when it fails.
void RunPlots(const std::string& run_dir);

}  // namespace dlmsim::render

#endif  // DLMSIM_RENDER_VIDEO_H_
