#include "render/ffmpeg_encoder.h"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/error.h"

namespace dlmsim::render {
namespace {

// Last non-empty line of ffmpeg's stderr, for a one-line error.
std::string LastLine(int fd) {
  if (fd < 0 || ::lseek(fd, 0, SEEK_SET) < 0) return "";
  std::string text;
  char buf[4096];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof(buf));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    text.append(buf, static_cast<std::size_t>(n));
    if (text.size() > (1u << 20)) text.erase(0, text.size() - (1u << 16));
  }
  std::size_t end = text.find_last_not_of(" \r\n\t");
  if (end == std::string::npos) return "";
  const std::size_t begin = text.rfind('\n', end);
  return text.substr(begin == std::string::npos ? 0 : begin + 1,
                     end - (begin == std::string::npos ? 0 : begin + 1) + 1);
}

}  // namespace

std::string TempVideoPath(const std::string& out_path) { return out_path + "." + std::to_string(::getpid()) + ".tmp"; }

int RemoveStaleTempVideos(const std::string& out_path) {
  namespace fs = std::filesystem;
  const fs::path out(out_path);
  const fs::path dir = out.has_parent_path() ? out.parent_path() : fs::path(".");
  const std::string prefix = out.filename().string() + ".";
  const std::string suffix = ".tmp";
  int removed = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.size() <= prefix.size() + suffix.size() || name.compare(0, prefix.size(), prefix) != 0 ||
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
      continue;
    const std::string pid_text = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
    if (pid_text.size() > 9 || pid_text.find_first_not_of("0123456789") != std::string::npos) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(pid_text));
    // kill(pid, 0) fails with ESRCH only when no such process exists (EPERM: it does).
    if (pid <= 0 || pid == ::getpid() || ::kill(pid, 0) == 0 || errno != ESRCH) continue;
    std::error_code rm;
    if (fs::remove(e.path(), rm)) ++removed;
  }
  return removed;
}

std::vector<std::string> FfmpegArgs(const EncoderSettings& s, const std::string& target) {
  const bool quality = s.preset == Preset::kQuality;
  return {s.program,
          "-hide_banner",
          "-nostdin",  // keyboard commands off: stdin carries the frames
          "-loglevel",
          "error",
          "-y",
          "-f",
          "rawvideo",
          "-pixel_format",
          "rgb24",
          "-video_size",
          std::to_string(s.width) + "x" + std::to_string(s.height),
          "-framerate",
          std::to_string(s.fps),
          "-i",
          "pipe:0",
          "-vf",
          "vflip",  // glReadPixels gives the bottom row first
          "-c:v",
          "libx264",
          "-preset",
          quality ? "veryfast" : "ultrafast",
          "-crf",
          quality ? "20" : "26",
          "-pix_fmt",
          "yuv420p",  // what browsers decode
          "-movflags",
          "+faststart",
          "-f",
          "mp4",  // the temp name has no .mp4 extension
          target};
}

FfmpegEncoder::FfmpegEncoder(const EncoderSettings& s)
    : settings_(s),
      temp_path_(TempVideoPath(s.out_path)),
      frame_bytes_(static_cast<std::size_t>(s.width) * static_cast<std::size_t>(s.height) * 3) {
  RemoveStaleTempVideos(s.out_path);
  {
    // Probe the output location before any work: a bad path is bad input, not an encoder failure.
    const int fd = ::open(temp_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw InputError(s.out_path + ": cannot write the video (" + std::strerror(errno) + ")");
    ::close(fd);
  }
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    ::unlink(temp_path_.c_str());
    throw RuntimeError(std::string("cannot create a pipe to ffmpeg: ") + std::strerror(errno));
  }
  UniqueFd read_end(fds[0]);
  pipe_ = UniqueFd(fds[1]);
  // A bigger pipe lets ffmpeg read a whole frame while we render the next (best effort).
  ::fcntl(pipe_.get(), F_SETPIPE_SZ, 1 << 20);
  stderr_fd_ = UniqueFd(::memfd_create("dlmsim-ffmpeg-stderr", MFD_CLOEXEC));

  ChildStdio stdio;
  stdio.stdin_fd = read_end.get();
  stdio.stderr_fd = stderr_fd_.get();
  try {
    child_ = std::make_unique<ChildProcess>(FfmpegArgs(s, temp_path_), stdio);
  } catch (const RuntimeError& e) {
    ::unlink(temp_path_.c_str());
    throw RuntimeError(std::string(e.what()) + "; install the Debian package ffmpeg (tools/setup)");
  }
  read_end.Reset();  // only ffmpeg holds the read end: its exit breaks the pipe

  pool_.resize(static_cast<std::size_t>(std::max(2, s.buffers)));
  for (auto& b : pool_) {
    b.resize(frame_bytes_);
    free_.push_back(b.data());
  }
  writer_ = std::thread([this] { WriterLoop(); });
}

