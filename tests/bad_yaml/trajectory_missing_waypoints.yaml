axes: [x, z]
nodes:
  target:
    type: trajectory
    interpolation: linear
  impedance:
    type: impedance
    reference: target
    stiffness: 5000
