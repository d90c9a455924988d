# MVDFC: multiple virtual dynamics-based force control, three layers (Kanekiyo et al.; the seed
# paper's eqs 1-3 with its simulation parameters, eqs 5-7 with zeta = 3).
#
#   target X0 --> force_control (3rd layer, eq 3) --> admittance (2nd layer, eq 1) --> impedance (eq 2)
#
# Forces follow the project convention: F_ext is the force of the environment ON the tool, so
# pressing down on a floor reads F_ext.z > 0 and desired_force.z = 10 means "press with 10 N".
axes: [x, z]
control_period: 0.001          # s, the 1 kHz torque loop

nodes:
  target:                      # X0, 5 mm below the workpiece surface at z = -0.5 m
    type: target
    position: [0.5, -0.505]

  force_control:               # eq 3: M x'' + D x' + K (x - X0) = integral k_i (F_ext(t-T) - F_d) dt
    type: virtual_dynamics
    reference: target
    mass: 1                    # M_da,2 = diag(1, 1) kg
    stiffness: 500             # K_da,2 = diag(500, 500) N/m
    damping_ratio: 3           # D_da,2 = 2 zeta sqrt(K M), eq 7
    virtual_forces:
      - type: force_error_integral
        gain: [0, 20]          # k_i: only z is force controlled
        desired_force: [0, 10] # F_d, N
        enable_above: 1        # switches on when F_ext.z first rises above 1 N ...
        disable_below: 0.5     # ... and resets to 0 on contact loss (sec IV-A)

  admittance:                  # eq 1: M (x'' - x2'') + D (x' - x2') + K (x - x2) = F_ext(t - T)
    type: virtual_dynamics
    reference: force_control
    mass: 1
    stiffness: 500
    damping_ratio: 3
    virtual_forces:
      - type: delayed_external_force   # T is the sensor's own dead time: none added here

  impedance:                   # eq 2: tau = -J^T (D_di (x' - x1') + K_di (x - x1)); hard impedance
    type: impedance
    reference: admittance
    stiffness: 5000            # K_di = diag(5000, 5000) N/m, ten times the admittance (eq 6)
    damping_ratio: 1           # D_di = 2 sqrt(K_di) (nominal mass 1 kg)
