# Both balancing terms (alpha = 10, beta = 100) for an estimated COM given directly, with every
# section of the format spelled out at its default value (see docs/scenario.md).
version: 1
name: paper_both
description: Fig. 3-style problem, force and torque balanced together.
tray:
  size: [0.30, 0.20]
  thickness: 0.002
  mass: 0.186
gripper:
  finger_length: 0.052
  finger_width: 0.020
  finger_thickness: 0.008
  palm_length: 0.084
  palm_width: 0.060
  max_opening: 0.050
  max_grip_force: 20
  mass: 0.230
load:
  com: [0.04, 0.03, 0.0]   # estimated COM on the tray surface, tray frame [m]
  mass: 0.486              # tray + a 0.3 kg object [kg]
balancing:
  alpha: 10
  beta: 100
  gamma: 1000
  d_min: 0.15
  penalty: smooth          # smooth | paper (eq. 11 as printed)
  cost: geometric          # geometric (eq. 10) | wrench (eq. 8)
  regions: {preset: rectangles}
  multistart: {starts: 1, grid_starts: 3, seed: 1}
grasps:
  initial:
    - {p: [-0.13, 0.0], theta_deg: 0}
    - {p: [0.13, 0.0], theta_deg: 180}
planning:
  resolution: 0.005
  angle_resolution_deg: 5
  obstacle_cost: 1000
  strict_obstacles: true
  ordering: load_aware
estimation:
  observation_noise: 0.1
  process_noise: 0.01
  rate_hz: 100
robot:
  payload_kg: 0.5
simulation:
  seed: 1
  duration_s: 10
  force_noise: 0.0
  torque_noise: 0.0
  events: []
