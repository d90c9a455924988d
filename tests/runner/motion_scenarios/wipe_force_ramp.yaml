# The wipe of graphs/tasks/wiping.yaml (case mvdfc) with the desired force ramped 10 -> 15 N over
# t = 2..3 s while the reference moves (t = 1.5..5.5 s): the motion metrics are judged against the
# commanded force (desired.z), not metrics.desired_force (15 N, the ramp's end; docs/scenarios.md).
duration: 4.5                    # s
physics_substeps: 1

robot:
  type: planar_2link
  link_lengths: [0.5, 0.5]       # m
  link_masses: [1.0, 1.0]        # kg, COM mid-link, I = m l^2 / 12
  tip_radius: 0.005              # m; the tool point is the sphere centre
  gravity_compensation: true
  initial_tool_position: [0.4, -0.499]   # at rest, 1 mm above the surface

environment:
  objects:
    workpiece:                   # top face at z = -0.5, x in [0.3, 0.7]
      type: box
      center: [0.5, 0.0, -0.55]
      size: [0.4, 0.2, 0.1]
      stiffness: 50000           # N/m, the paper's K_z
      damping: 0
      friction: 0.3              # Coulomb, sliding and sticking: 3 N against the motion at 10 N

sensors:
  force:
    dead_time: 0.01              # s, the paper's T
    cutoff_frequency: 0
    noise_std: 0

controller:                      # case mvdfc: graphs/mvdfc.yaml with the path as its target
  axes: [x, z]
  control_period: 0.001          # s
  nodes:
    target:                      # X0: 5 mm below the surface, held to 1.5 s, then 0.2 m along x in 4 s
      type: trajectory
      interpolation: linear
      start: [0.4, -0.505]
      waypoints:
        - {position: [0.4, -0.505], time: 1.5}
        - {position: [0.6, -0.505], time: 5.5}   # 0.05 m/s
    force_control:               # eq 3
      type: virtual_dynamics
      reference: target
      mass: 1
      stiffness: 500
      damping_ratio: 3
      virtual_forces:
        - type: force_error_integral
          gain: [0, 20]          # k_i: only z is force controlled
          desired_force: [0, 10] # N
          enable_above: 1
          disable_below: 0.5
    admittance:                  # eq 1, on z only: along x the path is position controlled
      type: virtual_dynamics
      reference: force_control
      mass: 1
      stiffness: 500
      damping_ratio: 3
      virtual_forces:
        - type: delayed_external_force
          gain: [0, 1]           # the friction on x is not fed to the admittance
    impedance:                   # eq 2, K_di = 5000 N/m, zeta 1
      type: impedance
      reference: admittance
      stiffness: 5000
      damping_ratio: 1

events:
  - time: 2.0                    # s
    set:
      force_control.force_error_integral.desired_force: [0, 15]   # N
    ramp: 1.0                    # s

metrics:
  axis: z
  desired_force: 15              # N, the ramp's end

outputs:
  trace: false
  plot: false
