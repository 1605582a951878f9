# Stability: stiff and slow (real basalt moduli at 0.1 m/s), the seed's geometry in 2-D.
campaign: stability-stiff-slow
base: scenes/stiff_slow.yaml
matrix:
  impact.target_angle_deg: [0, 60]
run: {jobs: 2, threads_per_job: 1}
report: {stability: true}
