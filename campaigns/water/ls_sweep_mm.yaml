# The head-on Leinhardt & Stewart sweep of ls_sweep.yaml (same bodies, same six speeds,
# v / v_esc = 1.25 ... 4.5, Q_R / Q'*_RD = 0.22 ... 2.8) with the default viscosity (alpha 1,
# beta 2 the ceiling) under Morris & Monaghan's switch (sph.viscosity.switch: morris_monaghan,
# alpha decaying to alpha_min 0.1 where nothing is compressed). README.md here.
campaign: ls-sweep-mm
base: scenes/impact.yaml
matrix:
  bodies.target.shape.path: [../../../results/water-bodies/rock_target_s20000/snapshots/snap_0000.h5]
  bodies.projectile.shape.path: [../../../results/water-bodies/rock_proj05_s20000/snapshots/snap_0000.h5]
  impact.velocity_vesc: [1.25, 1.8, 2.5, 3.1, 3.6, 4.5]
  sph.viscosity.switch: [morris_monaghan]
run: {jobs: 2, threads_per_job: 1}
report: {water: true}
