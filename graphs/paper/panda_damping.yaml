# The seed paper's Fig. 5 (sec. III-C/D) in simulation: MVDFC on the Panda-like 7-joint arm
# (models/panda/panda.urdf) presses a horizontal workpiece with F_d = 10 N (K_di = 2000, k_i = 10,
# K_da = 500), for four damping ratios zeta in {1, 2, 3, 4}, the same in both virtual layers (eq 7).
# The force is the arm's own estimate: dead time 5 ms + first-order low-pass tau = 5 ms (about
# 10 ms of lag at low frequencies, the paper's estimate of the experiment's delay) + 0.05 N noise.
# Claims (docs/reproduction.md): low damping oscillates; zeta = 3 and 4 show almost no
# oscillation; the settling time stays nearly the same as zeta grows.
description: paper Fig. 5 in simulation, Panda-like arm, damping sweep
duration: 3.0                    # s
physics_substeps: 1

robot:
  type: urdf
  urdf: ../../models/panda/panda.urdf
  tool_link: panda_tcp           # the hand's TCP (0.1034 m beyond the flange)
  tool_offset: [0, 0, 0.02]      # m, in panda_tcp's frame: a 2 cm fixture (the paper's PLA tip)
  tip_radius: 0.005              # m, the tool point is the sphere centre
  task_axes: [x, y, z]           # world axes of the controller's task vector
  gravity_compensation: true     # as under FCI
  joint_friction: true           # Gaz et al.'s identified friction on every joint
  torque_limits: true            # 87/87/87/87/12/12/12 N*m from the URDF
  # the "ready" pose: tool point at (0.306891, 0, 0.466882) pointing straight down
  initial_joint_positions: [0, -0.7853981633974483, 0, -2.356194490192345, 0, 1.5707963267948966, 0.7853981633974483]

environment:
  objects:
    workpiece:                   # horizontal, top face at z = 0.42 m, under the tool
      type: box
      center: [0.35, 0.0, 0.37]
      size: [0.3, 0.3, 0.1]      # m, full extents
      stiffness: 10000           # N/m: the PLA fixture on the metal part is the compliant element (our
      damping: 50                # N*s/m  assumption; at 50 000 N/m and D = 0 the tool bounces, see docs)

sensors:
  force:
    dead_time: 0.005             # s
    time_constant: 0.005         # s, first-order low-pass
    noise_std: 0.05              # N per axis
    seed: 1

controller: ../panda_mvdfc.yaml

metrics:
  axis: z
  desired_force: 10

# The claims as expectations, checked by `mvdc test` (docs/testing.md); the bounds are those of
# tests/panda/panda_claims_test.cc (docs/reproduction.md, "Panda").
expect:
  - finite == 1
cases:
  zeta_1:
    controller.nodes.force_control.damping_ratio: 1
    controller.nodes.admittance.damping_ratio: 1
    expect:                                  # low damping oscillates
      - overshoot_percent > 100
      - late_ripple > 5
  zeta_2:
    controller.nodes.force_control.damping_ratio: 2
    controller.nodes.admittance.damping_ratio: 2
    expect:
      - late_ripple > 2
  zeta_3:
    controller.nodes.force_control.damping_ratio: 3
    controller.nodes.admittance.damping_ratio: 3
    expect:                                  # almost no oscillation, 10 N held
      - overshoot_percent < 10
      - late_ripple < 0.2
      - abs(steady_state_error) < 0.05
  zeta_4:
    controller.nodes.force_control.damping_ratio: 4
    controller.nodes.admittance.damping_ratio: 4
    expect:
      - overshoot_percent < 10
      - late_ripple < 0.2
      - abs(steady_state_error) < 0.05
