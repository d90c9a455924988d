# Design for wiping (docs/design.md): the planar arm of graphs/tasks/wiping.yaml (case mvdfc)
# wipes 0.2 m at 0.05 m/s pressing 10 N on a surface with Coulomb friction. The friction pulls
# the tool behind the path by about mu F_n / K_di (3 N / 5000 N/m = 0.6 mm as shipped), so a
# small path error wants a stiff impedance; a stiff impedance narrows the delay margin of the
# force loop, which wants more virtual damping. Requirements, each with probability 0.95, for a
# friction coefficient anywhere from 0.1 to 0.5 and a dead time from 5 to 20 ms: the force error
# while moving below 0.02 N rms (the bound of wiping.yaml's own expect:), the path error below
# 0.5 mm rms, no contact loss. Objective: the softest impedance that achieves it (minimize k_di:
# a compliant arm is the safer one when it meets something unexpected); among points of the same
# K_di the lower index wins, i.e. the least damping. Both the path error (mu F_n / K_di) and the
# force error fall monotonically with stiffness and damping here, so minimising either of them
# would only pick the grid's stiffest, most damped corner.
#
# Free: K_di, the impedance's stiffness (log grid 2500..40000 N/m), and zeta of both virtual
# layers (tied, 2..12), 9 x 11 = 99 points; the baseline is the shipped K_di = 5000, zeta = 3, whose path
# error (mu F_n / K_di) passes 0.5 mm only for mu below about 0.25. A run (6 s simulated)
# costs about 25 ms of CPU.
#
#   mvdc design graphs/design/wiping.yaml --out out/design_wiping --jobs 2
#
# Result (seed 1, docs/design.md "Shipped designs"): K_di = 10000 N/m, zeta = 5: path error 0.25 mm,
# force error 0.011 N rms at nominal, all 80 samples passed. The shipped K_di = 5000, zeta = 3
# misses the path bound at nominal (0.549 mm) and meets every requirement on 42 of 100 common
# samples. The least certified zeta grows by about one per factor sqrt(2) of K_di (5, 6, 7, 8, 10
# for 10000 .. 40000 N/m). Cost: 3084 simulations, about 90 core-seconds (46 s with --jobs 2).
description: wiping with mu 0.1-0.5 and dead times 5-20 ms, force error while moving and path error
scenario: ../tasks/wiping.yaml
case: mvdfc
set: {outputs.trace: false, outputs.plot: false}

parameters:
  k_di:                          # N/m, the impedance (eq 2), on both axes
    path: controller.nodes.impedance.stiffness
    range: [2500, 40000]
    scale: log
    levels: 9                    # 2500, 3536, 5000, 7071, 10000, 14142, 20000, 28284, 40000
  zeta:
    paths: [controller.nodes.force_control.damping_ratio, controller.nodes.admittance.damping_ratio]
    range: [2, 12]
    levels: 11                   # 2, 3, ..., 12

conditions:
  mu:
    path: environment.objects.workpiece.friction
    dist: uniform(0.1, 0.5)
  dead_time:
    path: sensors.force.dead_time
    dist: uniform(0.005, 0.02, step=0.001)

requirements:
  - {name: force error while moving, condition: force_rms_error_motion < 0.02, probability: 0.95}
  - {name: path error, condition: path_error_rms < 0.0005, probability: 0.95}
  - {name: no contact loss, condition: contact_losses == 0, probability: 0.95}

objective: {minimize: k_di}     # a parameter's name: the softest impedance
certify: {max_samples: 160, batch: 16}
compare: {samples: 100}
baseline: {k_di: 5000, zeta: 3}  # as shipped
