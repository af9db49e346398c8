# The paper's tray between two UR5e arms (examples/robots/dual_ur5e.urdf): a second cell, loaded
# from its URDF, that runs the same pipeline as the YuMi (docs/bring_your_own_robot.md walks
# through this file). The load is the built-in demo's: a mug and a box; at 12 s an apple is added
# and the system balances again.
version: 1
name: dual_ur5e
description: the paper's tray held by two UR5e arms; an apple is added at t = 12 s
tray: {size: [0.30, 0.20], thickness: 0.002, mass: 0.186}
gripper:                        # the URDF's generic parallel gripper
  finger_length: 0.052
  finger_width: 0.020
  finger_thickness: 0.008
  palm_length: 0.090
  palm_width: 0.080
  max_opening: 0.085
  max_grip_force: 20
  min_grip_force: 0
  mass: 0.9
objects:
  - {name: mug, mass: 0.150, height: 0.09, box: {centre: [0.06, 0.055], size: [0.08, 0.08]}}
  - {name: box, mass: 0.060, height: 0.04, box: {centre: [-0.03, -0.06], size: [0.06, 0.04]}}
balancing:
  alpha: 10
  beta: 100
  gamma: 1000
  d_min: 0.15
  regions: {preset: sides}      # the two arms reach the whole outline between them
grasps:
  initial:                      # the middle of the short edges, 1 cm inside
    - {p: [-0.14, 0.0], theta_deg: 0}
    - {p: [0.14, 0.0], theta_deg: 180}
robot:
  urdf: ../robots/dual_ur5e.urdf
  base_link: world              # the table top's centre; x from arm 1 to arm 2
  tray_pose: {xyz: [0, 0, 0.30], rpy: [0, 0, 0]}
  payload_kg: 4.7               # the UR5e's 5 kg less the 0.3 kg wrist sensor
  arms:
    - name: right               # arm 1: base at (-0.70, 0, 0) facing +x
      base_link: right_base_link
      tip_link: right_gripper_tcp
      sensor: {link: right_ft_sensor}
      tool_mass_kg: 0.9         # what the sensor carries: the gripper
      tool_com: [0, 0, 0.060]   # in the sensor frame
    - name: left                # arm 2: base at (+0.70, 0, 0) facing -x
      base_link: left_base_link
      tip_link: left_gripper_tcp
      sensor: {link: left_ft_sensor}
      tool_mass_kg: 0.9
      tool_com: [0, 0, 0.060]
estimation: {observation_noise: 0.0001, process_noise: 0.00000001}
simulation:
  seed: 1
  duration_s: 26
  force_noise: 0.02
  torque_noise: 0.002
  events:
    - {t: 12.0, add: {name: apple, mass: 0.060, height: 0.07, box: {centre: [0.04, -0.05], size: [0.07, 0.07]}}}
