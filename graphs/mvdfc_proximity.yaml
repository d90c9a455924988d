# Four layers: a proximity layer above the MVDFC stack (MVDC, Arita et al., T-RO 2023: preemptive
# impact reduction). The top virtual object brakes its own approach toward an object that the
# proximity sensor sees, so the whole chain below it reaches the surface slowly; in contact the
# three lower layers are the paper's MVDFC.
#
#   target --> approach (proximity) --> force_control (integral) --> admittance (F_ext) --> impedance
axes: [x, z]
control_period: 0.001

nodes:
  target:
    type: target
    position: [0.5, -0.505]

  approach:                    # M x'' + D x' + K (x - X0) = F_proximity
    type: virtual_dynamics
    reference: target
    mass: 1
    stiffness: 500
    damping_ratio: 1.5
    virtual_forces:
      - type: proximity
        channel: 0             # SensorSignals::proximity[0]: distance along -z (down)
        direction: [0, -1]     # from the tool toward the workpiece
        range: 0.05            # m: braking starts 5 cm above the surface
        damping: 400           # N*s/m at contact, falling as (1 - d/range)^2
        exponent: 2

  force_control:               # relative to the approach object: eq 3 with X0 -> x_approach
    type: virtual_dynamics
    reference: approach
    mass: 1
    stiffness: 500
    damping_ratio: 3
    virtual_forces:
      - type: force_error_integral
        gain: [0, 20]
        desired_force: [0, 10]
        enable_above: 1
        disable_below: 0.5

  admittance:
    type: virtual_dynamics
    reference: force_control
    mass: 1
    stiffness: 500
    damping_ratio: 3
    virtual_forces:
      - type: delayed_external_force

  impedance:
    type: impedance
    reference: admittance
    stiffness: 5000
    damping_ratio: 1
