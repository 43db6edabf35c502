# A quick batch (4 short runs, a few seconds in all): station keeping for 3 s with the push at
# t = 0.5 s, two push strengths x two seeds. Used by the batch tests and tools/slurm examples.
name: smoke
scenarios: [../station_keeping.yaml]
set:
  duration_s: 3
  disturbance.push.t_s: 0.5
grid:
  disturbance.push.force_n: [[10, 0, 0], [20, 0, 0]]
seeds: [1, 2]
group_by: disturbance.push.force_n
timeout_s: 60
