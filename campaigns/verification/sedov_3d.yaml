# Verification: Sedov-Taylor in 3-D, three resolutions (core radius two spacings, E = 1:
# u = 1 / (rho 4/3 pi r_core^3)).
campaign: verify-sedov-3d
base: scenes/sedov_3d.yaml
zip:
  - {bodies.core.spacing: [0.04, 0.03, 0.025], bodies.ambient.spacing: [0.04, 0.03, 0.025],
     bodies.core.shape.radius: [0.0801, 0.0601, 0.0501], bodies.ambient.shape.inner: [0.0801, 0.0601, 0.0501],
     bodies.core.state.specific_energy: [464.530, 1099.73, 1898.45]}
run: {jobs: 1, threads_per_job: 2}
report: {verification: true}
