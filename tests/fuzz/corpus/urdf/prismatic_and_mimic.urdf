<robot name="gripper">
  <link name="palm"/>
  <link name="finger_a"/>
  <link name="finger_b"/>
  <joint name="a" type="prismatic">
    <parent link="palm"/><child link="finger_a"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.025" velocity="0.1" effort="20"/>
  </joint>
  <joint name="b" type="prismatic">
    <parent link="palm"/><child link="finger_b"/><axis xyz="-1 0 0"/>
    <limit lower="0" upper="0.025" velocity="0.1" effort="20"/>
    <mimic joint="a" multiplier="1" offset="0"/>
  </joint>
</robot>
