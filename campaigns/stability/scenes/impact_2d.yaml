# Stability base: a basalt disc projectile into a basalt disc target in 2-D (plane strain),
# Tillotson EOS, strength, von Mises, Grady-Kipp damage. The grids change materials,
# velocity, impact parameter and end time. About 1,400 particles.
scene: stability-impact
dimensions: 2
physics: {strength: true, plasticity: von_mises, damage: grady_kipp}
sph: {kernel: cubic_spline, smoothing: {eta: 1.2}, density: continuity, viscosity: {alpha: 1.0, beta: 2.0}}
time: {end: 2.0e-5, courant: 0.3}
output: {snapshot_every: 1.0e-5, checkpoint_every_wall: 600}
seed: 7
materials:
  - library: basalt
  - {library: iron, yield_stress: 1.0e9}
  - library: ice
bodies:
  - {name: target, material: basalt, shape: {type: sphere, radius: 0.05}, spacing: 2.5e-3, lattice: hcp}
  - {name: projectile, material: basalt, shape: {type: sphere, radius: 0.015}, spacing: 2.5e-3, lattice: hcp,
     flaws: false}
impact: {target: target, projectile: projectile, velocity: 5000, impact_parameter: 0.0, gap: 1.0e-4}
