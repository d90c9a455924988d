# a plugin given by path outside every trusted directory: refused before the file is opened
axes: [z]
plugins: [plugins/untrusted_plugin.so]
nodes:
  target: {type: target, position: 0}
  impedance: {type: impedance, reference: target, stiffness: 1}
