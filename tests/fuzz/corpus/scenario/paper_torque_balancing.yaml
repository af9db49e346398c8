# The paper's torque-balancing experiments (Sec. IV-2): alpha = 0, beta = 100, gamma = 1000,
# d_min = 0.15 m. Fig. 3 draws the regions as rectangles at the short ends; here each grasp stays in
# the band along its side that the fingers can pinch, so that the plan can be executed.
version: 1
name: paper_torque_balancing
tray:
  size: [0.30, 0.20]
  mass: 0.186
objects:
  - name: box
    mass: 0.2               # heavier boxes overload arm 2 before anything moves
    height: 0.05
    box: {centre: [0.06, 0.04], size: [0.06, 0.06]}
balancing:
  alpha: 0
  beta: 100
  gamma: 1000
  d_min: 0.15
  # alpha = 0 leaves every grasp line through the COM optimal; which one SLSQP returns then
  # hangs on sub-millimetre changes of the estimate, and some overload arm 1. Among them, prefer
  # the evenest split: solve with alpha = 1e-5 * beta (docs/optimization.md, tie-breaks).
  force_tie_break: 0.00001
  regions: {preset: sides, exclude_edges: [0]}   # the YuMi cannot reach the far -y edge
grasps:
  initial:
    - {p: [-0.13, 0.0], theta_deg: 0}
    - {p: [0.13, 0.0], theta_deg: 180}
