# The seed paper's Fig. 3 (sec. III-B): force response at a 10 ms sensor dead time for four
# damping ratios zeta in {1, 2, 3, 4}, the same in both virtual layers (eq 7: D = 2 zeta sqrt(K)).
# Claim: low damping oscillates, zeta = 3 and 4 show almost no oscillation, and the settling time
# stays nearly the same as zeta grows. docs/reproduction.md shows the result.
description: paper Fig. 3, damping sweep at T = 10 ms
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

cases:
  zeta_1:
    controller.nodes.force_control.damping_ratio: 1
    controller.nodes.admittance.damping_ratio: 1
  zeta_2:
    controller.nodes.force_control.damping_ratio: 2
    controller.nodes.admittance.damping_ratio: 2
  zeta_3:
    controller.nodes.force_control.damping_ratio: 3
    controller.nodes.admittance.damping_ratio: 3
  zeta_4:
    controller.nodes.force_control.damping_ratio: 4
    controller.nodes.admittance.damping_ratio: 4
