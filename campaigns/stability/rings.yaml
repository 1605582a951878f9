# Stability: the rubber rings without artificial stress (spurious tensile fracture expected;
# the run must stay finite), next to the same rings with it.
campaign: stability-rings
base: scenes/rings_no_art.yaml
matrix:
  physics.artificial_stress: [false, true]
run: {jobs: 2, threads_per_job: 1}
report: {stability: true}
