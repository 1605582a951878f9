# Planar Noh problem (Noh 1987): two cold streams (rho 1, v = +-1, gamma 5/3) meet at x = 0.
# Behind the shocks (speed 1/3) rho = 4, p = 4/3 at rest. The streams' outer ends are cold
# (p ~ 0) and stay put; the window leaves out their summation-density deficit.
scene: verify-noh-1d
dimensions: 1
sph: {kernel: cubic_spline, smoothing: {eta: 1.2}, density: summation, viscosity: {alpha: 1.0, beta: 2.0}}
time: {end: 0.6, courant: 0.3}
output: {snapshot_every: 0.2}
materials:
  - {name: gas, eos: {type: ideal_gas, gamma: 1.6666666666666667}}
bodies:
  - {name: left, material: gas, shape: {type: box, min: [-1, 0, 0], max: [0, 0, 0]}, spacing: 0.005,
     velocity: [1, 0, 0], state: {density: 1.0, specific_energy: 1.0e-6}}
  - {name: right, material: gas, shape: {type: box, min: [0, 0, 0], max: [1, 0, 0]}, spacing: 0.005,
     velocity: [-1, 0, 0], state: {density: 1.0, specific_energy: 1.0e-6}}
reference: {type: noh, rho: 1.0, v: 1.0, interface: 0.0, window: {min: -0.3, max: 0.3}}
