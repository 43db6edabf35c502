// Video throughput, both presets, over the logged states of a shipped scenario:
//   plain    — ApplyFrame + mj_forward + mjv_updateScene + mjr_render + mjr_readPixels
//   render   — the video's frame (world, operator inset, overlay) + readback, no encoding
//   pipeline — render + encode: frames piped to ffmpeg (libx264) while the next renders
// The passes alternate inside each iteration so that a shared machine's load hits them
// alike; the counters give fps and the ratio pipeline / plain (1.0: encoding, inset and
// overlay cost nothing). Flags besides Google Benchmark's:
//   --clip_s=S (run length, default 4)  --size=WxH (default 640x480)  --reps=N (default 1)
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include "render/ffmpeg_encoder.h"
#include "render/run_renderer.h"
#include "render/subprocess.h"
#include "render/video.h"
#include "sim/state_log.h"

namespace {

using dlmsim::render::Preset;

struct BenchConfig {
  double clip_s = 4.0;
  int width = 640, height = 480;
  int reps = 1;
  std::string run_dir;
  std::string out_dir;
};

double Now() {
  timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

double CpuNow() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

// The comparison loop the issue names, on the renderer's own model, scene and context.
void PlainPass(dlmsim::render::RunRenderer* r, const dlmsim::sim::StateFile& states,
               const std::vector<std::size_t>& schedule, std::vector<unsigned char>* rgb) {
  const mjModel* m = r->model();
  mjData* d = r->data();
  const mjrRect vp = {0, 0, r->width(), r->height()};
  const int base = mj_name2id(m, mjOBJ_BODY, "base_link");
  for (const std::size_t j : schedule) {
    dlmsim::sim::ApplyFrame(states, j, m, d);
    mj_forward(m, d);
    mju_copy3(r->camera()->lookat, d->xpos + 3 * base);
    mjv_updateScene(m, d, r->option(), nullptr, r->camera(), mjCAT_ALL, r->scene());
    mjr_render(vp, r->scene(), r->context());
    mjr_readPixels(rgb->data(), nullptr, vp, r->context());
  }
}

void RenderPass(dlmsim::render::RunRenderer* r, const dlmsim::sim::StateFile& states,
                const std::vector<std::size_t>& schedule, int fps, std::vector<unsigned char>* rgb) {
  for (std::size_t k = 0; k < schedule.size(); ++k) {
    r->Draw(states, schedule[k], k == 0 ? 0.0 : 1.0 / fps);
    r->ReadPixels(rgb->data());
  }
}

void PipelinePass(dlmsim::render::RunRenderer* r, const dlmsim::sim::StateFile& states, int fps, Preset preset,
                  const std::string& out) {
  dlmsim::render::EncoderSettings es;
  es.width = r->width();
  es.height = r->height();
  es.fps = fps;
  es.preset = preset;
  es.out_path = out;
  dlmsim::render::FfmpegEncoder enc(es);
  dlmsim::render::RenderFrames(r, states, fps, &enc);
  enc.Finish();
}

void BM_Video(benchmark::State& state, const BenchConfig* cfg, Preset preset) {
  const dlmsim::sim::StateFile states = dlmsim::sim::ReadStateFile(cfg->run_dir + "/states.bin");
  dlmsim::render::RenderSettings rs;
  rs.width = cfg->width;
  rs.height = cfg->height;
  rs.preset = preset;
  dlmsim::render::RunRenderer r(cfg->run_dir + "/model.xml", dlmsim::render::DefaultModelDir() + "/hmi.xml",
                                states.header, rs);
  const int fps = static_cast<int>(std::lround(states.header.rate_hz));
  const std::vector<std::size_t> schedule = dlmsim::render::VideoFrameStates(states, fps);
  std::vector<unsigned char> rgb(static_cast<std::size_t>(r.width()) * r.height() * 3);
  const std::string out = cfg->out_dir + (preset == Preset::kQuality ? "/bench_quality.mp4" : "/bench_preview.mp4");
  RenderPass(&r, states, schedule, fps, &rgb);  // warm-up: llvmpipe compiles its shaders

  double t_plain = 0, t_render = 0, t_pipe = 0, c_plain = 0, c_render = 0, c_pipe = 0;
  long passes = 0;
  for (auto _ : state) {
    for (int rep = 0; rep < cfg->reps; ++rep, ++passes) {
      for (int k = 0; k < 3; ++k) {
        const int which = static_cast<int>((k + passes) % 3);  // rotate the order
        const double w0 = Now(), c0 = CpuNow();
        if (which == 0) PlainPass(&r, states, schedule, &rgb);
        if (which == 1) RenderPass(&r, states, schedule, fps, &rgb);
        if (which == 2) PipelinePass(&r, states, fps, preset, out);
        const double w = Now() - w0, c = CpuNow() - c0;
        (which == 0 ? t_plain : which == 1 ? t_render : t_pipe) += w;
        (which == 0 ? c_plain : which == 1 ? c_render : c_pipe) += c;
      }
    }
    state.SetIterationTime(t_pipe / passes);
  }
  const double frames = static_cast<double>(schedule.size()) * passes;
  state.counters["frames"] = static_cast<double>(schedule.size());
  state.counters["plain_fps"] = frames / t_plain;
  state.counters["render_fps"] = frames / t_render;
  state.counters["pipeline_fps"] = frames / t_pipe;
  state.counters["ratio_pipeline_plain"] = t_plain / t_pipe;
  state.counters["ratio_pipeline_render"] = t_render / t_pipe;
  // This process's CPU per frame (all its threads; ffmpeg's own CPU is not included).
  state.counters["plain_cpu_ms"] = 1e3 * c_plain / frames;
  state.counters["render_cpu_ms"] = 1e3 * c_render / frames;
  state.counters["pipeline_cpu_ms"] = 1e3 * c_pipe / frames;
  state.SetLabel(std::to_string(r.width()) + "x" + std::to_string(r.height()));
}

bool ParseFlag(const char* arg, const char* name, std::string* value) {
  const std::string a(arg), prefix = std::string("--") + name + "=";
  if (a.rfind(prefix, 0) != 0) return false;
  *value = a.substr(prefix.size());
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  mju_user_warning = [](const char* msg) { std::fprintf(stderr, "MuJoCo warning: %s\n", msg); };
  BenchConfig cfg;
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    std::string v;
    if (i > 0 && ParseFlag(argv[i], "clip_s", &v)) {
      cfg.clip_s = std::atof(v.c_str());
    } else if (i > 0 && ParseFlag(argv[i], "size", &v)) {
      dlmsim::render::ParseSize(v, &cfg.width, &cfg.height);
    } else if (i > 0 && ParseFlag(argv[i], "reps", &v)) {
      cfg.reps = std::max(1, std::atoi(v.c_str()));
    } else {
      rest.push_back(argv[i]);
    }
  }
  int rest_argc = static_cast<int>(rest.size());
  benchmark::Initialize(&rest_argc, rest.data());

  char tmpl[] = "/tmp/dlmsim-render-bench-XXXXXX";
  if (!mkdtemp(tmpl)) return 3;
  cfg.out_dir = tmpl;
  cfg.run_dir = cfg.out_dir + "/run";
  char clip[64], push[64];
  std::snprintf(clip, sizeof(clip), "duration_s=%g", cfg.clip_s);
  std::snprintf(push, sizeof(push), "disturbance.push.t_s=%g", cfg.clip_s / 2);
  const int rc = dlmsim::render::RunToCompletion({DLMSIM_BINARY, "run",
                                                  std::string(DLMSIM_SOURCE_DIR) + "/scenarios/station_keeping.yaml",
                                                  "--set", clip, "--set", push, "--out", cfg.run_dir, "--quiet"});
  if (rc != 0 && rc != 1) {
    std::fprintf(stderr, "render_bench: dlmsim run failed (exit %d)\n", rc);
    return 3;
  }
  benchmark::RegisterBenchmark("BM_Video/quality", BM_Video, &cfg, Preset::kQuality)
      ->UseManualTime()
      ->Iterations(1)
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_Video/preview", BM_Video, &cfg, Preset::kPreview)
      ->UseManualTime()
      ->Iterations(1)
      ->Unit(benchmark::kMillisecond);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::error_code ec;
  std::filesystem::remove_all(cfg.out_dir, ec);
  return 0;
}
