tray: {}
planning: {angle_resolution_deg: 1e-300}
