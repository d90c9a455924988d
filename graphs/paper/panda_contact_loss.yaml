# The seed paper's Figs. 7-8 (sec. IV-B) in simulation: the Panda-like arm of
# graphs/paper/panda_damping.yaml holds 10 N on the workpiece; at t = 2.0 s the workpiece is
# removed. The admittance (2nd layer) keeps zeta1 = 4; the force_control (3rd layer) has
# zeta2 in {1, 4}; the force integral resets on contact loss (sec. IV-A).
# Claims (docs/reproduction.md): zeta2 = 1 < zeta1 moves the tool AWAY from where the workpiece
# was (up); zeta2 = zeta1 = 4 lets it move TOWARD it (down) until the virtual objects converge.
description: paper Figs. 7-8 in simulation, Panda-like arm, contact loss at t = 2.0 s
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

events:
  - time: 2.0                    # s, while 10 N is held
    remove: workpiece

# The claims as expectations, checked by `mvdc test` (docs/testing.md); the bounds are those of
# tests/panda/panda_claims_test.cc (docs/reproduction.md, "Panda").
expect:
  - abs(steady_state_error) < 0.2                      # 10 N held before the loss
cases:
  zeta2_1:
    controller.nodes.admittance.damping_ratio: 4       # zeta1
    controller.nodes.force_control.damping_ratio: 1    # zeta2
    expect:                                            # moves away from where the workpiece was
      - loss_excursion_away > 0.003
      - loss_excursion_away > 2 * loss_excursion_toward
  zeta2_4:
    controller.nodes.admittance.damping_ratio: 4
    controller.nodes.force_control.damping_ratio: 4
    expect:                                            # moves toward it, never away
      - loss_excursion_toward > 0.003
      - loss_excursion_away < 0.0005
