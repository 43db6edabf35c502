// Closed-loop step of station keeping vs bare mj_step of the same compiled model.
// tools/bench prints BM_StepRatio's ratio (bare / closed loop; 1.0 means the loop costs
// nothing extra).
#include <time.h>

#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include "scenario/scenario.h"
#include "sim/simulation.h"

namespace {

dlmsim::scenario::Scenario StationKeeping() {
  return dlmsim::scenario::LoadScenario(std::string(DLMSIM_SOURCE_DIR) + "/scenarios/station_keeping.yaml",
                                        {"duration_s=3600", "disturbance.push.t_s=-1"});
}

// The full loop: pilot, HMI pendulum, link, controller, plant, grader, log.
void BM_ClosedLoopStep(benchmark::State& state) {
  dlmsim::sim::Simulation sim(StationKeeping(), dlmsim::sim::DefaultPaths());
  for (int i = 0; i < 1000; ++i) sim.Step();  // settle
  for (auto _ : state) sim.Step();
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ClosedLoopStep)->MinTime(2.0);

// Thread CPU time (s): the step is single-threaded, and on a shared machine wall time also
// counts the time other processes hold the core.
double ThreadCpuS() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// The headline ratio, bare mj_step / closed-loop step, measured interleaved: blocks of
// kBlock closed-loop steps alternate with kBlock bare mj_steps of the same compiled model
// from the same state (torques held), so both see the same machine. Timing the two in
// separate benchmarks let the VM's load drift between them (three runs gave 0.70–1.18).
// After each bare block the closed loop's own state is put back, so the run goes on as if
// the bare block never happened.
void BM_StepRatio(benchmark::State& state) {
  constexpr int kBlock = 100;
  dlmsim::sim::Simulation sim(StationKeeping(), dlmsim::sim::DefaultPaths());
  for (int i = 0; i < 1000; ++i) sim.Step();  // settle
  const mjModel* m = sim.plant().model();
  mjData* d = sim.mutable_plant().mutable_data();
  mjData* start = mj_makeData(m);
  mjData* after = mj_makeData(m);
  double closed_s = 0.0, bare_s = 0.0;
  long steps = 0;
  for (auto _ : state) {
    mj_copyData(start, m, d);
    const double t0 = ThreadCpuS();
    for (int i = 0; i < kBlock; ++i) sim.Step();
    const double t1 = ThreadCpuS();
    mj_copyData(after, m, d);
    mj_copyData(d, m, start);
    const double t2 = ThreadCpuS();
    for (int i = 0; i < kBlock; ++i) mj_step(m, d);
    const double t3 = ThreadCpuS();
    mj_copyData(d, m, after);
    closed_s += t1 - t0;
    bare_s += t3 - t2;
    steps += kBlock;
  }
  mj_deleteData(after);
  mj_deleteData(start);
  state.counters["closed_us"] = 1e6 * closed_s / static_cast<double>(steps);
  state.counters["bare_us"] = 1e6 * bare_s / static_cast<double>(steps);
  state.counters["ratio"] = closed_s > 0.0 ? bare_s / closed_s : 0.0;
}
BENCHMARK(BM_StepRatio)->MinTime(2.0);

// Components of the loop's overhead, to see where the closed loop's extra time goes.
void BM_OperatorPendulumStep(benchmark::State& state) {
  dlmsim::hmi::OperatorPendulum hmi(dlmsim::sim::DefaultPaths().model_dir + "/hmi.xml", {});
  dlmsim::HapticFeedback fb;
  for (auto _ : state) hmi.Step(0.0, 0.0, fb);
}
BENCHMARK(BM_OperatorPendulumStep);

void BM_ControllerUpdate(benchmark::State& state) {
  dlmsim::sim::Simulation sim(StationKeeping(), dlmsim::sim::DefaultPaths());
  for (int i = 0; i < 1000; ++i) sim.Step();
  dlmsim::control::RobotController ctrl(sim.robot_model(), dlmsim::control::DefaultControllerConfig(sim.robot_model()));
  dlmsim::RobotSensors s;
  sim.plant().ReadSensors(&s);
  ctrl.Reset(s);
  dlmsim::HmiSample h;
  dlmsim::Command c;
  dlmsim::HapticFeedback fb;
  for (auto _ : state) {
    ctrl.Update(s, h, &c, &fb);
    benchmark::DoNotOptimize(c);
  }
}
BENCHMARK(BM_ControllerUpdate);

}  // namespace

BENCHMARK_MAIN();
