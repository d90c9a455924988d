axes: [x, z]
nodes:
  target:
    type: target
    position: [0.5, -0.505]
  vertical:
    type: virtual_dynamics
    axes: [z]
    reference: target
    stiffness: 500
  impedance:
    type: impedance
    reference: vertical
    stiffness: 5000
