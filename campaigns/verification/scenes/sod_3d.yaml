# Sod shock tube, 3-D: a periodic 2 x 0.25 x 0.25 tube of equally spaced particles whose
# masses carry the density jump (1/64 spacing: 128 x 16 x 16 = 32,768 particles).
scene: verify-sod-3d
dimensions: 3
sph: {kernel: cubic_spline, smoothing: {eta: 1.2}, density: summation, viscosity: {alpha: 1.0, beta: 2.0}}
time: {end: 0.2, courant: 0.3}
output: {snapshot_every: 0.1, checkpoint_every_wall: 600}
materials:
  - {name: gas, eos: {type: ideal_gas, gamma: 1.4}}
bodies:
  - {name: left, material: gas, shape: {type: box, min: [0, 0, 0], max: [1, 0.25, 0.25]}, spacing: 0.015625,
     state: {density: 1.0, pressure: 1.0}}
  - {name: right, material: gas, shape: {type: box, min: [1, 0, 0], max: [2, 0.25, 0.25]}, spacing: 0.015625,
     state: {density: 0.125, pressure: 0.1}}
domain: {min: [0, 0, 0], max: [2, 0.25, 0.25], periodic: [true, true, true]}
reference: {type: sod, interface: 1.0}
