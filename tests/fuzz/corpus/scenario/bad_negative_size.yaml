tray:
  size: [0.3, -0.2]
