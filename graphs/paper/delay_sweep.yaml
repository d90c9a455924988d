# Beyond the paper: how the largest stable force-sensor dead time grows with damping. The paper
# scenario (docs/conventions.md) with zeta in {1, 2, 3, 4} in both virtual layers (as in Fig. 3); the dead
# time is the swept parameter:
#
#   mvdc sweep graphs/paper/delay_sweep.yaml \
#     --param sensors.force.dead_time=0,0.005,0.01,0.015,0.02,0.025,0.03,0.035,0.04 \
#     --jobs 2 --out out/delay_sweep
#
# A run counts as stable when it is finite and late_ripple (max - min of the contact force over the
# last 0.5 s) is below 0.1 N. docs/reproduction.md tabulates the largest stable delay per zeta.
# Without --param, `mvdc run` uses the file's own dead time (10 ms, i.e. the damping sweep).
description: dead-time sweep per damping ratio (run with mvdc sweep --param sensors.force.dead_time=...)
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
    dead_time: 0.01              # s; the sweep overrides it

controller: ../mvdfc.yaml

outputs:
  trace: false                   # a sweep needs summaries only
  plot: false

# The claim as expectations at the file's 10 ms (`mvdc test`, docs/testing.md): stable means finite
# and late_ripple < 0.1 N (as in tests/reproduction/paper_claims_test.cc, where the sweep found the
# largest stable delays 5, 10, 15 and 30 ms); the analysed margin of each zeta lies above them.
expect:
  - finite == 1
cases:
  zeta_1:
    controller.nodes.force_control.damping_ratio: 1
    controller.nodes.admittance.damping_ratio: 1
    expect:
      - late_ripple >= 0.1                             # unstable at 10 ms: 19.7 N p-p
      - delay_margin_s > 0.005 and delay_margin_s < 0.01   # 7.56 ms
  zeta_2:
    controller.nodes.force_control.damping_ratio: 2
    controller.nodes.admittance.damping_ratio: 2
    expect:
      - late_ripple < 0.1                              # 6e-5 N
      - delay_margin_s > 0.01                          # 11.87 ms
  zeta_3:
    controller.nodes.force_control.damping_ratio: 3
    controller.nodes.admittance.damping_ratio: 3
    expect:
      - late_ripple < 0.1
      - delay_margin_s > 0.015                         # 22.38 ms
  zeta_4:
    controller.nodes.force_control.damping_ratio: 4
    controller.nodes.admittance.damping_ratio: 4
    expect:
      - late_ripple < 0.1
      - delay_margin_s > 0.03                          # 38.78 ms
