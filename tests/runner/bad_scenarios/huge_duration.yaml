# 10^12 control steps: refused up front instead of std::bad_alloc
duration: 1.0e9
robot:
  type: planar_2link
  initial_tool_position: [0.5, -0.45]
controller: ../../../graphs/mvdfc.yaml
