tray: {size: [0.3, 0.2]}
balancing: {alpha: .nan, gamma: 1e400}
