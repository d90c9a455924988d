axes: [x, z]
control_period: 0.001
