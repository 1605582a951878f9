# The seed's impact (SPEC §2 notes): a sphere hits a spheroidal target at 0.1 m/s.
# Grid axes: bodies.projectile.shape.radius [0.015, 0.05], impact.impact_parameter
# [0, 0.05], impact.target_angle_deg [0, 30, 60, 90], impact.velocity [0.1].
scene: seed-impact
dimensions: 3
physics:
  strength: true
  plasticity: von_mises
  damage: grady_kipp        # Weibull flaws in the target (flaws: true), none in the projectile
  gravity: none             # 1 kg bodies: escape speed ~4e-5 m/s, nothing to bind
sph:
  kernel: cubic_spline
  smoothing: {eta: 1.2, adaptive: true}
  density: continuity
  viscosity: {alpha: 1.0, beta: 2.0}
time:
  end: 0.05
  integrator: predictor_corrector
  courant: 0.3
output:
  snapshot_every: 0.005
seed: 20240607
materials:
  - library: seed_target
  - library: seed_projectile
bodies:
  - name: target
    material: seed_target
    shape: {type: spheroid, semi_axes: [0.1, 0.05, 0.05]}   # a = 0.1 m along x (symmetry axis), b = 0.05 m
    spacing: 5.0e-3
    lattice: hcp
    flaws: true
  - name: projectile
    material: seed_projectile
    shape: {type: sphere, radius: 0.015}
    spacing: 5.0e-3
    lattice: hcp
    flaws: false
impact:
  target: target
  projectile: projectile
  velocity: 0.1
  impact_parameter: 0.0
  target_angle_deg: 0
  gap: 1.0e-3
analysis:
  fragments: {linking: 1.5, min_particles: 1, damage_below: 1.0, gravity_bound: auto}
