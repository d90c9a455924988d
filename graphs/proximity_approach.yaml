# The 4-layer proximity graph (graphs/mvdfc_proximity.yaml) on the paper scenario: a proximity
# sensor on the tool looks down at the workpiece, and the top layer brakes the approach within
# 5 cm of it. In contact the sensor reads 0 (the tool touches the face it looks into), so the
# braking acts through the impact. docs/simulator.md §4 shows the impact force of both cases.
#   proximity      the 4-layer graph
#   no_proximity   the same run with the braking off (damping 0): the paper's MVDFC below it
description: preemptive impact reduction, the paper scenario with a downward proximity sensor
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
    workpiece:                   # top face at z = -0.5, x in [0.3, 0.7]
      type: box
      center: [0.5, 0.0, -0.55]
      size: [0.4, 0.2, 0.1]
      stiffness: 50000
      damping: 0

sensors:
  force:
    dead_time: 0.01              # s, the paper's T
  proximity:
    - direction: [0, 0, -1]      # channel 0: straight down from the tool point
      range: 0.05                # m

controller: mvdfc_proximity.yaml

cases:
  proximity: {}
  no_proximity:
    controller.nodes.approach.virtual_forces[0].damping: 0
