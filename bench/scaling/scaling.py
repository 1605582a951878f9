#!/usr/bin/python3
"""Cost of a step of a 3-D impact with strength and damage against N and threads (not a test).

    bench/scaling/scaling.py [--bin build/bin] [--sizes 1e4 1e5 1e6] [--threads 1 2]
                             [--steps 8] [--out /tmp/isph-scaling] [--table bench/scaling/README.md]

The scene (scene.yaml here): a basalt sphere R = 1 m hit by one of R/4 at 1 km/s, Tillotson
with strength, von Mises plasticity, Grady-Kipp damage with Weibull flaws, cubic spline,
adaptive h, predictor-corrector; the spacing sets N. Each run is `sph run` for --steps steps
(time.max_steps) under /usr/bin/time. Reported per run: particles, the wall time per step
(from diagnostics.csv, the first step left out: it includes the first evaluation), particle
updates per second, the share of each pass (result.json passes, of the passes' total),
neighbour searches and reuses, peak resident memory per particle (/usr/bin/time) beside
`sph check`'s estimate and result.json's bytes_per_particle (fields and lists), and the
speed-up of the largest thread count over one thread.
"""
import argparse
import csv
import json
import math
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def scene_text(spacing, steps):
    with open(os.path.join(HERE, "scene.yaml")) as f:
        text = f.read()
    return text.replace("@SPACING@", repr(spacing)).replace("@STEPS@", str(steps))


def spacing_for(n):
    # Target and projectile: (4/3) pi (1 + 1/64) R^3 / dx^3 particles on a cubic lattice.
    return (4.0 / 3.0 * math.pi * (1.0 + 1.0 / 64.0) / n) ** (1.0 / 3.0)


def run(sph, scene, out, threads, env):
    cmd = ["/usr/bin/time", "-f", "maxrss_kb %M", sph, "run", scene, "--out", out, "--threads", str(threads)]
    p = subprocess.run(cmd, env=env, capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"sph run failed ({p.returncode}):\n{p.stdout}\n{p.stderr}")
    rss = int(re.search(r"maxrss_kb (\d+)", p.stderr).group(1)) * 1024
    with open(os.path.join(out, "result.json")) as f:
        res = json.load(f)
    with open(os.path.join(out, "diagnostics.csv")) as f:
        rows = list(csv.DictReader(f))
    walls = [float(r["wall_s"]) for r in rows]
    per_step = (walls[-1] - walls[1]) / (len(walls) - 2)
    return res, rss, per_step


def estimate(sph, scene, env):
    p = subprocess.run([sph, "check", scene], env=env, capture_output=True, text=True)
    m = re.search(r"before the run \(with the integrator's copies\): ([0-9.]+) MB for (\d+) particles", p.stdout)
    return float(m.group(1)) * 1e6 / int(m.group(2)) if m else float("nan")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", default=os.path.join(HERE, "..", "..", "build", "bin"))
    ap.add_argument("--sizes", nargs="+", type=float, default=[1e4, 1e5, 1e6])
    ap.add_argument("--threads", nargs="+", type=int, default=[1, 2])
    ap.add_argument("--steps", type=int, default=8)
    ap.add_argument("--out", default="/tmp/isph-scaling")
    ap.add_argument("--table", help="write the markdown table here as well")
    a = ap.parse_args()
    sph = os.path.abspath(os.path.join(a.bin, "sph"))
    env = dict(os.environ, OMP_WAIT_POLICY="PASSIVE", ISPH_PICTURES="0",
               ISPH_MATERIALS=os.path.abspath(os.path.join(HERE, "..", "..", "campaigns", "materials")))
    os.makedirs(a.out, exist_ok=True)
    lines = ["| N | threads | s per step | updates/s | force | neighbours | damage | other passes | searches / reuses "
             "| peak RSS B/particle | `sph check` B/particle | fields+lists B/particle | speed-up |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for n in a.sizes:
        scene = os.path.join(a.out, f"scene_{int(n)}.yaml")
        with open(scene, "w") as f:
            f.write(scene_text(spacing_for(n), a.steps))
        est = estimate(sph, scene, env)
        base = None
        for t in a.threads:
            out = os.path.join(a.out, f"run_{int(n)}_{t}")
            res, rss, per_step = run(sph, scene, out, t, env)
            npart = res["particles"]
            passes = res["passes"]
            total = sum(p["seconds"] for p in passes.values())
            share = {k: p["seconds"] / total for k, p in passes.items()}
            other = 1.0 - share.get("force", 0) - share.get("neighbours", 0) - share.get("damage", 0)
            base = per_step if base is None else base
            lines.append(
                f"| {npart:,} | {t} | {per_step:.3g} | {npart / per_step:.3g} | {share.get('force', 0):.0%} "
                f"| {share.get('neighbours', 0):.0%} | {share.get('damage', 0):.0%} | {other:.0%} "
                f"| {res.get('neighbour_searches', '-')} / {res.get('neighbour_reuses', '-')} | {rss / npart:.0f} "
                f"| {est:.0f} | {res['bytes_per_particle']:.0f} | {base / per_step:.2f} |")
            print(lines[-1], flush=True)
    table = "\n".join(lines) + "\n"
    print(table)
    if a.table:
        with open(a.table) as f:
            text = f.read()
        start, end = "<!-- scaling table -->", "<!-- end scaling table -->"
        i, j = text.index(start) + len(start), text.index(end)
        with open(a.table, "w") as f:
            f.write(text[:i] + "\n" + table + text[j:])


if __name__ == "__main__":
    main()
