#include "app/live_command.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/commands.h"
#include "core/build_info.h"
#include "core/error.h"
#include "core/output.h"
#include "live/session.h"

namespace dlmsim::app {
namespace {

Json RealTimeJson(const live::RealTimeStats& s) {
  Json h = Json::object();
  const char* names[live::kLateBuckets] = {"0-0.1", "0.1-1", "1-10", "10-100", ">100"};
  for (int b = 0; b < live::kLateBuckets; ++b) h[names[b]] = s.late_histogram[static_cast<std::size_t>(b)];
  return Json{{"steps", s.steps},
              {"misses", s.misses},
              {"miss_share", s.steps ? static_cast<double>(s.misses) / static_cast<double>(s.steps) : 0.0},
              {"worst_late_ms", s.worst_late_s * 1000.0},
              {"mean_late_ms", s.misses ? s.total_late_s * 1000.0 / static_cast<double>(s.misses) : 0.0},
              {"late_ms_histogram", h},
              {"paused_s", s.paused_s}};
}

Json UdpJson(const live::UdpCounters& c) {
  return Json{{"datagrams", c.datagrams},
              {"accepted", c.accepted},
              {"used", c.used},
              {"superseded", c.superseded},
              {"unused_at_end", c.accepted - c.used - c.superseded},
              {"rejected", c.rejected()},
              {"malformed", c.malformed},
              {"non_finite", c.non_finite},
              {"out_of_range", c.out_of_range},
              {"out_of_order", c.out_of_order},
              {"foreign_sender", c.foreign_sender},
              {"replies", c.replies},
              {"lost_in_socket", c.lost_in_socket}};
}

}  // namespace

int LiveCommand(const LiveOptions& o) {
  const auto wall_start = std::chrono::steady_clock::now();
  live::ParseHmi(o.hmi, o.headless);  // a usage error before anything is loaded
  const std::string path =
      std::filesystem::absolute(o.scenario.empty() ? DefaultScenarioPath() : o.scenario).lexically_normal().string();
  const scenario::Scenario s = scenario::LoadScenario(path, o.overrides);
  const std::string name = scenario::ScenarioName(s);
  const std::string out_dir =
      std::filesystem::absolute(o.out_dir.empty() ? ThisBuild().source_dir + "/results/" + name + "-live-" + UtcStamp()
                                                  : o.out_dir)
          .lexically_normal()
          .string();
  EnsureWritableDir(out_dir);

  live::LiveConfig config;
  config.hmi = o.hmi;
  config.headless = o.headless;
  config.out_dir = out_dir;
  config.notices = &std::cout;
  config.stream_outputs = true;  // log, states and the trace go to disk as the person drives
  live::LiveSession session(s, sim::DefaultPaths(), config);
  const live::LiveResult r = session.Run();
  sim::Simulation& simulation = session.mutable_simulation();
  if (r.run.output_failed) {
    // A full disk mid-session: as dlmsim run, nothing of the record takes a final name.
    simulation.DiscardOutputs();
    throw RuntimeError(r.run.error_reason);
  }

  // The operator's recording (streamed to trace.csv, committed with the rest), and the
  // offline replay of this session (same verdict, bit-identical trajectory); none when the
  // clock never started (no tick to record: the session discarded the trace).
  const bool recorded = r.ticks > 0;
  const std::string trace = out_dir + "/trace.csv";
  std::vector<std::string> replay;
  if (recorded) {
    replay = {"dlmsim", "run", path, "--pilot", trace};
    for (const std::string& kv : o.overrides) replay.insert(replay.end(), {"--set", kv});
    if (r.quit) {
      char until[32];
      std::snprintf(until, sizeof(until), "%.3f", r.run.sim_time_s);
      replay.insert(replay.end(), {"--until", until});
    } else {
      replay.push_back("--full-duration");  // a session does not end when its task settles
    }
  }
  const auto& watchdog = simulation.controller().status();
  Json live = {{"hmi", r.hmi},
               {"end", r.run.error ? "error" : (r.quit ? "quit" : "duration")},
               {"quit_by", r.quit ? r.quit_by : ""},
               {"ended_at_s", r.run.sim_time_s},
               {"duration_s", s.duration_s},
               {"waited_for_hmi_s", r.waited_s},
               {"realtime", RealTimeJson(r.realtime)},
               {"link",
                {{"ticks", r.ticks},
                 {"stale_ticks", r.stale_ticks},
                 {"samples_sent", simulation.samples_sent()},
                 {"watchdog_events", watchdog.watchdog_events},
                 {"watchdog_hold_s", watchdog.watchdog_hold_s}}},
               {"trace", recorded ? Json("trace.csv") : Json(nullptr)},
               {"replay", replay}};
  if (r.udp) live["udp"] = UdpJson(r.udp_counters);
  if (session.kind() == live::HmiKind::kGamepad) live["rumble"] = r.rumble;
  if (!o.quiet) {
    std::cout << "live: " << r.hmi << ", " << (r.quit ? "quit at " : "ran to ") << r.run.sim_time_s << " s; "
              << r.realtime.misses << " of " << r.realtime.steps << " steps missed their deadline (worst "
              << r.realtime.worst_late_s * 1000.0 << " ms); " << r.stale_ticks << " of " << r.ticks
              << " link ticks had no fresh sample\n";
  }
  RunOutput out{out_dir, &s, &simulation, &r.run, o.overrides, wall_start, o.quiet, Json{{"live", live}}};
  out.streams = &simulation;
  return WriteRun(out);
}

int ViewCommand(const ViewOptions& o) {
  std::vector<std::string> args = {o.run_dir};
  if (!o.camera.empty()) args.insert(args.end(), {"--camera", o.camera});
  if (!o.size.empty()) args.insert(args.end(), {"--size", o.size});
  if (!o.preset.empty()) args.insert(args.end(), {"--preset", o.preset});
  if (o.at_s >= 0.0) args.insert(args.end(), {"--at", std::to_string(o.at_s)});
  if (o.paused) args.push_back("--paused");
  if (!o.screenshot.empty()) args.insert(args.end(), {"--screenshot", o.screenshot});
  return live::RunViewer(args);
}

}  // namespace dlmsim::app
