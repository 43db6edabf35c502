// H.264 MP4 through Debian's ffmpeg: raw RGB frames go down a pipe to an ffmpeg child
// (libx264, yuv420p, +faststart) that runs in its own process, so encoding overlaps the
// rendering of the next frame. A writer thread owns the pipe; the render loop hands it
// the very buffer glReadPixels filled (no frame is copied), and rows are flipped by
// ffmpeg's vflip filter. The file appears under its name only when ffmpeg succeeded.
#ifndef DLMSIM_RENDER_FFMPEG_ENCODER_H_
#define DLMSIM_RENDER_FFMPEG_ENCODER_H_

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "render/subprocess.h"

namespace dlmsim::render {

enum class Preset { kQuality, kPreview };

struct EncoderSettings {
  int width = 640;
  int height = 480;
  int fps = 30;
  Preset preset = Preset::kQuality;
  std::string out_path;            // final name; the encoder writes a temp sibling first
  std::string program = "ffmpeg";  // searched on PATH
  int buffers = 3;                 // frames in flight between renderer and pipe
};

// The temp sibling a video is written to before it is renamed into place.
std::string TempVideoPath(const std::string& out_path);
// Removes the temp files of renders to `out_path` whose process is gone (one killed with
// SIGKILL had no chance to): OUT.<pid>.tmp with no process <pid>. Returns how many.
int RemoveStaleTempVideos(const std::string& out_path);

// ffmpeg's argument vector for the settings, writing to `target` (exposed for tests).
std::vector<std::string> FfmpegArgs(const EncoderSettings& s, const std::string& target);

class FfmpegEncoder {
 public:
  // Creates the temp output (InputError when the path is not writable) and starts ffmpeg
  // (RuntimeError when it cannot be started, e.g. not installed).
  explicit FfmpegEncoder(const EncoderSettings& s);
  // Without Finish(): kills ffmpeg, reaps it and removes the temp file.
  ~FfmpegEncoder();
  FfmpegEncoder(const FfmpegEncoder&) = delete;
  FfmpegEncoder& operator=(const FfmpegEncoder&) = delete;

  std::size_t frame_bytes() const { return frame_bytes_; }
  // A free buffer of frame_bytes() for one RGB frame, bottom row first (as glReadPixels
  // writes it). Blocks while every buffer is queued. Throws RuntimeError (with ffmpeg's
  // message) once ffmpeg has stopped reading.
  unsigned char* AcquireFrame();
  // Queues a buffer from AcquireFrame() for the pipe.
  void SubmitFrame(unsigned char* frame);
  // Flushes the queue, closes the pipe, waits for ffmpeg and renames the file into place.
  // Throws RuntimeError with ffmpeg's last error line when it failed.
  void Finish();
  std::int64_t frames_written() const;

 private:
  void WriterLoop();
  std::string FailureMessage(const std::string& what);

  EncoderSettings settings_;
  std::string temp_path_;
  std::size_t frame_bytes_ = 0;
  std::vector<std::vector<unsigned char>> pool_;
  UniqueFd pipe_;       // write end
  UniqueFd stderr_fd_;  // ffmpeg's stderr (a memfd), read after it exits
  std::unique_ptr<ChildProcess> child_;

  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::deque<unsigned char*> free_, queued_;
  bool closing_ = false;
  bool failed_ = false;
  int write_errno_ = 0;
  std::int64_t written_ = 0;
  std::thread writer_;
  bool finished_ = false;
};

}  // namespace dlmsim::render

#endif  // DLMSIM_RENDER_FFMPEG_ENCODER_H_
