#!/usr/bin/python3
"""Figures of a campaign from its summary.csv; called by `campaign report`.

    campaign_figures.py SUMMARY.csv OUTDIR --axes PATH [PATH ...]
                        [--verification verification.csv] [--stability stability.csv]
                        [--damage-convergence damage_convergence.csv]
                        [--qstar qstar.csv --qstar-jobs qstar_jobs.csv] [--no-collision]

Writes into OUTDIR ("varying axes": the axes with more than one value, without zip partners
that follow from an earlier axis; "facets": one labelled panel per combination of the
varying axes after the first two)
  largest_fraction.png     m_largest_frac against the first varying axis, one line per value
                           of the second, marker colour the outcome, facets (not with --no-collision)
  outcome_map.png          the outcome of each job over the first two varying axes, facets
                           (the job's state where no outcome is known yet; not with --no-collision)
  energy_error_vs_wall.png each job's relative energy error against its wall time
  error_vs_runtime.png     (--verification) error_l1 against wall time, log-log, one line
                           per series, labelled with its fitted order
  stability_energy_vs_wall.png (--stability) energy error against wall time, stable runs
                           as dots, stopped ones as crosses
  damage_vs_runtime.png    (--damage-convergence) mean D, mass with D > 0.99, the largest
                           intact core (D < 0.99) and the largest fragment against wall time,
                           one line per swept axis through the default job (a star)
  qstar.png                (--qstar) Q*_D against target radius, with the bracketing jobs,
                           and Benz & Asphaug (1999) basalt at 3 km/s with its factor-1.5 band
  qstar_curves.png         (--qstar-jobs) m_largest / M_t against Q per target radius
and prints one `wrote PATH` line per figure. Exit status 3 when matplotlib is missing
(Debian: apt-get install python3-matplotlib), 2 on bad arguments.
"""
import argparse
import csv
import math
import os
import sys


def number(s):
    try:
        v = float(s)
    except (TypeError, ValueError):
        return None
    return v if math.isfinite(v) else None


