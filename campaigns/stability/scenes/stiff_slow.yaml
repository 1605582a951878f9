# Stability: the seed's geometry in 2-D (an elliptic target, semi-axes 0.1 and 0.05 m, and a
# 0.015 m projectile) with real basalt moduli (Murnaghan basalt, K = 26.7 GPa, mu = 22.7 GPa:
# c_L = 4.6 km/s) at 0.1 m/s: ~10^5 sound steps per unit of approach. The projectile starts
# 10 um from contact; 50 us cover the contact's first acoustic transit (about 7 crossings of
# the projectile). Strength and von Mises; no damage (nothing at 0.1 m/s breaks basalt).
scene: stability-stiff-slow
dimensions: 2
physics: {strength: true, plasticity: von_mises}
sph: {kernel: cubic_spline, smoothing: {eta: 1.2}, density: continuity}
time: {end: 5.0e-5, courant: 0.3}
output: {snapshot_every: 2.5e-5, checkpoint_every_wall: 600}
materials:
  - library: basalt_murnaghan
bodies:
  - {name: target, material: basalt_murnaghan, shape: {type: spheroid, semi_axes: [0.1, 0.05, 0.05]}, spacing: 2.5e-3,
     lattice: hcp}
  - {name: projectile, material: basalt_murnaghan, shape: {type: sphere, radius: 0.015}, spacing: 2.5e-3,
     lattice: hcp}
impact: {target: target, projectile: projectile, velocity: 0.1, impact_parameter: 0.0, gap: 1.0e-5}
