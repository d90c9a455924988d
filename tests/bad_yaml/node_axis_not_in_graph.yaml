axes: [x, z]
nodes:
  target:
    type: target
    position: [0.5, -0.505]
  admittance:
    type: virtual_dynamics
    axes: [y]
    reference: target
    stiffness: 500
  impedance:
    type: impedance
    reference: admittance
    stiffness: 5000
