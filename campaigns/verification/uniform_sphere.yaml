# Verification: the potential energy of a uniform sphere (Barnes-Hut, theta 0.5) at three
# resolutions (about 8k, 27k and 64k particles).
campaign: verify-uniform-sphere
base: scenes/uniform_sphere.yaml
matrix:
  bodies.ball.spacing: [0.09, 0.06, 0.045]
run: {jobs: 1, threads_per_job: 2}
report: {verification: true}
