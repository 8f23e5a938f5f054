#!/usr/bin/python3
"""Tables, figures and text of the robustness study (scripts/robustness-study.sh).

Reads the wmr_batch summaries in --data, writes the PNGs to --figures, the
report to --doc, and --readme with its block between <!-- robustness:begin -->
and <!-- robustness:end --> rewritten to --readme-out. Nothing is typed by hand:
every number of the text comes from the runs; the text itself is in
templates/robustness*.md and templates/readme-robustness.md (filled by docgen.render).

Statistics: a percentile is numpy's (linear interpolation); a fraction's 95%
interval is Wilson's score interval; the steady error and the peak torque are
taken over the runs that did not diverge, the settling time over the ok ones.
"""
import argparse
import csv
import glob
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.lines  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from docgen import g3, mm, num, provenance_lines, read_kv, render, render_block  # noqa: E402,F401
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

BEGIN, END = "<!-- robustness:begin -->", "<!-- robustness:end -->"
STATUSES = ("ok", "lost", "diverged", "tipped", "infeasible", "too-short")
STATUS_COLORS = {"ok": "tab:green", "lost": "tab:orange", "diverged": "tab:red", "tipped": "tab:pink",
                 "infeasible": "tab:gray", "too-short": "tab:olive"}
TRAJS = ("line", "circle", "figure8")
CURVE_CTRL = ("asmc", "fl-i", "backstepping", "smc")
NAMES = {
    "asmc": "asmc (paper's law + any-start supervisor)",
    "asmc-paper": "asmc-paper (the paper's law alone)",
    "asmc-linear": "asmc-linear (asmc without the wavelet layer)",
    "fl": "fl (feedback linearisation)",
    "fl-i": "fl-i (fl + integral action)",
    "backstepping": "backstepping (Kanayama, PI wheel loop)",
    "smc": "smc (boundary-layer sliding mode)",
    "pure-pursuit": "pure-pursuit (Coulter, PI wheel loop)",
}
COLORS = {"asmc": "tab:blue", "asmc-improved": "tab:cyan", "fl-i": "tab:red", "backstepping": "tab:purple",
          "smc": "tab:brown"}
GOAL_LOST = 0.01   # at most 1% lost over the any-start set
GOAL_NOISE_MM = 5  # 1 mm / 1 mrad raises the steady error by at most 5 mm
DPI = 110

plt.rcParams.update({"font.size": 10, "axes.titlesize": 10.5, "legend.fontsize": 8.5, "axes.grid": True,
                     "grid.alpha": 0.3, "figure.dpi": DPI})


def die(msg):
    sys.stderr.write("robustness.py: error: %s\n" % msg)
    sys.exit(1)


# ---------------------------------------------------------------- reading --
def read_rows(path):
    if not os.path.exists(path):
        die("missing batch summary %s" % path)
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        die("%s has no rows" % path)
    for r in rows:
        if r["status"] not in STATUSES:
            die("%s: row %s has status '%s'" % (path, r["index"], r["status"]))
        for k in ("steady_error", "settle_time", "max_torque", "diverged_at", "pose_noise1", "delay"):
            r[k + "#"] = num(r[k])
    return rows


def read_commands(path):
    cmds = []
    with open(path) as f:
        for line in f:
            name, cmd = line.rstrip("\n").split("\t", 1)
            cmds.append((name, cmd.strip()))
    return cmds


# ------------------------------------------------------------- statistics --
def finite(values):
    return [v for v in values if v == v]


def pct(values, q):
    v = finite(values)
    return float(np.percentile(v, q)) if v else float("nan")


def wilson(k, n, z=1.959964):
    """Wilson's 95% score interval of a binomial fraction k/n."""
    if n == 0:
        return float("nan"), float("nan")
    p = k / n
    d = 1 + z * z / n
    c = (p + z * z / (2 * n)) / d
    h = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d
    return max(0.0, c - h), min(1.0, c + h)


def stats(rows):
    n = len(rows)
    s = {"n": n}
    for st in STATUSES:
        s[st] = sum(1 for r in rows if r["status"] == st)
    alive = [r for r in rows if r["status"] != "diverged"]
    ok = [r for r in rows if r["status"] == "ok"]
    steady = [r["steady_error#"] for r in alive]
    settle = [r["settle_time#"] for r in ok]
    torque = [r["max_torque#"] for r in alive]
    for key, vals in (("steady", steady), ("settle", settle), ("torque", torque)):
        s[key + "_med"] = pct(vals, 50)
        s[key + "_p95"] = pct(vals, 95)
    return s


