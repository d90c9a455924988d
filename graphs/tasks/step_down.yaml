# Wiping over a step down (docs/tasks.md, "Contact tasks"): the wiping task of wiping.yaml (the
# paper's planar arm and MVDFC graph, T = 10 ms, 10 N, 0.2 m along x at 0.05 m/s from t = 1.5 s)
# over two boxes side by side whose top faces differ by 5 mm: z = -0.500 for x < 0.5 m, z = -0.505
# beyond. The tool reaches the edge at t = 3.5 s and loses contact while moving; the force integral
# resets (the paper's sec. IV-A) and what the tool does next is the paper's contact-loss design
# rule (sec. IV-B, graphs/paper/contact_loss.yaml), here with the admittance zeta1 = 4:
#   zeta2_1   zeta2 = 1 < zeta1: the 3rd layer springs back to X0 faster than the admittance's
#             offset decays, so the tool LIFTS after the edge (away from the surface) before it
#             comes down to the lower face;
#   zeta2_4   zeta2 = zeta1 = 4: the two layers relax as one, the tool FOLLOWS the surface down and
#             touches the lower face again without lifting.
# X0 (the path's z) is 5 mm below the LOWER face (10 mm below the upper one), so that after the
# edge the tool presses the lower face again: with X0 on the lower face it would come to rest
# touching it with no force and the integral (on above 1 N) would not switch on again.
# metrics.loss_after picks the contact loss at the edge (the first after 2 s) for
# loss_excursion_toward / _away (within 0.5 s of the loss, m), and ends the judged window where the
# force falls out of 10 N +- 2 % at the edge: settling_time, ripple and late_ripple are those of the
# pressing before it.
description: wipe over a 5 mm step down at 0.05 m/s pressing 10 N, contact lost at the edge, zeta2 in {1, 4}
duration: 6.0                    # s
physics_substeps: 1

robot:
  type: planar_2link
  link_lengths: [0.5, 0.5]       # m
  link_masses: [1.0, 1.0]        # kg
  tip_radius: 0.005              # m; the tool point is the sphere centre
  gravity_compensation: true
  initial_tool_position: [0.4, -0.499]   # at rest, 1 mm above the upper face

environment:
  objects:
    upper:                       # top face at z = -0.5, x in [0.3, 0.5]
      type: box
      center: [0.4, 0.0, -0.55]
      size: [0.2, 0.2, 0.1]
      stiffness: 50000           # N/m
      damping: 0
      friction: 0.3              # Coulomb, sliding and sticking
    lower:                       # top face at z = -0.505, x in [0.5, 0.7]
      type: box
      center: [0.6, 0.0, -0.5525]
      size: [0.2, 0.2, 0.095]
      stiffness: 50000
      damping: 0
      friction: 0.3

sensors:
  force:
    dead_time: 0.01              # s, the paper's T
    cutoff_frequency: 0
    noise_std: 0

controller:
  axes: [x, z]
  control_period: 0.001          # s
  nodes:
    target:                      # X0: 5 mm below the lower face; held to 1.5 s, then 0.2 m along x in 4 s
      type: trajectory
      interpolation: linear
      start: [0.4, -0.51]
      waypoints:
        - {position: [0.4, -0.51], time: 1.5}
        - {position: [0.6, -0.51], time: 5.5}   # 0.05 m/s; the edge x = 0.5 at t = 3.5 s
    force_control:               # eq 3, zeta2 by case
      type: virtual_dynamics
      reference: target
      mass: 1
      stiffness: 500
      damping_ratio: 1
      virtual_forces:
        - type: force_error_integral
          gain: [0, 20]
          desired_force: [0, 10] # N
          enable_above: 1
          disable_below: 0.5     # resets on contact loss
    admittance:                  # eq 1, zeta1 = 4, on z only (wiping.yaml explains the x gain)
      type: virtual_dynamics
      reference: force_control
      mass: 1
      stiffness: 500
      damping_ratio: 4
      virtual_forces:
        - type: delayed_external_force
          gain: [0, 1]
    impedance:
      type: impedance
      reference: admittance
      stiffness: 5000
      damping_ratio: 1

metrics:
  axis: z                        # the same judge for every case (two have no force_error_integral)
  desired_force: 10              # N
  loss_after: 2.0                # s: the loss judged is the first after the press has settled

outputs:
  trace: true
  plot: true

# Measured (docs/tasks.md, "Contact tasks"): the numbers beside each line; the loss is found at
# t = 3.512 s (the tool lags the reference by 0.55 mm, 11 ms at 0.05 m/s). The runs are
# deterministic; the bounds leave room for another compiler's rounding.
expect:
  - finite == 1
  - max(contact, t=1.5..3.5) == 1 and min(contact, t=1.5..3.5) == 1   # pressing the upper face
cases:
  zeta2_1:
    controller.nodes.force_control.damping_ratio: 1
    expect:                                   # lifts after the edge
      - loss_excursion_away > 1.5e-3          # 1.72 mm up (after a 1.2 mm dip)
      - max(contact, t=3.52..3.95) == 0       # off the surface until t = 4.016 s (0.50 s)
      - max(abs(f_ext.z - 10), t=5.5..6) < 0.1  # 10 N on the lower face in the end
  zeta2_4:
    controller.nodes.force_control.damping_ratio: 4
    expect:                                   # follows the surface down
      - loss_excursion_away < 1e-5            # 0: never up
      - loss_excursion_toward > 4.5e-3        # 4.98 mm: down onto the lower face
      - min(contact, t=3.7..6) == 1           # on it again from t = 3.684 s (0.17 s)
      - max(abs(f_ext.z - 10), t=4.5..6) < 0.05   # and 10 N on it (0.031 N: the stop at 5.5 s)
  series_admittance_impedance:   # for comparison: wiping.yaml's two layers (zeta 3), 10 N on the upper face
    expect:
      - loss_excursion_away < 1e-5            # 0
      - min(contact, t=3.6..6) == 1           # down on the lower face at t = 3.573 s (60 ms) ...
      - max(abs(f_ext.z - 7.748), t=4.5..6) < 0.05   # ... with 7.748 N = (22.2 - 5) mm / (2.22 mm/N)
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
  impedance:                     # for comparison: wiping.yaml's impedance, 2 mm into the upper face
    expect:
      - max(contact, t=3.55..6) == 0          # its reference is 3 mm above the lower face: never again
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
