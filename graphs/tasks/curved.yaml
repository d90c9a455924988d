# Wiping over a curved surface (docs/tasks.md, "graphs/tasks/curved.yaml"): the wiping task of
# graphs/tasks/wiping.yaml (the paper's planar 2-link arm, T = 10 ms, 10 N, 0.2 m along x at
# 0.05 m/s, mu = 0.3, the MVDFC chain with the admittance on z only) on the crest of a cylinder of
# radius 0.3 m whose axis is along y: the crest is at (0.5, -0.5), the path runs from x = 0.4 to 0.6,
# so the surface's normal turns under the tool from -19.47 to +19.47 deg (asin(0.1 / 0.3)) and the
# surface drops 17.16 mm (0.3 - sqrt(0.3^2 - 0.1^2)) at either end.
#
# The choice: the reference follows the surface, the press stays along the world z. The path is
# the flat wiping's path bent over the crest: at every x it is 5 mm (vertically) below the
# cylinder, z_ref(x) = -0.8 + sqrt(0.09 - (x - 0.5)^2) - 0.005, so along z the force loop sees what
# it sees on the flat surface and the force integral only has to correct the residue (the normal
# force's tilt and the friction's z part) instead of chasing a 17 mm drop. The desired force stays
# 10 N along the world z (a fixed task frame cannot follow the normal: docs/tasks.md, Task frames).
# With the normal at theta from the vertical and the friction against the motion,
# f_z = F_n (cos theta + mu sin theta): the normal force is 10 / 0.843 = 11.9 N on the way up
# (theta = -19.5 deg) and 10 / 1.043 = 9.6 N on the way down (measured 11.93 N and 9.57 N).
# Case straight_reference is the other choice, the flat wiping's straight path (5 mm below the
# surface at both ends, 22 mm at the crest), which leaves the 17 mm rise and drop to the force
# integral: it lags the surface's slope and the force error grows toward the ends (0.50 N at
# x = 0.6, against at most 0.060 N on the arc over the last 0.1 s).
# The start: during the press the tool rests on the slope at x = 0.4, the friction near its limit
# (2.87 N of 2.88 N) holding it up-slope; when the path starts up-slope the friction turns over
# (by 6.4 N along the tangent) and f_z dips to 7.2 N for about 0.1 s (force_max_error_motion);
# from t = 1.7 s the force stays within 0.13 N of 10 N over the rest of the path.
# The path is 80 straight segments (linear interpolation, every 2.5 mm of x, 0.05 s each: 0.05 m/s
# along x): waypoint k (t = 1.5 + 0.05 k s) is at x = 0.4 + 0.0025 k; a chord departs from the arc
# by at most 3.1 um (vertically; rounding the waypoints to 1 um adds < 1 um).
# The tool starts at rest 1 mm above the surface at x = 0.4 m; the reference starts at its press
# depth there and holds until t = 1.5 s (the press settles), then moves 4 s, then holds.
description: wipe over a cylinder crest (R = 0.3 m) pressing 10 N, mu = 0.3, T = 10 ms (planar arm, MVDFC)
duration: 6.0                    # s
physics_substeps: 1

robot:
  type: planar_2link
  link_lengths: [0.5, 0.5]       # m
  link_masses: [1.0, 1.0]        # kg, COM mid-link, I = m l^2 / 12
  tip_radius: 0.005              # m; the tool point is the sphere centre
  gravity_compensation: true
  initial_tool_position: [0.4, -0.516157]   # at rest, 1 mm above the cylinder at x = 0.4

environment:
  objects:
    drum:                        # axis along y through (0.5, 0, -0.8): the crest at z = -0.5
      type: cylinder
      center: [0.5, 0.0, -0.8]
      radius: 0.3                # m
      length: 0.2                # m along the axis, y in [-0.1, 0.1]
      axis: [0, 1, 0]
      stiffness: 50000           # N/m along the normal, the paper's K_z
      damping: 0
      friction: 0.3              # Coulomb, kinetic = static

