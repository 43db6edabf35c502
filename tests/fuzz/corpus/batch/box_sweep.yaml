# Box mass x friction x 20 seeds (3 x 2 x 20 = 120 runs), grouped by mass.
name: box_sweep
scenarios: [../station_keeping.yaml]
grid:
  world.box.mass_kg: [5.0, 10.5, 20.0]
  world.box.friction: [0.2, 0.5]
seeds: 20
group_by: [world.box.mass_kg]
