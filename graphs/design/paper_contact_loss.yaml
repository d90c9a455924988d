# Design for the contact loss (docs/design.md): the paper's Figs. 7-8 scenario
# (graphs/paper/contact_loss.yaml: the planar arm holds 10 N, the workpiece is removed at
# t = 2.0 s) with the requirements of paper_delay.yaml plus "retreat by at least 1 mm after the
# loss" (loss_excursion_away > 0.001: the largest displacement away from the surface within
# 0.5 s of the loss, docs/scenarios.md), for dead times 5-30 ms and K_env 1e4-1e5 N/m.
#
# Free and independent: zeta1 (the admittance, 2nd layer) and zeta2 (force_control, 3rd layer)
# on the same 10 values from 1 to 8, and k_i (10 x 10 x 5 = 500 points). Nothing in the spec says which layer gets
# more damping: the paper's rule zeta2 < zeta1 (the 3rd layer returns to X0 faster than the
# admittance's offset decays, so the tool moves away) is what the design has to find.
#
# Stable here is the analysed delay margin only: the judged window ends at the removal (2.0 s),
# so late_ripple (the last 0.5 s of it) would judge a force still converging at low k_i rather
# than an oscillation. The removal is a contact loss: contact_losses == 1 is "no other one".
#
#   mvdc design graphs/design/paper_contact_loss.yaml --out out/design_paper_contact_loss --jobs 2
#
# Result (seed 1, docs/design.md "Shipped designs"): zeta1 = 6, zeta2 = 2.5, k_i = 17.5, settling in
# 0.648 s at nominal, retreating 1.76 mm, margin 36.0 ms. All 13 certified points have zeta2 < zeta1
# (zeta1 / zeta2 from 2.3 to 3); none of the 275 points with zeta2 >= zeta1 got past the nominal
# run. The paper's zeta1 = 4, zeta2 = 1 (margin 19.6 ms) meets every requirement on 38 of 100
# common samples (the design on 99). Cost: 4068 simulations and 4157 analyses, about 95
# core-seconds (under 2 minutes with --jobs 2).
description: the paper's contact loss, 10 N within 1 s and a >= 1 mm retreat, dead times 5-30 ms
scenario: ../paper/contact_loss.yaml
case: zeta2_1

parameters:
  zeta1:                         # the admittance (eq 1)
    path: controller.nodes.admittance.damping_ratio
    choices: [1, 1.5, 2, 2.5, 3, 3.5, 4, 5, 6, 8]
  zeta2:                         # force_control (eq 3), the same values
    path: controller.nodes.force_control.damping_ratio
    choices: [1, 1.5, 2, 2.5, 3, 3.5, 4, 5, 6, 8]
  k_i:                           # 1/s, the force integral's gain on z
    path: controller.nodes.force_control.virtual_forces[0].gain[1]
    range: [10, 20]
    levels: 5                    # 10, 12.5, 15, 17.5, 20

conditions:
  dead_time:
    path: sensors.force.dead_time
    dist: uniform(0.005, 0.03, step=0.001)
  k_env:
    path: environment.objects.workpiece.stiffness
    dist: loguniform(1e4, 1e5)

requirements:
  - {name: settles within 1 s, condition: settling_time < 1, probability: 0.95}
  - {name: no contact loss but the removal, condition: contact_losses == 1, probability: 0.95}
  - {name: dead time inside the delay margin, condition: delay_margin_s > dead_time, probability: 0.95}
  - {name: retreats >= 1 mm, condition: loss_excursion_away > 0.001, probability: 0.95}

objective: {minimize: settling_time}
certify: {max_samples: 160, batch: 16}
compare: {samples: 100}
baseline: {zeta1: 4, zeta2: 1, k_i: 20}   # the paper's Fig. 8 (case zeta2_1)
