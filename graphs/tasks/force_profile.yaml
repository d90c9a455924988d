# A force profile on the paper scenario (graphs/paper/paper_scenario.yaml): the planar 2-link arm
# presses the stiff workpiece with the MVDFC graph, the force sensor 10 ms late. The 3rd layer's
# desired force follows a schedule (docs/tasks.md, "Force profiles"): 10 N, from t = 2 s a linear
# ramp to 20 N over 0.5 s, held; at t = 4 s a run-time input event steps it back to 10 N.
# The true contact force settles within 0.1 N of each commanded value (expect: below).
description: MVDFC force profile 10 N -> ramp to 20 N -> step back to 10 N, dead time 10 ms, zeta = 3
duration: 6.0                    # s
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
    workpiece:                   # top face at z = -0.5, x in [0.3, 0.7]
      type: box
      center: [0.5, 0.0, -0.55]
      size: [0.4, 0.2, 0.1]
      stiffness: 50000           # N/m
      damping: 0

sensors:
  force:
    dead_time: 0.01              # s, the paper's T
    cutoff_frequency: 0
    noise_std: 0

controller:                      # graphs/mvdfc.yaml with the scheduled desired force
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
          desired_force: [0, 20]   # the schedule's last row
          desired_force_schedule:  # [t s, F_x N, F_z N]: 10 N, ramp to 20 N over 2..2.5 s, hold
            - [0.0, 0, 10]
            - [2.0, 0, 10]
            - [2.5, 0, 20]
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

events:
  - time: 4.0                    # s: back to 10 N at once, through the run-time input
    set:
      force_control.force_error_integral.desired_force: [0, 10]

metrics:
  desired_force: 10              # N, the force commanded at the end (after the step back)

outputs:
  trace: true
  plot: true

expect:
  - finite == 1
  - max(abs(f_ext.z - 10), t=1.5..2) < 0.1
  - max(abs(f_ext.z - 20), t=3..4) < 0.1
  - max(abs(f_ext.z - 10), t=5..6) < 0.1
  - abs(steady_state_error) < 1e-3
