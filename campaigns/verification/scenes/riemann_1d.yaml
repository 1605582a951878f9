# A Riemann problem with other states: Toro's test 1 (ch. 4.3.3), a left state moving at
# 0.75 into the low state: (rho, p, v) = (1, 1, 0.75) | (0.125, 0.1, 0), t = 0.2. An open
# tube [-1, 1] (no mirror image: the states are not symmetric); the free ends expand into
# vacuum, so the norms are taken over the window [-0.6, 0.6], which their waves do not reach.
scene: verify-riemann-1d
dimensions: 1
sph: {kernel: cubic_spline, smoothing: {eta: 1.2}, density: summation, viscosity: {alpha: 1.0, beta: 2.0}}
time: {end: 0.2, courant: 0.3}
output: {snapshot_every: 0.1}
materials:
  - {name: gas, eos: {type: ideal_gas, gamma: 1.4}}
bodies:
  - {name: left, material: gas, shape: {type: box, min: [-1, 0, 0], max: [0, 0, 0]}, spacing: 0.0025,
     velocity: [0.75, 0, 0], state: {density: 1.0, pressure: 1.0}}
  - {name: right, material: gas, shape: {type: box, min: [0, 0, 0], max: [1, 0, 0]}, spacing: 0.02,
     state: {density: 0.125, pressure: 0.1}}
reference:
  type: riemann
  left: {rho: 1.0, p: 1.0, v: 0.75}
  right: {rho: 0.125, p: 0.1, v: 0.0}
  gamma: 1.4
  interface: 0.0
  window: {min: -0.6, max: 0.6}
