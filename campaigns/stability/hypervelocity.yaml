# Stability: hypervelocity, basalt and iron (Tillotson) at 5 and 10 km/s, into expanded and
# vapour states (u beyond u_cv), with damage.
campaign: stability-hypervelocity
base: scenes/impact_2d.yaml
matrix:
  impact.velocity: [5000, 10000]
zip:
  - {bodies.target.material: [basalt, iron], bodies.projectile.material: [basalt, iron]}
run: {jobs: 2, threads_per_job: 1}
report: {stability: true}
