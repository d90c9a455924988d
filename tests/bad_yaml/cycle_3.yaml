axes: [x, z]
nodes:
  target:
    type: target
    position: [0.5, -0.505]
  a:
    type: virtual_dynamics
    reference: c
    mass: 1
    stiffness: 500
    damping_ratio: 3
    virtual_forces:
      - type: delayed_external_force
  b:
    type: virtual_dynamics
    reference: a
    mass: 1
    stiffness: 500
    damping_ratio: 3
    virtual_forces:
      - type: delayed_external_force
  c:
    type: virtual_dynamics
    reference: b
    mass: 1
    stiffness: 500
    damping_ratio: 3
    virtual_forces:
      - type: delayed_external_force
  impedance:
    type: impedance
    reference: b
    stiffness: 5000