# -------------------------------------------------------------- formatting --
def pc(k, n):
    return "%.1f%%" % (100.0 * k / n) if n else "n/a"


def frac_cell(k, n):
    lo, hi = wilson(k, n)
    return "%d (%s; %.2f–%.2f%%)" % (k, pc(k, n), 100 * lo, 100 * hi)


def outcome_table(by_ctrl, controllers, long_names=True):
    head = ("| controller | n | ok | lost (95% CI) | diverged (95% CI) | steady error median / 95th (mm) "
            "| settling time median / 95th (s) | peak \\|τ\\| median / 95th (N m) |")
    lines = [head, "|---|---|---|---|---|---|---|---|"]
    for c in controllers:
        s = by_ctrl[c]
        name = NAMES[c] if long_names else c
        lines.append("| %s | %d | %d (%s) | %s | %s | %s / %s | %s / %s | %s / %s |" % (
            name, s["n"], s["ok"], pc(s["ok"], s["n"]), frac_cell(s["lost"], s["n"]),
            frac_cell(s["diverged"], s["n"]), mm(s["steady_med"]), mm(s["steady_p95"]),
            g3(s["settle_med"]), g3(s["settle_p95"]), g3(s["torque_med"]), g3(s["torque_p95"])))
    return lines


# Issue 22's far-start goal: these numbers, in the prose and in the verdict.
FAR_MAX_DIVERGED = 0
FAR_MAX_LOST = 0.01
FAR_GOAL = "0 diverged, at most 1% lost, every other run ok (settled within 60 s of the 65 s)"


def far_fields(data, far_controllers, quick):
    """The fields of (f) Far starts: per controller and plant, the outcomes of every far_* summary."""
    plants = []
    cells = {}
    for c in far_controllers:
        for path in sorted(glob.glob(os.path.join(data, "far_%s_*.csv" % c))):
            plant = os.path.basename(path)[len("far_%s_" % c):].split("_")[0]
            if plant not in plants:
                plants.append(plant)
            cells.setdefault((c, plant), []).extend(read_rows(path))
    rows_text = []
    for c in far_controllers:
        for plant in plants:
            rows = cells.get((c, plant), [])
            if not rows:
                continue
            s = stats(rows)
            settle = finite([r["settle_time#"] for r in rows if r["status"] == "ok"])
            steady = finite([r["steady_error#"] for r in rows if r["status"] != "diverged"])
            rows_text.append("| %s | %s | %d | %d | %s | %d | %d | %d | %s | %s / %s |" % (
                c, plant, s["n"], s["ok"], pc(s["lost"], s["n"]), s["diverged"], s["tipped"], s["infeasible"],
                g3(max(settle)) if settle else "n/a", mm(pct(steady, 50)), mm(max(steady) if steady else float("nan"))))
    # The goal, judged from the table's own rows, per controller and plant. In a 65 s run an ok
    # run has settled within 60 s (the 5 s window), so "ok" carries the settling part.
    misses = []
    for (c, plant), rows in sorted(cells.items()):
        s = stats(rows)
        other = s["n"] - s["ok"] - s["lost"] - s["diverged"]
        if s["diverged"] > FAR_MAX_DIVERGED or s["lost"] > FAR_MAX_LOST * s["n"] or other:
            misses.append("`%s` on %s (%d diverged, %s lost, %d other: tipped, infeasible or too-short)" % (
                c, plant, s["diverged"], pc(s["lost"], s["n"]), other))
    scope = " of this quick run" if quick else ""
    if misses:
        verdict = "**Goal missed**%s by %s." % (scope, "; ".join(misses))
    else:
        verdict = "**Goal met**%s by every controller on every plant (%s; %d runs)." % (
            scope, FAR_GOAL, sum(len(r) for r in cells.values()))
    return {"far_goal": FAR_GOAL,
            "far_quick": " (Quick run: the offsets -10 and 10 m, the circle, the paper's plant.)" if quick else "",
            "far_rows": "".join("\n" + r for r in rows_text),  # after the table's head: no line when no row
            "far_verdict": verdict}


