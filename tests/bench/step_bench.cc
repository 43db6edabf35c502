// Closed-loop step of station keeping vs bare mj_step of the same compiled model.
// tools/bench prints the ratio (bare / closed loop; 1.0 means the loop costs nothing extra).
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <vector>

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

// mj_step alone on the same compiled model and the same (balanced) state, torques held.
void BM_BareMjStep(benchmark::State& state) {
  dlmsim::sim::Simulation sim(StationKeeping(), dlmsim::sim::DefaultPaths());
  for (int i = 0; i < 1000; ++i) sim.Step();
  const mjModel* m = sim.plant().model();
  mjData* d = sim.mutable_plant().mutable_data();
  // Held torques let the robot drift; restore the balanced state every 200 steps so the
  // contact set stays the same as in the closed loop (the copy is ~50 doubles).
  const std::vector<mjtNum> qpos(d->qpos, d->qpos + m->nq), qvel(d->qvel, d->qvel + m->nv);
  int n = 0;
  for (auto _ : state) {
    mj_step(m, d);
    if (++n == 200) {
      n = 0;
      std::copy(qpos.begin(), qpos.end(), d->qpos);
      std::copy(qvel.begin(), qvel.end(), d->qvel);
    }
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BareMjStep)->MinTime(2.0);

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
