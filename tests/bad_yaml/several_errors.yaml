control_period: fast
axes: [x, z]
nodes:
  target:
    type: target
    position: [0.5, nan]
  admittance:
    type: virtual_dynamics
    reference: targt
    mass: -1
    stiffness: 500
    dampnig: 40
  impedance:
    type: impedance
    reference: admittance
