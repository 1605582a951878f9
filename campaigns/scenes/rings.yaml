# Colliding rubber rings (Monaghan 2000; Gray, Monaghan & Swift 2001, sec. 4.3), in
# dimensionless units: rings of radii 3 to 4, centres at x = -/+5, velocities +/-0.059 c0
# (c0 = sqrt(K/rho0) = 1), rho0 = 1, K = 1, mu = 0.22, spacing 0.075 (about 7800 particles),
# artificial stress eps = 0.3, n = 4. With it the rings collide, rebound and separate whole;
# set physics.artificial_stress: false to see the tensile instability. Tens of CPU minutes;
# tests/solver/test_rings.cpp runs a coarse version (spacing 0.25).
scene: rings
dimensions: 2
physics:
  strength: true
  artificial_stress: true
sph:
  kernel: cubic_spline
  smoothing: {eta: 1.2, adaptive: false}
  density: continuity
  viscosity: {alpha: 1.0, beta: 2.0}
  artificial_stress: {eps: 0.3, n: 4}
time:
  end: 200
  courant: 0.3
output:
  snapshot_every: 5
materials:
  - name: rubber
    eos: {type: murnaghan, rho0: 1.0, K: 1.0, n: 1}
    shear_modulus: 0.22
bodies:
  - name: left
    material: rubber
    shape: {type: shell, inner: 3.0, outer: 4.0}
    spacing: 0.075
    position: [-5, 0, 0]
    velocity: [0.059, 0, 0]
    state: {density: 1.0}
  - name: right
    material: rubber
    shape: {type: shell, inner: 3.0, outer: 4.0}
    spacing: 0.075
    position: [5, 0, 0]
    velocity: [-0.059, 0, 0]
    state: {density: 1.0}
