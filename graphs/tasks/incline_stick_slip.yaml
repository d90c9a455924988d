# Stick-slip on an incline (docs/tasks.md, "graphs/tasks/incline_stick_slip.yaml"; docs/analysis.md,
# Friction): the paper's arm, sensor and MVDFC graph (graphs/mvdfc.yaml) pressing 10 N along world
# z on a plane tilted 15 deg about y with Coulomb friction mu = 0.4. The admittance's
# delayed_external_force is fed on both axes (its default gain 1 on x and z), so the friction the
# plane holds the tool with along the surface is fed back, 10 ms late, too. World axes, no
# task_frame: the command presses straight down and the plane's friction holds the tool in place.
#
# Geometry (world x-z plane): normal n = (sin 15, cos 15); the plane passes through (0.5, -0.5),
# so offset = n.(0.5, -0.5) = -0.353553 m. The tool starts 5 mm above that point, the target is
# 5 mm below it: the first contact is at (0.5, -0.5), where the friction's anchor is set. Pressing
# F = (0, 10) N there needs 10 sin 15 = 2.588 N along the surface at F_n = 10 cos 15 = 9.659 N,
# within mu F_n = 3.864 N: the contact sticks, and the anchor spring (k_t = K = 50 kN/m) makes the
# surface direction a stiff contact the delayed force feeds back on (the sticking loop).
#
# Each case presses still from its first contact (0.19 s, 0.37 s) to the end of the run; the
# command never moves. zeta_3, the paper's damping: the frictionless model (friction ignored) puts
# the margin at 21.97 ms, but the sticking loop's is 0.97 ms, so at 10 ms the sticking contact
# oscillates until the friction slips: a stick-slip limit cycle at 22.4 Hz (22.9 Hz predicted),
# 3.0 N peak to peak on f_ext.x over 1-1.5 s (3.7 N by 3 s), the tool creeping up the slope by
# slips (0.25 mm over 1-1.5 s). zeta_6: both layers at zeta = 6, margin 55.58 ms: it sticks still
# (the tool moves 0.4 um after 0.5 s, 2.588 N held along the surface).
#   mvdc stability-map graphs/tasks/incline_stick_slip.yaml --param case=zeta_3,zeta_6 --delay 0:0.02:0.001 --simulate
description: MVDFC pressing 10 N on a 15 deg incline with friction mu = 0.4, the admittance fed on x and z
duration: 3.0                    # s
physics_substeps: 1

robot:
  type: planar_2link
  link_lengths: [0.5, 0.5]       # m
  link_masses: [1.0, 1.0]        # kg, COM mid-link, I = m l^2 / 12
  tip_radius: 0.005              # m; the tool point is the sphere centre
  gravity_compensation: true
  initial_tool_position: [0.5, -0.495]   # world x, z: 5 mm above the plane (it is at z = -0.5 at x = 0.5)

environment:
  objects:
    incline:                     # the half-space n.p <= offset, n = (sin 15, 0, cos 15)
      type: plane
      normal: [0.25881904510252074, 0.0, 0.9659258262890683]
      offset: -0.3535533905932738  # m
      stiffness: 50000           # N/m, the paper's K_z; the anchor spring k_t is the same
      damping: 0
      friction: 0.4              # Coulomb, kinetic = static

sensors:
  force:
    dead_time: 0.01              # s, the paper's T
    cutoff_frequency: 0
    noise_std: 0

controller:
  axes: [x, z]
  control_period: 0.001          # s
  nodes:
    target:                      # 5 mm below the first contact point, straight down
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
          gain: [0, 20]          # only z is force controlled
          desired_force: [0, 10] # N along world z
          enable_above: 1
          disable_below: 0.5
    admittance:
      type: virtual_dynamics
      reference: force_control
      mass: 1
      stiffness: 500
      damping_ratio: 3
      virtual_forces:
        - type: delayed_external_force   # gain 1 on x and z: the friction is fed back too
    impedance:
      type: impedance
      reference: admittance
      stiffness: 5000
      damping_ratio: 1

outputs:
  trace: true
  plot: true

# What the analysis predicts and the run shows: the limit cycle of zeta_3 and the stillness of zeta_6
# (tests/analysis/contact_friction_test.cc measures them against the simulation).
expect:
  - finite == 1
cases:
  zeta_3:
    expect:
      - delay_margin_s < 0.002                 # 0.97 ms: the sticking loop
      - configured_dead_time_stable == 0       # spectral radius 1.00526 at 10 ms
      - stick_slip_frequency_hz > 21.5 and stick_slip_frequency_hz < 24   # 22.90 Hz (measured 22.4 Hz)
      - max(f_ext.x, t=1..1.5) - min(f_ext.x, t=1..1.5) > 2.5             # 3.04 N peak to peak
      - max(f_ext.x, t=1..1.5) - min(f_ext.x, t=1..1.5) < 4
      - max(ee.x, t=1..1.5) - min(ee.x, t=1..1.5) > 1e-4                  # 0.25 mm: it slips
      - max(f_ext.z, t=1..1.5) - min(f_ext.z, t=1..1.5) > 0.1             # 0.26 N on the metrics axis
  zeta_6:
    controller.nodes.force_control.damping_ratio: 6
    controller.nodes.admittance.damping_ratio: 6
    expect:
      - delay_margin_s > 0.05                  # 55.58 ms
      - configured_dead_time_stable == 1
      - stick_slip_frequency_hz == 0
      - max(ee.x, t=0.5..3) - min(ee.x, t=0.5..3) < 1e-6                  # sticks: 0.40 um
      - max(abs(f_ext.z - 10), t=1.5..3) < 0.01                           # 5.4e-5 N
      - max(abs(f_ext.x), t=1.5..3) < 0.01                                # 6.7e-4 N: the press stays vertical
