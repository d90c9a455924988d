# parse-level and build-level mistakes in one file: all of them should be reported in one pass
axes: [x, z]
nodes:
  target:
    type: target
    position: [0.5, -0.505]
  admittance:
    type: virtual_dynamics
    reference: target
    stiffness: 500
    damping: 40
    damping_ratio: 3
    virtual_forces:
      - type: delayed_external_force
        dead_time: 0.0025
  impedance:
    type: impedance
    reference: admittance
    stifness: 5000
