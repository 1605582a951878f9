# bench/scaling/scaling.py's scene: a basalt sphere R = 1 m hit head-on by one of R/4 at
# 1 km/s, strength, von Mises plasticity and Grady-Kipp damage; the script sets the spacing
# (@SPACING@) for the N it wants and the number of steps (@STEPS@).
scene: bench-scaling
dimensions: 3
physics: {strength: true, plasticity: von_mises, damage: grady_kipp, gravity: none}
sph: {kernel: cubic_spline, smoothing: {eta: 1.2, adaptive: true}, density: continuity}
time: {end: 1.0e-3, max_steps: @STEPS@, integrator: predictor_corrector, courant: 0.3}
output: {snapshot_every: 1.0, checkpoint_every_wall: 100000, pictures: false}
seed: 1
materials:
  - {library: basalt}
bodies:
  - {name: target, material: basalt, shape: {type: sphere, radius: 1.0}, spacing: @SPACING@, lattice: cubic, flaws: true}
  - {name: projectile, material: basalt, shape: {type: sphere, radius: 0.25}, spacing: @SPACING@, lattice: cubic,
     flaws: true, position: [-1.35, 0, 0], velocity: [1000, 0, 0]}
