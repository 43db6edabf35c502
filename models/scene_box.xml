<!-- Box-slotting world: floor, the heavy box, one slot bay (two side walls and a backrest),
     an obstacle the pilot cannot see (parked out of the way unless a scenario places it),
     and the robot (generated from satyrr.urdf at build time). Scenario keys move the box,
     the slot, the obstacle and the robot and set the box mass and friction. -->
<mujoco model="dlmsim_box">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.001" integrator="Euler" cone="elliptic"/>
  <!-- The catalogue's runs peak at 13 contacts and 39 constraint rows (box slotting) and 4 and
       17 (the carry); 64 and 256 leave five times that, and a run that fills either fails
       loudly (Simulation::CheckHealth: mjWARN_CONTACTFULL / mjWARN_CNSTRFULL). MuJoCo 2.2.2
       sizes the data's stack from them: 3.1 MB instead of 15.5 MB for 600 rows, which every
       mj_makeData (the compiler's test step included) allocates and clears. -->
  <size nconmax="64" njmax="256"/>
  <visual>
    <global offwidth="1280" offheight="720"/>
    <quality shadowsize="2048"/>
  </visual>
  <include file="satyrr.xml"/>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.32 0.34 0.36" rgb2="0.26 0.28 0.30" width="512" height="512"/>
    <material name="floor" texture="grid" texrepeat="8 8" reflectance="0.1"/>
    <material name="box" rgba="0.72 0.52 0.30 1"/>
    <material name="slot" rgba="0.25 0.55 0.35 1"/>
  </asset>
  <default>
    <!-- World geoms: contype 1, conaffinity 3, so they touch each other and the robot. -->
    <default class="world">
      <geom contype="1" conaffinity="3" condim="3"/>
    </default>
  </default>
  <worldbody>
    <light name="sun" pos="0 0 6" dir="0 0.2 -1" directional="true" castshadow="true" diffuse="0.8 0.8 0.8"/>
    <!-- Floor friction is low so the box's own friction (MuJoCo takes the larger) governs. -->
    <geom name="floor" class="world" type="plane" size="0 0 0.05" material="floor" friction="0.1 0.005 0.0001"/>
    <camera name="overview" pos="-2.0 -3.5 3.0" xyaxes="0.87 -0.5 0 0.28 0.48 0.83"/>
    <camera name="top" pos="1.5 0 7" xyaxes="1 0 0 0 1 0"/>
    <body name="box" pos="0.7 0 0.15">
      <freejoint name="box_root"/>
      <geom name="box_geom" class="world" type="box" size="0.2 0.15 0.15" mass="10.5" material="box" friction="0.35 0.005 0.0001"/>
    </body>
    <!-- The bay's walls and backrest, like the floor and the obstacle, have a low friction so
         that the box's own (cardboard on wood, docs/contact_physics.md) governs under MuJoCo's
         max rule; unset, they were MuJoCo's 1.0. -->
    <!-- Slot frame: origin at the centre of the seated box footprint, opening toward -x.
         Bay 0.38 m wide (0.30 m box + 4 cm clearance per side), backrest inner face at x = +0.20. -->
    <body name="slot" pos="2.5 0.7 0">
      <geom name="slot_backrest" class="world" type="box" size="0.02 0.25 0.15" pos="0.22 0 0.15" friction="0.1 0.005 0.0001" material="slot"/>
      <geom name="slot_wall_left" class="world" type="box" size="0.22 0.02 0.1" pos="0 0.21 0.1" friction="0.1 0.005 0.0001" material="slot"/>
      <geom name="slot_wall_right" class="world" type="box" size="0.22 0.02 0.1" pos="0 -0.21 0.1" friction="0.1 0.005 0.0001" material="slot"/>
      <site name="slot_marker" type="box" size="0.2 0.15 0.001" pos="0 0 0.001" rgba="0.3 0.8 0.4 0.25"/>
    </body>
    <!-- A fixed wall, 1 m tall, its face at the body origin facing -x (for the DCM push). -->
    <body name="wall" pos="0 20 0">
      <geom name="wall_geom" class="world" type="box" size="0.05 1.0 0.5" pos="0.05 0 0.5" rgba="0.55 0.55 0.6 1"/>
    </body>
    <body name="obstacle" pos="0 -20 0">
      <geom name="obstacle_geom" class="world" type="capsule" fromto="0 -0.03 0.19 0 0.03 0.19" size="0.05" friction="0.1 0.005 0.0001" rgba="0.4 0.4 0.4 1"/>
    </body>
  </worldbody>
</mujoco>
