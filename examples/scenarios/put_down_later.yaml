# around_an_object.yaml with the salt shaker put down after the start (t = 0.2 s, before the
# first plan): it is in no list the planner is given. The cell's camera reports the objects on
# the tray (simulation.object_camera, on by default), so the planner sees the shaker and arm 1
# slides out toward the edge and around it, as in around_an_object.yaml. With
# `object_camera: false` the same episode slides straight up into the shaker, and the mock
# reports the collision.
#   wrench_balancing simulate --scenario examples/scenarios/put_down_later.yaml
# draws the executed paths in simulate_output/top_view.svg (docs/images/put_down_later.svg).
version: 1
name: put_down_later
description: a salt shaker put down after the start is seen by the camera and avoided
tray: {size: [0.30, 0.20], thickness: 0.002, mass: 0.186}
objects:
  - {name: jug, mass: 0.15, height: 0.12, box: {centre: [0.0, 0.065], size: [0.07, 0.07]}}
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
  object_camera: true
  events:
    - {t: 0.2, add: {name: salt shaker, mass: 0.04, height: 0.08, box: {centre: [-0.118, 0.025], size: [0.02, 0.02]}}}