def compact_table(by_ctrl, controllers):
    lines = ["| controller | ok / lost / diverged (of n) | steady error median / 95th (mm) "
             "| settling median (s) | peak \\|τ\\| median (N m) |", "|---|---|---|---|---|"]
    for c in controllers:
        s = by_ctrl[c]
        lines.append("| `%s` | %d / %d / %d (of %d) | %s / %s | %s | %s |" % (
            c, s["ok"], s["lost"], s["diverged"], s["n"], mm(s["steady_med"]), mm(s["steady_p95"]),
            g3(s["settle_med"]), g3(s["torque_med"])))
    return lines


# ------------------------------------------------------------------ ablation --
def paired(rows_a, rows_b):
    """asmc against asmc-linear, scenario by scenario (the same draws)."""
    if len(rows_a) != len(rows_b):
        die("ablation: %d against %d rows" % (len(rows_a), len(rows_b)))
    diffs, identical, outcome_diff, keys_diff = [], 0, [], 0
    for a, b in zip(rows_a, rows_b):
        for k in ("index", "traj", "start_x", "start_y", "start_theta", "traj_scale", "delay", "noise_seed"):
            if a[k] != b[k]:
                keys_diff += 1
                break
        if a["status"] != b["status"]:
            outcome_diff.append((a, b))
        if a["status"] != "diverged" and b["status"] != "diverged":
            d = a["steady_error#"] - b["steady_error#"]
            if d == d:
                diffs.append(d)
                identical += a["steady_error"] == b["steady_error"]
    if keys_diff:
        die("ablation: %d scenarios are not the same draws" % keys_diff)
    return {
        "n": len(rows_a), "pairs": len(diffs), "identical": identical, "outcome_diff": outcome_diff,
        "med": pct(diffs, 50), "p5": pct(diffs, 5), "p95": pct(diffs, 95),
        "absmax": max((abs(d) for d in diffs), default=float("nan")),
        "asmc_better": sum(1 for d in diffs if d < 0), "linear_better": sum(1 for d in diffs if d > 0),
    }


# ------------------------------------------------------------------ curves --
def curve(rows, key, traj):
    """x -> steady errors of the runs of one trajectory, by the value of key."""
    out = {}
    for r in rows:
        if r["traj"] != traj:
            continue
        out.setdefault(r[key + "#"], []).append(r)
    return dict(sorted(out.items()))


def curve_series(data):
    """{(label, traj): {x: rows}} for the noise and the delay runs."""
    noise, delay = {}, {}
    for name, store, key in (("noise", noise, "pose_noise1"), ("delay", delay, "delay")):
        rows = read_rows(os.path.join(data, name + ".csv"))
        imp = read_rows(os.path.join(data, name + "_improved.csv"))
        for traj in ("line", "circle"):
            for c in CURVE_CTRL:
                store[(c, traj)] = curve([r for r in rows if r["controller"] == c], key, traj)
            store[("asmc-improved", traj)] = curve(imp, key, traj)
    return noise, delay


def curve_stats(points):
    xs = list(points)
    med = [pct([r["steady_error#"] for r in points[x] if r["status"] != "diverged"], 50) for x in xs]
    p95 = [pct([r["steady_error#"] for r in points[x] if r["status"] != "diverged"], 95) for x in xs]
    bad = [sum(1 for r in points[x] if r["status"] != "ok") for x in xs]
    n = [len(points[x]) for x in xs]
    return xs, med, p95, bad, n


def label(c):
    return "asmc, improved settings" if c == "asmc-improved" else c


