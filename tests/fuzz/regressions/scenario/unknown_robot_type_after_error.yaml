duration: 1.0
robot:
  type: plan`r_2link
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
  - setling_time < 1
  - max(abs(f_ext.y - 10), t=0.5..2) < 0.2
cases:
  soft:
    controller.nodes.admittance.stiffness: 400
    expect:
      - delay_margin < 0.01 and maxx(peak_force, 1) < 12
