# The water campaign at the issue's resolution, 2 x 10^4 particles in the target: planetesimals
# of Ceres' mass (R_t = 500 km, 9.2e20 kg with its 30 % ice mantle), the bodies of water.yaml
# scaled by 5 at the same particle counts as the 100 km bodies at 6.5 km: 21 523 in the
# target, 2 149 and 10 743 in the projectiles of mass ratio 0.1 and 0.5. At a fixed particle
# count a larger body is cheaper: the collision's duration in seconds, ~3 (R_t + R_p) / v_esc,
# does not depend on the size (v_esc grows with R), while the sound-speed step h / c grows
# with it. Both materials hold no tension (`eos.tension: false`: strengthless fluids, see
# README.md here, "Tension"), Morris & Monaghan's viscosity, gravity once per 8 SPH steps,
# the scenes' Courant number 0.3. 30 % water mantles, 2 mass ratios x 4 speeds x 4 angles =
# 32 jobs. Bodies first:
#   for b in target_w30 proj01_w30 proj05_w30; do ONLY=$b campaigns/water/relax.sh 32500 1 500; done
campaign: water-r500km-s32500
base: scenes/impact.yaml
matrix:
  bodies.target.shape.path: [../../../results/water-bodies/target_w30_r500km_s32500/snapshots/snap_0000.h5]
  bodies.projectile.shape.path: [../../../results/water-bodies/proj01_w30_r500km_s32500/snapshots/snap_0000.h5,
                                 ../../../results/water-bodies/proj05_w30_r500km_s32500/snapshots/snap_0000.h5]
  impact.velocity_vesc: [1.0, 1.5, 2.0, 3.0]
  impact.angle_deg: [0.0, 30.0, 45.0, 60.0]
  impact.gap: [3.25e4]
  sph.viscosity.switch: [morris_monaghan]
  gravity.every: [8]
  materials.basalt.eos.tension: [false]
  materials.ice.eos.tension: [false]
# All 32 jobs ran (2026-12-25): the first 14 with the code before 643feb5, the rest after it
# (result.json code_version; at 3 081 particles the two agree to 0.0016 in water retained).
# A job costs 10-30 minutes on one thread with two jobs on the 2 cores (572-1 878 s of wall
# time a job in result.json, the later ones beside other work).
run: {jobs: 2, threads_per_job: 1}
report: {water: true}
