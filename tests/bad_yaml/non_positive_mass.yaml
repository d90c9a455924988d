axes: [x, z]
nodes:
  target:
    type: target
    position: [0.5, -0.505]
  admittance:
    type: virtual_dynamics
    reference: target
    mass: 0
    stiffness: 500
  second:
    type: virtual_dynamics
    reference: admittance
    mass: [1, -2]
    stiffness: 500
  impedance:
    type: impedance
    reference: second
    stiffness: 5000
