# A slide that must go around an object: the load's COM sits toward the +y edge, so both grasps
# slide that way, and a salt shaker stands in the band the -x gripper would slide straight
# through. The planner knows the objects (they are DMG obstacles), so the -x gripper's path
# leaves the straight line and passes the shaker nearer the edge; the mock checks every
# physics step for finger-object contact (`collisions` in `simulate --json`).
version: 1
name: around_an_object
tray:
  size: [0.30, 0.20]
  mass: 0.186
objects:
  - name: jug
    mass: 0.25
    height: 0.12
    box: {centre: [0.0, 0.06], size: [0.06, 0.06]}
  - name: salt shaker
    mass: 0.03
    height: 0.08
    box: {centre: [-0.118, 0.03], size: [0.02, 0.02]}
grasps:
  initial:
    - {p: [-0.13, 0.0], theta_deg: 0}
    - {p: [0.13, 0.0], theta_deg: 180}
