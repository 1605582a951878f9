# Stability: a grazing path, impact parameter 0.06 m against a sum of radii of 0.065 m, basalt
# at 2 km/s.
campaign: stability-grazing
base: scenes/impact_2d.yaml
matrix:
  impact.impact_parameter: [0.06]
  impact.velocity: [2000]
  time.end: [4.0e-5]
run: {jobs: 1, threads_per_job: 1}
report: {stability: true}
