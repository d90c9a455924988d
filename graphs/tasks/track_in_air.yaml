# Tracking in mid-air (docs/tasks.md, "Moving references"): the planar 2-link arm of the paper
# scenario follows a min-jerk path 0.2 m along x and 0.05 m along z in 1.0 s, then holds, with
# nothing to touch. The controller is the MVDFC chain of graphs/mvdfc.yaml with its fixed target
# replaced by a `trajectory` node named `target`: the path's x, dx, ddx flow down the chain (in
# relative coordinates every virtual layer follows it exactly in free space) and the impedance
# tracks it. The force integral never switches on (no contact force rises above 1 N).
# `tracking_error_max` is the largest distance from the tool to `target` over the run.
#   plain        the paper's impedance
#   feedforward  the impedance adds the acceleration feed-forward Lambda ddx_ref
description: track a min-jerk path in mid-air with the MVDFC chain (planar arm, paper parameters)
duration: 2.0                    # s
physics_substeps: 1

robot:
  type: planar_2link
  link_lengths: [0.5, 0.5]       # m
  link_masses: [1.0, 1.0]        # kg, COM mid-link, I = m l^2 / 12
  tip_radius: 0.005              # m
  gravity_compensation: true
  initial_tool_position: [0.5, -0.45]   # at rest; the path starts here

sensors:
  force:
    dead_time: 0.01              # s, the paper's T
    cutoff_frequency: 0
    noise_std: 0

controller:
  axes: [x, z]
  control_period: 0.001          # s
  nodes:
    target:                      # the moving X0: from the tool at reset to [0.7, -0.4] in 1 s, then held
      type: trajectory
      interpolation: min_jerk
      waypoints:
        - {position: [0.7, -0.40], time: 1.0}   # +0.2 m along x, +0.05 m along z
    force_control:               # eq 3, as in graphs/mvdfc.yaml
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
    admittance:                  # eq 1
      type: virtual_dynamics
      reference: force_control
      mass: 1
      stiffness: 500
      damping_ratio: 3
      virtual_forces:
        - type: delayed_external_force
    impedance:                   # eq 2, K_di = 5000 N/m, zeta 1
      type: impedance
      reference: admittance
      stiffness: 5000
      damping_ratio: 1

outputs:
  trace: true
  plot: true

# Measured (docs/tasks.md): the numbers beside each line.
expect:
  - finite == 1
  - contact_losses == 0                                # no contact at all (peak_force 0)
  - tracking_error_max < 0.002                         # the required bound; measured 0.508 mm at t = 0.70 s
  - tracking_error_max < 0.0006
  - tracking_error_rms < 0.0003                        # 0.221 mm
  - max(abs(target.x - 0.7), t=1.1..2) < 1e-12        # the path holds its end exactly
  - max(abs(target.z + 0.4), t=1.1..2) < 1e-12
  - max(abs(ee.x - 0.7), t=1.5..2) < 1e-9             # and the tool settles on it (1e-14)
  - max(abs(ee.z + 0.4), t=1.5..2) < 1e-9
cases:
  plain: {}                                            # the impedance as in the paper
  feedforward:                                         # + Lambda ddx_ref (RobotState::task_inertia)
    controller.nodes.impedance.acceleration_feedforward: true
    expect:
      - tracking_error_max < 0.00045                   # 0.386 mm (plain: 0.508 mm)
      - tracking_error_rms < 0.0002                    # 0.173 mm (plain: 0.221 mm)
