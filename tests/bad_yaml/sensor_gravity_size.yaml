axes: [x, y, z]
sensor:
  gravity: [0, -9.81]
nodes:
  target:
    type: target
    position: [0.5, 0.1, -0.505]
  admittance:
    type: virtual_dynamics
    reference: target
    mass: 1
    stiffness: 500
    damping_ratio: 3
    virtual_forces:
      - type: delayed_external_force
  impedance:
    type: impedance
    reference: admittance
    stiffness: 5000