def plot_curves(series, xkey, xlabel, path, xscale):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.8))
    many = False
    for ax, traj in zip(axes, ("line", "circle")):
        for c in CURVE_CTRL + ("asmc-improved",):
            xs, med, p95, bad, n = curve_stats(series[(c, traj)])
            x = [v * xscale for v in xs]
            ax.plot(x, [m * 1000 for m in med], "o-", color=COLORS[c], label=label(c))
            if max(n) > 1:
                many = True
                ax.plot(x, [m * 1000 for m in p95], "^--", color=COLORS[c], alpha=0.6, ms=4, lw=0.9)
            for xi, m, b in zip(x, med, bad):
                if b:
                    ax.plot([xi], [m * 1000 if m == m else ax.get_ylim()[1]], "x", color="black", ms=9, mew=2)
        ax.set_yscale("log")
        ax.set_xlabel(xlabel)
        ax.set_ylabel("steady error (mm, mean |e| over the last 5 s)")
        ax.set_title("Example %s (%s), paper's start, 40 s" % ("1" if traj == "line" else "2", traj))
    handles, labels = axes[0].get_legend_handles_labels()
    handles.append(matplotlib.lines.Line2D([], [], color="gray", ls="-", marker="o"))
    labels.append("median" + (" over the seeds" if many else " (one run per point)"))
    if many:
        handles.append(matplotlib.lines.Line2D([], [], color="gray", ls="--", marker="^", ms=4))
        labels.append("95th percentile")
    handles.append(matplotlib.lines.Line2D([], [], color="black", ls="", marker="x", ms=9, mew=2))
    labels.append("a run not ok (lost or diverged)")
    fig.legend(handles, labels, loc="lower center", ncol=4, framealpha=0.9)
    fig.tight_layout(rect=(0, 0.14, 1, 1))
    fig.savefig(path, dpi=DPI)
    plt.close(fig)


def plot_outcomes(tables, controllers, path):
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), sharey=True)
    for ax, (title, by_ctrl) in zip(axes, tables):
        bottom = np.zeros(len(controllers))
        for st in STATUSES:
            vals = np.array([100.0 * by_ctrl[c][st] / by_ctrl[c]["n"] for c in controllers])
            ax.bar(range(len(controllers)), vals, bottom=bottom, color=STATUS_COLORS[st], label=st)
            for i, (v, b) in enumerate(zip(vals, bottom)):
                if v >= 4:
                    ax.text(i, b + v / 2, "%d" % by_ctrl[controllers[i]][st], ha="center", va="center",
                            fontsize=8, color="white")
            bottom += vals
        ax.set_xticks(range(len(controllers)))
        ax.set_xticklabels(controllers, rotation=30, ha="right")
        ax.set_title(title + " (n = %d each)" % by_ctrl[controllers[0]]["n"])
        ax.set_ylim(0, 100)
    axes[0].set_ylabel("scenarios (%)")
    axes[1].legend(loc="lower right", framealpha=0.9)
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)


def plot_starts(rows_by_ctrl, path):
    fig, axes = plt.subplots(1, 2, figsize=(11, 5.2), sharey=True)
    for ax, c in zip(axes, ("asmc", "asmc-paper")):
        for st in STATUSES:
            sel = [r for r in rows_by_ctrl[c] if r["status"] == st]
            if not sel:
                continue
            x = np.array([float(r["start_x"]) for r in sel])
            y = np.array([float(r["start_y"]) for r in sel])
            th = np.array([float(r["start_theta"]) for r in sel])
            ax.quiver(x, y, np.cos(th), np.sin(th), color=STATUS_COLORS[st], scale=40, width=0.003,
                      headwidth=3, label="%s (%d)" % (st, len(sel)))
        ax.set_aspect("equal")
        ax.set_xlim(-2.2, 2.2)
        ax.set_ylim(-2.2, 2.2)
        ax.set_xlabel("start x0 (m)")
        ax.set_title("%s: start poses (arrow: heading) by outcome" % c)
        ax.legend(loc="upper right", framealpha=0.9)
    axes[0].set_ylabel("start y0 (m)")
    fig.tight_layout()
    fig.savefig(path, dpi=DPI)
    plt.close(fig)


# ---------------------------------------------------------------- the text --
def best(by_ctrl, controllers, key):
    vals = [(by_ctrl[c][key], c) for c in controllers if by_ctrl[c][key] == by_ctrl[c][key]]
    return min(vals) if vals else (float("nan"), "n/a")


