# Series admittance-impedance control (Fujiki & Tahara, ROBOMECH J. 2022): two layers.
# The admittance (virtual object driven by the sensed force) is soft and well damped for a safe
# contact with a stiff, unknown environment; the impedance under it is hard for accurate tracking.
# It is MVDFC (graphs/mvdfc.yaml) without the force-control layer: the target is the admittance's
# reference, so in contact it settles where K_da (x - X0) = F_ext.
axes: [x, z]
control_period: 0.001

nodes:
  target:
    type: target
    position: [0.5, -0.505]

  admittance:                  # M (x'' - 0) + D x' + K (x - X0) = F_ext(t - T)
    type: virtual_dynamics
    reference: target
    mass: 1                    # kg
    stiffness: 500             # N/m, soft
    damping_ratio: 3
    virtual_forces:
      - type: delayed_external_force

  impedance:                   # hard: ten times the admittance stiffness
    type: impedance
    reference: admittance
    stiffness: 5000
    damping_ratio: 1