sensors:
  force:
    dead_time: 0.01              # s, the paper's T
    cutoff_frequency: 0
    noise_std: 0

controller:                      # graphs/mvdfc.yaml with the path as its target, as wiping.yaml
  axes: [x, z]
  control_period: 0.001          # s
  nodes:
    target:                      # X0: 5 mm below the cylinder (vertically) at every x
      type: trajectory
      interpolation: linear
      start: [0.4, -0.522157]
      waypoints:
        - {position: [0.4, -0.522157], time: 1.5}   # held while the press settles
        - {position: [0.4025, -0.521286], time: 1.55}
        - {position: [0.4050, -0.520439], time: 1.60}
        - {position: [0.4075, -0.519616], time: 1.65}
        - {position: [0.4100, -0.518818], time: 1.70}
        - {position: [0.4125, -0.518044], time: 1.75}
        - {position: [0.4150, -0.517294], time: 1.80}
        - {position: [0.4175, -0.516567], time: 1.85}
        - {position: [0.4200, -0.515863], time: 1.90}
        - {position: [0.4225, -0.515183], time: 1.95}
        - {position: [0.4250, -0.514526], time: 2.00}
        - {position: [0.4275, -0.513892], time: 2.05}
        - {position: [0.4300, -0.513281], time: 2.10}
        - {position: [0.4325, -0.512692], time: 2.15}
        - {position: [0.4350, -0.512126], time: 2.20}
        - {position: [0.4375, -0.511583], time: 2.25}
        - {position: [0.4400, -0.511061], time: 2.30}
        - {position: [0.4425, -0.510562], time: 2.35}
        - {position: [0.4450, -0.510085], time: 2.40}
        - {position: [0.4475, -0.509629], time: 2.45}
        - {position: [0.4500, -0.509196], time: 2.50}
        - {position: [0.4525, -0.508784], time: 2.55}
        - {position: [0.4550, -0.508394], time: 2.60}
        - {position: [0.4575, -0.508026], time: 2.65}
        - {position: [0.4600, -0.507679], time: 2.70}
        - {position: [0.4625, -0.507353], time: 2.75}
        - {position: [0.4650, -0.507049], time: 2.80}
        - {position: [0.4675, -0.506766], time: 2.85}
        - {position: [0.4700, -0.506504], time: 2.90}
        - {position: [0.4725, -0.506263], time: 2.95}
        - {position: [0.4750, -0.506043], time: 3.00}
        - {position: [0.4775, -0.505845], time: 3.05}
        - {position: [0.4800, -0.505667], time: 3.10}
        - {position: [0.4825, -0.505511], time: 3.15}
        - {position: [0.4850, -0.505375], time: 3.20}
        - {position: [0.4875, -0.505261], time: 3.25}
        - {position: [0.4900, -0.505167], time: 3.30}
        - {position: [0.4925, -0.505094], time: 3.35}
        - {position: [0.4950, -0.505042], time: 3.40}
        - {position: [0.4975, -0.505010], time: 3.45}
        - {position: [0.5000, -0.505000], time: 3.50}
        - {position: [0.5025, -0.505010], time: 3.55}
        - {position: [0.5050, -0.505042], time: 3.60}
        - {position: [0.5075, -0.505094], time: 3.65}
        - {position: [0.5100, -0.505167], time: 3.70}
        - {position: [0.5125, -0.505261], time: 3.75}
        - {position: [0.5150, -0.505375], time: 3.80}
        - {position: [0.5175, -0.505511], time: 3.85}
        - {position: [0.5200, -0.505667], time: 3.90}
        - {position: [0.5225, -0.505845], time: 3.95}
        - {position: [0.5250, -0.506043], time: 4.00}
        - {position: [0.5275, -0.506263], time: 4.05}
        - {position: [0.5300, -0.506504], time: 4.10}
        - {position: [0.5325, -0.506766], time: 4.15}
        - {position: [0.5350, -0.507049], time: 4.20}
        - {position: [0.5375, -0.507353], time: 4.25}
        - {position: [0.5400, -0.507679], time: 4.30}
        - {position: [0.5425, -0.508026], time: 4.35}
        - {position: [0.5450, -0.508394], time: 4.40}
        - {position: [0.5475, -0.508784], time: 4.45}
        - {position: [0.5500, -0.509196], time: 4.50}
        - {position: [0.5525, -0.509629], time: 4.55}
        - {position: [0.5550, -0.510085], time: 4.60}
        - {position: [0.5575, -0.510562], time: 4.65}
        - {position: [0.5600, -0.511061], time: 4.70}
        - {position: [0.5625, -0.511583], time: 4.75}
        - {position: [0.5650, -0.512126], time: 4.80}
        - {position: [0.5675, -0.512692], time: 4.85}
        - {position: [0.5700, -0.513281], time: 4.90}
        - {position: [0.5725, -0.513892], time: 4.95}
        - {position: [0.5750, -0.514526], time: 5.00}
        - {position: [0.5775, -0.515183], time: 5.05}
        - {position: [0.5800, -0.515863], time: 5.10}
        - {position: [0.5825, -0.516567], time: 5.15}
        - {position: [0.5850, -0.517294], time: 5.20}
        - {position: [0.5875, -0.518044], time: 5.25}
        - {position: [0.5900, -0.518818], time: 5.30}
        - {position: [0.5925, -0.519616], time: 5.35}
        - {position: [0.5950, -0.520439], time: 5.40}
        - {position: [0.5975, -0.521286], time: 5.45}
        - {position: [0.6000, -0.522157], time: 5.50}
    force_control:               # eq 3
      type: virtual_dynamics
      reference: target
      mass: 1
      stiffness: 500
      damping_ratio: 3
      virtual_forces:
        - type: force_error_integral
          gain: [0, 20]          # k_i: only z is force controlled
          desired_force: [0, 10] # N along the world z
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
          gain: [0, 1]           # the friction and the normal's tilt on x are not fed to the admittance
    impedance:                   # eq 2, K_di = 5000 N/m, zeta 1
      type: impedance
      reference: admittance
      stiffness: 5000
      damping_ratio: 1

