# Stability: a pre-stressed (1 % compressed) basalt disc spinning at 2,000 rad/s.
campaign: stability-spinning
base: scenes/spinning_disc.yaml
matrix:
  bodies.disc.angular_velocity: [[0, 0, 2000]]
run: {jobs: 1, threads_per_job: 1}
report: {stability: true}
