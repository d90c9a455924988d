# MVDFC for the Panda-like 7-joint arm (models/panda/panda.urdf), the seed paper's experiment
# (sec. III-C): the same three layers as graphs/mvdfc.yaml, on the tool position in 3-D, with the
# experiment's impedance K_di = 2000 (eq 8) and k_i = 10.
#
#   target X0 --> force_control (3rd layer, eq 3) --> admittance (2nd layer, eq 1) --> impedance (eq 2)
#
# Axes: the world x, y, z of the tool point (the scenario's robot.task_axes must be [x, y, z]).
# Only z is force controlled (k_i = (0, 0, 10), F_d = (0, 0, 10) N: press down with 10 N); x and y
# are the paper's plane axis and the out-of-plane axis, both plain admittance + impedance tracking
# of X0. The impedance also holds the tool orientation (a 7-joint arm has 6 task dof) and the
# remaining null-space dof (the elbow) with a joint posture term, both toward the state at reset.
# Forces follow the project convention (docs: F_ext is the force of the environment ON the tool).
axes: [x, y, z]
control_period: 0.001          # s, the Panda's 1 kHz torque loop (FCI)
safety:                        # the Panda's limits (docs/hardware.md, "Safety values")
  max_torque: [87, 87, 87, 87, 12, 12, 12]   # N*m per joint (the Panda's rated torques)
  max_force_age: 10              # control periods (10 ms) without a new force sample: stale
  max_contact_force: {norm: 40, reaction: retract, distance: 0.02, speed: 0.05}   # N, m, m/s: 4x the 10 N press
  # On the robot add max_torque_rate: 1000 (N*m/s). The simulated runs start from zero torque, and
  # the rate would limit their first 2 ms (1.12 N*m on joint 4 in the first 1 ms period).


nodes:
  target:                      # X0: the tool's start x, y; z 5 mm below the workpiece top (z = 0.42 m)
    type: target
    position: [0.306891, 0.0, 0.415]

  force_control:               # eq 3
    type: virtual_dynamics
    reference: target
    mass: 1                    # M_da,2 = 1 kg per axis
    stiffness: 500             # K_da,2 = 500 N/m per axis
    damping_ratio: 3           # D_da,2 = 2 zeta sqrt(K M) (eq 7); the scenarios sweep it
    virtual_forces:
      - type: force_error_integral
        gain: [0, 0, 10]       # k_i (sec III-C): only z is force controlled
        desired_force: [0, 0, 10]   # F_d, N
        enable_above: 1        # switches on when F_ext.z first rises above 1 N ...
        disable_below: 0.5     # ... and resets to 0 on contact loss (sec IV-A)

  admittance:                  # eq 1, driven by the delayed, filtered force estimate
    type: virtual_dynamics
    reference: force_control
    mass: 1
    stiffness: 500
    damping_ratio: 3
    virtual_forces:
      - type: delayed_external_force   # the delay is the sensor's own (scenario sensors.force)

  impedance:                   # eq 2 with eq 8: K_di = 2000 N/m, D_di = 2 sqrt(K_di)
    type: impedance
    reference: admittance
    stiffness: 2000
    damping_ratio: 1           # nominal mass 1 kg, as in the paper
    orientation_stiffness: 60  # N*m/rad: holds the tool pointing down
    orientation_damping: 4     # N*m*s/rad
    posture_stiffness: 10      # N*m/rad: the elbow's null-space motion, toward q at reset
    posture_damping: 2         # N*m*s/rad
