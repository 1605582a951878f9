# Verification: planar Noh, three resolutions.
campaign: verify-noh-1d
base: scenes/noh_1d.yaml
zip:
  - {bodies.left.spacing: [0.01, 0.005, 0.0025], bodies.right.spacing: [0.01, 0.005, 0.0025]}
run: {jobs: 2, threads_per_job: 1}
report: {verification: true}
