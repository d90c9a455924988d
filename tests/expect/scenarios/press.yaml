# A 1.5 s press on the paper's workpiece (graphs/paper/paper_scenario.yaml, shorter) with
# expectations that hold; tests/expect change a parameter with --set to watch them fail.
description: expectations fixture
duration: 1.5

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

sensors:
  force:
    dead_time: 0.01

controller: ../../../graphs/mvdfc.yaml

outputs:
  trace: false
  plot: false

expect:
  - finite == 1
  - peak_force < 15
cases:
  zeta_3:
    expect:
      - settling_time < 0.35
      - max(abs(f_ext.z - 10), t=1.2..1.5) < 0.2
  zeta_4:
    controller.nodes.force_control.damping_ratio: 4
    controller.nodes.admittance.damping_ratio: 4
    expect: abs(steady_state_error) < 0.01   # 6e-3 N at 1.5 s
