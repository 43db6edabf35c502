<?xml version="1.0"?>
<!-- SATYRR-like wheeled humanoid (dlmsim). Source of truth for the controller model and the
     generated MuJoCo robot. Frame: x forward, y left, z up; base_link origin at the wheel-axle
     midpoint. Legs are rigid (fixed joints): the reduced model is a cart-pole body on two wheels.
     Total mass 12.6 kg; whole-robot CoM 0.426 m above the axle at the zero arm pose. -->
<robot name="satyrr">
  <material name="body"><color rgba="0.75 0.75 0.78 1"/></material>
  <material name="dark"><color rgba="0.15 0.15 0.17 1"/></material>
  <material name="accent"><color rgba="0.85 0.35 0.1 1"/></material>
  <material name="hand"><color rgba="0.2 0.45 0.8 1"/></material>
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.00058" ixy="0" ixz="0" iyy="0.00025" iyz="0" izz="0.00065"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <geometry><box size="0.08 0.14 0.06"/></geometry>
      <material name="dark"/>
    </visual>
  </link>
  <link name="l_shin">
    <inertial>
      <origin xyz="0.02 0 0.0725" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0006025" ixy="0" ixz="0" iyy="0.0006025" iyz="0" izz="8e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.02 0 0.0725" rpy="0 0.2705 0"/>
      <geometry><box size="0.04 0.04 0.15"/></geometry>
      <material name="body"/>
    </visual>
  </link>
  <joint name="l_shin_fixed" type="fixed">
    <parent link="base_link"/>
    <child link="l_shin"/>
    <origin xyz="0 0.085 0" rpy="0 0 0"/>
  </joint>
  <link name="l_thigh">
    <inertial>
      <origin xyz="-0.02 0 0.0725" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000613125" ixy="0" ixz="0" iyy="0.000613125" iyz="0" izz="0.00010125"/>
    </inertial>
    <visual>
      <origin xyz="-0.02 0 0.0725" rpy="0 -0.2705 0"/>
      <geometry><box size="0.045 0.045 0.15"/></geometry>
      <material name="body"/>
    </visual>
  </link>
  <joint name="l_knee_fixed" type="fixed">
    <parent link="l_shin"/>
    <child link="l_thigh"/>
    <origin xyz="0.04 0 0.145" rpy="0 0 0"/>
  </joint>
  <link name="l_wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.53"/>
      <inertia ixx="0.00051675" ixy="0" ixz="0" iyy="0.000954" iyz="0" izz="0.00051675"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.03"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.03"/></geometry>
    </collision>
  </link>
  <joint name="l_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="l_wheel"/>
    <origin xyz="0 0.115 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="7" velocity="60"/>
  </joint>
  <link name="r_shin">
    <inertial>
      <origin xyz="0.02 0 0.0725" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0006025" ixy="0" ixz="0" iyy="0.0006025" iyz="0" izz="8e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.02 0 0.0725" rpy="0 0.2705 0"/>
      <geometry><box size="0.04 0.04 0.15"/></geometry>
      <material name="body"/>
    </visual>
  </link>
  <joint name="r_shin_fixed" type="fixed">
    <parent link="base_link"/>
    <child link="r_shin"/>
    <origin xyz="0 -0.085 0" rpy="0 0 0"/>
  </joint>
  <link name="r_thigh">
    <inertial>
      <origin xyz="-0.02 0 0.0725" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.000613125" ixy="0" ixz="0" iyy="0.000613125" iyz="0" izz="0.00010125"/>
    </inertial>
    <visual>
      <origin xyz="-0.02 0 0.0725" rpy="0 -0.2705 0"/>
      <geometry><box size="0.045 0.045 0.15"/></geometry>
      <material name="body"/>
    </visual>
  </link>
  <joint name="r_knee_fixed" type="fixed">
    <parent link="r_shin"/>
    <child link="r_thigh"/>
    <origin xyz="0.04 0 0.145" rpy="0 0 0"/>
  </joint>
  <link name="r_wheel">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.53"/>
      <inertia ixx="0.00051675" ixy="0" ixz="0" iyy="0.000954" iyz="0" izz="0.00051675"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.03"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.03"/></geometry>
    </collision>
  </link>
  <joint name="r_wheel_joint" type="continuous">
    <parent link="base_link"/>
    <child link="r_wheel"/>
    <origin xyz="0 -0.115 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit effort="7" velocity="60"/>
  </joint>
  <link name="torso">
    <inertial>
      <origin xyz="0 0 0.2622" rpy="0 0 0"/>
      <mass value="7.58"/>
      <inertia ixx="0.118" ixy="0" ixz="0" iyy="0.105" iyz="0" izz="0.0336"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.155" rpy="0 0 0"/>
      <geometry><box size="0.14 0.2 0.31"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.155" rpy="0 0 0"/>
      <geometry><box size="0.14 0.2 0.31"/></geometry>
    </collision>
    <visual>
      <origin xyz="0.01 0 0.37" rpy="0 0 0"/>
      <geometry><box size="0.1 0.12 0.1"/></geometry>
      <material name="accent"/>
    </visual>
    <collision>
      <origin xyz="0.01 0 0.37" rpy="0 0 0"/>
      <geometry><box size="0.1 0.12 0.1"/></geometry>
    </collision>
  </link>
  <joint name="torso_fixed" type="fixed">
    <parent link="base_link"/>
    <child link="torso"/>
    <origin xyz="0 0 0.29" rpy="0 0 0"/>
  </joint>
  <link name="l_shoulder_yaw_link">
    <inertial>
      <origin xyz="0 0.02 0" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.00025" ixy="0" ixz="0" iyy="0.00025" iyz="0" izz="0.00025"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.035"/></geometry>
      <material name="dark"/>
    </visual>
  </link>
  <joint name="l_shoulder_yaw" type="revolute">
    <parent link="torso"/>
    <child link="l_shoulder_yaw_link"/>
    <origin xyz="0 0.135 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.66" upper="0.66" effort="20" velocity="10"/>
  </joint>
  <link name="l_shoulder_roll_link">
    <inertial>
      <origin xyz="0 0.02 -0.02" rpy="0 0 0"/>
      <mass value="0.23"/>
      <inertia ixx="0.00023" ixy="0" ixz="0" iyy="0.00023" iyz="0" izz="0.00023"/>
    </inertial>
    <visual>
      <origin xyz="0 0.015 -0.015" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
      <material name="dark"/>
    </visual>
  </link>
  <joint name="l_shoulder_roll" type="revolute">
    <parent link="l_shoulder_yaw_link"/>
    <child link="l_shoulder_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.16" upper="1.57" effort="20" velocity="10"/>
  </joint>
  <link name="l_upper_arm">
    <inertial>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <mass value="0.59"/>
      <inertia ixx="0.00216904" ixy="0" ixz="0" iyy="0.00216904" iyz="0" izz="0.000245833"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.102" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.16"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.102" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.16"/></geometry>
    </collision>
  </link>
  <joint name="l_shoulder_pitch" type="revolute">
    <parent link="l_shoulder_roll_link"/>
    <child link="l_upper_arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.23" upper="1.07" effort="20" velocity="10"/>
  </joint>
  <link name="l_forearm">
    <inertial>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <mass value="0.11"/>
      <inertia ixx="0.000194333" ixy="0" ixz="0" iyy="0.000194333" iyz="0" izz="2.93333e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.09"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.09"/></geometry>
    </collision>
  </link>
  <joint name="l_elbow" type="revolute">
    <parent link="l_upper_arm"/>
    <child link="l_forearm"/>
    <origin xyz="0 0 -0.204" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.58" upper="0.1" effort="10" velocity="10"/>
  </joint>
  <link name="l_hand">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="2.08333e-05" ixy="0" ixz="0" iyy="2.08333e-05" iyz="0" izz="2.08333e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.05"/></geometry>
      <material name="hand"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.05"/></geometry>
    </collision>
  </link>
  <joint name="l_hand_fixed" type="fixed">
    <parent link="l_forearm"/>
    <child link="l_hand"/>
    <origin xyz="0 0 -0.14" rpy="0 0 0"/>
  </joint>
  <link name="r_shoulder_yaw_link">
    <inertial>
      <origin xyz="0 -0.02 0" rpy="0 0 0"/>
      <mass value="0.25"/>
      <inertia ixx="0.00025" ixy="0" ixz="0" iyy="0.00025" iyz="0" izz="0.00025"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.035"/></geometry>
      <material name="dark"/>
    </visual>
  </link>
  <joint name="r_shoulder_yaw" type="revolute">
    <parent link="torso"/>
    <child link="r_shoulder_yaw_link"/>
    <origin xyz="0 -0.135 0.2" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.66" upper="0.66" effort="20" velocity="10"/>
  </joint>
  <link name="r_shoulder_roll_link">
    <inertial>
      <origin xyz="0 -0.02 -0.02" rpy="0 0 0"/>
      <mass value="0.23"/>
      <inertia ixx="0.00023" ixy="0" ixz="0" iyy="0.00023" iyz="0" izz="0.00023"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.015 -0.015" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
      <material name="dark"/>
    </visual>
  </link>
  <joint name="r_shoulder_roll" type="revolute">
    <parent link="r_shoulder_yaw_link"/>
    <child link="r_shoulder_roll_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-1.57" upper="0.16" effort="20" velocity="10"/>
  </joint>
  <link name="r_upper_arm">
    <inertial>
      <origin xyz="0 0 -0.09" rpy="0 0 0"/>
      <mass value="0.59"/>
      <inertia ixx="0.00216904" ixy="0" ixz="0" iyy="0.00216904" iyz="0" izz="0.000245833"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.102" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.16"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.102" rpy="0 0 0"/>
      <geometry><cylinder radius="0.025" length="0.16"/></geometry>
    </collision>
  </link>
  <joint name="r_shoulder_pitch" type="revolute">
    <parent link="r_shoulder_roll_link"/>
    <child link="r_upper_arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.23" upper="1.07" effort="20" velocity="10"/>
  </joint>
  <link name="r_forearm">
    <inertial>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <mass value="0.11"/>
      <inertia ixx="0.000194333" ixy="0" ixz="0" iyy="0.000194333" iyz="0" izz="2.93333e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.09"/></geometry>
      <material name="body"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.06" rpy="0 0 0"/>
      <geometry><cylinder radius="0.02" length="0.09"/></geometry>
    </collision>
  </link>
  <joint name="r_elbow" type="revolute">
    <parent link="r_upper_arm"/>
    <child link="r_forearm"/>
    <origin xyz="0 0 -0.204" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.58" upper="0.1" effort="10" velocity="10"/>
  </joint>
  <link name="r_hand">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.05"/>
      <inertia ixx="2.08333e-05" ixy="0" ixz="0" iyy="2.08333e-05" iyz="0" izz="2.08333e-05"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.05"/></geometry>
      <material name="hand"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><box size="0.05 0.05 0.05"/></geometry>
    </collision>
  </link>
  <joint name="r_hand_fixed" type="fixed">
    <parent link="r_forearm"/>
    <child link="r_hand"/>
    <origin xyz="0 0 -0.14" rpy="0 0 0"/>
  </joint>
</robot>
