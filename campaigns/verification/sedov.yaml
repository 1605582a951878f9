# Verification: Sedov-Taylor in 2-D, three resolutions (the core radius is two spacings, its
# energy E = 1 per unit length: u = 1 / (rho pi r_core^2)).
campaign: verify-sedov-2d
base: scenes/sedov_2d.yaml
zip:
  - {bodies.core.spacing: [0.02, 0.01, 0.007], bodies.ambient.spacing: [0.02, 0.01, 0.007],
     bodies.core.shape.radius: [0.0401, 0.0201, 0.0141], bodies.ambient.shape.inner: [0.0401, 0.0201, 0.0141],
     bodies.core.state.specific_energy: [197.953, 787.876, 1601.08]}
run: {jobs: 2, threads_per_job: 1}
report: {verification: true}