def what_it_shows(any_s, rnd_s, any_rows_g, rnd_rows_g, controllers, delay, noise):
    """The fields of (e)'s paragraphs (templates/robustness.md), every number from the runs."""
    others = [c for c in controllers if c != "asmc"]
    a = any_s["asmc"]
    nodiv = [c for c in controllers if any_s[c]["diverged"] == 0]
    allok = [c for c in controllers if any_s[c]["ok"] == any_s[c]["n"]]
    F = dict(asmc_diverged=a["diverged"], asmc_lost=a["lost"], paper_diverged=any_s["asmc-paper"]["diverged"],
             paper_lost=any_s["asmc-paper"]["lost"],
             supervisor=(": the any-start supervisor is what keeps the ASMC from diverging"
                         if a["diverged"] < any_s["asmc-paper"]["diverged"] else ""),
             never_diverge=", ".join("`%s`" % c for c in nodiv) or "none",
             always_settle=", ".join("`%s`" % c for c in allok) or "none")
    bv, bc = best(any_s, controllers, "steady_med")
    rank = sorted(controllers, key=lambda c: any_s[c]["steady_med"] if any_s[c]["steady_med"] == any_s[c]["steady_med"]
                  else 1e9)
    worse = [c for c in others if any_s[c]["steady_med"] < a["steady_med"]]
    F.update(accurate=bc, accurate_mm=mm(bv), asmc_mm=mm(a["steady_med"]), asmc_rank=rank.index("asmc") + 1,
             n_controllers=len(controllers),
             lower_than_asmc=(": lower than the ASMC's are " + ", ".join("`%s` (%s mm)" % (c, mm(any_s[c]["steady_med"]))
                                                                         for c in worse)) if worse else ": the best")
    r = rnd_s["asmc"]
    bv, bc = best(rnd_s, controllers, "steady_med")
    ok_best = max(controllers, key=lambda c: rnd_s[c]["ok"])
    F.update(rnd_ok=r["ok"], rnd_lost=r["lost"], rnd_diverged=r["diverged"], rnd_mm=mm(r["steady_med"]),
             most_ok=ok_best, most_ok_n=rnd_s[ok_best]["ok"], rnd_accurate=bc, rnd_accurate_mm=mm(bv))
    tq = sorted(controllers, key=lambda c: any_s[c]["torque_med"])
    F["torques"] = ", ".join("`%s` %s" % (c, g3(any_s[c]["torque_med"])) for c in tq)
    # Wins and losses, paired scenario by scenario (the same draws for every controller).
    wins, losses, mixed = [], [], []
    for c in others:
        if c == "asmc-linear":
            continue
        cells, signs = [], []
        for name, rows in (("any start", any_rows_g), ("randomised", rnd_rows_g)):
            w = l_ = 0
            for x, y in zip(rows["asmc"], rows[c]):
                rx, ry = STATUSES.index(x["status"]), STATUSES.index(y["status"])
                if rx != ry:
                    w, l_ = w + (rx < ry), l_ + (rx > ry)
                elif rx < 2:
                    w, l_ = w + (x["steady_error#"] < y["steady_error#"]), l_ + (x["steady_error#"] > y["steady_error#"])
            cells.append("%s better in %d, worse in %d of %d" % (name, w, l_, len(rows["asmc"])))
            signs.append((w > l_) - (w < l_))
        text = "`%s` (%s)" % (c, "; ".join(cells))
        (wins if min(signs) > 0 else losses if max(signs) < 0 else mixed).append(text)
    F.update(wins=", ".join(wins) or "none", losses=", ".join(losses) or "none",
             mixed="; mixed against " + ", ".join(mixed) if mixed else "")
    # Noise: the raise at 1 mm of each controller on the circle and the line (no paragraph without).
    parts = []
    for c in CURVE_CTRL + ("asmc-improved",):
        raises = []
        for traj in ("line", "circle"):
            pts = noise[(c, traj)]
            if 0.0 in pts and 0.001 in pts:
                base = pct([x["steady_error#"] for x in pts[0.0]], 50)
                one = pct([x["steady_error#"] for x in pts[0.001]], 50)
                raises.append("%s %+.3g" % (traj, (one - base) * 1000))
        if raises:
            parts.append("`%s` %s mm" % (label(c), ", ".join(raises)))
    F["pose_noise"] = render("robustness-pose-noise.md", raises="; ".join(parts)) + "\n" if parts else ""
    # Delay: the largest delay with every run ok.
    parts = []
    for c in CURVE_CTRL + ("asmc-improved",):
        ok_up = []
        for traj in ("line", "circle"):
            pts = delay[(c, traj)]
            good = [x for x in pts if all(r["status"] == "ok" for r in pts[x])]
            last = max(good) if good else None
            first_bad = min((x for x in pts if x not in good), default=None)
            ok_up.append("%s %s" % (traj, ("ok up to %g" % last if first_bad is None else
                                           "ok up to %s, not at %g" % ("%g" % last if last is not None else "none",
                                                                      first_bad))))
        parts.append("`%s` %s" % (label(c), ", ".join(ok_up)))
    F["delays"] = "; ".join(parts)
    return F


