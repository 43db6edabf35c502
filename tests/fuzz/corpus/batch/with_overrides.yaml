--set duration_s=1
--set seed=7
# Push recovery across push strengths and seeds: 3 forces x 4 seeds of station keeping
# (12 runs). `dlmsim batch scenarios/batches/push_sweep.yaml --jobs 2`
name: push_sweep
scenarios: [../station_keeping.yaml]
grid:
  disturbance.push.force_n: [[10, 0, 0], [20, 0, 0], [40, 0, 0]]
seeds: 4
group_by: disturbance.push.force_n
timeout_s: 120
