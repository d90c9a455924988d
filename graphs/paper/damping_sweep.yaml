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

# The claim as expectations, checked by `mvdc test` (docs/testing.md); the bounds are those of
# tests/reproduction/paper_claims_test.cc, the measured values in the comments (docs/reproduction.md).
expect:
  - finite == 1
cases:
  zeta_1:
    controller.nodes.force_control.damping_ratio: 1
    controller.nodes.admittance.damping_ratio: 1
    expect:
      - late_ripple > 10                  # sustained bouncing: 19.7 N p-p over the last 0.5 s
      - contact_losses > 10               # the bouncing leaves the surface again and again: 27 times
      - peak_force > 15                   # 19.7 N
      - delay_margin_s < 0.01             # 10 ms is outside the margin (7.56 ms, docs/analysis.md)
  zeta_2:
    controller.nodes.force_control.damping_ratio: 2
    controller.nodes.admittance.damping_ratio: 2
    expect:
      - ripple > 2                        # a decaying oscillation: 3.65 N
      - overshoot_percent > 8             # 13.3 %
      - late_ripple < 1e-3                # decayed by the end: 6.3e-5 N
      - settling_time < 0.7               # 0.494 s
      - contact_losses == 0               # it oscillates in contact, never off it
  zeta_3:
    controller.nodes.force_control.damping_ratio: 3
    controller.nodes.admittance.damping_ratio: 3
    expect:
      - ripple < 0.75                     # almost no oscillation: 0.257 N
      - overshoot_percent < 7.5           # 2.5 %
      - late_ripple < 1e-6                # 2e-11 N
      - abs(steady_state_error) < 1e-3
      - settling_time < 0.35              # 0.213 s
      - contact_losses == 0
      - max(abs(f_ext.z - 10), t=1..3) < 0.2   # inside the 2 % band from 1 s on
  zeta_4:
    controller.nodes.force_control.damping_ratio: 4
    controller.nodes.admittance.damping_ratio: 4
    expect:
      - ripple < 0.75                     # 0.476 N
      - overshoot_percent < 7.5           # 4.6 %
      - late_ripple < 1e-6                # 6e-10 N
      - abs(steady_state_error) < 1e-3
      - settling_time < 0.35              # 0.261 s: not slower than zeta 3 (0.213 s) by 1.5x
      - contact_losses == 0