def axis_positions(values):
    """x positions for an axis's values: the numbers themselves, or category indices."""
    nums = [number(v) for v in values]
    if all(n is not None for n in nums):
        return nums, None
    cats = []
    for v in values:
        if v not in cats:
            cats.append(v)
    return [cats.index(v) for v in values], cats


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def load_pyplot():
    """matplotlib.pyplot on the Agg backend, or None (having said so) when it is missing."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as e:
        print(f"matplotlib is missing for {sys.executable} ({e})")
        return None
    return plt


def error_vs_runtime(plt, rows):
    """error_l1 against wall time per series of verification.csv (log-log)."""
    fig, ax = plt.subplots(figsize=(6.5, 5.2))
    series = []
    for r in rows:
        if r.get("series") not in series:
            series.append(r.get("series"))
    drawn = 0
    for s in series:
        pts = [(number(r.get("wall_s")), number(r.get("error_l1"))) for r in rows if r.get("series") == s]
        pts = sorted((w, e) for w, e in pts if w is not None and e is not None and w > 0 and e > 0)
        if not pts:
            continue
        order = next((r.get("order") for r in rows if r.get("series") == s and r.get("order")), "")
        label = s if not order else f"{s} (order {float(order):.2f})"
        ax.plot([w for w, _ in pts], [e for _, e in pts], marker="o", label=label)
        drawn += 1
    if drawn:
        ax.set_xscale("log")
        ax.set_yscale("log")
        # Below the axes, so that it covers no point (the top points sat under it).
        ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.16), ncol=2, frameon=False)
    else:
        ax.text(0.5, 0.5, "no finished job with error_l1 yet", ha="center", va="center", transform=ax.transAxes)
    ax.set_xlabel("wall time [s]")
    ax.set_ylabel("error_l1 (against the reference)")
    ax.set_title("error against run time per series", fontsize=11)
    ax.grid(alpha=0.3, which="both")
    fig.tight_layout()
    return fig


def stability_energy(plt, rows):
    """energy error against wall time from stability.csv; stopped runs marked."""
    fig, ax = plt.subplots(figsize=(6.0, 4.3))
    pts = [(number(r.get("wall_s")), number(r.get("energy_error")), r) for r in rows]
    pts = [(w, max(e, 1e-17), r) for w, e, r in pts if w is not None and e is not None and w > 0]
    for stable, marker, colour, name in ((True, "o", "tab:blue", "stable"), (False, "x", "tab:red", "stopped")):
        sel = [(w, e) for w, e, r in pts if (r.get("outcome") == "stable") == stable]
        if sel:
            ax.scatter([w for w, _ in sel], [e for _, e in sel], marker=marker, color=colour, s=35, label=name)
    if pts:
        ws = [w for w, _, _ in pts]
        es = [e for _, e, _ in pts]
        if max(ws) > 10 * min(ws):
            ax.set_xscale("log")
        if max(es) > 10 * min(es):
            ax.set_yscale("log")
        ax.legend(fontsize=8, loc="best")
    else:
        ax.text(0.5, 0.5, "no job with an energy error yet", ha="center", va="center", transform=ax.transAxes)
    ax.set_xlabel("wall time [s]")
    ax.set_ylabel("relative energy error")
    ax.set_title("stability: energy error against wall time", fontsize=11)
    ax.grid(alpha=0.3, which="both")
    fig.tight_layout()
    return fig


# Benz & Asphaug (1999, Icarus 142, 5) table III, basalt: (Q0 erg/g, a, B erg cm^3/g^2, b);
# the same numbers as campaign/qstar.hpp.
BA99_BASALT = {"3 km/s": (3.5e7, -0.38, 0.3, 1.36), "5 km/s": (9.0e7, -0.36, 0.5, 1.36)}


def ba99(radius_m, law, rho=2.7):
    """Q*_D in J/kg (1 erg/g = 1e-4 J/kg) at radius R (m)."""
    q0, a, b_cgs, b = law
    r_cm = radius_m * 100.0
    return 1e-4 * (q0 * r_cm ** a + b_cgs * rho * r_cm ** b)


DAMAGE_PANELS = [("mean_damage", "mean D (brittle mass)"),
                 ("mass_frac_d099", "mass fraction with D > 0.99"),
                 ("cores_d099_largest_frac", "largest intact core (D < 0.99)"),
                 ("m_largest_frac", "largest fragment / total mass")]


def damage_vs_runtime(plt, rows):
    """Each damage figure against wall time, one line per swept axis through the default."""
    fig, axs = plt.subplots(2, 2, figsize=(10.0, 7.5), squeeze=False)
    done = [r for r in rows if r.get("state") == "done" and number(r.get("wall_s"))]
    default = [r for r in done if r.get("default") == "1"]
    series = []
    for r in done:
        s = r.get("series")
        if s not in series and s not in ("default", "several"):
            series.append(s)
    cmap = plt.get_cmap("tab10")
    for ax, (key, label) in zip([a for row in axs for a in row], DAMAGE_PANELS):
        for i, s in enumerate(series):
            members = [r for r in done if r.get("series") == s] + default
            pts = sorted((number(r["wall_s"]), number(r.get(key)), r.get(s, "")) for r in members
                         if number(r.get(key)) is not None)
            if not pts:
                continue
            # Seeds have no order: markers only; other axes: a line in wall-time order.
            ls = "none" if s.split(".")[-1] == "seed" else "-"
            ax.plot([p[0] for p in pts], [p[1] for p in pts], marker="o", ls=ls, color=cmap(i % 10), label=s)
            for w, v, t in pts:
                ax.annotate(t, (w, v), fontsize=6, xytext=(3, 3), textcoords="offset points", color=cmap(i % 10))
        other = [(number(r["wall_s"]), number(r.get(key))) for r in done if r.get("series") == "several"]
        other = [p for p in other if p[1] is not None]
        if other:
            ax.scatter([p[0] for p in other], [p[1] for p in other], color="grey", s=15, label="several axes moved")
        dv = [(number(r["wall_s"]), number(r.get(key))) for r in default if number(r.get(key)) is not None]
        if dv:
            ax.scatter([p[0] for p in dv], [p[1] for p in dv], marker="*", s=220, color="k", zorder=5,
                       label="default settings")
        if not done:
            ax.text(0.5, 0.5, "no finished job yet", ha="center", va="center", transform=ax.transAxes)
        ws = [number(r["wall_s"]) for r in done]
        if ws and max(ws) > 10 * min(ws):
            ax.set_xscale("log")
        ax.set_xlabel("wall time [s]")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3, which="both")
    handles, labels = axs[0][0].get_legend_handles_labels()
    if handles:
        axs[0][0].legend(fontsize=7, loc="best")
    fig.suptitle("damage outcome against run time (one line per swept axis)", fontsize=11)
    fig.tight_layout()
    return fig


def qstar_figure(plt, rows):
    """Q*_D per target radius against Benz & Asphaug (1999)."""
    fig, ax = plt.subplots(figsize=(6.5, 4.8))
    radii = [number(r.get("target_radius")) for r in rows if number(r.get("target_radius"))]
    lo = min(radii + [0.01]) / 3
    hi = max(radii + [10.0]) * 3
    rs = [lo * (hi / lo) ** (i / 199) for i in range(200)]
    q3 = [ba99(r, BA99_BASALT["3 km/s"]) for r in rs]
    ax.fill_between(rs, [q / 1.5 for q in q3], [q * 1.5 for q in q3], color="tab:blue", alpha=0.15,
                    label="factor 1.5")
    ax.plot(rs, q3, color="tab:blue", label="Benz & Asphaug 1999, basalt 3 km/s")
    ax.plot(rs, [ba99(r, BA99_BASALT["5 km/s"]) for r in rs], color="tab:blue", ls="--", lw=0.8,
            label="Benz & Asphaug 1999, basalt 5 km/s")
    first = {"est": True, "up": True, "down": True}
    for r in rows:
        R = number(r.get("target_radius"))
        qs, qb, qa = number(r.get("q_star")), number(r.get("q_below")), number(r.get("q_above"))
        if R is None:
            continue
        if qs is not None:
            err = [[qs - qb if qb else 0], [qa - qs if qa else 0]]
            ax.errorbar([R], [qs], yerr=err, fmt="o", color="k", capsize=3,
                        label="this code (bracketing jobs)" if first["est"] else None)
            first["est"] = False
        elif qb is not None:
            ax.scatter([R], [qb], marker="^", color="tab:red", s=50,
                       label="no crossing: Q* above" if first["up"] else None)
            first["up"] = False
        elif qa is not None:
            ax.scatter([R], [qa], marker="v", color="tab:red", s=50,
                       label="no crossing: Q* below" if first["down"] else None)
            first["down"] = False
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("target radius [m]")
    ax.set_ylabel("Q*_D [J/kg]")
    ax.set_title("catastrophic disruption threshold (M_largest = M_target / 2)", fontsize=10)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7, loc="best")
    fig.tight_layout()
    return fig


def qstar_curves(plt, rows):
    """m_largest / M_t against Q for each target radius; B&A's Q*_D dashed."""
    fig, ax = plt.subplots(figsize=(6.5, 4.6))
    pts = [(number(r.get("target_radius")), number(r.get("q")), number(r.get("frac"))) for r in rows]
    pts = [p for p in pts if None not in p]
    radii = sorted({p[0] for p in pts})
    cmap = plt.get_cmap("viridis")
    for i, R in enumerate(radii):
        c = cmap(i / max(1, len(radii) - 1))
        sel = sorted((q, f) for r, q, f in pts if r == R)
        ax.plot([q for q, _ in sel], [f for _, f in sel], marker="o", color=c, label=f"R = {R:g} m")
        ax.axvline(ba99(R, BA99_BASALT["3 km/s"]), color=c, ls="--", lw=0.8)
    ax.axhline(0.5, color="k", lw=0.8)
    if not pts:
        ax.text(0.5, 0.5, "no finished job yet", ha="center", va="center", transform=ax.transAxes)
    else:
        ax.set_xscale("log")
        ax.legend(fontsize=7, loc="best")
    ax.set_xlabel("Q = m_p v^2 / (2 M_t) [J/kg]")
    ax.set_ylabel("m_largest / M_target")
    ax.set_title("largest fragment against specific energy (dashed: B&A 1999 Q*_D, 3 km/s)", fontsize=9)
    ax.grid(alpha=0.3, which="both")
    fig.tight_layout()
    return fig


