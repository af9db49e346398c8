<robot name="arm">
  <link name="base"/>
  <link name="l1"/>
  <link name="l2"/>
  <link name="flange"/>
  <link name="sensor"/>
  <link name="tcp"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" velocity="1.5" effort="10"/>
  </joint>
  <joint name="j2" type="continuous">
    <parent link="l1"/><child link="l2"/>
    <origin xyz="0.2 0 0" rpy="1.5707963 0 0"/><axis xyz="0 1 0"/>
    <limit velocity="2" effort="10"/>
  </joint>
  <joint name="flange_joint" type="fixed">
    <parent link="l2"/><child link="flange"/><origin xyz="0 0 0.05"/>
  </joint>
  <joint name="sensor_joint" type="fixed">
    <parent link="flange"/><child link="sensor"/><origin xyz="0 0 0.01" rpy="0 0 3.14159"/>
  </joint>
  <joint name="tcp_joint" type="fixed">
    <parent link="sensor"/><child link="tcp"/><origin xyz="0 0 0.12"/>
  </joint>
</robot>
