<?xml version="1.0"?>
<!--
  ABB YuMi (IRB 14000), both arms, as used by wrench_balancing: each arm with a wrist
  force-torque sensor, a SmartGripper and the tool centre point (TCP) as links.

  Written for this library from the kinematic numbers of its built-in model
  (include/wrench_balancing/motion/yumi_model.hpp); those numbers were gathered from public YuMi
  robot descriptions and ABB's product specification. Loaded through wrench_balancing::urdf, the
  chains yumi_body -> gripper_<r|l>_tcp reproduce motion::YumiModel's forward kinematics (link 7,
  sensor frame, TCP) to 1e-9 (tests/urdf/yumi_urdf_test.cpp).

  Conventions
  - Base frame: yumi_body. Every arm joint turns about its child link's z axis; origins are
    parent -> child, xyz [m], rpy [rad] (fixed axes: R = Rz(yaw) Ry(pitch) Rx(roll)).
  - Links and joints in CHAIN order: yumi_link_k_<r|l> is the k-th link of the chain. Joint names
    keep ABB's axis numbers, so the third joint of the chain is yumi_joint_7_<r|l> (ABB axis 7).
  - Right arm = arm 1 of the paper (tray's -x side); left arm = arm 2.
  - Limits: ABB's position ranges and maximum axis speeds (180 deg/s for ABB axes 1, 2, 7, 3;
    400 deg/s for 4, 5, 6). ABB publishes no joint torques: effort="0" means "unknown" here (the
    library does not read it). No acceleration limits are published either.
  - Kinematics first: the arm links carry no inertia (none is published that we could check);
    the sensor and the gripper carry their masses for tool gravity compensation.

  Chains for the loader: base_link yumi_body, tip_link gripper_r_tcp (or yumi_link_7_r), sensor
  link yumi_ft_sensor_r; the same with _l for the left arm.
