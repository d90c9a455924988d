# The seed paper's Figs. 7-8 (sec. IV-B): motion after contact loss. The paper scenario
# (docs/conventions.md) holds 10 N on the workpiece; at t = 2.0 s the workpiece is removed. The
# admittance (2nd layer) keeps zeta1 = 4; the force_control (3rd layer) has zeta2 in {1, 4}.
# The force integral resets on contact loss (sec. IV-A), so afterwards both layers relax freely:
#   zeta2_1    zeta2 < zeta1: the 3rd layer returns to X0 faster than the admittance's offset
#              decays, so the end-effector moves AWAY from where the environment was (Fig. 8);
#   zeta2_4    zeta2 = zeta1: one combined virtual dynamics, the end-effector creeps TOWARD it (Fig. 7);
#   zeta2_1_no_reset   zeta2_1 with reset_on_contact_loss: false: the integral of (0 - F_d) keeps
#              growing and the arm accelerates into the force direction (what the reset prevents).
# Metrics: loss_excursion_toward / loss_excursion_away (max within 0.5 s of the loss) and
# loss_displacement_50ms (+ = away). docs/reproduction.md shows the result.
description: paper Figs. 7-8, contact loss at t = 2.0 s, zeta1 = 4, zeta2 in {1, 4}
duration: 3.0
physics_substeps: 1

robot:
  type: planar_2link
  link_lengths: [0.5, 0.5]
  link_masses: [1.0, 1.0]
  tip_radius: 0.005
  gravity_compensation: true
  initial_tool_position: [0.5, -0.45]

environment:
  objects:
    workpiece:
      type: box
      center: [0.5, 0.0, -0.55]
      size: [0.4, 0.2, 0.1]
      stiffness: 50000
      damping: 0

sensors:
  force:
    dead_time: 0.01

controller: ../mvdfc.yaml

events:
  - time: 2.0                    # s, while 10 N is held
    remove: workpiece

# The claims as expectations, checked by `mvdc test` (docs/testing.md); the bounds are those of
# tests/reproduction/paper_claims_test.cc, the measured values in the comments (docs/reproduction.md).
expect:
  - finite == 1
  - abs(steady_state_error) < 0.1         # 10 N held before the loss: -0.015 N / -8e-6 N
  - contact_losses == 1                   # the removal only: no bounce at impact, no touch after
cases:
  zeta2_1:
    controller.nodes.admittance.damping_ratio: 4       # zeta1
    controller.nodes.force_control.damping_ratio: 1    # zeta2
    expect:                                            # Fig. 8: moves away from the environment
      - loss_excursion_away > 4e-3                     # 5.83 mm within 0.5 s
      - loss_excursion_toward < 1.5e-3                 # a 1.02 mm dip in the first ~20 ms
      - loss_excursion_away > 4 * loss_excursion_toward
      - loss_displacement_50ms > 0                     # +0.27 mm
  zeta2_4:
    controller.nodes.admittance.damping_ratio: 4
    controller.nodes.force_control.damping_ratio: 4
    expect:                                            # Fig. 7: moves toward the environment
      - loss_excursion_toward > 3e-3                   # 4.09 mm
      - loss_excursion_away < 1e-4                     # 0
      - loss_displacement_50ms < -1e-3                 # -1.95 mm
  zeta2_1_no_reset:
    controller.nodes.admittance.damping_ratio: 4
    controller.nodes.force_control.damping_ratio: 1
    controller.nodes.force_control.virtual_forces[0].reset_on_contact_loss: false
    expect:                                            # without the reset the arm runs away
      - loss_excursion_toward > 0.1                    # 177 mm
      - loss_excursion_away == 0
