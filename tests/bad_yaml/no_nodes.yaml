axes: [x, z]
nodes: {}
