# The demo campaign (scripts/demo.sh, the README's first command): two discs of a stiff
# fluid colliding in 2-D (campaigns/scenes/demo_discs.yaml), at two impact velocities and
# three impact parameters: 6 jobs of ~1,500 particles, about a minute on 2 cores.
#   build/bin/campaign run campaigns/demo.yaml      # results in results/demo/
#   build/bin/campaign status campaigns/demo.yaml
campaign: demo
base: scenes/demo_discs.yaml
matrix:
  impact.velocity: [10, 30]
  impact.impact_parameter: [0.0, 0.03, 0.06]
run: {jobs: 2, threads_per_job: 1, max_wall_per_job: 600, retries: 1}
