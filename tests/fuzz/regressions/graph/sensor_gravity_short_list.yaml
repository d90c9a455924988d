axes: [x, y, z]
sensor:
  gravity: [0.50, .inf]
