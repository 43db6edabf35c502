#include "batch/runner.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/signalfd.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>

#include "batch/progress.h"
#include "core/error.h"
#include "core/output.h"

namespace dlmsim::batch {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr std::size_t kStderrTail = 4096;

struct Active {
  std::size_t slot = 0;
  const RunSpec* spec = nullptr;
  pid_t pid = -1;
  Clock::time_point start;
  std::string tmp;
  bool timed_out = false;
  bool killed = false;  // by an interrupt
};

std::string SignalName(int sig) {
  const char* abbrev = sigabbrev_np(sig);
  return abbrev ? std::string("SIG") + abbrev : "signal " + std::to_string(sig);
}

// The last few KiB of the worker's stderr, starting at a line.
std::string ReadTail(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.size() > kStderrTail) {
    text = text.substr(text.size() - kStderrTail);
    const auto nl = text.find('\n');
    if (nl != std::string::npos) text = text.substr(nl + 1);
  }
  return text;
}

std::string LastLine(const std::string& text) {
  std::size_t end = text.find_last_not_of("\n\r ");
  if (end == std::string::npos) return "";
  const std::size_t begin = text.rfind('\n', end);
  return text.substr(begin == std::string::npos ? 0 : begin + 1,
                     end + 1 - (begin == std::string::npos ? 0 : begin + 1));
}

// Puts a finished run directory at `final` in one rename (swapping out an older one).
void MoveIntoPlace(const std::string& tmp, const std::string& final_dir) {
  if (std::rename(tmp.c_str(), final_dir.c_str()) == 0) return;
  if (errno != ENOTEMPTY && errno != EEXIST && errno != ENOTDIR && errno != EISDIR) {
    throw RuntimeError(final_dir + ": cannot move the run into place (" + std::strerror(errno) + ")");
  }
  if (renameat2(AT_FDCWD, tmp.c_str(), AT_FDCWD, final_dir.c_str(), RENAME_EXCHANGE) != 0) {
    throw RuntimeError(final_dir + ": cannot replace the older run (" + std::strerror(errno) + ")");
  }
  std::error_code ec;
  fs::remove_all(tmp, ec);  // now the older run
}

// One signal, to the worker's group (it leads it: setpgid in both processes). Sending it to
// the pid as well would be a second SIGTERM whenever the worker's handler ran in between, and
// a worker's second signal kills it at once, losing the record its first one keeps.
void KillGroup(const Active& a, int sig = SIGKILL) {
  if (::kill(-a.pid, sig) != 0) ::kill(a.pid, sig);
}

}  // namespace

std::string TempRunDir(const std::string& out_dir, const std::string& id) {
  return out_dir + "/." + id + ".tmp-" + std::to_string(::getpid());
}

void RemoveStaleTempDirs(const std::string& out_dir, const std::vector<const RunSpec*>& runs) {
  std::set<std::string> ids;
  for (const auto* r : runs) ids.insert(r->id);
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(out_dir, ec)) {
    const std::string name = e.path().filename().string();
    const auto at = name.rfind(".tmp-");
    if (name.size() < 2 || name[0] != '.' || at == std::string::npos || at < 1) continue;
    if (ids.count(name.substr(1, at - 1))) fs::remove_all(e.path(), ec);
  }
}

