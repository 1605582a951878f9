# Race 2 of issue 17 (README.md here): the 3-D Sod tube the peers' figures were measured on,
# a periodic 2 x 0.25 x 0.25 box of 32,768 equally spaced particles (128 x 16 x 16, spacing
# 1/64), left state rho 1, p 1, right rho 0.125, p 0.1, gamma 1.4, t = 0.2; L1(rho) against the
# exact solution in result.json (rho_l1). Ours at eta 1.5 (cubic spline, 119 neighbours:
# the resolution study of campaigns/verification/README.md) with the leapfrog.
#   build/bin/sph run bench/peers/sod_3d.yaml --out /tmp/sod3d --threads 1
scene: race-sod-3d
dimensions: 3
sph: {kernel: cubic_spline, smoothing: {eta: 1.5}, density: summation, viscosity: {alpha: 1.0, beta: 2.0}}
time: {end: 0.2, courant: 0.3, integrator: leapfrog}
output: {snapshot_every: 0.1, checkpoint_every_wall: 600, pictures: false}
materials:
  - {name: gas, eos: {type: ideal_gas, gamma: 1.4}}
bodies:
  - {name: left, material: gas, shape: {type: box, min: [0, 0, 0], max: [1, 0.25, 0.25]}, spacing: 0.015625,
     state: {density: 1.0, pressure: 1.0}}
  - {name: right, material: gas, shape: {type: box, min: [1, 0, 0], max: [2, 0.25, 0.25]}, spacing: 0.015625,
     state: {density: 0.125, pressure: 0.1}}
domain: {min: [0, 0, 0], max: [2, 0.25, 0.25], periodic: [true, true, true]}
reference: {type: sod, interface: 1.0}
