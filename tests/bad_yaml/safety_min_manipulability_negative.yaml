axes: [x, z]
safety:
  min_manipulability: -0.02
nodes:
  target:
    type: target
    position: [0.5, -0.505]
  impedance:
    type: impedance
    reference: target
    stiffness: 5000
