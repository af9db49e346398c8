tray: {}
robot:
  urdf: r.urdf
  arms:
    - {tip_link: a, home_deg: [1, 2, 3, 4, 5, 6, 7, 8], tcp: {link: b, rpy: [0, 0, 1]}}
    - {name: x}
