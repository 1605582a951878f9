# Verification: Toro's test 1 (a moving left state), three resolutions.
campaign: verify-riemann-1d
base: scenes/riemann_1d.yaml
zip:
  - {bodies.left.spacing: [0.005, 0.0025, 0.00125], bodies.right.spacing: [0.04, 0.02, 0.01]}
run: {jobs: 2, threads_per_job: 1}
report: {verification: true}