-->
<robot name="yumi">
  <link name="yumi_body"/>

  <!-- ===================== right arm (arm 1 of the paper) ===================== -->
  <link name="yumi_link_1_r"/>
  <link name="yumi_link_2_r"/>
  <link name="yumi_link_3_r"/>
  <link name="yumi_link_4_r"/>
  <link name="yumi_link_5_r"/>
  <link name="yumi_link_6_r"/>
  <link name="yumi_link_7_r"/>
  <joint name="yumi_joint_1_r" type="revolute">  <!-- chain joint 1, ABB axis 1 -->
    <parent link="yumi_body"/>
    <child link="yumi_link_1_r"/>
    <origin xyz="0.05355 -0.07250 0.41492" rpy="-0.9795 -0.5682 -2.3155"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.940879789610445" upper="2.940879789610445" velocity="3.141592653589793" effort="0"/>
  </joint>
  <joint name="yumi_joint_2_r" type="revolute">  <!-- chain joint 2, ABB axis 2 -->
    <parent link="yumi_link_1_r"/>
    <child link="yumi_link_2_r"/>
    <origin xyz="0.03 0 0.1" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.504547476611863" upper="0.7592182246175333" velocity="3.141592653589793" effort="0"/>
  </joint>
  <joint name="yumi_joint_7_r" type="revolute">  <!-- chain joint 3, ABB axis 7 -->
    <parent link="yumi_link_2_r"/>
    <child link="yumi_link_3_r"/>
    <origin xyz="-0.03 0.17283 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.940879789610445" upper="2.940879789610445" velocity="3.141592653589793" effort="0"/>
  </joint>
  <joint name="yumi_joint_3_r" type="revolute">  <!-- chain joint 4, ABB axis 3 -->
    <parent link="yumi_link_3_r"/>
    <child link="yumi_link_4_r"/>
    <origin xyz="-0.04188 0 0.07873" rpy="1.5707963267948966 -1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.155481626212997" upper="1.3962634015954636" velocity="3.141592653589793" effort="0"/>
  </joint>
  <joint name="yumi_joint_4_r" type="revolute">  <!-- chain joint 5, ABB axis 4 -->
    <parent link="yumi_link_4_r"/>
    <child link="yumi_link_5_r"/>
    <origin xyz="0.0405 0.16461 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-5.061454830783555" upper="5.061454830783555" velocity="6.981317007977318" effort="0"/>
  </joint>
  <joint name="yumi_joint_5_r" type="revolute">  <!-- chain joint 6, ABB axis 5 -->
    <parent link="yumi_link_5_r"/>
    <child link="yumi_link_6_r"/>
    <origin xyz="-0.027 0 0.10039" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.53588974175501" upper="2.4085543677521746" velocity="6.981317007977318" effort="0"/>
  </joint>
  <joint name="yumi_joint_6_r" type="revolute">  <!-- chain joint 7, ABB axis 6 -->
    <parent link="yumi_link_6_r"/>
    <child link="yumi_link_7_r"/>
    <origin xyz="0.027 0.029 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.9968039870670142" upper="3.9968039870670142" velocity="6.981317007977318" effort="0"/>
  </joint>

  <!-- Wrist F/T sensor: frame S has link 7's axes, origin on the sensor's tool-side face. -->
  <link name="yumi_ft_sensor_r">
    <!-- about 0.35 kg (unverified); inertia of a 40 mm radius cylinder, 66 mm high (approximate) -->
    <inertial>
      <origin xyz="0 0 -0.033" rpy="0 0 0"/>
      <mass value="0.35"/>
      <inertia ixx="2.67e-4" ixy="0" ixz="0" iyy="2.67e-4" iyz="0" izz="2.8e-4"/>
    </inertial>
  </link>
  <joint name="yumi_ft_sensor_joint_r" type="fixed">
    <parent link="yumi_link_7_r"/>
    <child link="yumi_ft_sensor_r"/>
    <origin xyz="0 0 0.066" rpy="0 0 0"/>
  </joint>

  <!-- SmartGripper base: mounted 7 mm out, turned half a turn about z. -->
  <link name="gripper_r_base">
    <!-- 0.230 kg; COM (8.2, 11.7, 52.0) mm in the flange frame, here in the gripper base frame;
         inertia of a 70 x 50 x 90 mm box (approximate) -->
    <inertial>
      <origin xyz="-0.0082 -0.0117 0.045" rpy="0 0 0"/>
      <mass value="0.230"/>
      <inertia ixx="2.03e-4" ixy="0" ixz="0" iyy="2.49e-4" iyz="0" izz="1.42e-4"/>
    </inertial>
  </link>
  <joint name="gripper_r_mount_joint" type="fixed">
    <parent link="yumi_ft_sensor_r"/>
    <child link="gripper_r_base"/>
    <origin xyz="0 0 0.007" rpy="0 0 3.141592653589793"/>
  </joint>

  <!-- TCP (frame G): between the finger pads, 0.130 m along the gripper's z (the finger joints
       are at 0.0837 m, the 52 mm fingers end at about 0.136 m, the pads' contact centre is taken
       6 mm behind the tips). z = approach, x = closing direction. -->
  <link name="gripper_r_tcp"/>
  <joint name="gripper_r_tcp_joint" type="fixed">
    <parent link="gripper_r_base"/>
    <child link="gripper_r_tcp"/>
    <origin xyz="0 0 0.130" rpy="0 0 0"/>
  </joint>

  <!-- Fingers: each travels 0 (closed) ... 25 mm (open) along the gripper's x; the second one
       mirrors the first. Not part of the arm chain. -->
  <link name="gripper_r_finger_r"/>
  <link name="gripper_r_finger_l"/>
  <joint name="gripper_r_joint" type="prismatic">
    <parent link="gripper_r_base"/>
    <child link="gripper_r_finger_r"/>
    <origin xyz="0 0 0.0837" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.025" velocity="0.025" effort="20"/>
  </joint>
  <joint name="gripper_r_joint_m" type="prismatic">
    <parent link="gripper_r_base"/>
    <child link="gripper_r_finger_l"/>
    <origin xyz="0 0 0.0837" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.025" velocity="0.025" effort="20"/>
    <mimic joint="gripper_r_joint" multiplier="1" offset="0"/>
  </joint>

  <!-- ===================== left arm (arm 2 of the paper) ===================== -->
  <link name="yumi_link_1_l"/>
  <link name="yumi_link_2_l"/>
  <link name="yumi_link_3_l"/>
  <link name="yumi_link_4_l"/>
  <link name="yumi_link_5_l"/>
  <link name="yumi_link_6_l"/>
  <link name="yumi_link_7_l"/>
  <joint name="yumi_joint_1_l" type="revolute">  <!-- chain joint 1, ABB axis 1 -->
    <parent link="yumi_body"/>
    <child link="yumi_link_1_l"/>
    <origin xyz="0.05355 0.07250 0.41492" rpy="0.9781 -0.5716 2.3180"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.940879789610445" upper="2.940879789610445" velocity="3.141592653589793" effort="0"/>
  </joint>
  <joint name="yumi_joint_2_l" type="revolute">  <!-- chain joint 2, ABB axis 2 -->
    <parent link="yumi_link_1_l"/>
    <child link="yumi_link_2_l"/>
    <origin xyz="0.03 0 0.1" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.504547476611863" upper="0.7592182246175333" velocity="3.141592653589793" effort="0"/>
  </joint>
  <joint name="yumi_joint_7_l" type="revolute">  <!-- chain joint 3, ABB axis 7 -->
    <parent link="yumi_link_2_l"/>
    <child link="yumi_link_3_l"/>
    <origin xyz="-0.03 0.17283 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.940879789610445" upper="2.940879789610445" velocity="3.141592653589793" effort="0"/>
  </joint>
  <joint name="yumi_joint_3_l" type="revolute">  <!-- chain joint 4, ABB axis 3 -->
    <parent link="yumi_link_3_l"/>
    <child link="yumi_link_4_l"/>
    <origin xyz="-0.04188 0 0.07873" rpy="1.5707963267948966 -1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.155481626212997" upper="1.3962634015954636" velocity="3.141592653589793" effort="0"/>
  </joint>
  <joint name="yumi_joint_4_l" type="revolute">  <!-- chain joint 5, ABB axis 4 -->
    <parent link="yumi_link_4_l"/>
    <child link="yumi_link_5_l"/>
    <origin xyz="0.0405 0.16461 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-5.061454830783555" upper="5.061454830783555" velocity="6.981317007977318" effort="0"/>
  </joint>
  <joint name="yumi_joint_5_l" type="revolute">  <!-- chain joint 6, ABB axis 5 -->
    <parent link="yumi_link_5_l"/>
    <child link="yumi_link_6_l"/>
    <origin xyz="-0.027 0 0.10039" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.53588974175501" upper="2.4085543677521746" velocity="6.981317007977318" effort="0"/>
  </joint>
  <joint name="yumi_joint_6_l" type="revolute">  <!-- chain joint 7, ABB axis 6 -->
    <parent link="yumi_link_6_l"/>
    <child link="yumi_link_7_l"/>
    <origin xyz="0.027 0.029 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.9968039870670142" upper="3.9968039870670142" velocity="6.981317007977318" effort="0"/>
  </joint>

  <!-- Wrist F/T sensor: frame S has link 7's axes, origin on the sensor's tool-side face. -->
  <link name="yumi_ft_sensor_l">
    <!-- about 0.35 kg (unverified); inertia of a 40 mm radius cylinder, 66 mm high (approximate) -->
    <inertial>
      <origin xyz="0 0 -0.033" rpy="0 0 0"/>
      <mass value="0.35"/>
      <inertia ixx="2.67e-4" ixy="0" ixz="0" iyy="2.67e-4" iyz="0" izz="2.8e-4"/>
    </inertial>
  </link>
  <joint name="yumi_ft_sensor_joint_l" type="fixed">
    <parent link="yumi_link_7_l"/>
    <child link="yumi_ft_sensor_l"/>
    <origin xyz="0 0 0.066" rpy="0 0 0"/>
  </joint>

  <!-- SmartGripper base: mounted 7 mm out, turned half a turn about z. -->
  <link name="gripper_l_base">
    <!-- 0.230 kg; COM (8.2, 11.7, 52.0) mm in the flange frame, here in the gripper base frame;
         inertia of a 70 x 50 x 90 mm box (approximate) -->
    <inertial>
      <origin xyz="-0.0082 -0.0117 0.045" rpy="0 0 0"/>
      <mass value="0.230"/>
      <inertia ixx="2.03e-4" ixy="0" ixz="0" iyy="2.49e-4" iyz="0" izz="1.42e-4"/>
    </inertial>
  </link>
  <joint name="gripper_l_mount_joint" type="fixed">
    <parent link="yumi_ft_sensor_l"/>
    <child link="gripper_l_base"/>
    <origin xyz="0 0 0.007" rpy="0 0 3.141592653589793"/>
  </joint>

  <!-- TCP (frame G): between the finger pads, 0.130 m along the gripper's z (the finger joints
       are at 0.0837 m, the 52 mm fingers end at about 0.136 m, the pads' contact centre is taken
       6 mm behind the tips). z = approach, x = closing direction. -->
  <link name="gripper_l_tcp"/>
  <joint name="gripper_l_tcp_joint" type="fixed">
    <parent link="gripper_l_base"/>
    <child link="gripper_l_tcp"/>
    <origin xyz="0 0 0.130" rpy="0 0 0"/>
  </joint>

  <!-- Fingers: each travels 0 (closed) ... 25 mm (open) along the gripper's x; the second one
       mirrors the first. Not part of the arm chain. -->
  <link name="gripper_l_finger_r"/>
  <link name="gripper_l_finger_l"/>
  <joint name="gripper_l_joint" type="prismatic">
    <parent link="gripper_l_base"/>
    <child link="gripper_l_finger_r"/>
    <origin xyz="0 0 0.0837" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.025" velocity="0.025" effort="20"/>
  </joint>
  <joint name="gripper_l_joint_m" type="prismatic">
    <parent link="gripper_l_base"/>
    <child link="gripper_l_finger_l"/>
    <origin xyz="0 0 0.0837" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="0.025" velocity="0.025" effort="20"/>
    <mimic joint="gripper_l_joint" multiplier="1" offset="0"/>
  </joint>
</robot>
