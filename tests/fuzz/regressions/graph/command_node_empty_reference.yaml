axes: [x]
nodes:
  i: {type: impedance, reference: '', stiffness: 1}
