# A uniform self-gravitating sphere (G = 1, M = 1 spread over R = 1 at rho = 3/(4 pi)): its
# potential energy against -3 G M^2 / (5 R) = -0.6, one short step after t = 0 (the
# sphere is not in equilibrium without pressure support; only its potential is compared).
scene: verify-uniform-sphere
dimensions: 3
physics: {gravity: barnes_hut}
gravity: {theta: 0.5, G: 1.0}
sph: {kernel: cubic_spline, smoothing: {eta: 1.2}, density: continuity}
time: {end: 1.0e-4, dt_initial: 1.0e-4}
materials:
  - {name: dust, eos: {type: ideal_gas, gamma: 1.6666666666666667}}
bodies:
  - {name: ball, material: dust, shape: {type: sphere, radius: 1.0}, spacing: 0.06, lattice: hcp,
     state: {density: 0.238732414637843, specific_energy: 1.0e-6}}
reference: {type: uniform_sphere, radius: 1.0}
