axes: [x, z]
nodes:
  target:
    type: target
    position: [0.5, -0.505]
  admittance:
    type: virtual_dynamics
    reference: target
    stiffness: 500
    stiffness: 600
    virtual_forces:
      - type: delayed_external_force
        gain: 1
        gain: 2
  impedance:
    type: impedance
    reference: admittance
    stiffness: 5000