def ablation_sentence(abl_any, abl_rnd):
    parts = []
    for name, ab in (("any-start", abl_any), ("randomised", abl_rnd)):
        parts.append(render_block(
            "robustness-ablation-set.md", set=name, median=g3(ab["med"] * 1000), p5=g3(ab["p5"] * 1000),
            p95=g3(ab["p95"] * 1000), absmax=g3(ab["absmax"] * 1000), identical=ab["identical"], pairs=ab["pairs"],
            asmc_lower=ab["asmc_better"], linear_lower=ab["linear_better"], n_differ=len(ab["outcome_diff"]),
            n=ab["n"]))
    worst = max(ab["absmax"] for ab in (abl_any, abl_rnd))
    same_outcomes = not abl_any["outcome_diff"] and not abl_rnd["outcome_diff"]
    if worst < 1e-6 and same_outcomes:
        verdict = ("measured, the wavelet layer adds nothing: no outcome changes and no steady error moves by as "
                   "much as %s mm (a micrometre is 1e-3 mm); the adaptive linear part of the law does all the work"
                   % g3(worst * 1000))
    elif all(abs(ab["med"]) < 1e-3 for ab in (abl_any, abl_rnd)):
        verdict = ("measured, the wavelet layer changes the typical steady error by less than 1 mm (largest "
                   "difference %s mm)%s" % (g3(worst * 1000), "" if same_outcomes else ", but some outcomes differ"))
    else:
        verdict = "measured, the wavelet layer changes the steady error by the amounts above"
    return "; ".join(parts) + ". So, " + verdict + "."


