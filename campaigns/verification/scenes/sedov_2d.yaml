# Sedov-Taylor blast in 2-D (cylindrical, E = 1 per unit length, rho 1, gamma 1.4): the energy
# sits in the core disc of radius 2 spacings; the ambient disc (a shell around it on the same
# lattice) is cold. R(t) = 1.00402 (E t^2/rho)^(1/4): 0.30 at t = 0.09.
scene: verify-sedov-2d
dimensions: 2
sph: {kernel: cubic_spline, smoothing: {eta: 1.2}, density: summation, viscosity: {alpha: 1.0, beta: 2.0}}
time: {end: 0.09, courant: 0.3}
output: {snapshot_every: 0.03}
materials:
  - {name: gas, eos: {type: ideal_gas, gamma: 1.4}}
bodies:
  - {name: core, material: gas, shape: {type: sphere, radius: 0.0201}, spacing: 0.01,
     state: {density: 1.0, specific_energy: 787.876}}
  - {name: ambient, material: gas, shape: {type: shell, inner: 0.0201, outer: 0.5}, spacing: 0.01,
     state: {density: 1.0, specific_energy: 1.0e-6}}
reference: {type: sedov, rho: 1.0, energy: 1.0, gamma: 1.4}
