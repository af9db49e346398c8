tray: {size: [0.3, 0.2]}
load: {com: [0.0, 0.02, 0.0], f_com: [0, 0, -5]}
balancing:
  regions:
    preset: custom
    region1: [[-0.15, -0.1], [-0.1, -0.1], [-0.1, 0.1], [-0.15, 0.1]]
    region2: [[[0.1, -0.1], [0.15, -0.1], [0.15, 0.0]], [[0.1, 0.0], [0.15, 0.0], [0.15, 0.1], [0.1, 0.1]]]
  multistart: {starts: 2, grid_starts: 1, grid_points: 4, seed: 3}
grasps:
  initial:
    - {p: [-0.13, 0.0]}
    - {p: [0.13, 0.0], theta_deg: 180}
planning: {resolution: 0.01, angle_resolution_deg: 10, obstacle_cost: 1, strict_obstacles: false, ordering: paper}
estimation: {observation_noise: 0.2, process_noise: 0.001, rate_hz: 50}