# ------------------------------------------------------------------- main --
def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", required=True)
    ap.add_argument("--figures", required=True)
    ap.add_argument("--doc", required=True)
    ap.add_argument("--readme", required=True)
    ap.add_argument("--readme-out", required=True)
    ap.add_argument("--controllers", required=True)
    ap.add_argument("--far-controllers", required=True)
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    controllers = args.controllers.split()
    data = args.data
    prov = read_kv(os.path.join(data, "provenance.txt"))
    cmds = read_commands(os.path.join(data, "commands.txt"))
    improved = open(os.path.join(data, "improved.txt")).read().strip()

    any_rows = {c: read_rows(os.path.join(data, "anystart_%s.csv" % c)) for c in controllers}
    rnd_rows = {c: read_rows(os.path.join(data, "random_%s.csv" % c)) for c in controllers}
    any_s = {c: stats(any_rows[c]) for c in controllers}
    rnd_s = {c: stats(rnd_rows[c]) for c in controllers}
    abl_any = paired(any_rows["asmc"], any_rows["asmc-linear"])
    abl_rnd = paired(rnd_rows["asmc"], rnd_rows["asmc-linear"])
    noise, delay = curve_series(data)
    exact = read_rows(os.path.join(data, "exact.csv"))
    exact_imp = read_rows(os.path.join(data, "exact_improved.csv"))

    # Goals.
    a = any_s["asmc"]
    goal_any = a["diverged"] == 0 and a["lost"] <= GOAL_LOST * a["n"]
    noise_goal = []  # (settings, traj, exact, estimated at 0, median at 1 mm, max at 1 mm, n, raise, met)
    for settings, key, ex_rows in (("default (tuned)", "asmc", exact), ("improved", "asmc-improved", exact_imp)):
        for traj in ("line", "circle"):
            ex = [r for r in ex_rows if r["traj"] == traj and r["controller"] == "asmc"]
            if len(ex) != 1:
                die("exact run of asmc on %s: %d rows" % (traj, len(ex)))
            ref = ex[0]["steady_error#"]
            pts = noise[(key, traj)]
            if 0.001 not in pts:
                die("no 1 mm noise level in the noise runs")
            one = [r["steady_error#"] for r in pts[0.001]]
            zero = pct([r["steady_error#"] for r in pts.get(0.0, [])], 50)
            worst = max(one) if all(v == v for v in one) else float("nan")
            raise_ = worst - ref
            noise_goal.append((settings, traj, ref, zero, pct(one, 50), worst, len(one), raise_,
                               raise_ == raise_ and raise_ <= GOAL_NOISE_MM / 1000))
    goal_noise = all(g[-1] for g in noise_goal)

    os.makedirs(args.figures, exist_ok=True)
    plot_outcomes([("any start", any_s), ("randomised", rnd_s)], controllers,
                  os.path.join(args.figures, "robustness_outcomes.png"))
    plot_starts(any_rows, os.path.join(args.figures, "robustness_starts.png"))
    plot_curves(noise, "pose_noise1", "pose noise σ (mm on x, y and mrad on θ; estimated pose rate)",
                os.path.join(args.figures, "robustness_noise.png"), 1000)
    plot_curves(delay, "delay", "measurement delay (control periods of 1 ms)",
                os.path.join(args.figures, "robustness_delay.png"), 1)

    # ---- the document: its prose in templates/robustness*.md, the tables and verdicts computed here.
    fig_rel = os.path.relpath(args.figures, os.path.dirname(os.path.abspath(args.doc)))
    any_traj_rows = []
    for c in ("asmc", "asmc-paper"):
        for traj in TRAJS:
            s = stats([r for r in any_rows[c] if r["traj"] == traj])
            any_traj_rows.append("| %s | %s | %d | %d | %d | %d | %s / %s | %s / %s | %s / %s |" % (
                c, traj, s["n"], s["ok"], s["lost"], s["diverged"], mm(s["steady_med"]), mm(s["steady_p95"]),
                g3(s["settle_med"]), g3(s["settle_p95"]), g3(s["torque_med"]), g3(s["torque_p95"])))
    rnd_factor_rows = []
    for key, name, fmt in (("pose_noise1", "pose noise σ (mm, mrad)", lambda v: g3(v * 1000)),
                           ("delay", "delay (periods)", lambda v: "%g" % v)):
        for v in sorted({r[key + "#"] for r in rnd_rows["asmc"]}):
            s = stats([r for r in rnd_rows["asmc"] if r[key + "#"] == v])
            rnd_factor_rows.append("| %s | %s | %d | %d | %d | %d | %s / %s |" % (
                name, fmt(v), s["n"], s["ok"], s["lost"], s["diverged"], mm(s["steady_med"]), mm(s["steady_p95"])))

    def curve_table(series, xname, xfmt):
        xs = list(series[("asmc", "line")])
        lines = ["| controller | trajectory | " + " | ".join("%s = %s" % (xname, xfmt(x)) for x in xs) + " |",
                 "|---|---|" + "---|" * len(xs)]
        for c in CURVE_CTRL + ("asmc-improved",):
            for traj in ("line", "circle"):
                cx, med, p95, bad, n = curve_stats(series[(c, traj)])
                cells = []
                for m, p, b, k in zip(med, p95, bad, n):
                    cell = mm(m) if k == 1 else "%s / %s" % (mm(m), mm(p))
                    cells.append(cell + (" *" if b else ""))
                lines.append("| %s | %s | %s |" % (label(c), traj, " | ".join(cells)))
        return "\n".join(lines)

    ablation_rows = []
    for name, ab in (("any start", abl_any), ("randomised", abl_rnd)):
        ablation_rows.append("| %s | %d | %s | %s / %s | %s | %d | %d / %d | %d of %d |" % (
            name, ab["pairs"], g3(ab["med"] * 1000), g3(ab["p5"] * 1000), g3(ab["p95"] * 1000),
            g3(ab["absmax"] * 1000), ab["identical"], ab["asmc_better"], ab["linear_better"],
            len(ab["outcome_diff"]), ab["n"]))
    diff_rows = abl_any["outcome_diff"] + abl_rnd["outcome_diff"]
    outcome_diffs = ""
    if diff_rows:
        items = ["- %s %s at (%s, %s, %s): %s → %s" % (
            a_["index"], a_["traj"], g3(float(a_["start_x"])), g3(float(a_["start_y"])),
            g3(float(a_["start_theta"])), a_["status"], b_["status"]) for a_, b_ in diff_rows[:20]]
        if len(diff_rows) > 20:
            items.append("- … and %d more" % (len(diff_rows) - 20))
        outcome_diffs = render("robustness-outcome-diffs.md", scenarios="\n".join(items)) + "\n"
    n_seeds = max(len(v) for v in noise[("asmc", "line")].values())
    goals = goals_text(a, goal_any, noise_goal, goal_noise)
    doc = render(
        "robustness.md", quick=" --quick" if args.quick else "",
        provenance="\n".join(provenance_lines(prov, "wmr_batch on %s threads; the runs took %s s" % (
            prov.get("jobs"), prov.get("runs_seconds")))),
        n_any=a["n"], any_table="\n".join(outcome_table(any_s, controllers)), any_traj_rows="\n".join(any_traj_rows),
        fig=fig_rel, n_rnd=rnd_s["asmc"]["n"], rnd_table="\n".join(outcome_table(rnd_s, controllers)),
        rnd_factor_rows="\n".join(rnd_factor_rows), n_seeds=n_seeds, improved=improved,
        noise_table=curve_table(noise, "σ (mm, mrad)", lambda v: g3(v * 1000)),
        delay_table=curve_table(delay, "delay (periods)", lambda v: "%g" % v),
        ablation_rows="\n".join(ablation_rows), outcome_diffs=outcome_diffs,
        ablation=ablation_sentence(abl_any, abl_rnd), goals=goals,
        commands="\n".join(cmd for name, cmd in cmds),
        **what_it_shows(any_s, rnd_s, any_rows, rnd_rows, controllers, delay, noise),
        **far_fields(data, args.far_controllers.split(), args.quick))
    with open(args.doc, "w") as f:
        f.write(doc)

    # ---- the README block (templates/readme-robustness.md), a blank line either side.
    with open(args.readme) as f:
        text = f.read()
    if BEGIN not in text or END not in text:
        die("%s lacks %s and %s" % (args.readme, BEGIN, END))
    block = render(
        "readme-robustness.md", n_any=a["n"], compact_table="\n".join(compact_table(any_s, controllers)), goals=goals,
        any_median=g3(abl_any["med"] * 1000), rnd_median=g3(abl_rnd["med"] * 1000),
        any_absmax=g3(abl_any["absmax"] * 1000), rnd_absmax=g3(abl_rnd["absmax"] * 1000),
        any_differ=len(abl_any["outcome_diff"]), any_n=abl_any["n"], rnd_differ=len(abl_rnd["outcome_diff"]),
        rnd_n=abl_rnd["n"])
    new = text[:text.index(BEGIN) + len(BEGIN)] + "\n\n" + block + "\n" + text[text.index(END):]
    with open(args.readme_out, "w") as f:
        f.write(new)
    sys.stderr.write("robustness.py: wrote %s, %s, 4 figures in %s\n" % (args.doc, args.readme_out, args.figures))


