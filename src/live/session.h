// One live session (`dlmsim live`): the scenario's closed loop run in real time, physics at
// 1 kHz and the link at 200 Hz paced by the wall clock, with a person as the operator: at a
// keyboard (keys from the viewer window) or a gamepad, as a pilot on the simulated HMI, or a
// real HMI streaming samples over UDP. It shows the run in the viewer window unless
// headless, records what went over the link (trace.csv) and counts its real-time health.
#ifndef DLMSIM_LIVE_SESSION_H_
#define DLMSIM_LIVE_SESSION_H_

#include <signal.h>

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>

#include "live/device.h"
#include "live/keyboard.h"
#include "live/pacer.h"
#include "live/teleop_pilot.h"
#include "live/udp_hmi.h"
#include "live/viewer_process.h"
#include "scenario/scenario.h"
#include "sim/simulation.h"

namespace dlmsim::live {

enum class HmiKind { kKeyboard, kGamepad, kUdp };

struct LiveConfig {
  std::string hmi = "keyboard";  // keyboard | gamepad | udp:[HOST:]PORT
  bool headless = false;
  std::string out_dir;              // the run directory: model.xml goes there first (the viewer loads it)
  std::string viewer_program;       // empty: dlmsim-viewer next to this program
  std::string hmi_model;            // the operator model the viewer's inset draws; empty: the build's
  std::ostream* notices = nullptr;  // one-line notices (the UDP address, waiting, a lost viewer)
  double viewer_ready_timeout_s = 60.0;
  // Stream log.csv, states.bin and trace.csv into out_dir as the session goes (dlmsim live:
  // memory stays flat however long a person drives; committed by WriteRun). Off: all three
  // stay in memory (Simulation::recorded_trace()), for tests that look at them.
  bool stream_outputs = false;
};

// InputError for anything but keyboard, gamepad and udp:[HOST:]PORT, and for keyboard with
// --headless (its keys come from the viewer window).
HmiKind ParseHmi(const std::string& hmi, bool headless);

struct LiveResult {
  sim::RunResult run;
  bool quit = false;    // the person ended it before the scenario's duration
  std::string quit_by;  // "viewer", "gamepad", "signal"
  std::string hmi;      // what drove it: "keyboard", "gamepad (NAME)", "udp 127.0.0.1:PORT"
  RealTimeStats realtime;
  double waited_s = 0.0;  // before the clock started (the HMI's first sample)
  std::int64_t ticks = 0, stale_ticks = 0;
  bool udp = false;
  UdpCounters udp_counters;
  bool rumble = false;  // a gamepad that rumbles
};

// Blocks SIGINT and SIGTERM for its lifetime and reads them from a signalfd, so Ctrl-C ends
// a session normally (its outputs are written) instead of killing it.
class SignalWatch {
 public:
  SignalWatch();
  ~SignalWatch();
  SignalWatch(const SignalWatch&) = delete;
  SignalWatch& operator=(const SignalWatch&) = delete;
  bool Caught();  // a signal arrived since the last call

 private:
  int fd_ = -1;
  sigset_t old_{};
};

class LiveSession {
 public:
  // Builds the operator (a gamepad is opened here; a UDP socket is bound) and the simulation.
  // InputError for a bad --hmi, no gamepad, or an address that cannot be bound.
  LiveSession(const scenario::Scenario& s, const sim::Paths& paths, const LiveConfig& config);
  ~LiveSession();

  // Runs the session to the scenario's duration or until the person quits.
  LiveResult Run();

  const sim::Simulation& simulation() const { return *sim_; }
  sim::Simulation& mutable_simulation() { return *sim_; }
  HmiKind kind() const { return kind_; }
  // The bound port of a UDP session (0 otherwise).
  int udp_port() const { return udp_ ? udp_->port() : 0; }

 private:
  // Viewer messages, device input and signals: between steps, every link tick.
  void Service();
  void SendFrame(std::uint32_t flags);
  void Notice(const std::string& line);
  std::uint32_t StatusFlags() const;

  scenario::Scenario scenario_;
  LiveConfig config_;
  HmiKind kind_;
  std::string hmi_name_;
  SignalWatch signals_;
  std::unique_ptr<OperatorDevice> gamepad_;
  KeyboardDevice keyboard_;
  OperatorDevice* device_ = nullptr;  // &keyboard_ or gamepad_ (null for udp)
  TeleopPilot teleop_;
  std::unique_ptr<UdpHmiSource> udp_;
  std::unique_ptr<sim::Simulation> sim_;
  std::unique_ptr<ViewerProcess> viewer_;
  Pacer pacer_{0.001};
  std::uint64_t frames_sent_ = 0;
  bool quit_ = false;
  std::string quit_by_;
  bool pause_requested_ = false;  // toggled by Space or Start
  bool rumble_ = false;
};

}  // namespace dlmsim::live

#endif  // DLMSIM_LIVE_SESSION_H_