RunnerStats RunWorkers(const std::vector<const RunSpec*>& pending, const RunnerConfig& cfg, Progress* progress,
                       std::vector<RunOutcome>* outcomes) {
  RunnerStats stats;
  outcomes->assign(pending.size(), RunOutcome{});

  // Signals arrive through a signalfd; they stay blocked until the process exits, so an
  // interrupt while the aggregates are written cannot lose them.
  sigset_t mask, old_mask;
  sigemptyset(&mask);
  sigaddset(&mask, SIGCHLD);
  sigaddset(&mask, SIGINT);
  sigaddset(&mask, SIGTERM);
  sigprocmask(SIG_BLOCK, &mask, &old_mask);
  const int sfd = signalfd(-1, &mask, SFD_CLOEXEC | SFD_NONBLOCK);
  if (sfd < 0) throw RuntimeError(std::string("batch: signalfd failed (") + std::strerror(errno) + ")");

  const pid_t parent = ::getpid();
  std::vector<Active> active;
  std::size_t next = 0;
  bool stopping = false, killing = false, hard_killing = false;

  auto fail = [&](std::size_t slot, const std::string& type, const std::string& reason) {
    RunOutcome& o = (*outcomes)[slot];
    o.verdict = "error";
    o.error_type = type;
    o.reason = reason;
    progress->Started(*pending[slot]);
    progress->Finished(*pending[slot], o);
  };

  auto start = [&](std::size_t slot) {
    const RunSpec& r = *pending[slot];
    Active a;
    a.slot = slot;
    a.spec = &r;
    a.tmp = TempRunDir(cfg.out_dir, r.id);
    std::error_code ec;
    fs::remove_all(a.tmp, ec);
    if (::mkdir(a.tmp.c_str(), 0755) != 0) {
      fail(slot, "exit", a.tmp + ": cannot create the run directory (" + std::strerror(errno) + ")");
      return;
    }
    std::vector<std::string> args = {"dlmsim", "run", r.scenario_file, "--out", a.tmp, "--quiet"};
    if (cfg.full_duration) args.push_back("--full-duration");
    for (const auto& o : r.overrides) {
      args.push_back("--set");
      args.push_back(o);
    }
    std::vector<char*> argv;
    for (auto& s : args) argv.push_back(s.data());
    argv.push_back(nullptr);
    const std::string err_path = a.tmp + "/worker.stderr";
    const char* exe = cfg.exe.c_str();
    const char* scenario = r.scenario.c_str();
    const char* id = r.id.c_str();

    a.start = Clock::now();
    const pid_t pid = ::fork();
    if (pid == 0) {
      // Child: only async-signal-safe calls until exec.
      ::setpgid(0, 0);  // its own group: the terminal's Ctrl-C reaches the batch only
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != parent) ::_exit(127);
      sigprocmask(SIG_SETMASK, &old_mask, nullptr);
      // Test-only hooks: make this run's worker crash or hang (never set in normal use).
      const char* crash = ::getenv("DLMSIM_TEST_CRASH_SCENARIO");
      if (crash && (std::strcmp(crash, scenario) == 0 || std::strcmp(crash, id) == 0)) {
        const struct rlimit no_core = {0, 0};
        ::setrlimit(RLIMIT_CORE, &no_core);
        std::abort();
      }
      const char* hang = ::getenv("DLMSIM_TEST_HANG_SCENARIO");
      if (hang && (std::strcmp(hang, scenario) == 0 || std::strcmp(hang, id) == 0)) {
        for (;;) ::pause();
      }
      const int in = ::open("/dev/null", O_RDWR);
      const int err = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (in >= 0) {
        ::dup2(in, STDIN_FILENO);
        ::dup2(in, STDOUT_FILENO);
      }
      if (err >= 0) ::dup2(err, STDERR_FILENO);
      ::execv(exe, argv.data());
      const char msg[] = "dlmsim batch: cannot exec the worker\n";
      [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, msg, sizeof(msg) - 1);
      ::_exit(127);
    }
    if (pid < 0) {
      fs::remove_all(a.tmp, ec);
      fail(slot, "exit", std::string("cannot start a worker (fork: ") + std::strerror(errno) + ")");
      return;
    }
    ::setpgid(pid, pid);  // also from here, so a kill of the group never races the child's own call
    a.pid = pid;
    active.push_back(a);
    progress->Started(r);
  };

  auto finish = [&](const Active& a, int status) {
    RunOutcome o;
    o.wall_time_s = std::chrono::duration<double>(Clock::now() - a.start).count();
    const std::string final_dir = cfg.out_dir + "/" + a.spec->id;
    const std::string err_path = a.tmp + "/worker.stderr";
    std::error_code ec;
    const bool exited = WIFEXITED(status);
    const int code = exited ? WEXITSTATUS(status) : -1;
    try {
      if (a.killed && exited && code == kExitRuntime && HasCompleteSummary(a.tmp)) {
        // Stopped by the batch's SIGTERM: its record so far (verdict error, end_reason
        // interrupted), which --resume runs again.
        fs::remove(err_path, ec);
        MoveIntoPlace(a.tmp, final_dir);
        if (auto loaded = LoadRunDir(final_dir)) o = std::move(*loaded);
        o.error_type = "interrupted";
      } else if (a.killed) {
        o.verdict = "error";
        o.error_type = "interrupted";
        o.reason = "killed: the batch was interrupted";
        fs::remove_all(a.tmp, ec);
      } else if (!a.timed_out && exited && (code == kExitPass || code == kExitFail || code == kExitRuntime) &&
                 HasCompleteSummary(a.tmp)) {
        fs::remove(err_path, ec);
        MoveIntoPlace(a.tmp, final_dir);
        if (auto loaded = LoadRunDir(final_dir)) o = std::move(*loaded);
      } else {
        o.verdict = "error";
        o.stderr_tail = ReadTail(err_path);
        const std::string last = LastLine(o.stderr_tail);
        char buf[128];
        if (a.timed_out) {
          o.error_type = "timeout";
          std::snprintf(buf, sizeof(buf), "timed out after %g s wall time (killed)", cfg.timeout_s);
          o.reason = buf;
        } else if (WIFSIGNALED(status)) {
          o.error_type = "crash";
          o.reason = "worker killed by signal " + std::to_string(WTERMSIG(status)) + " (" +
                     SignalName(WTERMSIG(status)) + ")" + (WCOREDUMP(status) ? ", core dumped" : "");
        } else {
          o.error_type = "exit";
          o.reason = "worker exited with code " + std::to_string(code) + (last.empty() ? "" : ": " + last);
        }
        fs::remove(a.tmp + "/summary.json", ec);
        fs::rename(err_path, a.tmp + "/stderr.txt", ec);
        WriteFileAtomic(a.tmp + "/error.json", ErrorJson(o));
        MoveIntoPlace(a.tmp, final_dir);
      }
    } catch (const std::exception& e) {
      o = RunOutcome{};
      o.verdict = "error";
      o.error_type = "exit";
      o.reason = e.what();
    }
    (*outcomes)[a.slot] = o;
    progress->Finished(*a.spec, o);
  };

  while (true) {
    while (!stopping && next < pending.size() && static_cast<int>(active.size()) < cfg.jobs) start(next++);
    if (active.empty()) break;

    pollfd p{sfd, POLLIN, 0};
    ::poll(&p, 1, 200);
    signalfd_siginfo si;
    while (::read(sfd, &si, sizeof(si)) == static_cast<ssize_t>(sizeof(si))) {
      const int sig = static_cast<int>(si.ssi_signo);
      if (sig == SIGCHLD) continue;
      stats.interrupted = true;
      if (sig == SIGINT && !stopping) {
        stopping = true;
        progress->Note("dlmsim batch: interrupted: starting no new runs; waiting for " + std::to_string(active.size()) +
                       " running (Ctrl-C again kills them)");
      } else if (!killing) {
        // The workers end at their next step and write what they have (dlmsim run's own
        // SIGTERM handling); a further signal kills them outright.
        stopping = killing = true;
        progress->Note("dlmsim batch: " + std::string(sig == SIGTERM ? "terminated" : "interrupted again") +
                       ": stopping " + std::to_string(active.size()) + " running (again: kill them)");
        for (auto& a : active) {
          a.killed = true;
          KillGroup(a, SIGTERM);
        }
      } else if (!hard_killing) {
        hard_killing = true;
        progress->Note("dlmsim batch: killing " + std::to_string(active.size()) + " running");
        for (auto& a : active) KillGroup(a);
      }
    }
    int status = 0;
    rusage ru{};
    pid_t pid;
    while ((pid = ::wait4(-1, &status, WNOHANG, &ru)) > 0) {
      stats.peak_rss_kb = std::max(stats.peak_rss_kb, static_cast<long>(ru.ru_maxrss));
      auto it = std::find_if(active.begin(), active.end(), [pid](const Active& a) { return a.pid == pid; });
      if (it == active.end()) continue;
      const Active a = *it;
      active.erase(it);
      finish(a, status);
    }
    const auto now = Clock::now();
    for (auto& a : active) {
      if (!a.timed_out && cfg.timeout_s > 0.0 && std::chrono::duration<double>(now - a.start).count() > cfg.timeout_s) {
        a.timed_out = true;
        KillGroup(a);
      }
    }
    progress->Tick();
  }
  for (std::size_t i = next; i < pending.size(); ++i) {
    RunOutcome& o = (*outcomes)[i];
    o.verdict = "skipped";
    o.reason = "the batch was interrupted before this run started";
  }
  ::close(sfd);
  rusage children{};
  if (::getrusage(RUSAGE_CHILDREN, &children) == 0) {
    stats.peak_rss_kb = std::max(stats.peak_rss_kb, static_cast<long>(children.ru_maxrss));
  }
  return stats;
}

}  // namespace dlmsim::batch