metrics:
  axis: z
  desired_force: 10              # N

outputs:
  trace: true
  plot: true

# Measured (docs/tasks.md), the numbers beside each line. The run is deterministic (no noise); the
# bounds leave 10-30 % for rounding differences between builds. tests/runner/curved_test.cc checks
# the geometry: the tool stays 0.17-0.25 mm deep in the cylinder along its normal, the friction is
# mu F_n along the tangent, and the arc beats the straight path.
expect:
  - finite == 1
  - contact_losses == 0                                # the tool never leaves the cylinder
  - path_error_rms < 0.001                             # arc 0.730 mm, straight 0.751 mm (x only)
  - friction_force_mean > 3.0                          # 3.07 N: mu F_n, F_n above 10 N on the way up
  - friction_force_mean < 3.15
cases:
  arc_reference:                 # the path 5 mm below the arc (above)
    expect:
      - force_rms_error_motion < 0.18                  # 0.152 N, most of it the 0.1 s of the start
      - force_max_error_motion < 3.2                   # 2.84 N, at t = 1.506 s (the friction turning over)
      - max(abs(f_ext.z - 10), t=1.7..5.5) < 0.15     # 0.125 N after the start
      - max(abs(f_ext.z - 10), t=5.4..5.5) < 0.08     # 0.060 N over the last 0.1 s, where the surface drops fastest
  straight_reference:            # the flat wiping's straight path, 5 mm below the surface at both ends:
    controller.nodes.target.waypoints:   # at the crest 22.2 mm below it; the force integral does the rest
      - {position: [0.4, -0.522157], time: 1.5}
      - {position: [0.6, -0.522157], time: 5.5}
    expect:
      - force_rms_error_motion > 0.28                  # 0.316 N: twice the arc's
      - force_rms_error_motion < 0.36
      - max(abs(f_ext.z - 10), t=5.4..5.5) > 0.45     # 0.50 N at the end, the integral lags the drop
