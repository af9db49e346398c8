name: hexagon_tray
tray:
  outline: [[-0.15, -0.1], [0.15, -0.1], [0.17, 0.0], [0.15, 0.1], [-0.15, 0.1], [-0.17, 0.0]]
  thickness: 0.003
  mass: 0.2
  holes: [[[-0.1, -0.05], [-0.08, -0.05], [-0.08, -0.03], [-0.1, -0.03]]]
  features:
    - {name: foot1, face: bottom, height: 0.01, box: {centre: [-0.1, 0.05], size: [0.02, 0.02], yaw_deg: 10}}
    - {name: rim, face: top, height: 0.005, footprint: [[0.05, -0.09], [0.14, -0.09], [0.14, -0.08]]}
objects:
  - {name: box, mass: 0.3, height: 0.05, box: {centre: [-0.05, -0.02], size: [0.06, 0.06], yaw: 0.3}}
  - {name: cup, mass: 0.1, height: 0.1, footprint: [[0.05, -0.05], [0.1, -0.05], [0.1, -0.02]], com: [0.08, -0.04]}
balancing:
  alpha: 0
  beta: 100
  force_tie_break: 0.01
  regions: {preset: sides, min_depth: 0.005, exclude_edges: [0, 3]}
robot:
  payload_kg: 0.5
  tray_pose: {xyz: [0.35, 0, 0.30], rpy: [0, 0, 1.5708]}
simulation:
  seed: 7
  duration_s: 5
  force_noise: 0.05
  object_camera: false
  grasp_stiffness:
    - {translational: 2.0e4, rotational: 10}
    - {translational: 1.0e4, rotational: 5}
  events:
    - {t: 1.0, add: {name: mug, mass: 0.2, box: {centre: [-0.1, 0], size: [0.05, 0.05]}}}
    - {t: 3.5, remove: box}
