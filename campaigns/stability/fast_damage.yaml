# Stability: fast damage, a basalt rod torn apart at +-50 m/s grips (strain rate ~1e3 /s).
campaign: stability-fast-damage
base: scenes/rod_2d.yaml
matrix:
  physics.damage_growth: [cube_root, linear]
run: {jobs: 2, threads_per_job: 1}
report: {stability: true}
