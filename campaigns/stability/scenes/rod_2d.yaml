# Stability: a basalt rod torn apart at a high strain rate: its two end grips (bodies of
# their own, touching it on the same lattice) move apart at +-50 m/s, so tension waves meet
# in the middle. Grady-Kipp damage must break it without a NaN.
scene: stability-rod
dimensions: 2
physics: {strength: true, damage: grady_kipp}
sph: {kernel: cubic_spline, smoothing: {eta: 1.2}, density: continuity}
time: {end: 2.0e-5, courant: 0.3}
output: {snapshot_every: 1.0e-5, checkpoint_every_wall: 600}
seed: 11
materials:
  - library: basalt
bodies:
  - {name: rod, material: basalt, shape: {type: box, min: [-0.04, -0.005, 0], max: [0.04, 0.005, 0]}, spacing: 1.0e-3}
  - {name: left_grip, material: basalt, shape: {type: box, min: [-0.05, -0.005, 0], max: [-0.04, 0.005, 0]},
     spacing: 1.0e-3, velocity: [-50, 0, 0], flaws: false}
  - {name: right_grip, material: basalt, shape: {type: box, min: [0.04, -0.005, 0], max: [0.05, 0.005, 0]},
     spacing: 1.0e-3, velocity: [50, 0, 0], flaws: false}
