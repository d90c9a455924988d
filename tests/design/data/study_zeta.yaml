# A small design for tests/design/design_study_test.cc: five zeta from 1 to 10 for a sensor dead
# time of 5 to 30 ms (on the 1 ms control period's grid); certification stops at 96 samples.
scenario: ../../../graphs/paper/delay_sweep.yaml
case: zeta_3
parameters:
  zeta:
    paths: [controller.nodes.admittance.damping_ratio, controller.nodes.force_control.damping_ratio]
    range: [1, 10]
    scale: log
    levels: 5
conditions:
  dead_time: {path: sensors.force.dead_time, dist: 'uniform(0.005, 0.03, step=0.001)'}
requirements:
  - {condition: delay_margin_s > dead_time, probability: 0.95}
  - {condition: late_ripple < 0.1, probability: 0.95}
objective: {minimize: settling_time}
certify: {max_samples: 96, batch: 16}
compare: {samples: 8}
baseline: {zeta: 3}
