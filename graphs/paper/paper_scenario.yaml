# The paper scenario (docs/conventions.md): the planar 2-link arm presses a stiff workpiece with the
# MVDFC graph of graphs/mvdfc.yaml, the force sensor 10 ms late. One case, zeta = 3 in both
# virtual layers: the controller holds 10 N.
description: MVDFC on the paper's 2-link arm, dead time 10 ms, zeta = 3
duration: 3.0                    # s
physics_substeps: 1              # physics steps per 1 ms control period (ZOH torque)

robot:
  type: planar_2link
  link_lengths: [0.5, 0.5]       # m
  link_masses: [1.0, 1.0]        # kg, COM mid-link, I = m l^2 / 12
  tip_radius: 0.005              # m; the tool point is the sphere centre
  gravity_compensation: true     # the robot compensates its own gravity (like a Panda under FCI)
  initial_tool_position: [0.5, -0.45]   # at rest; elbow near (0.0024, -0.5), link 1 hanging down

environment:
  objects:
    workpiece:                   # top face at z = -0.5, x in [0.3, 0.7]
      type: box
      center: [0.5, 0.0, -0.55]
      size: [0.4, 0.2, 0.1]      # m, full extents
      stiffness: 50000           # N/m, the paper's K_z
      damping: 0                 # no contact damping, no friction

sensors:
  force:
    dead_time: 0.01              # s, the paper's T
    cutoff_frequency: 0          # Hz, no filter
    noise_std: 0                 # N

controller: ../mvdfc.yaml        # target -> force_control -> admittance -> impedance

outputs:
  trace: true
  plot: true


# What this scenario must show, checked by `mvdc test` (docs/testing.md): zeta = 3 holds 10 N at
# T = 10 ms with almost no oscillation (tests/reproduction/paper_claims_test.cc) and inside its
# delay margin (tests/analysis/analyze_test.cc).
expect:
  - finite == 1
  - overshoot_percent < 7.5              # 2.5 %
  - late_ripple < 1e-6
  - abs(steady_state_error) < 1e-3
  - settling_time < 0.35                 # 0.213 s
  - max(abs(f_ext.z - 10), t=1..3) < 0.2 # inside the 2 % band from 1 s on
  - configured_dead_time_stable == 1
  - delay_margin_s > 0.01                # 22.38 ms
