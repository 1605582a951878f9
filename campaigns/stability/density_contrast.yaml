# Stability: a large density contrast, an iron projectile (7,800 kg/m^3) into an ice target
# (917 kg/m^3) at 2 km/s, with continuity and with summation density.
campaign: stability-density-contrast
base: scenes/impact_2d.yaml
matrix:
  sph.density: [continuity, summation]
  bodies.target.material: [ice]
  bodies.projectile.material: [iron]
  impact.velocity: [2000]
  time.end: [3.0e-5]
run: {jobs: 2, threads_per_job: 1}
report: {stability: true}
