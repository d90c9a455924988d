axes: [x, z]
nodes:
  target:
    type: target
    position: [0.5, -0.505]
  admittance:
    type: virtual_dynamics
    reference: target
    stiffness: [[500, 50], [50, 500]]
    damping_ratio: 2
  impedance:
    type: impedance
    reference: admittance
    stiffness: 5000