def independent_axes(rows, axes):
    """The axes that vary, without those that follow from an earlier one (zip partners)."""
    out = []
    for p in axes:
        vals = {r.get(p, "") for r in rows}
        if len(vals) < 2:
            continue
        before = {tuple(r.get(q, "") for q in out) for r in rows}
        with_p = {tuple(r.get(q, "") for q in out) + (r.get(p, ""),) for r in rows}
        if len(with_p) > len(before):
            out.append(p)
    return out


def short(path):
    return path.split(".")[-1]


def ordered_values(rows, path):
    """An axis's values in numeric order when they are numbers, else in order of appearance."""
    vals = []
    for r in rows:
        if r.get(path, "") not in vals:
            vals.append(r.get(path, ""))
    if all(number(v) is not None for v in vals):
        vals.sort(key=number)
    return vals


def facets(rows, varying):
    """(title, rows) per combination of the axes after the first two: one panel each."""
    further = varying[2:]
    if not further:
        return [("", rows)]
    combos = [()]
    for p in further:
        combos = [c + (v,) for c in combos for v in ordered_values(rows, p)]
    out = []
    for c in combos:
        sel = [r for r in rows if tuple(r.get(p, "") for p in further) == c]
        if sel:
            out.append((", ".join(f"{short(p)} = {v}" for p, v in zip(further, c)), sel))
    return out


