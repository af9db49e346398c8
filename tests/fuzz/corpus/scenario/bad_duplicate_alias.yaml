tray: &a {size: [0.3, 0.2]}
objects: [{name: a, mass: 0.1, box: {centre: [0, 0], size: [0.01, 0.01]}}, {name: a, mass: 0.1, box: *a}]
