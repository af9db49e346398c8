<?xml version="1.0"?>
<!--
  Two UR5e arms on a table, facing each other, each with a wrist force-torque sensor and a
  parallel gripper: the second cell of wrench_balancing (docs/bring_your_own_robot.md walks
  through this file). Written for this library: kinematics, plus the tools' masses.

  Sources of the arm's numbers (each UR5e below uses them unchanged):
  - Universal Robots, "DH Parameters for calculations of kinematics and dynamics" (UR support
    article): d1 = 0.1625, a2 = -0.425, a3 = -0.3922, d4 = 0.1333, d5 = 0.0997, d6 = 0.0996 m,
    alpha = (pi/2, 0, 0, pi/2, -pi/2, 0).
  - The joint origins below are those of UR's ROS descriptions, which write the same numbers as
    URDF origins: ros-industrial/universal_robot and UniversalRobots/Universal_Robots_ROS2_
    Description, ur_description/config/ur5e/default_kinematics.yaml (the default calibration's
    numerical residues, z terms of about 2e-11 m, are dropped) and urdf/ur_macro.xacro (frames
    base_link, base_link_inertia, base, flange, tool0).
  - Limits from the same packages' config/ur5e/joint_limits.yaml, which cite the UR5e user
    manual: +-2 pi on every joint except the elbow, which ROS limits to +-pi (the shoulder blocks
    it beyond); 180 deg/s on every joint; effort 150 N m (shoulder, elbow) and 28 N m (wrists).
    UR publishes no acceleration limits.
  Frames per arm (prefix right_ or left_): base_link (REP-103: x forward, z up), base (UR's
  controller Base frame = DH frame 0 = base_link turned by pi about z), tool0 (UR's tool flange
  frame = DH frame 6, z out of the flange), flange (ROS-Industrial, x out of the flange).
  Check: tool0 in base at q = 0 is (-0.8172, -0.2329, 0.0628) m, at q = (0, -pi/2, 0, -pi/2,
  0, 0) (0, -0.2329, 1.0794) m (tests/urdf/dual_ur5e_urdf_test.cpp, with UR's DH table and KDL).

  Tools (assumed, generic; replace them with your own):
  - Wrist F/T sensor on tool0: 40 mm high, 0.3 kg. Its frame S (link <prefix>ft_sensor) has
    tool0's axes and its origin on the sensor's tool-side face, where the gripper is mounted.
  - Parallel-jaw gripper of the size of common 85 mm-stroke two-finger grippers: 0.9 kg, centre
    of mass 60 mm out; TCP (link <prefix>gripper_tcp, frame G of docs/conventions.md) between
    the finger pads 0.150 m from the mounting face, so 0.190 m from tool0; z = approach
    (palm -> fingertips), fingers close along x, each 0 ... 42.5 mm. Tool mass with the sensor:
    1.2 kg of the UR5e's 5 kg payload.
  The arm links carry no inertia: take UR's description for dynamics.

  Cell layout. world: the table top's centre, z up; x from arm 1 to arm 2.
  - right_ = arm 1 of the paper: base_link at (-0.70, 0, 0), facing +x (as the YuMi's right arm,
    it holds the tray's -x short edge). left_ = arm 2: base_link at (+0.70, 0, 0), facing -x.
  - Tray pose assumed (frame T: centre of the top surface, x along the 300 mm side, z up):
    X_world_T = translation (0, 0, 0.30) m, axes = world axes. The tray is held at the middle of
    its short edges (grasp points 1 cm inside the edges, p_T = (-0.14, 0) and (+0.14, 0)),
    grippers level and pointing at each other, 0.28 m apart.
  - Why 0.70 m: sampled with a simple IK over bases 0.45 ... 0.90 m from the tray centre and
    tray heights 0 ... 0.45 m (grasps every 1 cm, approach normal to the edge, gripper level,
    either way up). Nearer than 0.60 m an arm cannot reach its whole short edge with the
    gripper pointing away from its own base; between 0.60 and 0.70 m it can, but the wrist folds
    in towards the shoulder (smallest singular value of the Jacobian, translation rows divided
    by 0.5 m: 0.12 at 0.60 m, 0.19 at 0.65 m, 0.26 at 0.70 m). At 0.70 m each arm reaches its
    whole short edge and both long edges up to 3 cm past the tray's middle, so the two arms
    together cover the whole perimeter; at 0.75 m they no longer meet in the middle of the long
    edges. Why 0.30 m: between 0.2 and 0.4 m the reach hardly changes; 0.30 m keeps the grippers
    0.14 m above the shoulder axes and every joint axis' origin well above the table top.

  Chains for the loader (wrench_balancing::urdf): base_link world, tip_link right_gripper_tcp
  (or right_tool0 with the TCP given as a frame), sensor link right_ft_sensor; the same with
  left_.
-->
<robot name="dual_ur5e">
  <link name="world"/>
  <!-- The table top; the arms stand on it. -->
  <link name="table"/>
  <joint name="world-table" type="fixed">
    <parent link="world"/>
    <child link="table"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

  <!-- ================ right arm: arm 1 of the paper, at world -x, facing +x ================ -->
  <link name="right_base_link"/>
  <joint name="right_base_mount_joint" type="fixed">
    <parent link="table"/>
    <child link="right_base_link"/>
    <origin xyz="-0.7 0 0" rpy="0 0 0"/>
  </joint>

  <!-- UR controller "Base" frame (DH frame 0): base_link turned half a turn about z. -->
  <link name="right_base"/>
  <joint name="right_base_link-base_fixed_joint" type="fixed">
    <parent link="right_base_link"/>
    <child link="right_base"/>
    <origin xyz="0 0 0" rpy="0 0 3.141592653589793"/>
  </joint>

  <!-- The joint chain starts at base_link_inertia, base_link turned half a turn about z. -->
  <link name="right_base_link_inertia"/>
  <joint name="right_base_link-base_link_inertia" type="fixed">
    <parent link="right_base_link"/>
    <child link="right_base_link_inertia"/>
    <origin xyz="0 0 0" rpy="0 0 3.141592653589793"/>
  </joint>

  <link name="right_shoulder_link"/>
  <joint name="right_shoulder_pan_joint" type="revolute">
    <parent link="right_base_link_inertia"/>
    <child link="right_shoulder_link"/>
    <origin xyz="0 0 0.1625" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="150"/>
  </joint>

  <link name="right_upper_arm_link"/>
  <joint name="right_shoulder_lift_joint" type="revolute">
    <parent link="right_shoulder_link"/>
    <child link="right_upper_arm_link"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="150"/>
  </joint>

  <link name="right_forearm_link"/>
  <joint name="right_elbow_joint" type="revolute">
    <parent link="right_upper_arm_link"/>
    <child link="right_forearm_link"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" velocity="3.141592653589793" effort="150"/>
  </joint>

  <link name="right_wrist_1_link"/>
  <joint name="right_wrist_1_joint" type="revolute">
    <parent link="right_forearm_link"/>
    <child link="right_wrist_1_link"/>
    <origin xyz="-0.3922 0 0.1333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28"/>
  </joint>

  <link name="right_wrist_2_link"/>
  <joint name="right_wrist_2_joint" type="revolute">
    <parent link="right_wrist_1_link"/>
    <child link="right_wrist_2_link"/>
    <origin xyz="0 -0.0997 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28"/>
  </joint>

  <link name="right_wrist_3_link"/>
  <joint name="right_wrist_3_joint" type="revolute">
    <parent link="right_wrist_2_link"/>
    <child link="right_wrist_3_link"/>
    <origin xyz="0 0.0996 0" rpy="1.5707963267948966 3.141592653589793 3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28"/>
  </joint>

  <!-- ROS-Industrial flange (x out of the flange) and UR's tool flange frame tool0 (DH frame 6,
       z out of the flange). -->
  <link name="right_flange"/>
  <joint name="right_wrist_3-flange" type="fixed">
    <parent link="right_wrist_3_link"/>
    <child link="right_flange"/>
    <origin xyz="0 0 0" rpy="0 -1.5707963267948966 -1.5707963267948966"/>
  </joint>
  <link name="right_tool0"/>
  <joint name="right_flange-tool0" type="fixed">
    <parent link="right_flange"/>
    <child link="right_tool0"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
  </joint>

  <!-- Wrist F/T sensor (assumed: 40 mm high, 0.3 kg). Frame S: tool0's axes, origin on the
       sensor's tool-side face. -->
  <link name="right_ft_sensor">
    <inertial>
      <origin xyz="0 0 -0.020" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="2.3e-4" ixy="0" ixz="0" iyy="2.3e-4" iyz="0" izz="3.8e-4"/>
    </inertial>
  </link>
  <joint name="right_ft_sensor_joint" type="fixed">
    <parent link="right_tool0"/>
    <child link="right_ft_sensor"/>
    <origin xyz="0 0 0.040" rpy="0 0 0"/>
  </joint>

  <!-- Parallel gripper (assumed, generic): mounted on the sensor face, 0.9 kg, TCP between the
       finger pads 0.150 m out; z = approach, fingers close along x. -->
  <link name="right_gripper_base">
    <inertial>
      <origin xyz="0 0 0.060" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="1.6e-3" ixy="0" ixz="0" iyy="1.3e-3" iyz="0" izz="9.0e-4"/>
    </inertial>
  </link>
  <joint name="right_gripper_mount_joint" type="fixed">
    <parent link="right_ft_sensor"/>
    <child link="right_gripper_base"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="right_gripper_tcp"/>
  <joint name="right_gripper_tcp_joint" type="fixed">
    <parent link="right_gripper_base"/>
    <child link="right_gripper_tcp"/>
    <origin xyz="0 0 0.150" rpy="0 0 0"/>
  </joint>
  <!-- Fingers: each travels 0 (closed) ... 42.5 mm (open) along the gripper's x; the second one
       mirrors the first. Not part of the arm chain. -->
  <link name="right_gripper_finger_1"/>
  <link name="right_gripper_finger_2"/>
  <joint name="right_gripper_finger_1_joint" type="prismatic">
    <parent link="right_gripper_base"/>
    <child link="right_gripper_finger_1"/>
    <origin xyz="0 0 0.110" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.0425" velocity="0.15" effort="100"/>
  </joint>
  <joint name="right_gripper_finger_2_joint" type="prismatic">
    <parent link="right_gripper_base"/>
    <child link="right_gripper_finger_2"/>
    <origin xyz="0 0 0.110" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.0425" velocity="0.15" effort="100"/>
    <mimic joint="right_gripper_finger_1_joint" multiplier="1" offset="0"/>
  </joint>

  <!-- ================ left arm: arm 2 of the paper, at world +x, facing -x ================ -->
  <link name="left_base_link"/>
  <joint name="left_base_mount_joint" type="fixed">
    <parent link="table"/>
    <child link="left_base_link"/>
    <origin xyz="0.7 0 0" rpy="0 0 3.141592653589793"/>
  </joint>

  <!-- UR controller "Base" frame (DH frame 0): base_link turned half a turn about z. -->
  <link name="left_base"/>
  <joint name="left_base_link-base_fixed_joint" type="fixed">
    <parent link="left_base_link"/>
    <child link="left_base"/>
    <origin xyz="0 0 0" rpy="0 0 3.141592653589793"/>
  </joint>

  <!-- The joint chain starts at base_link_inertia, base_link turned half a turn about z. -->
  <link name="left_base_link_inertia"/>
  <joint name="left_base_link-base_link_inertia" type="fixed">
    <parent link="left_base_link"/>
    <child link="left_base_link_inertia"/>
    <origin xyz="0 0 0" rpy="0 0 3.141592653589793"/>
  </joint>

  <link name="left_shoulder_link"/>
  <joint name="left_shoulder_pan_joint" type="revolute">
    <parent link="left_base_link_inertia"/>
    <child link="left_shoulder_link"/>
    <origin xyz="0 0 0.1625" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="150"/>
  </joint>

  <link name="left_upper_arm_link"/>
  <joint name="left_shoulder_lift_joint" type="revolute">
    <parent link="left_shoulder_link"/>
    <child link="left_upper_arm_link"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="150"/>
  </joint>

  <link name="left_forearm_link"/>
  <joint name="left_elbow_joint" type="revolute">
    <parent link="left_upper_arm_link"/>
    <child link="left_forearm_link"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" velocity="3.141592653589793" effort="150"/>
  </joint>

  <link name="left_wrist_1_link"/>
  <joint name="left_wrist_1_joint" type="revolute">
    <parent link="left_forearm_link"/>
    <child link="left_wrist_1_link"/>
    <origin xyz="-0.3922 0 0.1333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28"/>
  </joint>

  <link name="left_wrist_2_link"/>
  <joint name="left_wrist_2_joint" type="revolute">
    <parent link="left_wrist_1_link"/>
    <child link="left_wrist_2_link"/>
    <origin xyz="0 -0.0997 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28"/>
  </joint>

  <link name="left_wrist_3_link"/>
  <joint name="left_wrist_3_joint" type="revolute">
    <parent link="left_wrist_2_link"/>
    <child link="left_wrist_3_link"/>
    <origin xyz="0 0.0996 0" rpy="1.5707963267948966 3.141592653589793 3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28"/>
  </joint>

  <!-- ROS-Industrial flange (x out of the flange) and UR's tool flange frame tool0 (DH frame 6,
       z out of the flange). -->
  <link name="left_flange"/>
  <joint name="left_wrist_3-flange" type="fixed">
    <parent link="left_wrist_3_link"/>
    <child link="left_flange"/>
    <origin xyz="0 0 0" rpy="0 -1.5707963267948966 -1.5707963267948966"/>
  </joint>
  <link name="left_tool0"/>
  <joint name="left_flange-tool0" type="fixed">
    <parent link="left_flange"/>
    <child link="left_tool0"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
  </joint>

  <!-- Wrist F/T sensor (assumed: 40 mm high, 0.3 kg). Frame S: tool0's axes, origin on the
       sensor's tool-side face. -->
  <link name="left_ft_sensor">
    <inertial>
      <origin xyz="0 0 -0.020" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="2.3e-4" ixy="0" ixz="0" iyy="2.3e-4" iyz="0" izz="3.8e-4"/>
    </inertial>
  </link>
  <joint name="left_ft_sensor_joint" type="fixed">
    <parent link="left_tool0"/>
    <child link="left_ft_sensor"/>
    <origin xyz="0 0 0.040" rpy="0 0 0"/>
  </joint>

  <!-- Parallel gripper (assumed, generic): mounted on the sensor face, 0.9 kg, TCP between the
       finger pads 0.150 m out; z = approach, fingers close along x. -->
  <link name="left_gripper_base">
    <inertial>
      <origin xyz="0 0 0.060" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="1.6e-3" ixy="0" ixz="0" iyy="1.3e-3" iyz="0" izz="9.0e-4"/>
    </inertial>
  </link>
  <joint name="left_gripper_mount_joint" type="fixed">
    <parent link="left_ft_sensor"/>
    <child link="left_gripper_base"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="left_gripper_tcp"/>
  <joint name="left_gripper_tcp_joint" type="fixed">
    <parent link="left_gripper_base"/>
    <child link="left_gripper_tcp"/>
    <origin xyz="0 0 0.150" rpy="0 0 0"/>
  </joint>
  <!-- Fingers: each travels 0 (closed) ... 42.5 mm (open) along the gripper's x; the second one
       mirrors the first. Not part of the arm chain. -->
  <link name="left_gripper_finger_1"/>
  <link name="left_gripper_finger_2"/>
  <joint name="left_gripper_finger_1_joint" type="prismatic">
    <parent link="left_gripper_base"/>
    <child link="left_gripper_finger_1"/>
    <origin xyz="0 0 0.110" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.0425" velocity="0.15" effort="100"/>
  </joint>
  <joint name="left_gripper_finger_2_joint" type="prismatic">
    <parent link="left_gripper_base"/>
    <child link="left_gripper_finger_2"/>
    <origin xyz="0 0 0.110" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.0425" velocity="0.15" effort="100"/>
    <mimic joint="left_gripper_finger_1_joint" multiplier="1" offset="0"/>
  </joint>
</robot>
