# Design for the dead time on the Panda (docs/design.md): the Panda-like 7-joint arm of the
# paper's Fig. 5 scenario (graphs/paper/panda_damping.yaml: URDF arm with joint friction and
# torque limits, the force estimate 5 ms late, low-passed at 5 ms and noisy) presses 10 N; it
# must settle into +-2 % within 1 s without a contact loss or a sustained oscillation (late
# ripple below 0.2 N, the bound of panda_damping.yaml) for any dead time from 5 to 30 ms (the
# paper estimates about 10 ms of lag on the real arm), each with probability 0.95; among those,
# the point settling fastest at the scenario's own 5 ms.
#
# Free: zeta of both virtual layers (tied, as in Fig. 5) and k_i, 10 x 6 = 60 points; the
# baseline is the paper's zeta = 3, k_i = 10. What fails here is damping, not stability: zeta = 3
# is inside its analysed margin (69 ms) at every dead time drawn, but from about 15 ms on its
# oscillation decays too slowly (at 25 ms by 0.65 per second, the analysis says 0.67) to settle
# within 1 s, so the requirements are judged on the runs.
# A Panda run costs about 40 ms of CPU (3 s simulated), three times the planar arm's.
#
#   mvdc design graphs/design/panda_delay.yaml --out out/design_panda_delay --jobs 2
#
# Result (seed 1, docs/design.md "Shipped designs"): zeta = 4.5, k_i = 25, settling in 0.382 s at
# nominal (the paper's zeta = 3, k_i = 10: 0.587 s), all 80 samples passed; zeta = 3 is rejected
# after 16 samples and meets every requirement on 30 of 100 common samples. Cost: 3445
# simulations, about 142 core-seconds (72 s of wall time with --jobs 2, idle 2-core machine).
description: the Panda, 10 N within 1 s for force dead times 5-30 ms
scenario: ../paper/panda_damping.yaml
case: zeta_3

parameters:
  zeta:
    paths: [controller.nodes.force_control.damping_ratio, controller.nodes.admittance.damping_ratio]
    range: [2.5, 7]
    levels: 10                   # 2.5, 3, ..., 7
  k_i:                           # 1/s, on z (the task axes are x, y, z)
    path: controller.nodes.force_control.virtual_forces[0].gain[2]
    range: [5, 30]
    levels: 6                    # 5, 10, ..., 30

conditions:
  dead_time:                     # s, on the control period's 1 ms grid; nominal: the scenario's 5 ms
    path: sensors.force.dead_time
    dist: uniform(0.005, 0.03, step=0.001)

requirements:
  - {name: settles within 1 s, condition: settling_time < 1, probability: 0.95}
  - {name: no contact loss, condition: contact_losses == 0, probability: 0.95}
  - {name: no sustained oscillation, condition: late_ripple < 0.2, probability: 0.95}

objective: {minimize: settling_time}
certify: {max_samples: 160, batch: 16}
compare: {samples: 100}
baseline: {zeta: 3, k_i: 10}     # the paper's Fig. 5
