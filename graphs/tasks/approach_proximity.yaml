# A task on the 4-layer proximity graph (graphs/mvdfc_proximity.yaml): approach a workpiece from
# 8 cm above it with proximity braking, then press it with 10 N. The proximity sensor looks down;
# within 5 cm of the surface the top layer brakes its own approach, so the chain below reaches
# the surface slowly; in contact the three lower layers are the paper's MVDFC and hold 10 N.
# `mvdc analyze` linearises the proximity brake at the operating point (docs/analysis.md).
#   braked     the task as written
#   unbraked   the same approach with the braking off (damping 0), for comparison
description: approach with proximity braking, then press with 10 N (planar arm, paper scenario)
duration: 3.0
physics_substeps: 1

robot:
  type: planar_2link
  link_lengths: [0.5, 0.5]
  link_masses: [1.0, 1.0]
  tip_radius: 0.005
  gravity_compensation: true
  initial_tool_position: [0.5, -0.42]   # 8 cm above the workpiece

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

controller: ../mvdfc_proximity.yaml

expect:
  - finite == 1
  - abs(steady_state_error) < 0.05     # 10 N held
  - late_ripple < 0.1
  - configured_dead_time_stable == 1   # the analysis: 10 ms inside the margin
cases:
  braked:                              # measured: 0.92 N impact, contact at 1.41 s
    expect:
      - peak_impact_force < 2
      - contact_time < 2
  unbraked:                            # measured: 9.39 N impact, contact at 0.35 s
    controller.nodes.approach.virtual_forces[0].damping: 0
    expect:
      - peak_impact_force > 5
