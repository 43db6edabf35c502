// dlmsim — one program, subcommands (docs/design.md, "Run outputs").
#include <unistd.h>

#include <cstdio>
#include <iostream>

#include <mujoco/mujoco.h>
#include <CLI/CLI.hpp>

#include "app/commands.h"
#include "app/interrupt.h"
#include "app/live_command.h"
#include "app/report.h"
#include "batch/baseline.h"
#include "batch/batch_command.h"
#include "core/error.h"
#include "render/video.h"

namespace {

// MuJoCo's default error handler calls exit(1), which would read as a graded failure.
void MujocoError(const char* msg) {
  std::fprintf(stderr, "dlmsim: MuJoCo error: %s\n", msg);
  std::fflush(stderr);
  _exit(dlmsim::kExitRuntime);
}

// Warnings go to stderr; the run detects bad states itself from mjData's warning counters.
void MujocoWarning(const char* msg) { std::fprintf(stderr, "dlmsim: MuJoCo warning: %s\n", msg); }

// `run --video/--plots`: the media are made afterwards from the run directory alone, so they
// cannot change the run's results. Bad media options fail before the simulation starts.
int RunWithMedia(dlmsim::app::RunOptions run, dlmsim::render::VideoOptions video, bool plots) {
  const bool media = !video.out_path.empty() || plots;
  if (!media) return dlmsim::app::RunCommand(run);
  if (!video.out_path.empty()) dlmsim::render::CheckVideoOptions(video);
  if (run.out_dir.empty()) {
    run.out_dir = dlmsim::render::DefaultRunDir(
        run.scenario.empty() ? dlmsim::app::DefaultScenarioPath() : run.scenario, run.overrides);
  }
  const int code = dlmsim::app::RunCommand(run);
  try {
    if (!video.out_path.empty()) {
      video.run_dir = run.out_dir;
      const dlmsim::app::InterruptWatch interrupts;
      video.stop_signal = interrupts.flag();
      const dlmsim::render::VideoStats stats = dlmsim::render::RenderVideo(video);
      if (!run.quiet) std::cout << dlmsim::render::DescribeVideo(video, stats) << "\n";
    }
    if (plots) dlmsim::render::RunPlots(run.out_dir);
  } catch (const std::exception& e) {
    // A run that already failed at run time keeps its exit 3; the media error is still shown.
    if (code != dlmsim::kExitRuntime) throw;
    std::cerr << "dlmsim: " << e.what() << "\n";
  }
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  mju_user_error = MujocoError;
  mju_user_warning = MujocoWarning;

  CLI::App app{"dlmsim: bilateral teleoperation testbed for a wheeled humanoid (Dynamic Loco-Manipulation)"};
  app.require_subcommand(1);

  dlmsim::app::RunOptions run;
  auto* run_cmd = app.add_subcommand("run", "Run one scenario and grade it");
  run_cmd->add_option("scenario", run.scenario, "Scenario YAML (default: the default scenario)");
  run_cmd->add_option("--out", run.out_dir, "Output directory (default results/<scenario>-<UTC>/)");
  run_cmd->add_option("--set", run.overrides, "Override a scenario key: key=value (value is YAML)")
      ->take_all()
      ->allow_extra_args(false);
  run_cmd->add_option("--save-model", run.save_model, "Write the compiled MJCF of the run (for mujoco-simulate)");
  run_cmd->add_flag("--quiet", run.quiet, "Do not print the verdict table");
  run_cmd->add_flag("--full-duration", run.full_duration,
                    "Run to duration_s even once the task's verdict is settled (by default a run ends then)");
  run_cmd->add_option("--pilot", run.pilot, "Pilot file or recorded trace (.csv) to use instead of the scenario's");
  run_cmd->add_option("--record-trace", run.record_trace, "Record the HMI samples sent over the link as a trace CSV");
  run_cmd->add_option("--until", run.until_s,
                      "Stop after S s of simulated time (the replay of a live session that was quit)");
  dlmsim::render::VideoOptions run_video;
  bool run_plots = false;
  run_video.option_prefix = "--video-";  // errors name --video-size, not render's --size
  run_cmd->add_option("--video", run_video.out_path, "When the run ends, render it to FILE.mp4 (as `dlmsim render`)");
  run_cmd->add_option("--video-camera", run_video.camera, "Camera for --video: follow (default), overview, top");
  run_cmd->add_option("--video-size", run_video.size, "Frame size for --video, WxH (default: the scene's 1280x720)");
  run_cmd->add_option("--video-preset", run_video.preset, "quality (MSAA, shadows, reflections; default) or preview");
  run_cmd->add_flag("--plots", run_plots, "When the run ends, write RUN_DIR/plots/*.png with tools/plot");

  dlmsim::render::VideoOptions render;
  auto* render_cmd = app.add_subcommand("render", "Render a finished run from its logged states to an H.264 MP4");
  render_cmd->add_option("run_dir", render.run_dir, "Run directory (holds states.bin and model.xml)")->required();
  render_cmd->add_option("--out", render.out_path, "Output video, FILE.mp4")->required();
  render_cmd->add_option("--camera", render.camera, "follow (default: tracks base_link), overview or top");
  render_cmd->add_option("--size", render.size, "Frame size WxH, even (default: the scene's offscreen size, 1280x720)");
  render_cmd->add_option("--fps", render.fps, "Frames per second (default: the logged state rate, 30)");
  render_cmd->add_option("--preset", render.preset, "quality (MSAA, shadows, reflections; default) or preview (none)");
  render_cmd->add_option("--from", render.from_s,
                         "Start the clip at this simulated time, s (default: the run's start)");
  render_cmd->add_option("--to", render.to_s, "End the clip at this simulated time, s (default: the run's end)");

  dlmsim::app::LiveOptions live;
  auto* live_cmd =
      app.add_subcommand("live", "Drive a scenario in real time from a keyboard, a gamepad or an HMI over UDP");
  live_cmd->add_option("scenario", live.scenario, "Scenario YAML (default: the default scenario)");
  live_cmd->add_option("--hmi", live.hmi, "keyboard (default; in the viewer window), gamepad, or udp:[HOST:]PORT");
  live_cmd->add_flag("--headless", live.headless, "No viewer window (gamepad and udp only)");
  live_cmd->add_option("--out", live.out_dir, "Output directory (default results/<scenario>-live-<UTC>/)");
  live_cmd->add_option("--set", live.overrides, "Override a scenario key: key=value (value is YAML)")
      ->take_all()
      ->allow_extra_args(false);
  live_cmd->add_flag("--quiet", live.quiet, "Do not print the verdict table");

  dlmsim::app::ViewOptions view;
  auto* view_cmd = app.add_subcommand("view", "Watch a finished run in a window (dlmsim-viewer)");
  view_cmd->add_option("run_dir", view.run_dir, "Run directory (holds states.bin and model.xml)")->required();
  view_cmd->add_option("--camera", view.camera, "follow (default: tracks base_link), overview or top");
  view_cmd->add_option("--size", view.size, "Window size WxH (default 1280x720)");
  view_cmd->add_option("--preset", view.preset, "quality (MSAA, shadows, reflections; default) or preview");
  view_cmd->add_option("--at", view.at_s, "Start at this simulated time, s");
  view_cmd->add_flag("--paused", view.paused, "Start paused");
  view_cmd->add_option("--screenshot", view.screenshot, "Draw one frame into FILE.ppm and exit (no interaction)");

  dlmsim::app::GainsOptions gains;
  auto* gains_cmd = app.add_subcommand("gains", "Print the linearised model and the designed LQR gains");
  gains_cmd->add_option("scenario", gains.scenario, "Scenario YAML");
  gains_cmd->add_option("--set", gains.overrides, "Override a scenario key")->take_all()->allow_extra_args(false);
  gains_cmd->add_flag("--json", gains.json, "Print as JSON");

  std::vector<std::string> files;
  auto* validate_cmd = app.add_subcommand("validate", "Check scenario, pilot and trace files without running them");
  validate_cmd->add_option("files", files, "Files to check")->required();

  dlmsim::batch::BatchOptions batch;
  auto* batch_cmd = app.add_subcommand("batch", "Run many scenarios or a sweep, each in its own worker process");
  batch_cmd->add_option("scenarios", batch.inputs, "Scenario files and batch files (YAML with runs:/grid:/scenarios:)");
  batch_cmd->add_option("--jobs,-j", batch.jobs, "Worker processes at once (default: available CPUs)");
  batch_cmd->add_option("--shard", batch.shard, "Run the i-th of N round-robin slices of the run list (i/N, 0-based)");
  batch_cmd->add_option("--out", batch.out_dir, "Output directory (default results/batch-<name>-<UTC>/)");
  batch_cmd->add_flag("--resume", batch.resume, "Skip runs whose summary.json is complete; run the rest");
  batch_cmd->add_option("--junit", batch.junit, "Write JUnit XML, one testcase per run");
  batch_cmd->add_option("--set", batch.overrides, "Override a scenario key in every run: key=value")
      ->take_all()
      ->allow_extra_args(false);
  batch_cmd->add_option("--timeout-s", batch.timeout_s, "Per-run wall timeout (default: batch file's, else 900 s)");
  batch_cmd->add_flag("--list", batch.list, "Print the run list (ids and overrides) and exit");
  batch_cmd->add_flag("--full-duration", batch.full_duration,
                      "Run every run to its duration_s even once its verdict is settled");
  bool batch_report = false;
  batch_cmd->add_flag("--report", batch_report,
                      "When the batch ends, write DIR/batch.html and report.html in each run directory");
  dlmsim::batch::MergeOptions merge;
  auto* merge_cmd = batch_cmd->add_subcommand("merge", "Merge shard outputs into one set of aggregates");
  merge_cmd->add_option("dirs", merge.dirs, "Shard output directories")->required();
  merge_cmd->add_option("--out", merge.out_dir, "Output directory for the merged aggregates")->required();
  merge_cmd->add_option("--junit", merge.junit, "Write JUnit XML, one testcase per run");
  bool merge_report = false;
  merge_cmd->add_flag("--report", merge_report, "Write OUT/batch.html and report.html in each run directory");

  dlmsim::app::ReportOptions report;
  auto* report_cmd = app.add_subcommand(
      "report", "Write a self-contained HTML page of a run (DIR/report.html) or a batch (DIR/batch.html)");
  report_cmd->add_option("dir", report.dir, "Run directory or batch directory")->required();
  report_cmd->add_option("--out", report.out, "Output page, FILE.html (default: in DIR)");
  report_cmd->add_option("--jobs,-j", report.jobs, "For a batch: run pages made at once (default: available CPUs)");

  dlmsim::batch::BaselineOptions baseline;
  auto* baseline_cmd = app.add_subcommand(
      "baseline", "Run the scenario catalogue and write (--out) or check (--check) the regression baseline");
  baseline_cmd->add_option("--out", baseline.out, "Write the baseline to FILE (results/baseline.json)");
  baseline_cmd->add_option("--check", baseline.check,
                           "Compare the catalogue with the baseline FILE; exit 1 on a change");
  baseline_cmd->add_option("--scenarios", baseline.scenario_dir,
                           "Catalogue directory (default: the source's scenarios/)");
  baseline_cmd->add_option("--jobs,-j", baseline.jobs, "Worker processes at once (default: available CPUs)");
  baseline_cmd->add_flag("--keep", baseline.keep, "Keep the catalogue's run directories (printed)");
  baseline_cmd->add_option("--batch-dir", baseline.batch_dir,
                           "Write the catalogue's batch to DIR (replacing it) and keep it there");
  baseline_cmd->add_option("--source-commit", baseline.source_commit, "Source revision to record in the baseline");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : dlmsim::kExitInput;
  }
  try {
    if (*run_cmd) return RunWithMedia(run, run_video, run_plots);
    if (*render_cmd) {
      // SIGINT/SIGTERM stop the render at its next frame; it removes its partial file.
      const dlmsim::app::InterruptWatch interrupts;
      render.stop_signal = interrupts.flag();
      const dlmsim::render::VideoStats stats = dlmsim::render::RenderVideo(render);
      std::cout << dlmsim::render::DescribeVideo(render, stats) << "\n";
      return dlmsim::kExitPass;
    }
    if (*live_cmd) return dlmsim::app::LiveCommand(live);
    if (*view_cmd) return dlmsim::app::ViewCommand(view);
    if (*gains_cmd) return dlmsim::app::GainsCommand(gains);
    if (*validate_cmd) return dlmsim::app::ValidateCommand(files);
    if (*report_cmd) return dlmsim::app::ReportCommand(report);
    if (*merge_cmd) {
      if (!batch.inputs.empty()) throw dlmsim::InputError("batch merge: scenarios given before 'merge'");
      if (merge_report) merge.report = dlmsim::app::WriteBatchReport;
      return dlmsim::batch::MergeCommand(merge);
    }
    if (*batch_cmd) {
      if (batch_report) batch.report = dlmsim::app::WriteBatchReport;
      return dlmsim::batch::BatchCommand(batch);
    }
    if (*baseline_cmd) return dlmsim::batch::BaselineCommand(baseline);
  } catch (const dlmsim::InputError& e) {
    std::cerr << "dlmsim: " << e.what() << "\n";
    return dlmsim::kExitInput;
  } catch (const dlmsim::RuntimeError& e) {
    std::cerr << "dlmsim: " << e.what() << "\n";
    return dlmsim::kExitRuntime;
  } catch (const std::exception& e) {
    std::cerr << "dlmsim: internal error: " << e.what() << "\n";
    return dlmsim::kExitRuntime;
  }
  return dlmsim::kExitInput;
}