def goals_text(a, goal_any, noise_goal, goal_noise):
    """The two goals of issue 11 (templates/robustness-goals.md), in the document and the README."""
    lo, hi = wilson(a["lost"], a["n"])
    dlo, dhi = wilson(a["diverged"], a["n"])
    over = "" if goal_any else "; over the goal by %s" % ", ".join(filter(None, [
        ("%d diverged" % a["diverged"]) if a["diverged"] else "",
        ("%d lost (%s above 1%%)" % (a["lost"] - int(GOAL_LOST * a["n"]),
                                     "%.2f points" % (100.0 * a["lost"] / a["n"] - 100 * GOAL_LOST)))
        if a["lost"] > GOAL_LOST * a["n"] else ""]))
    cases = []
    for settings, traj, ref, zero, med1, worst1, n, raise_, met in noise_goal:
        cases.append(render_block(
            "robustness-goal-noise-case.md", settings=settings, traj=traj, exact=mm(ref), median=mm(med1),
            worst=mm(worst1), n=n, zero=mm(zero), raise_mm=g3(raise_ * 1000),
            verdict="met" if met else "not met, by %s mm" % g3(raise_ * 1000 - GOAL_NOISE_MM)))
    return render_block(
        "robustness-goals.md", any_verdict="met" if goal_any else "not met", diverged=a["diverged"],
        diverged_lo="%.2f" % (100 * dlo), diverged_hi="%.2f" % (100 * dhi), lost=a["lost"], n=a["n"],
        lost_pc=pc(a["lost"], a["n"]), lost_lo="%.2f" % (100 * lo), lost_hi="%.2f" % (100 * hi), over_goal=over,
        goal_mm=GOAL_NOISE_MM, noise_verdict="met" if goal_noise else "not met", noise_cases="; ".join(cases))


if __name__ == "__main__":
    main()
