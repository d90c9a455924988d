# Design for the force-sensor dead time (docs/design.md): the paper's planar 2-link arm on its
# workpiece (graphs/paper/delay_sweep.yaml, the three-layer MVDFC of graphs/mvdfc.yaml) must press
# 10 N, settling into +-2 % (metrics.settle_band 0.02) within 1 s, without losing contact and
# without a sustained oscillation, for any dead time from 5 to 30 ms and a workpiece stiffness
# anywhere from 1e4 to 1e5 N/m, each requirement with probability 0.95; among the points that
# achieve it, the one settling fastest at the nominal conditions (10 ms, 5e4 N/m).
#
# Free: zeta, the damping ratio of both virtual layers (force_control and admittance, tied as in
# the paper's Fig. 3: the knob the paper turns against the delay), and k_i, the force integral's
# gain on z (the knob that buys speed and costs margin). The grid is 13 x 9 = 117 points and
# holds the paper's choice (zeta = 3, k_i = 20), which is the baseline: its analysed delay margin
# is 22.4 ms at 5e4 N/m (21.1 ms at 1e5), so it oscillates at the long dead times (a sweep of 40
# samples passed 28: 70 %).
#
# The dead time is drawn on the control period's 1 ms grid (a dead time is a whole number of
# control periods): uniform(0.005, 0.03, step=0.001).
#
#   mvdc design graphs/design/paper_delay.yaml --out out/design_paper_delay --jobs 2
#
# Result (seed 1, docs/design.md "Shipped designs"): zeta = 3.5, k_i = 15, settling in 0.163 s at
# nominal (zeta = 3, k_i = 20: 0.213 s), margin 34.1 ms; certified on 144 samples (the weakest
# requirement, settling, 142 passed: Wilson lower bound 0.9508). zeta = 3, k_i = 20 is rejected
# after 16 samples and meets every requirement on 68 of 100 common samples (the design on 98).
# Cost: 8699 simulations and 8702 analyses, about 203 core-seconds; 104 s of wall time with
# --jobs 2 on an idle 2-core machine.
description: the paper's arm, 10 N within 1 s for dead times 5-30 ms and K_env 1e4-1e5 N/m
scenario: ../paper/delay_sweep.yaml
case: zeta_3

parameters:
  zeta:                          # D = 2 zeta sqrt(K M) in both virtual layers (eq 7)
    paths: [controller.nodes.force_control.damping_ratio, controller.nodes.admittance.damping_ratio]
    range: [2, 8]
    levels: 13                   # 2, 2.5, ..., 8
  k_i:                           # 1/s, the force integral's gain on z (x is not force controlled)
    path: controller.nodes.force_control.virtual_forces[0].gain[1]
    range: [10, 50]
    levels: 9                    # 10, 15, ..., 50

conditions:
  dead_time:                     # s; nominal: the scenario's 10 ms
    path: sensors.force.dead_time
    dist: uniform(0.005, 0.03, step=0.001)
  k_env:                         # N/m; nominal: the scenario's 5e4
    path: environment.objects.workpiece.stiffness
    dist: loguniform(1e4, 1e5)

requirements:
  - {name: settles within 1 s, condition: settling_time < 1, probability: 0.95}
  - {name: no contact loss, condition: contact_losses == 0, probability: 0.95}
  - {name: no sustained oscillation, condition: late_ripple < 0.1, probability: 0.95}
  - {name: dead time inside the delay margin, condition: delay_margin_s > dead_time, probability: 0.95}

objective: {minimize: settling_time}
certify: {max_samples: 160, batch: 16}   # all 80 pass: certified; 1 failure: 112; 2: 144
compare: {samples: 100}
baseline: {zeta: 3, k_i: 20}     # the paper's
