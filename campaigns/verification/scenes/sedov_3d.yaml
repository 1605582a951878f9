# Sedov-Taylor blast in 3-D (E = 1, rho 1, gamma 1.4): the energy sits in the core sphere of
# radius 2 spacings. R(t) = 1.03278 (E t^2/rho)^(1/5): 0.30 at t = 0.046.
scene: verify-sedov-3d
dimensions: 3
sph: {kernel: cubic_spline, smoothing: {eta: 1.2}, density: summation, viscosity: {alpha: 1.0, beta: 2.0}}
time: {end: 0.046, courant: 0.3}
output: {snapshot_every: 0.023, checkpoint_every_wall: 600}
materials:
  - {name: gas, eos: {type: ideal_gas, gamma: 1.4}}
bodies:
  - {name: core, material: gas, shape: {type: sphere, radius: 0.0601}, spacing: 0.03,
     state: {density: 1.0, specific_energy: 1099.73}}
  - {name: ambient, material: gas, shape: {type: shell, inner: 0.0601, outer: 0.45}, spacing: 0.03,
     state: {density: 1.0, specific_energy: 1.0e-6}}
reference: {type: sedov, rho: 1.0, energy: 1.0, gamma: 1.4}
