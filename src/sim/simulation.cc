#include "sim/simulation.h"

#include <signal.h>
#include <string.h>

#include <cmath>
#include <cstdio>

#include "core/build_info.h"
#include "core/error.h"

namespace dlmsim::sim {
namespace {

hmi::LinkSettings ToLinkSettings(const scenario::LinkConfig& c) {
  hmi::LinkSettings l;
  l.delay_ms = c.delay_ms;
  l.jitter_ms = c.jitter_ms;
  l.loss = c.loss;
  if (c.outage_start_s >= 0.0 && c.outage_duration_s > 0.0) {
    l.outage_start_s = c.outage_start_s;
    l.outage_end_s = c.outage_start_s + c.outage_duration_s;
  }
  return l;
}

std::string SceneFile(const scenario::Scenario& s, const Paths& p) {
  return p.model_dir + "/scene_" + s.world.scene + ".xml";
}

// A link direction whose in-flight queue overflowed goes in summary.json's `overflows`; no
// criterion reads the queue itself, so none fails for it.
template <typename T>
void ReportLinkOverflow(const char* buffer, const hmi::Channel<T>& c, grading::GradeReport* report) {
  if (c.overflowed() == 0) return;
  report->overflows.push_back(
      {buffer, static_cast<long>(c.capacity()), static_cast<long>(c.overflowed()), c.first_overflow_s()});
}

}  // namespace

Paths DefaultPaths() { return Paths{ThisBuild().model_dir, ThisBuild().urdf_path}; }

bool IsTraceFile(const std::string& pilot) {
  return pilot.size() > 4 && pilot.compare(pilot.size() - 4, 4, ".csv") == 0;
}

void CheckOperatorFile(const scenario::Scenario& s) {
  if (IsTraceFile(s.pilot)) {
    pilot::ReadTraceFile(s.pilot);
  } else {
    pilot::MakePilot(s.pilot, s.operator_settings, s.seed);
  }
}

Simulation::Simulation(const scenario::Scenario& s, const Paths& paths, const SimOptions& options)
    : scenario_(s),
      hmi_(paths.model_dir + "/hmi.xml", hmi::HmiLimits{}),
      robot_model_(control::RobotModel::FromUrdfFile(paths.urdf)),
      plant_(std::make_unique<plant::Plant>(plant::LoadModel(SceneFile(s, paths)), SceneFile(s, paths))),
      task_(s.task_settings->MakeTask(scenario::ContextOf(s))),
      link_(ToLinkSettings(s.link), s.seed, plant_->model()->opt.timestep),
      scripted_(options.pilot || options.samples || IsTraceFile(s.pilot)
                    ? nullptr
                    : pilot::MakePilot(s.pilot, s.operator_settings, s.seed)),
      trace_(!options.pilot && !options.samples && IsTraceFile(s.pilot)
                 ? std::make_unique<pilot::TraceSource>(pilot::ReadTraceFile(s.pilot))
                 : nullptr),
      pilot_(options.pilot ? options.pilot : scripted_.get()),
      samples_(options.samples ? options.samples : trace_.get()),
      options_(options),
      common_(s.grading) {
  if (options.pilot && options.samples) throw InputError("an operator is a pilot or a sample source, not both");
  dt_s_ = plant_->model()->opt.timestep;
  if (std::abs(dt_s_ - 0.001) > 1e-12) throw InputError("scene: physics step must be 1 ms");
  log_every_ = static_cast<int>(std::lround(1.0 / (200.0 * dt_s_)));
  scene_ = world::SetUpScene(s.world, plant_.get(), task_.get());
  if (s.debug_nconmax > 0) {
    // Shrinking the contact buffer below the scene's need (the arena was sized for more) is
    // how a test provokes MuJoCo's contact-overflow warning.
    plant_->mutable_model()->nconmax = std::min(plant_->model()->nconmax, static_cast<int>(s.debug_nconmax));
  }

  control::ControllerConfig cc = control::DefaultControllerConfig(robot_model_);
  cc.dt_s = dt_s_;
  cc.loco.omega_h = std::sqrt(control::kGravity / hmi_.body().com_height_m);
  cc.feedback.gamma_h_n = hmi_.body().mass_kg * control::kGravity;
  cc.feedback.force_gain = s.feedback.force_gain;
  cc.feedback.contact_term = s.feedback.force_contact_term;
  cc.apply_switch_resets = s.apply_switch_resets;
  cc.moment.k_fb = s.feedback.moment_gain;
  cc.moment.mode =
      s.feedback.moment_mode == "full" ? control::MomentFeedbackMode::kFull : control::MomentFeedbackMode::kContactOnly;
  cc.moment.i_zh = hmi_.body().yaw_inertia;
  cc.moment.on_request = s.feedback.moment_switch == "button";
  cc.watchdog_s = s.watchdog_s;
  cc.loco.yaw_omega_n = s.yaw_omega_n;
  cc.manipulation.impedance.kx_n_m =
      Eigen::Vector3d(s.arm_stiffness_n_m[0], s.arm_stiffness_n_m[1], s.arm_stiffness_n_m[2]);
  controller_ = std::make_unique<control::RobotController>(robot_model_, cc);

  plant_->ReadSensors(&sensors_);
  controller_->Reset(sensors_);
  const auto& body = hmi_.body();
  balance_ = std::make_unique<pilot::BalanceStrategy>(pilot_ ? pilot_->balance() : pilot::BalanceParams{}, body.mass_kg,
                                                      body.com_height_m, body.pitch_inertia_ankle, body.yaw_inertia);
  // What the pilot sees is `reaction_delay_s` old: a ring of world snapshots, one per step.
  delay_steps_ = pilot_ ? std::lround(pilot_->reaction_delay_s() / dt_s_) : 0;
  if (options_.record_trace && !options_.trace_path.empty()) {
    trace_file_.Open(options_.trace_path, std::size_t{64} << 10);
    trace_file_.Write(pilot::kTraceHeader.data(), pilot::kTraceHeader.size());
    trace_file_.Write("\n", 1);
  } else if (options_.record_trace) {
    recorded_.reserve(static_cast<std::size_t>(s.duration_s * 200.0) + 2);
    recorded_fresh_.reserve(recorded_.capacity());
  }
  seen_.assign(static_cast<std::size_t>(delay_steps_) + 1,
               world::View(plant_->model(), plant_->data(), plant_->index(), scene_));
  state_every_ = std::max(1L, std::lround(1.0 / (s.video_rate_hz * dt_s_)));
  const double state_rate_hz = 1.0 / (state_every_ * dt_s_);
  if (!options_.out_dir.empty()) {
    // Streamed: memory stays flat however long the run.
    log_.Stream(options_.out_dir + "/log.csv");
    state_log_.Stream(plant_->model(), state_rate_hz, options_.out_dir + "/states.bin");
  } else {
    log_.Reserve(static_cast<std::size_t>(s.duration_s * 200.0) + 2);
    state_log_.Reset(plant_->model(), state_rate_hz, s.duration_s);
  }
  RecordState();
  // The task sizes its buffers last: from here on nothing in the loop allocates.
  task_->Reset(plant_->model(), grading::RunIndices{&plant_->index(), &scene_});
  common_.Reset(plant_->model(), grading::RunIndices{&plant_->index(), &scene_});
}

void Simulation::Step() {
  const double t = plant_->time_s();
  // Operator side: what the HMI measures, what the pilot intends, how the body moves — or,
  // replaying a recorded trace, the operator's HMI states at their timestamps.
  if (samples_) {
    fresh_ |= samples_->Sample(t, &operator_sample_);
    hmi_.Present(link_.downlink().Receive(t));
  } else {
    hmi_.Measure(&operator_sample_);
    const HapticFeedback& felt = link_.downlink().Receive(t);
    seen_[static_cast<std::size_t>(step_ % static_cast<long>(seen_.size()))] = world::View(
        plant_->model(), plant_->data(), plant_->index(), scene_, pose_.Get(plant_->data(), plant_->index()));
    pilot::Observation obs = seen_[static_cast<std::size_t>((step_ + 1) % static_cast<long>(seen_.size()))];
    obs.time_s = t;  // the pilot acts now, on what it saw reaction_delay_s ago
    obs.self = operator_sample_;
    obs.haptic_force_n = hmi_.applied_force_n();
    obs.haptic_moment_nm = hmi_.applied_moment_nm();
    pilot_->Act(obs, &intent_);
    operator_sample_.arm_q_rad = intent_.arm_q_rad;
    operator_sample_.u_s = intent_.u_s;
    operator_sample_.u_y = intent_.u_y;
    operator_sample_.u_a = intent_.u_a;
    operator_sample_.u_fb = intent_.u_fb;
    const pilot::OperatorEfforts efforts = balance_->Step(operator_sample_, intent_, dt_s_);
    hmi_.Step(efforts.ankle_torque_nm, efforts.yaw_moment_nm, felt);
  }

  // The link samples both directions at 200 Hz.
  if (link_.IsSampleTick(step_)) {
    // An operator of samples sends only what is new; a pilot's HMI measures every tick.
    const bool send = !samples_ || fresh_;
    if (send) {
      operator_sample_.seq = ++uplink_seq_;
      operator_sample_.time_s = t;
      link_.uplink().Send(operator_sample_, t);
      fresh_ = false;
    }
    if (options_.record_trace) RecordTraceSample(operator_sample_, send);
    feedback_out_.seq = ++downlink_seq_;
    link_.downlink().Send(feedback_out_, t);
  }

  // Robot side: the controller sees its sensors and the held operator sample only.
  const HmiSample& held = link_.uplink().Receive(t);
  controller_->Update(sensors_, held, &command_, &feedback_out_);

  // Scripted disturbance on the torso (world frame, at its CoM).
  mjData* d = plant_->mutable_data();
  const int torso = plant_->index().torso_body;
  const auto& push = scenario_.push;
  const bool pushing = push.t_s >= 0.0 && t >= push.t_s && t < push.t_s + push.duration_s;
  for (int i = 0; i < 3; ++i) d->xfrc_applied[6 * torso + i] = pushing ? push.force_n[i] : 0.0;
  // The task's actors (the carry's collaborator: its hand, its wrench on the bar, the latches).
  task_->Act(plant_->mutable_model(), d, dt_s_);

  // Test hooks (scenario debug.*): a kick that makes the state run away.
  if (scenario_.debug_kick_at_s >= 0.0 && t >= scenario_.debug_kick_at_s && !kicked_) {
    kicked_ = true;
    d->qvel[plant_->index().root_qvel + 4] += scenario_.debug_kick_rad_s;
  }
  plant_->Step(command_);
  plant_->ReadSensors(&sensors_);
  ++step_;

  const grading::StepView v{plant_->model(),          d,
                            &plant_->index(),         &scene_,
                            &controller_->status(),   hmi_.applied_force_n(),
                            hmi_.applied_moment_nm(), pose_.Get(d, plant_->index())};
  task_->Observe(v);
  common_.Observe(v, dt_s_);
  if (step_ % log_every_ == 0) Record(v.robot_pose);
  if (step_ % state_every_ == 0) RecordState();
}

const char* Simulation::CheckHealth() const {
  // Divergence and simulator trouble end the run as an error (exit 3), never a silent result:
  // MuJoCo's bad-number warnings, full contact or constraint buffers (contacts were dropped),
  // a non-finite state, or a runaway speed no physical motion of this robot reaches.
  const mjModel* m = plant_->model();
  const mjData* d = plant_->data();
  if (d->warning[mjWARN_BADQACC].number > 0) return "MuJoCo reported a bad acceleration (mjWARN_BADQACC)";
  if (d->warning[mjWARN_BADQVEL].number > 0) return "MuJoCo reported a bad velocity (mjWARN_BADQVEL)";
  if (d->warning[mjWARN_BADQPOS].number > 0) return "MuJoCo reported a bad position (mjWARN_BADQPOS)";
  if (d->warning[mjWARN_CONTACTFULL].number > 0) return "contact buffer full (mjWARN_CONTACTFULL): contacts were lost";
  if (d->warning[mjWARN_CNSTRFULL].number > 0) return "constraint buffer full (mjWARN_CNSTRFULL)";
  for (int i = 0; i < m->nv; ++i) {
    if (!std::isfinite(d->qvel[i])) return "non-finite velocity";
    if (std::abs(d->qvel[i]) > scenario_.runaway_qvel) return "runaway: a joint speed beyond the physical bound";
  }
  for (int i = 0; i < m->nq; ++i) {
    if (!std::isfinite(d->qpos[i])) return "non-finite position";
  }
  return nullptr;
}

void Simulation::RecordTraceSample(const HmiSample& sample, bool fresh) {
  HmiSample rec = sample;
  rec.time_s = plant_->time_s();  // the tick's time, also when nothing new went (a stale row)
  // The pitch stop is soft in MuJoCo: keep recorded angles within the HMI's range.
  rec.theta_h_rad = std::clamp(rec.theta_h_rad, -pilot::kTraceMaxThetaH, pilot::kTraceMaxThetaH);
  ++recorded_ticks_;
  if (!fresh) ++recorded_stale_ticks_;
  if (trace_file_.is_open()) {
    char row[pilot::kMaxTraceRowBytes];
    trace_file_.Write(row, static_cast<std::size_t>(pilot::FormatTraceRow(rec, fresh, row) - row));
  } else if (recorded_.size() < recorded_.capacity()) {  // sized for the whole run
    recorded_.push_back(rec);
    recorded_fresh_.push_back(fresh ? 1 : 0);
  }
}

std::string Simulation::StopError() {
  char at[64];
  if (options_.stop_signal) {
    if (const int sig = options_.stop_signal->load(std::memory_order_relaxed)) {
      const char* name = sigabbrev_np(sig);
      char buf[160];
      std::snprintf(buf, sizeof(buf), "interrupted at t = %.3f s (SIG%s)", static_cast<double>(step_) * dt_s_,
                    name ? name : "?");
      interrupted_ = true;
      return buf;
    }
  }
  if (!log_.failed() && !state_log_.failed() && !trace_file_.failed()) return {};
  std::snprintf(at, sizeof(at), " at t = %.3f s", static_cast<double>(step_) * dt_s_);
  return (log_.failed() ? log_.error() : state_log_.failed() ? state_log_.error() : trace_file_.error()) + at;
}

void Simulation::SealOutputs() {
  log_.Seal();
  state_log_.Seal();
  trace_file_.Seal();
}

void Simulation::CommitOutputs() {
  log_.Commit();
  state_log_.Commit();
  trace_file_.Commit();
}

void Simulation::DiscardTrace() { trace_file_.Discard(); }

void Simulation::DiscardOutputs() {
  log_.Discard();
  state_log_.Discard();
  trace_file_.Discard();
}

void Simulation::RecordState() {
  const auto& c = controller_->status();
  double overlay[kOverlayCount] = {};
  overlay[kOverlayUs] = static_cast<double>(c.u_s);
  overlay[kOverlayUy] = static_cast<double>(c.u_y);
  overlay[kOverlayUa] = static_cast<double>(c.u_a);
  overlay[kOverlayForceN] = hmi_.applied_force_n();
  overlay[kOverlayMomentNm] = hmi_.applied_moment_nm();
  overlay[kOverlayContactLeft] = control::ModeHasHand(c.contact, 0) ? 1.0 : 0.0;
  overlay[kOverlayContactRight] = control::ModeHasHand(c.contact, 1) ? 1.0 : 0.0;
  overlay[kOverlayThetaH] = operator_sample_.theta_h_rad;
  overlay[kOverlayPhiH] = operator_sample_.phi_h_rad;
  state_log_.Record(plant_->model(), plant_->data(), overlay);
}

void Simulation::Record(const world::TruePose& pose) {
  LogSources src;
  src.m = plant_->model();
  src.d = plant_->data();
  src.scene = &scene_;
  src.pose = pose;
  src.c = &controller_->status();
  src.op = &operator_sample_;
  src.haptic_force_n = hmi_.applied_force_n();
  src.haptic_moment_nm = hmi_.applied_moment_nm();
  src.applied = &plant_->applied();
  src.pilot_phase = scripted_ ? scripted_->phase_index() : -1;
  log_.Append(src);
}

RunResult Simulation::Run(const std::function<void(double sim_time_s)>& each_second) {
  const long steps = total_steps();
  std::string error;
  const char* settled = nullptr;
  for (long i = 0; i < steps && error.empty() && !settled; ++i) {
    Step();
    error = HealthError();
    if (error.empty()) error = StopError();
    if (error.empty()) settled = SettledReason();
    if (each_second && step_ % 1000 == 0) each_second(static_cast<double>(step_) * dt_s_);
  }
  return Finish(error, settled);
}

const char* Simulation::SettledReason() const { return options_.full_duration ? nullptr : task_->Settled(); }

long Simulation::total_steps() const { return std::lround(scenario_.duration_s / dt_s_); }

std::string Simulation::HealthError() const {
  const char* why = CheckHealth();
  if (!why) return {};
  char buf[200];
  // The loop's own clock: on a bad state MuJoCo resets mjData (and its time) itself.
  std::snprintf(buf, sizeof(buf), "simulation stopped at t = %.3f s: %s", static_cast<double>(step_) * dt_s_, why);
  return buf;
}

RunResult Simulation::Finish(const std::string& error, const char* settled) {
  RunResult r;
  r.error = !error.empty();
  r.error_reason = error;
  r.output_failed = log_.failed() || state_log_.failed() || trace_file_.failed();
  if (r.error) {
    r.end_reason = interrupted_ ? "interrupted" : "error";
  } else if (settled) {
    r.end_reason = "settled";
    r.settled_reason = settled;
  }
  r.sim_time_s = static_cast<double>(step_) * dt_s_;
  task_->Finish(*controller_, &r.report);
  common_.Finish(*controller_, &r.report);
  ReportLinkOverflow("link_uplink", link_.uplink(), &r.report);
  ReportLinkOverflow("link_downlink", link_.downlink(), &r.report);
  r.verdict = grading::Decide(scenario_.expect, r.report);
  for (int i = 0; i < controller_->switch_count(); ++i) r.switches.push_back(controller_->switch_event(i));
  for (int i = 0; i < controller_->toggle_count(); ++i) r.feedback_toggles.push_back(controller_->toggle(i));
  return r;
}

}  // namespace dlmsim::sim