def panel_grid(plt, n, w=4.2, h=3.6):
    ncols = min(4, n)
    nrows = (n + ncols - 1) // ncols
    fig, axs = plt.subplots(nrows, ncols, figsize=(w * ncols, h * nrows + 0.6), squeeze=False)
    flat = [ax for row in axs for ax in row]
    for ax in flat[n:]:
        ax.set_visible(False)
    return fig, flat[:n]


def largest_fraction(plt, rows, varying, colour, label_of, labels):
    """m_largest / total against the first varying axis, one line per value of the second,
    one panel per combination of the others; marker colour is the outcome."""
    have = [r for r in rows if number(r.get("m_largest_frac")) is not None]
    panels = facets(have, varying) if have else [("", [])]
    fig, axs = panel_grid(plt, len(panels))
    px = varying[0] if varying else None
    py = varying[1] if len(varying) > 1 else None
    xvals = ordered_values(rows, px) if px else []
    numeric_x = bool(xvals) and all(number(v) is not None for v in xvals)
    styles = ["-", "--", ":", "-."]
    series = ordered_values(rows, py) if py else [None]
    for ax, (title, sel) in zip(axs, panels):
        for k, sv in enumerate(series):
            pts = [r for r in sel if py is None or r.get(py, "") == sv]
            if px is None:
                xs = list(range(len(pts)))
            else:
                xs = [number(r.get(px)) if numeric_x else xvals.index(r.get(px, "")) for r in pts]
            order = sorted(range(len(pts)), key=lambda i: xs[i])
            xs = [xs[i] for i in order]
            ys = [number(pts[i]["m_largest_frac"]) for i in order]
            if not xs:
                continue
            ax.plot(xs, ys, color="0.45", ls=styles[k % len(styles)], lw=1,
                    label=f"{short(py)} = {sv}" if py else None)
            ax.scatter(xs, ys, color=[colour[label_of(pts[i])] for i in order], s=40, zorder=3, edgecolor="k", lw=0.4)
        if px and not numeric_x:
            ax.set_xticks(range(len(xvals)))
            ax.set_xticklabels(xvals, rotation=30, ha="right", fontsize=8)
        ax.set_xlabel(px or "job", fontsize=9)
        ax.set_ylabel("m_largest / total mass")
        ax.set_ylim(0, 1.05)
        ax.grid(alpha=0.3)
        if title:
            ax.set_title(title, fontsize=9)
        if not sel:
            ax.text(0.5, 0.5, "no m_largest_frac in the results yet", ha="center", va="center",
                    transform=ax.transAxes, fontsize=9, color="grey")
    handles = [plt.Line2D([], [], marker="o", ls="", color=colour[l], markeredgecolor="k", label=l) for l in labels]
    if py:
        handles += [plt.Line2D([], [], color="0.45", ls=styles[k % len(styles)], label=f"{short(py)} = {sv}")
                    for k, sv in enumerate(series)]
    if handles:
        fig.legend(handles=handles, fontsize=8, loc="lower center", ncol=min(6, len(handles)), frameon=False)
    fig.suptitle("largest fragment" + (f" (one panel per {', '.join(short(p) for p in varying[2:])})"
                                       if len(varying) > 2 else ""), fontsize=11)
    fig.tight_layout(rect=(0, 0.08, 1, 0.97))
    return fig


