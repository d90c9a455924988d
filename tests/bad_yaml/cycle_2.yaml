axes: [x, z]
nodes:
  a:
    type: virtual_dynamics
    reference: b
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
  impedance:
    type: impedance
    reference: a
    stiffness: 5000