FfmpegEncoder::~FfmpegEncoder() {
  if (finished_) return;
  // Abort: the child goes first, so a writer blocked on a full pipe gets EPIPE and returns.
  if (child_) child_->Kill();
  {
    std::lock_guard<std::mutex> lock(mu_);
    closing_ = true;
    failed_ = true;
  }
  cv_.notify_all();
  if (writer_.joinable()) writer_.join();
  pipe_.Reset();
  child_.reset();  // reaps
  ::unlink(temp_path_.c_str());
}

void FfmpegEncoder::WriterLoop() {
  // A write to a pipe whose reader is gone raises SIGPIPE in this thread; blocked here, the
  // write returns EPIPE instead and the process (and its other threads) are unaffected.
  sigset_t pipe_only;
  sigemptyset(&pipe_only);
  sigaddset(&pipe_only, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_only, nullptr);

  std::unique_lock<std::mutex> lock(mu_);
  for (;;) {
    cv_.wait(lock, [this] { return closing_ || !queued_.empty(); });
    if (queued_.empty()) return;  // closing and drained
    unsigned char* frame = queued_.front();
    queued_.pop_front();
    const bool skip = failed_;
    lock.unlock();
    int err = 0;
    std::size_t done = 0;
    while (!skip && done < frame_bytes_) {
      const ssize_t n = ::write(pipe_.get(), frame + done, frame_bytes_ - done);
      if (n < 0) {
        if (errno == EINTR) continue;
        err = errno;
        break;
      }
      done += static_cast<std::size_t>(n);
    }
    lock.lock();
    if (err != 0 && !failed_) {
      failed_ = true;
      write_errno_ = err;
    }
    if (!skip && err == 0) ++written_;
    free_.push_back(frame);
    cv_.notify_all();
  }
}

std::string FfmpegEncoder::FailureMessage(const std::string& what) {
  // ffmpeg has closed its input, so it is exiting: reap it (bounded) and quote its error.
  int status = -1;
  if (child_) status = child_->WaitOrKill(5.0);
  std::string line = LastLine(stderr_fd_.get());
  std::string msg = "ffmpeg " + what;
  if (status >= 0) msg += " (exit status " + std::to_string(status) + ")";
  if (!line.empty()) msg += ": " + line;
  return msg;
}

unsigned char* FfmpegEncoder::AcquireFrame() {
  std::unique_lock<std::mutex> lock(mu_);
  cv_.wait(lock, [this] { return failed_ || !free_.empty(); });
  if (failed_) {
    const int err = write_errno_;
    lock.unlock();
    throw RuntimeError(FailureMessage(std::string("stopped reading frames") +
                                      (err ? std::string(" [") + std::strerror(err) + "]" : "")));
  }
  unsigned char* f = free_.front();
  free_.pop_front();
  return f;
}

void FfmpegEncoder::SubmitFrame(unsigned char* frame) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    queued_.push_back(frame);
  }
  cv_.notify_all();
}

void FfmpegEncoder::Finish() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    closing_ = true;
  }
  cv_.notify_all();
  writer_.join();
  pipe_.Reset();  // EOF: ffmpeg flushes and writes the moov atom
  const int status = child_->Wait();
  const bool write_failed = failed_;
  if (status != 0 || write_failed) {
    finished_ = true;
    const std::string line = LastLine(stderr_fd_.get());
    ::unlink(temp_path_.c_str());
    std::string msg = "ffmpeg failed to encode " + settings_.out_path + " (exit status " + std::to_string(status) + ")";
    if (!line.empty()) msg += ": " + line;
    throw RuntimeError(msg);
  }
  if (std::rename(temp_path_.c_str(), settings_.out_path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    finished_ = true;
    ::unlink(temp_path_.c_str());
    throw InputError(settings_.out_path + ": cannot rename the video into place (" + why + ")");
  }
  finished_ = true;
}

std::int64_t FfmpegEncoder::frames_written() const {
  std::lock_guard<std::mutex> lock(mu_);
  return written_;
}

}  // namespace dlmsim::render