def outcome_map(plt, rows, varying, colour, label_of, labels):
    """The outcome over the first two varying axes, one panel per combination of the others."""
    if not varying:
        fig, ax = plt.subplots(figsize=(5.5, 4.5))
        ax.text(0.5, 0.5, "no axis varies", ha="center", va="center", transform=ax.transAxes)
        return fig
    px = varying[0]
    py = varying[1] if len(varying) > 1 else None
    xvals = ordered_values(rows, px)
    yvals = ordered_values(rows, py) if py else [""]
    panels = facets(rows, varying)
    fig, axs = panel_grid(plt, len(panels), 4.0, 3.4)
    for ax, (title, sel) in zip(axs, panels):
        for r in sel:
            x = xvals.index(r.get(px, ""))
            y = yvals.index(r.get(py, "")) if py else 0
            ax.scatter([x], [y], color=colour[label_of(r)], s=260, marker="s", edgecolor="k", lw=0.5)
        ax.set_xticks(range(len(xvals)))
        ax.set_xticklabels(xvals, fontsize=8)
        ax.set_yticks(range(len(yvals)))
        ax.set_yticklabels(yvals, fontsize=8)
        ax.set_xlim(-0.6, len(xvals) - 0.4)
        ax.set_ylim(-0.6, len(yvals) - 0.4)
        ax.set_xlabel(px, fontsize=9)
        ax.set_ylabel(py or "", fontsize=9)
        if title:
            ax.set_title(title, fontsize=9)
        ax.grid(alpha=0.3)
    handles = [plt.Line2D([], [], marker="s", ls="", color=colour[l], markeredgecolor="k", label=l) for l in labels]
    if handles:
        fig.legend(handles=handles, fontsize=8, loc="lower center", ncol=min(6, len(handles)), frameon=False)
    what = "outcome" if any(r.get("outcome") for r in rows) else "state (no outcome yet)"
    if len(varying) > 2:
        what += f", one panel per {', '.join(short(p) for p in varying[2:])}"
    fig.suptitle(what, fontsize=11)
    fig.tight_layout(rect=(0, 0.1, 1, 0.95))
    return fig


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("summary")
    ap.add_argument("outdir")
    ap.add_argument("--axes", nargs="*", default=[])
    ap.add_argument("--verification", default=None)
    ap.add_argument("--stability", default=None)
    ap.add_argument("--damage-convergence", default=None)
    ap.add_argument("--qstar", default=None)
    ap.add_argument("--qstar-jobs", default=None)
    ap.add_argument("--no-collision", action="store_true",
                    help="the grid has no collision: no largest_fraction.png, no outcome_map.png")
    a = ap.parse_args()
    plt = load_pyplot()
    if plt is None:
        return 3

    rows = read_rows(a.summary)
    axes = [x for x in a.axes if rows and x in rows[0]]
    os.makedirs(a.outdir, exist_ok=True)
    written = []

    def save(fig, name):
        path = os.path.join(a.outdir, name)
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(path)

    def label_of(r):
        return r.get("outcome") or r.get("state") or "?"

    labels = sorted({label_of(r) for r in rows})
    cmap = plt.get_cmap("tab10")
    colour = {l: cmap(i % 10) for i, l in enumerate(labels)}

    # 1-2. Collision figures (not for grids without a collision: --no-collision).
    if not a.no_collision:
        varying = independent_axes(rows, axes)
        save(largest_fraction(plt, rows, varying, colour, label_of, labels), "largest_fraction.png")
        save(outcome_map(plt, rows, varying, colour, label_of, labels), "outcome_map.png")

    # 3. Energy error against wall time.
    fig, ax = plt.subplots(figsize=(5.5, 4.2))
    pts = [(number(r.get("wall_s")), number(r.get("energy_error")), r) for r in rows]
    pts = [(w, e, r) for w, e, r in pts if w is not None and e is not None and w > 0]
    for w, e, r in pts:
        ax.scatter([w], [max(e, 1e-17)], color=colour[label_of(r)], s=30)
        ax.annotate(r["job_id"][:6], (w, max(e, 1e-17)), fontsize=7, xytext=(3, 3), textcoords="offset points")
    if pts:
        # Log scales where the values span more than a decade.
        ws = [w for w, _, _ in pts]
        es = [max(e, 1e-17) for _, e, _ in pts]
        if max(ws) > 10 * min(ws):
            ax.set_xscale("log")
        if max(es) > 10 * min(es):
            ax.set_yscale("log")
        else:
            ax.ticklabel_format(axis="y", style="sci", scilimits=(-3, 3))
    else:
        ax.text(0.5, 0.5, "no finished job yet", ha="center", va="center", transform=ax.transAxes)
    ax.set_xlabel("wall time [s]")
    ax.set_ylabel("|E(t_end) - E(0)| / max(|E(0)|, E_kin(0))")
    ax.set_title("energy error per job", fontsize=11)
    ax.grid(alpha=0.3, which="both")
    fig.tight_layout()
    save(fig, "energy_error_vs_wall.png")

    if a.verification:
        fig = error_vs_runtime(plt, read_rows(a.verification))
        save(fig, "error_vs_runtime.png")
    if a.stability:
        fig = stability_energy(plt, read_rows(a.stability))
        save(fig, "stability_energy_vs_wall.png")
    if a.damage_convergence:
        save(damage_vs_runtime(plt, read_rows(a.damage_convergence)), "damage_vs_runtime.png")
    if a.qstar:
        save(qstar_figure(plt, read_rows(a.qstar)), "qstar.png")
    if a.qstar_jobs:
        save(qstar_curves(plt, read_rows(a.qstar_jobs)), "qstar_curves.png")

    for p in written:
        print(f"wrote {p}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
