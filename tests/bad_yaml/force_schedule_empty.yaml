axes: [x, z]
nodes:
  target:
    type: target
    position: [0.5, -0.505]
  force_control:
    type: virtual_dynamics
    reference: target
    stiffness: 500
    virtual_forces:
      - type: force_error_integral
        gain: [0, 20]
        desired_force: [0, 20]
        desired_force_schedule: []
  impedance:
    type: impedance
    reference: force_control
    stiffness: 5000
