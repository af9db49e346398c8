# The paper's force-balancing experiments (Sec. IV-1): beta = 0, alpha = 10, gamma = 1000,
# d_min = 0.15 m; each grasp stays on its initial side of the tray (preset "sides").
version: 1
name: paper_force_balancing
description: Balance the forces of a 0.2 kg box placed off-centre on the paper's tray.
tray:
  size: [0.30, 0.20]      # 300 x 200 mm aluminium plate
  thickness: 0.002
  mass: 0.186
objects:
  - name: box
    mass: 0.2               # heavier boxes overload arm 2 before anything moves
    height: 0.05
    box: {centre: [0.06, 0.04], size: [0.06, 0.06], yaw_deg: 0}
balancing:
  alpha: 10
  beta: 0
  gamma: 1000
  d_min: 0.15
  # beta = 0 leaves a whole family of optimal grasps (any pair with the COM halfway along the
  # grasp line); the tie-break solves with beta = 0.01 * alpha = 0.1 to pick the one with a low
  # torque. The paper's successful force runs were those that also lowered the torque. Set it
  # to 0 to solve alpha = 10, beta = 0 exactly.
  torque_tie_break: 0.01
  penalty: smooth
  regions: {preset: sides, exclude_edges: [0]}   # the YuMi cannot reach the far -y edge
grasps:
  initial:
    - {p: [-0.13, 0.0], theta_deg: 0}     # grasp 1: right arm, the tray's -x side
    - {p: [0.13, 0.0], theta_deg: 180}    # grasp 2: left arm, the +x side
estimation:
  observation_noise: 0.1
  process_noise: 0.01
