# Two-body orbit (G = 1): two single-particle bodies of mass 0.5 each (rho 1e6 in a sphere of
# radius 0.0049237: m = rho 4/3 pi r^3, so h = 1.2 (m/rho)^(1/3) = 0.0095), relative orbit of eccentricity 0.5 from apocentre at
# separation 1, over 3 periods (T = 2 pi (2/3)^1.5 = 3.4202). Kernel softening h << pericentre
# (1/3). The error is the relative position against the exact Kepler orbit.
scene: verify-orbit
dimensions: 3
physics: {gravity: direct}
gravity: {G: 1.0}
sph: {kernel: cubic_spline, smoothing: {eta: 1.2, adaptive: false}, density: continuity}
time: {end: 10.2606, courant: 0.3, force_factor: 0.05}
output: {snapshot_every: 3.4202}
materials:
  - {name: dust, eos: {type: ideal_gas, gamma: 1.4}}
bodies:
  - {name: a, material: dust, shape: {type: sphere, radius: 0.0049237}, particles: 1, position: [-0.5, 0, 0],
     velocity: [0, -0.35355339, 0], state: {density: 1.0e6, specific_energy: 1.0e-12}}
  - {name: b, material: dust, shape: {type: sphere, radius: 0.0049237}, particles: 1, position: [0.5, 0, 0],
     velocity: [0, 0.35355339, 0], state: {density: 1.0e6, specific_energy: 1.0e-12}}
reference: {type: kepler}
