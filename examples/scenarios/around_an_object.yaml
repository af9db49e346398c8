# A straight slide would run a finger into an object. A 150 g jug near the +y edge pulls the
# grasps toward +y; a salt shaker stands just above arm 1's grasp, 12 mm in from the -x edge.
# Sliding straight up, arm 1's fingertips (6 mm beyond the contact, model/gripper.hpp) would
# hit it. The planner knows both objects (they are on the tray at the start), so arm 1 first
# slides out toward the edge, where its fingertips pass the shaker, and then up.
#   wrench_balancing simulate --scenario examples/scenarios/around_an_object.yaml
# draws the executed paths in simulate_output/top_view.svg (docs/images/around_an_object.svg).
version: 1
name: around_an_object
description: the jug pulls the grasps toward +y; arm 1 slides around the salt shaker
tray: {size: [0.30, 0.20], thickness: 0.002, mass: 0.186}
objects:
  - {name: jug, mass: 0.15, height: 0.12, box: {centre: [0.0, 0.065], size: [0.07, 0.07]}}
  - {name: salt shaker, mass: 0.04, height: 0.08, box: {centre: [-0.118, 0.025], size: [0.02, 0.02]}}
balancing:
  alpha: 10
  beta: 100
  gamma: 1000
  d_min: 0.15
grasps:
  initial:
    - {p: [-0.13, 0.0], theta_deg: 0}
    - {p: [0.13, 0.0], theta_deg: 180}
estimation: {observation_noise: 0.0001, process_noise: 0.00000001}
simulation:
  seed: 1
  duration_s: 16
  force_noise: 0.02
  torque_noise: 0.002
