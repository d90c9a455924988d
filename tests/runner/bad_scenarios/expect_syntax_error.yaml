duration: 1.0
robot:
  type: planar_2link
  initial_tool_position: [0.5, -0.45]
environment:
  objects:
    workpiece:
      type: box
      center: [0.5, 0.0, -0.55]
      size: [0.4, 0.2, 0.1]
      stiffness: 50000
controller: ../../../graphs/mvdfc.yaml
expect:
  - settling_time < 1 and
  - "max(f_ext.z, t=0.8..0.2) < 3"
  - {peak_force: 10}
  - peak_force = 10
cases:
  soft:
    controller.nodes.admittance.stiffness: 400
    expect: abs(peak_force)
