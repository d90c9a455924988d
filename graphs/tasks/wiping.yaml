# Wiping (docs/tasks.md, "Contact tasks"): the paper's planar 2-link arm, force sensor 10 ms late,
# presses 10 N on a flat workpiece (K = 50 000 N/m) while its reference moves 0.2 m along x at
# 0.05 m/s (x = 0.4 -> 0.6 m over t = 1.5 .. 5.5 s, linear), and the surface pulls back with
# Coulomb friction mu = 0.3 (3 N along -x while sliding at 10 N). Three controllers on the same
# path, each with the reference depth that makes its own static force 10 N where it can:
#   mvdfc                        the paper's three layers (graphs/mvdfc.yaml, zeta = 3): the force
#                                integral drives the force to 10 N whatever the surface's height or
#                                stiffness; reference 5 mm below the surface
#   series_admittance_impedance  the two layers (graphs/series_admittance_impedance.yaml), no
#                                integral: the force is set by where the reference is, through the
#                                springs in series K_da, K_di, K_env: 10 N needs it 10/500 + 10/5000
#                                + 10/50000 = 22.2 mm below the surface
#   impedance                    the impedance alone, its reference 2 mm into the surface: 10 N if
#                                the surface were rigid; on this one 5000 (2 - d) = 50000 d gives
#                                d = 0.18 mm and 9.09 N. It does not read the force sensor at all.
# The friction: along the surface (x) the task is position control. The admittance's
# delayed_external_force would see the 3 N friction on x too and give way by 3 N / K_da = 6 mm
# behind the path (and let the 10 ms-old friction push its virtual object around); what a user
# ships is the admittance on the force-controlled axis only, `gain: [0, 1]` (0 deselects x), so
# that along x the hard impedance (K_di = 5000 N/m) holds the path: it lags 3 N / 5000 N/m = 0.6 mm.
# docs/tasks.md gives the numbers of both choices.
# The tool starts at rest 1 mm above the surface at x = 0.4 m; the reference starts at its press
# depth there and holds until t = 1.5 s (the press settles), then moves.
description: wipe 0.2 m along x at 0.05 m/s pressing 10 N on a surface with mu = 0.3, T = 10 ms (planar arm)
duration: 6.0                    # s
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

metrics:                         # the same judge for all three (two have no force_error_integral)
  axis: z
  desired_force: 10              # N

outputs:
  trace: true
  plot: true

# Measured (docs/tasks.md, "Contact tasks"): the numbers beside each line. The runs are
# deterministic; the bounds leave ~30 % (at least 0.05 N) for another compiler's rounding and
# catch a change of behaviour.
expect:
  - finite == 1
  - contact_losses == 0                       # the tool never leaves the surface
  - max(contact, t=1.5..5.5) == 1
cases:
  mvdfc:
    expect:
      - force_rms_error_motion < 0.5          # the required bound; measured 0.0094 N
      - force_rms_error_motion < 0.02
      - force_max_error_motion < 0.25         # 0.172 N, at the start of the motion
      - path_error_rms < 0.0007               # 0.549 mm: 3 N of friction on K_di = 5000 N/m
      - friction_force_mean > 2.9 and friction_force_mean < 3.1   # 2.997 N = 0.3 x 10 N
  series_admittance_impedance:   # two layers, the reference 22.2 mm below the surface
    expect:
      - force_rms_error_motion < 0.02         # 0.0085 N
      - force_max_error_motion < 0.25         # 0.172 N
      - path_error_rms < 0.0007               # 0.549 mm
      - friction_force_mean > 2.9 and friction_force_mean < 3.1   # 2.998 N
    controller.nodes:
      target:
        type: trajectory
        interpolation: linear
        start: [0.4, -0.5222]
        waypoints:
          - {position: [0.4, -0.5222], time: 1.5}
          - {position: [0.6, -0.5222], time: 5.5}
      admittance:
        type: virtual_dynamics
        reference: target
        mass: 1
        stiffness: 500
        damping_ratio: 3
        virtual_forces:
          - type: delayed_external_force
            gain: [0, 1]
      impedance:
        type: impedance
        reference: admittance
        stiffness: 5000
        damping_ratio: 1
  impedance:                     # the impedance alone, the reference 2 mm into the surface
    expect:
      - force_rms_error_motion > 0.85 and force_rms_error_motion < 0.95   # 0.9086 N: 10 - 9.0909 N
      - force_max_error_motion < 1.3          # 1.081 N
      - path_error_rms < 0.0007               # 0.495 mm
      - friction_force_mean > 2.6 and friction_force_mean < 2.85  # 2.725 N = 0.3 x 9.09 N
    controller.nodes:
      target:
        type: trajectory
        interpolation: linear
        start: [0.4, -0.502]
        waypoints:
          - {position: [0.4, -0.502], time: 1.5}
          - {position: [0.6, -0.502], time: 5.5}
      impedance:
        type: impedance
        reference: target
        stiffness: 5000
        damping_ratio: 1
