# Series admittance-impedance control whose admittance ignores contact forces up to 2 N: the
# example plugin's `deadband_external_force` in place of the built-in `delayed_external_force`.
#
# Build the plugin first (scripts/build.sh does, or examples/plugins/CMakeLists.txt on its own),
# then:  MVDC_PLUGIN_PATH=build/examples/plugins build/tools/cli/mvdc graph examples/plugins/deadband_admittance.yaml
axes: [x, z]
control_period: 0.001

# by name: deadband_external_force.so in MVDC_PLUGIN_PATH or the installed plugin directory
plugins: [deadband_external_force]

nodes:
  target:
    type: target
    position: [0.5, -0.505]

  admittance:
    type: virtual_dynamics
    reference: target
    mass: 1
    stiffness: 500
    damping_ratio: 3
    virtual_forces:
      - type: deadband_external_force
        width: 2               # N: |F_ext| up to 2 N moves nothing
        time_constant: 0       # s: e.g. 0.005 to low-pass the sensor first

  impedance:
    type: impedance
    reference: admittance
    stiffness: 5000
    damping_ratio: 1
