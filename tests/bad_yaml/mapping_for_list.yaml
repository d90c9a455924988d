axes: {x: 1, z: 2}
nodes:
  target:
    type: target
    position: [0.5, -0.505]
  impedance:
    type: impedance
    reference: target
    stiffness: 5000
