# The seed's impact matrix (SPEC §2 notes, §3): a sphere into a spheroidal target at 0.1 m/s.
# 2 projectile radii x 2 impact parameters x 4 target angles x 1 velocity, each with two
# kernel/smoothing pairs (the zip group): 32 jobs. No combination misses: the impact
# placement (sph check, campaign expand) finds a contact for every one, the 0.05 m
# projectile at impact parameter 0.05 m included, so nothing is excluded. A path that
# missed would be rejected by `campaign expand campaigns/seed_matrix.yaml`, naming the job;
# an `exclude:` entry such as {impact.impact_parameter: 0.05, impact.target_angle_deg: 90}
# would then skip it.
campaign: seed-matrix
base: scenes/seed_impact.yaml
matrix:
  bodies.projectile.shape.radius: [0.015, 0.05]
  impact.impact_parameter: [0.0, 0.05]
  impact.target_angle_deg: [0, 30, 60, 90]
  impact.velocity: [0.1]
zip:
  - {sph.kernel: [cubic_spline, wendland_c4], sph.smoothing.eta: [1.2, 1.6]}
run: {jobs: 2, threads_per_job: 1, max_wall_per_job: 86400, retries: 1}
analysis:
  fragments: {linking: 1.5, min_particles: 1, damage_below: 1.0, gravity_bound: auto}
