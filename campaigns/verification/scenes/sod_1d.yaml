# Sod shock tube, 1-D (the verification base; the grid sweeps the spacing, kernel and
# integrator). Periodic tube [0, 2]: high state in [0, 1), low state in [1, 2); equal-mass
# particles (the spacing 8 times larger on the right). Exact: Toro ch. 4.
scene: verify-sod-1d
dimensions: 1
sph: {kernel: cubic_spline, smoothing: {eta: 1.2}, density: summation, viscosity: {alpha: 1.0, beta: 2.0}}
time: {end: 0.2, courant: 0.3, integrator: predictor_corrector, tolerance: 1.0e-3}
output: {snapshot_every: 0.1}
materials:
  - {name: gas, eos: {type: ideal_gas, gamma: 1.4}}
bodies:
  - {name: left, material: gas, shape: {type: box, min: [0, 0, 0], max: [1, 0, 0]}, spacing: 0.0025,
     state: {density: 1.0, pressure: 1.0}}
  - {name: right, material: gas, shape: {type: box, min: [1, 0, 0], max: [2, 0, 0]}, spacing: 0.02,
     state: {density: 0.125, pressure: 0.1}}
domain: {min: [0, 0, 0], max: [2, 0, 0], periodic: [true, false, false]}
reference: {type: sod, interface: 1.0}
