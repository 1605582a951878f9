# Two discs of a stiff fluid (Murnaghan EOS, hydro only) colliding in 2-D: the demo
# campaign's base scene (campaigns/demo.yaml varies the impact velocity and parameter).
# About 1,400 particles and 1,000 steps: a few seconds on one core.
scene: demo-discs
dimensions: 2
sph:
  kernel: cubic_spline
  smoothing: {eta: 1.2, adaptive: true}
  density: continuity
  viscosity: {alpha: 1.0, beta: 2.0}
time:
  end: 5.0e-3
  courant: 0.3
output:
  snapshot_every: 1.0e-3
materials:
  - name: soft
    eos: {type: murnaghan, rho0: 1000, K: 1.0e7, n: 4.0}
bodies:
  - name: target
    material: soft
    shape: {type: sphere, radius: 0.05}
    spacing: 2.5e-3
    state: {density: 1000}
  - name: projectile
    material: soft
    shape: {type: sphere, radius: 0.02}
    spacing: 2.5e-3
    state: {density: 1000}
impact:
  target: target
  projectile: projectile
  velocity: 20
  impact_parameter: 0.02
  gap: 1.0e-3
