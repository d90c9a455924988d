# The design of the paper's zeta for a sensor dead time of 5 to 30 ms (tests/design/design_spec_test.cc).
scenario: ../../../graphs/paper/delay_sweep.yaml
case: zeta_3
set: {outputs.trace: false, metrics.settle_band: 0.02}
parameters:
  zeta:
    paths: [controller.nodes.admittance.damping_ratio, controller.nodes.force_control.damping_ratio]
    range: [1, 10]
    scale: log
    levels: 7
conditions:
  dead_time: {path: sensors.force.dead_time, dist: 'uniform(0.005, 0.03, step=0.001)'}
requirements:
  - {condition: delay_margin_s > 1.2 * dead_time, probability: 0.95}
  - {condition: settling_time < 1, probability: 0.95, name: settles}
objective: {minimize: settling_time}
certify: {max_samples: 160, batch: 16}
compare: {samples: 50}
baseline: {zeta: 3}
