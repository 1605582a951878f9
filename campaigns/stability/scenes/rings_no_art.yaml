# Stability: the colliding rubber rings (Monaghan 2000; Gray et al. 2001) without the
# artificial-stress correction, at a coarse spacing: spurious tensile clumping and fracture
# are expected; the run must stay finite and conservative.
scene: stability-rings-no-art
dimensions: 2
physics: {strength: true, artificial_stress: false}
sph: {kernel: cubic_spline, smoothing: {eta: 1.2, adaptive: false}, density: continuity}
time: {end: 150.0, courant: 0.3}
output: {snapshot_every: 50.0, checkpoint_every_wall: 600}
materials:
  - {name: rubber, eos: {type: murnaghan, rho0: 1.0, K: 1.0, n: 1}, shear_modulus: 0.22}
bodies:
  - {name: left, material: rubber, shape: {type: shell, inner: 3.0, outer: 4.0}, spacing: 0.25,
     position: [-5, 0, 0], velocity: [0.059, 0, 0], state: {density: 1.0}}
  - {name: right, material: rubber, shape: {type: shell, inner: 3.0, outer: 4.0}, spacing: 0.25,
     position: [5, 0, 0], velocity: [-0.059, 0, 0], state: {density: 1.0}}
