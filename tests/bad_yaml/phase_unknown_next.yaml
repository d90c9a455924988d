axes: [x, z]
nodes:
  target:
    type: target
    position: [0.5, -0.505]
  admittance:
    type: virtual_dynamics
    reference: target
    stiffness: 500
    damping_ratio: 3
    virtual_forces:
      - type: delayed_external_force
  impedance:
    type: impedance
    reference: admittance
    stiffness: 5000
phases:
  - name: approach
    until: force.z > 2
    next: pres
  - name: press
