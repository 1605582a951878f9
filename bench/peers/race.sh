#!/bin/sh
# The race of issue 17 (README.md here), rows 1 and 2, rerunnable: each scene once per thread
# count, printing wall time, steps, the outcome figure and the passes. Usage:
#   bench/peers/race.sh [BUILD_BIN_DIR] [THREADS...]        (default build/bin, threads 1 2)
# Row 1 needs SWIFT's particle file: bench/peers/make_ic.sh first. Runs go to /tmp/isph-race.
set -e
here=$(cd "$(dirname "$0")" && pwd)
bin=$(cd "${1:-$here/../../build/bin}" && pwd)
[ $# -gt 0 ] && shift
threads=${*:-1 2}
out=/tmp/isph-race
mkdir -p "$out"
export OMP_WAIT_POLICY=PASSIVE ISPH_PICTURES=0 ISPH_MATERIALS="$here/../../campaigns/materials"
for t in $threads; do
  for scene in basalt_spheres sod_3d; do
    [ "$scene" = basalt_spheres ] && [ ! -f "$here/spheres_basalt_v250.hdf5" ] && { echo "skip $scene: run make_ic.sh"; continue; }
    rm -rf "$out/${scene}_$t"
    (cd "$here" && "$bin/sph" run "$scene.yaml" --out "$out/${scene}_$t" --threads "$t" > "$out/${scene}_$t.log" 2>&1)
    /usr/bin/python3 - "$out/${scene}_$t/result.json" "$scene" "$t" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
fig = f"L1(rho) {r['rho_l1']:.4f}" if "rho_l1" in r else f"mean D {r['mean_damage']:.3f}, f(D>0.99) {r['mass_frac_d099']:.3f}"
passes = ", ".join(f"{k} {v['seconds']:.1f}" for k, v in sorted(r["passes"].items(), key=lambda kv: -kv[1]["seconds"]))
print(f"{sys.argv[2]}, {sys.argv[3]} thread(s): {r['wall_s']:.1f} s, {r['steps']} steps, {fig}; "
      f"neighbour searches {r.get('neighbour_searches')}, reuses {r.get('neighbour_reuses')}; passes (s): {passes}")
PY
  done
done
