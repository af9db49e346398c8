# The paper's torque-balancing experiments (Sec. IV-2): alpha = 0, beta = 100, gamma = 1000,
# d_min = 0.15 m, grasps in two rectangles at the tray's short ends (Fig. 3).
version: 1
name: paper_torque_balancing
tray:
  size: [0.30, 0.20]
  mass: 0.186
objects:
  - name: box
    mass: 0.3
    height: 0.05
    box: {centre: [0.06, 0.04], size: [0.06, 0.06]}
balancing:
  alpha: 0
  beta: 100
  gamma: 1000
  d_min: 0.15
  regions: {preset: rectangles}
grasps:
  initial:
    - {p: [-0.13, 0.0], theta_deg: 0}
    - {p: [0.13, 0.0], theta_deg: 180}
