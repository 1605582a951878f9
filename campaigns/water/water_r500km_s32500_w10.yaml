# water_r500km_s32500.yaml with 10 % water: the same Ceres-mass bodies (R_t = 500 km) and
# lattice (32.5 km spacing: 21 523 particles in the target, 2 149 and 10 743 in the projectiles),
# basalt cores under ice mantles of 10 % of the mass (the mantle's outer_fraction 0.0899 of
# the radius, relax.sh). Against water_r500km_s32500.yaml it changes the water content alone.
# 2 mass ratios x 4 speeds x 4 angles = 32 jobs. Bodies first:
#   for b in target_w10 proj01_w10 proj05_w10; do ONLY=$b campaigns/water/relax.sh 32500 1 500; done
campaign: water-r500km-s32500-w10
base: scenes/impact.yaml
matrix:
  bodies.target.shape.path: [../../../results/water-bodies/target_w10_r500km_s32500/snapshots/snap_0000.h5]
  bodies.projectile.shape.path: [../../../results/water-bodies/proj01_w10_r500km_s32500/snapshots/snap_0000.h5,
                                 ../../../results/water-bodies/proj05_w10_r500km_s32500/snapshots/snap_0000.h5]
  impact.velocity_vesc: [1.0, 1.5, 2.0, 3.0]
  impact.angle_deg: [0.0, 30.0, 45.0, 60.0]
  impact.gap: [3.25e4]
  sph.viscosity.switch: [morris_monaghan]
  gravity.every: [8]
  materials.basalt.eos.tension: [false]
  materials.ice.eos.tension: [false]
run: {jobs: 2, threads_per_job: 1}
report: {water: true}
