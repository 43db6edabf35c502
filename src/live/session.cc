#include "live/session.h"

#include <poll.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ostream>
#include <thread>

#include <mujoco/mujoco.h>

#include "core/error.h"
#include "live/gamepad.h"

namespace dlmsim::live {
namespace {

constexpr long kStepsPerTick = 5;  // the link's 200 Hz tick in 1 ms steps
constexpr auto kPausedPoll = std::chrono::milliseconds(20);
constexpr double kWaitingFramePeriodS = 0.1;

// Writes the compiled model atomically (what `dlmsim run` writes as model.xml at its end).
void SaveModel(const mjModel* m, const std::string& path) {
  char err[512] = "";
  const std::string tmp = path + ".tmp";
  if (!mj_saveLastXML(tmp.c_str(), m, err, sizeof(err)) || std::rename(tmp.c_str(), path.c_str()) != 0) {
    throw InputError(path + ": cannot save the compiled model: " + err);
  }
}

}  // namespace

HmiKind ParseHmi(const std::string& hmi, bool headless) {
  if (hmi == "keyboard") {
    if (headless) {
      throw InputError(
          "--hmi keyboard: the keys come from the viewer window, so it cannot be --headless (use --hmi gamepad or "
          "udp:PORT)");
    }
    return HmiKind::kKeyboard;
  }
  if (hmi == "gamepad") return HmiKind::kGamepad;
  if (hmi.starts_with("udp:")) {
    ParseUdpEndpoint(hmi.substr(4));
    return HmiKind::kUdp;
  }
  throw InputError("--hmi: expected keyboard, gamepad, udp:PORT or udp:HOST:PORT, got " + Quoted(hmi));
}

SignalWatch::SignalWatch() {
  sigset_t mask;
  sigemptyset(&mask);
  sigaddset(&mask, SIGINT);
  sigaddset(&mask, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &mask, &old_);
  fd_ = signalfd(-1, &mask, SFD_NONBLOCK | SFD_CLOEXEC);
  if (fd_ < 0) {
    pthread_sigmask(SIG_SETMASK, &old_, nullptr);
    throw RuntimeError(std::string("live: signalfd failed (") + std::strerror(errno) + ")");
  }
}

SignalWatch::~SignalWatch() {
  close(fd_);
  pthread_sigmask(SIG_SETMASK, &old_, nullptr);
}

bool SignalWatch::Caught() {
  signalfd_siginfo si;
  bool caught = false;
  while (read(fd_, &si, sizeof(si)) == static_cast<ssize_t>(sizeof(si))) caught = true;
  return caught;
}

LiveSession::LiveSession(const scenario::Scenario& s, const sim::Paths& paths, const LiveConfig& config)
    : scenario_(s), config_(config), kind_(ParseHmi(config.hmi, config.headless)) {
  if (config_.hmi_model.empty()) config_.hmi_model = paths.model_dir + "/hmi.xml";
  // The viewer is a person's eyes: state frames at 60 Hz (a presentation setting; the run's
  // trajectory does not depend on it).
  scenario_.video_rate_hz = std::max(scenario_.video_rate_hz, 60.0);
  sim::SimOptions options;
  options.record_trace = true;
  if (config_.stream_outputs) {
    options.out_dir = config_.out_dir;
    options.trace_path = config_.out_dir + "/trace.csv";
  }
  switch (kind_) {
    case HmiKind::kKeyboard:
      device_ = &keyboard_;
      hmi_name_ = "keyboard";
      break;
    case HmiKind::kGamepad: {
      auto pad = std::make_unique<GamepadDevice>();
      hmi_name_ = "gamepad (" + pad->name() + ")";
      rumble_ = pad->has_rumble();
      gamepad_ = std::move(pad);
      device_ = gamepad_.get();
      break;
    }
    case HmiKind::kUdp:
      udp_ = std::make_unique<UdpHmiSource>(ParseUdpEndpoint(config.hmi.substr(4)));
      hmi_name_ = "udp " + udp_->address();
      break;
  }
  if (udp_) {
    options.samples = udp_.get();
  } else {
    options.pilot = &teleop_;
  }
  sim_ = std::make_unique<sim::Simulation>(scenario_, paths, options);
}

LiveSession::~LiveSession() = default;

void LiveSession::Notice(const std::string& line) {
  if (!config_.notices) return;
  *config_.notices << "dlmsim live: " << line << std::endl;
}

std::uint32_t LiveSession::StatusFlags() const {
  std::uint32_t f = 0;
  if (sim_->controller().status().watchdog_hold) f |= viewer::kFrameWatchdog;
  if (udp_ ? udp_->latest().u_fb : teleop_.wanted().u_fb) f |= viewer::kFrameFeedbackButton;
  return f;
}

void LiveSession::SendFrame(std::uint32_t flags) {
  const double* frame = sim_->state_log().LastFrame();
  if (!viewer_ || !frame) return;
  viewer::FrameStatus status;
  status.flags = flags | StatusFlags();
  status.misses = static_cast<std::uint64_t>(pacer_.stats().misses);
  status.worst_late_ms = pacer_.stats().worst_late_s * 1000.0;
  viewer_->SendFrame(status, frame);
}

void LiveSession::Service() {
  if (signals_.Caught() && !quit_) {
    quit_ = true;
    quit_by_ = "signal";
  }
  if (viewer_) {
    viewer::Channel& ch = viewer_->channel();
    unsigned char buf[64];
    for (std::size_t n; (n = ch.Receive(buf, sizeof(buf))) > 0;) {
      const viewer::Msg type = viewer::TypeOf(buf, n);
      if (type == viewer::Msg::kQuit && !quit_) {
        quit_ = true;
        quit_by_ = "viewer";
      }
      if (type != viewer::Msg::kKey || n != sizeof(viewer::KeyEvent)) continue;
      viewer::KeyEvent e;
      std::memcpy(&e, buf, sizeof(e));
      if (e.key == viewer::Key::kSpace) {
        if (e.down && kind_ != HmiKind::kUdp) pause_requested_ = !pause_requested_;
      } else if (e.key == viewer::Key::kQ || e.key == viewer::Key::kEscape) {
        if (e.down && !quit_) {
          quit_ = true;
          quit_by_ = "viewer";
        }
      } else if (kind_ == HmiKind::kKeyboard) {
        keyboard_.OnKey(e.key, e.down != 0);
      }
    }
    if (ch.closed() && !quit_) {
      quit_ = true;
      quit_by_ = "viewer";
      Notice("the viewer window closed: the session ends");
    }
  }
  if (device_) {
    DeviceState in;
    device_->Poll(&in);
    teleop_.Command(in, sim_->time_s());
    if (in.pause) pause_requested_ = !pause_requested_;
    if (in.quit && !quit_) {
      quit_ = true;
      quit_by_ = "gamepad";
    }
  }
}

LiveResult LiveSession::Run() {
  LiveResult r;
  r.hmi = hmi_name_;
  r.udp = udp_ != nullptr;
  r.rumble = rumble_;
  SteadyClock wall;

  // The viewer loads the run's compiled model from the run directory.
  const std::string model_xml = config_.out_dir + "/model.xml";
  SaveModel(sim_->plant().model(), model_xml);
  if (!config_.headless) {
    const sim::StateHeader& h = sim_->state_log().header();
    viewer::Hello hello;
    hello.nq = h.nq;
    hello.nv = h.nv;
    hello.na = h.na;
    hello.nmocap = h.nmocap;
    hello.n_overlay = h.n_overlay;
    hello.pausable = kind_ != HmiKind::kUdp;  // a network HMI owns its clock
    hello.keyboard = kind_ == HmiKind::kKeyboard;
    viewer::SetHmiName(&hello, hmi_name_);
    const std::string program = config_.viewer_program.empty() ? ViewerProgram() : config_.viewer_program;
    // Software GL (llvmpipe) draws on the CPU the real-time loop needs: the live window goes
    // without shadows, reflections and MSAA (the preview preset).
    viewer_ = std::make_unique<ViewerProcess>(program, model_xml, config_.hmi_model, hello,
                                              std::vector<std::string>{"--preset", "preview"});
    // The clock starts when the person can see the robot.
    const double give_up = wall.Now() + config_.viewer_ready_timeout_s;
    for (bool ready = false; !ready;) {
      viewer::Channel& ch = viewer_->channel();
      unsigned char buf[64];
      ch.WaitReadable(0.1);
      // Up to Ready only: what the window sends after it (a key already held) is the
      // session's, read by Service once the clock runs.
      for (std::size_t n; !ready && (n = ch.Receive(buf, sizeof(buf))) > 0;)
        ready = viewer::TypeOf(buf, n) == viewer::Msg::kReady;
      if (ch.closed()) throw RuntimeError("the viewer window did not open (dlmsim-viewer ended; see its message)");
      if (signals_.Caught()) throw RuntimeError("interrupted before the viewer window opened");
      if (wall.Now() > give_up) throw RuntimeError("the viewer window did not open within its time");
    }
    SendFrame(0);
  }

  const double waiting_since = wall.Now();
  if (udp_) {
    Notice("waiting for the HMI: send samples to udp " + udp_->address());
    double next_frame = 0.0;
    while (!udp_->has_sample() && !quit_) {
      udp_->Poll();
      Service();
      if (wall.Now() >= next_frame) {
        SendFrame(viewer::kFrameWaiting);
        next_frame = wall.Now() + kWaitingFramePeriodS;
      }
      if (!udp_->has_sample()) {
        pollfd p{udp_->fd(), POLLIN, 0};
        poll(&p, 1, 10);
      }
    }
    if (udp_->has_sample()) Notice("the HMI's first sample arrived: the clock runs");
  }
  r.waited_s = wall.Now() - waiting_since;

  pacer_.Start();
  const long steps = sim_->total_steps();
  std::string error;
  std::uint32_t sent = sim_->samples_sent();
  std::uint64_t frames = sim_->state_log().header().frame_count;
  for (long i = 0; i < steps && !quit_; ++i) {
    if (i % kStepsPerTick == 0) {
      Service();
      if (pause_requested_ && !quit_) {
        pacer_.Pause();
        while (pause_requested_ && !quit_) {
          SendFrame(viewer::kFramePaused);
          std::this_thread::sleep_for(kPausedPoll);
          Service();
        }
        pacer_.Resume();
      }
      if (quit_) break;
      if (device_) device_->Feel(sim_->hmi().applied_force_n(), sim_->hmi().applied_moment_nm());
    }
    const double t = sim_->time_s();
    sim_->Step();
    error = sim_->HealthError();
    if (error.empty()) error = sim_->StopError();  // a streamed output that could not be written
    if (!error.empty()) break;
    if (udp_ && sim_->samples_sent() != sent) {
      sent = sim_->samples_sent();
      udp_->Used(t, sim_->hmi().applied_force_n(), sim_->hmi().applied_moment_nm());
    }
    if (const std::uint64_t f = sim_->state_log().header().frame_count; f != frames) {
      frames = f;
      SendFrame(0);
    }
    pacer_.StepDone();
  }
  r.quit = quit_ && error.empty();
  r.quit_by = quit_by_;
  r.run = sim_->Finish(error);
  r.realtime = pacer_.stats();
  r.ticks = sim_->recorded_ticks();
  r.stale_ticks = sim_->recorded_stale_ticks();
  if (r.ticks == 0) sim_->DiscardTrace();
  if (udp_) {
    udp_->Poll();  // what arrived during the last step is counted too
    r.udp_counters = udp_->counters();
  }
  viewer_.reset();  // tells the window the session ended, and reaps it
  return r;
}

}  // namespace dlmsim::live
