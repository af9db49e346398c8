<robot name="yumi">
  <link name="yumi_body"/>
  <link name="yumi_link_1_r"/>
  <link name="yumi_link_2_r"/>
  <link name="yumi_link_3_r"/>
  <link name="yumi_link_4_r"/>
  <link name="yumi_link_5_r"/>
  <link name="yumi_link_6_r"/>
  <link name="yumi_link_7_r"/>
  <joint name="yumi_joint_1_r" type="revolute">
    <parent link="yumi_body"/>
    <child link="yumi_link_1_r"/>
    <origin xyz="0.05355 -0.07250 0.41492" rpy="-0.9795 -0.5682 -2.3155"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.940879789610445" upper="2.940879789610445" velocity="3.141592653589793" effort="0"/>
  </joint>
  <joint name="yumi_joint_2_r" type="revolute">
    <parent link="yumi_link_1_r"/>
    <child link="yumi_link_2_r"/>
    <origin xyz="0.03 0 0.1" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.504547476611863" upper="0.7592182246175333" velocity="3.141592653589793" effort="0"/>
  </joint>
  <joint name="yumi_joint_7_r" type="revolute">
    <parent link="yumi_link_2_r"/>
    <child link="yumi_link_3_r"/>
    <origin xyz="-0.03 0.17283 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.940879789610445" upper="2.940879789610445" velocity="3.141592653589793" effort="0"/>
  </joint>
  <joint name="yumi_joint_3_r" type="revolute">
    <parent link="yumi_link_3_r"/>
    <child link="yumi_link_4_r"/>
    <origin xyz="-0.04188 0 0.07873" rpy="1.5707963267948966 -1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.155481626212997" upper="1.3962634015954636" velocity="3.141592653589793" effort="0"/>
  </joint>
  <joint name="yumi_joint_4_r" type="revolute">
    <parent link="yumi_link_4_r"/>
    <child link="yumi_link_5_r"/>
    <origin xyz="0.0405 0.16461 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-5.061454830783555" upper="5.061454830783555" velocity="6.981317007977318" effort="0"/>
  </joint>
  <joint name="yumi_joint_5_r" type="revolute">
    <parent link="yumi_link_5_r"/>
    <child link="yumi_link_6_r"/>
    <origin xyz="-0.027 0 0.10039" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.53588974175501" upper="2.4085543677521746" velocity="6.981317007977318" effort="0"/>
  </joint>
  <joint name="yumi_joint_6_r" type="revolute">
    <parent link="yumi_link_6_r"/>
    <child link="yumi_link_7_r"/>
    <origin xyz="0.027 0.029 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.9968039870670142" upper="3.9968039870670142" velocity="6.981317007977318" effort="0"/>
  </joint>
  <link name="yumi_ft_sensor_r">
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
  <link name="gripper_r_base">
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
  <link name="gripper_r_tcp"/>
  <joint name="gripper_r_tcp_joint" type="fixed">
    <parent link="gripper_r_base"/>
    <child link="gripper_r_tcp"/>
    <origin xyz="0 0 0.130" rpy="0 0 0"/>
  </joint>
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
</robot>
