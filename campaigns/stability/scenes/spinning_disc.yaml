# Stability: a pre-stressed spinning body: a basalt disc compressed 1 % (it starts under
# uniform pressure, with no deviator) spinning at 2,000 rad/s (rim speed 100 m/s against
# c_L = 4.6 km/s). The compression rebounds while the disc turns: the Jaumann rate must keep
# S co-rotating, and tension on the rebound may damage it.
scene: stability-spinning-disc
dimensions: 2
physics: {strength: true, plasticity: von_mises, damage: grady_kipp}
sph: {kernel: cubic_spline, smoothing: {eta: 1.2}, density: continuity}
time: {end: 4.0e-5, courant: 0.3}
output: {snapshot_every: 2.0e-5, checkpoint_every_wall: 600}
seed: 13
materials:
  - library: basalt
bodies:
  - {name: disc, material: basalt, shape: {type: sphere, radius: 0.05}, spacing: 2.5e-3, lattice: hcp,
     angular_velocity: [0, 0, 2000], state: {density: 2727}}
