# The outside consumer's graph-configuration test (tests/install): its own controller, inline,
# pressing 10 N on a stiff workpiece with a 10 ms sensor delay; `ctest` in the consumer's build
# runs `mvdc test` on it through mvdc_add_scenario_test (CMakeLists.txt).
description: consumer press, 10 N at T = 10 ms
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

controller:
  axes: [x, z]
  control_period: 0.001
  nodes:
    target:
      type: target
      position: [0.5, -0.505]
    force_control:
      type: virtual_dynamics
      reference: target
      mass: 1
      stiffness: 500
      damping_ratio: 3
      virtual_forces:
        - type: force_error_integral
          gain: [0, 20]
          desired_force: [0, 10]
          enable_above: 1
          disable_below: 0.5
    admittance:
      type: virtual_dynamics
      reference: force_control
      mass: 1
      stiffness: 500
      damping_ratio: 3
      virtual_forces:
        - type: delayed_external_force
    impedance:
      type: impedance
      reference: admittance
      stiffness: 5000
      damping_ratio: 1

outputs:
  trace: false
  plot: false

expect:
  - finite == 1
  - settling_time < 0.35                      # 0.213 s
  - max(abs(f_ext.z - 10), t=1.2..1.5) < 0.2  # within 2 % of 10 N
  - delay_margin_s > 0.015                    # 22.4 ms
