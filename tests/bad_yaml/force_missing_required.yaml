axes: [x, z]
nodes:
  target:
    type: target
    position: [0.5, -0.505]
  admittance:
    type: virtual_dynamics
    reference: target
    stiffness: 500
    virtual_forces:
      - type: force_error_integral
        gain: [0, 20]
      - type: proximity
        direction: [0, -1]
  impedance:
    type: impedance
    reference: admittance
    stiffness: 5000
