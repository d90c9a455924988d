# Bumpless retuning (docs/tasks.md): the paper's press (graphs/paper/paper_scenario.yaml) holds
# 10 N; at t = 2 s a `set` event retunes the admittance from damping ratio 3 and stiffness 500 N/m
# to 1.5 and 1000 N/m, at once (case `instant`) or over 0.2 s (case `ramped`). The damping follows
# the new ratio: D = 2 zeta sqrt(K M) goes from 134.2 to 94.9 N*s/m. Both cases come back to
# 10 N; the ramped one changes the torque per step far less (tests/runner/retune_scenario_test.cc
# compares the two cases' largest per-step torque change after the retune).
description: MVDFC press, the admittance retuned at t = 2 s (zeta 3 -> 1.5, K 500 -> 1000 N/m)
duration: 4.0                    # s
physics_substeps: 1

robot:
  type: planar_2link
  link_lengths: [0.5, 0.5]       # m
  link_masses: [1.0, 1.0]        # kg
  tip_radius: 0.005              # m
  gravity_compensation: true
  initial_tool_position: [0.5, -0.45]

environment:
  objects:
    workpiece:                   # top face at z = -0.5
      type: box
      center: [0.5, 0.0, -0.55]
      size: [0.4, 0.2, 0.1]
      stiffness: 50000           # N/m
      damping: 0

sensors:
  force:
    dead_time: 0.01              # s, the paper's T

controller: ../mvdfc.yaml        # target -> force_control -> admittance -> impedance

events:
  - time: 2.0                    # s
    set:
      admittance.damping_ratio: 1.5
      admittance.stiffness: 1000 # N/m
    ramp: 0                      # s; the case `ramped` sets 0.2

cases:
  instant:
    expect: max(abs(f_ext.z - 10), t=2..4) < 15   # 13.74 N: the retune at once nearly lifts the tool
  ramped:
    events[0].ramp: 0.2
    expect: max(abs(f_ext.z - 10), t=2..4) < 3    # 2.50 N

outputs:
  trace: true
  plot: true

expect:
  - finite == 1
  - max(abs(f_ext.z - 10), t=1.5..2) < 0.1    # holding 10 N before the retune
  - max(abs(f_ext.z - 10), t=3.5..4) < 0.1    # and again after it
