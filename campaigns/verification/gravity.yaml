# Verification: the two-body orbit over three time-step factors (the force criterion sets
# the step), and the uniform sphere's potential energy over three resolutions, separately:
#   campaign run campaigns/verification/gravity.yaml         (orbit)
#   campaign run campaigns/verification/uniform_sphere.yaml  (sphere)
campaign: verify-orbit
base: scenes/orbit.yaml
matrix:
  time.force_factor: [0.1, 0.05, 0.025]
run: {jobs: 2, threads_per_job: 1}
report: {verification: true}
