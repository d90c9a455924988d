axes: [x, z]
nodes:
  target:
    type: target
    position: [0.5, -0.505]
  impedance:
    type: impedance
    reference: ""
    stiffness: 5000
