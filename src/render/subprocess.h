// Child processes for the encoder and the plot script: started with posix_spawnp from an
// argument vector (never through a shell), and always reaped.
#ifndef DLMSIM_RENDER_SUBPROCESS_H_
#define DLMSIM_RENDER_SUBPROCESS_H_

#include <sys/types.h>

#include <string>
#include <vector>

namespace dlmsim::render {

// An owned file descriptor, closed on destruction.
class UniqueFd {
 public:
  UniqueFd() = default;
  explicit UniqueFd(int fd) : fd_(fd) {}
  ~UniqueFd() { Reset(); }
  UniqueFd(UniqueFd&& o) noexcept : fd_(o.Release()) {}
  UniqueFd& operator=(UniqueFd&& o) noexcept;
  UniqueFd(const UniqueFd&) = delete;
  UniqueFd& operator=(const UniqueFd&) = delete;

  int get() const { return fd_; }
  bool valid() const { return fd_ >= 0; }
  int Release();
  void Reset();

 private:
  int fd_ = -1;
};

// Where the child's standard streams go: an fd of ours (dup'ed onto 0/1/2), or, with -1,
// stdin and stdout from /dev/null and stderr inherited.
struct ChildStdio {
  int stdin_fd = -1;
  int stdout_fd = -1;
  int stderr_fd = -1;
  bool inherit_stdout = false;  // stdout_fd == -1: inherit instead of /dev/null
};

// A running child. The destructor kills (SIGKILL) and reaps a child nobody waited for, so
// an exception on our side never leaves a process behind.
class ChildProcess {
 public:
  // argv[0] is searched on PATH when it has no '/'. Throws RuntimeError naming it when it
  // cannot be started (e.g. not installed).
  ChildProcess(const std::vector<std::string>& argv, const ChildStdio& stdio);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Blocks until the child exits. Returns its exit code, or 128 + signal number.
  int Wait();
  // Waits at most `timeout_s`, then kills it; returns the status as Wait() does.
  int WaitOrKill(double timeout_s);
  void Kill();
  bool running() const { return pid_ > 0; }

 private:
  pid_t pid_ = -1;
  int status_ = -1;
};

// Runs a program to completion with inherited stdout/stderr; returns its exit status.
int RunToCompletion(const std::vector<std::string>& argv);

}  // namespace dlmsim::render

#endif  // DLMSIM_RENDER_SUBPROCESS_H_
