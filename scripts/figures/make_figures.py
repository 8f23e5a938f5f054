#!/usr/bin/python3
"""Figures and tables of the README from the runs of scripts/figures.sh.

Run by scripts/figures.sh with Debian's /usr/bin/python3 (python3-matplotlib,
python3-numpy). Reads the wmr_sim traces and the wmr_batch summaries in
--data, writes the PNGs to --figures, docs/RESULTS.md to --results, and the
part of --readme between <!-- results:begin --> and <!-- results:end -->.
Nothing here is typed by hand: every number comes from the runs. The documents'
prose is in templates/ beside this script (results.md, readme-results.md and
the results-*.md sections), filled by docgen.render: edit the text there.
"""
import argparse
import csv
import math
import os
import re
import sys
import xml.etree.ElementTree as ET

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from docgen import g3, mm, provenance_lines as provenance_of, read_kv, render, render_block  # noqa: E402
# (one provenance, one format; the prose in templates/)

BEGIN, END = "<!-- results:begin -->", "<!-- results:end -->"
EXAMPLES = [("line", "Example 1 (line)"), ("circle", "Example 2 (circle)")]
COLORS = {"D": "black", "asmc": "tab:blue", "fl": "tab:orange", "asmc_i": "tab:green", "fl_i": "tab:red"}
DPI = 110

plt.rcParams.update({
    "font.size": 10, "axes.titlesize": 10.5, "axes.labelsize": 10, "legend.fontsize": 8.5,
    "axes.grid": True, "grid.alpha": 0.3, "lines.linewidth": 1.3, "figure.dpi": DPI,
})


def die(msg):
    sys.stderr.write("make_figures: error: %s\n" % msg)
    sys.exit(1)


# ---------------------------------------------------------------- reading --
def read_trace(path):
    """A wmr_sim CSV as a dict of numpy arrays."""
    if not os.path.exists(path):
        die("missing trace %s" % path)
    data = np.genfromtxt(path, delimiter=",", names=True)
    return {n: np.atleast_1d(np.asarray(data[n], dtype=float)) for n in data.dtype.names}  # one row: arrays too


# The metrics of a wmr_batch summary: an empty field is a metric that does not
# exist (a diverged run, a run shorter than the metric's window), read as NaN,
# printed "n/a" and left out of every average, minimum and maximum.
METRICS = ("settle_time", "diverged_at", "rms_error", "steady_error", "max_error_after", "max_torque",
           "max_torque_after", "max_wheel_speed", "energy", "max_weight_norm", "final_weight_norm",
           "max_slip_after_1s", "mean_slip_after_1s", "max_abs_torque", "min_normal_load", "max_abs_pitch")


def read_rows(path):
    if not os.path.exists(path):
        die("missing batch summary %s" % path)
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        for k, v in list(r.items()):
            if v == "" and k in METRICS:
                r[k + "#"] = float("nan")
                continue
            try:
                r[k + "#"] = float(v)
            except ValueError:
                pass
    return rows


def finite(values):
    """The values that exist (not NaN): what an average or an extreme is taken over."""
    return [v for v in values if v == v]


def fmax(values):
    v = finite(values)
    return max(v) if v else float("nan")


def fmin(values):
    v = finite(values)
    return min(v) if v else float("nan")


def outcome(r):
    """ok (settled at t) / lost / diverged at t, from a summary row."""
    if r["status"] == "diverged":
        return "diverged at %.2f s" % r["diverged_at#"]
    if r["status"] == "ok" and r["settle_time#"] == r["settle_time#"]:
        return "ok (settled at %s s)" % g3(r["settle_time#"])
    return r["status"]


def pick(rows, **kw):
    out = [r for r in rows if all(r[k] == str(v) for k, v in kw.items())]
    if not out:
        die("no row with %s" % kw)
    return out


def one(rows, **kw):
    out = pick(rows, **kw)
    if len(out) != 1:
        die("%d rows with %s, expected 1" % (len(out), kw))
    return out[0]


def tail_means(tr, seconds, duration):
    """Mean |s| and |e| over t >= duration - seconds (trace samples)."""
    m = tr["t"] >= duration - seconds - 1e-9
    s = np.hypot(tr["s1"][m], tr["s2"][m])
    e = np.hypot(tr["e1"][m], tr["e2"][m])
    return float(s.mean()), float(e.mean())


# ------------------------------------------------------------- formatting --
def close(a, b, rel=0.02):
    return abs(a - b) <= rel * abs(b)


def table(header, rows):
    out = ["| " + " | ".join(header) + " |", "|" + "|".join(["---"] * len(header)) + "|"]
    for r in rows:
        out.append("| " + " | ".join(r) + " |")
    return "\n".join(out)


def metric_cells(r):
    """The outcome, then every metric; a metric that does not exist is n/a."""
    return [outcome(r), g3(r["rms_error#"]), mm(r["steady_error#"]), mm(r["max_error_after#"]),
            g3(r["max_torque#"]), g3(r["max_torque_after#"]), g3(r["energy#"])]


STEADY = "steady error (mean \\|e\\| over the last 5 s)"
METRIC_HEADER = ["outcome", "RMS \\|e\\| (m)", STEADY + ", mm", "max \\|e\\| after 5 s (mm)",
                 "max \\|τ\\| (N m)", "max \\|τ\\| after 1 s (N m)", "energy ∫τᵀτ dt (N² m² s)"]


# ---------------------------------------------------------------- figures --
def save(fig, figdir, name):
    path = os.path.join(figdir, name)
    fig.savefig(path, dpi=DPI, bbox_inches="tight")
    plt.close(fig)
    return name


def shade_patch(ax, label=None):
    ax.axvspan(5, 15, color="0.85", alpha=0.5, lw=0, label=label)


def fig_slips(tr, figdir):
    t = tr["t"]
    fig, axs = plt.subplots(2, 1, figsize=(9, 5.2), sharex=True)
    names = [("gamma_R", "γ_R (right wheel, longitudinal)"), ("gamma_L", "γ_L (left wheel, longitudinal)"),
             ("eta", "η (lateral)")]
    for key, label in names:
        axs[0].plot(t, tr[key], label=label)
        axs[1].plot(t, np.gradient(tr[key], t), label="d/dt " + label.split(" ")[0])
    axs[0].set_ylabel("slip coordinate (m)")
    axs[1].set_ylabel("slip rate (m/s)")
    axs[1].set_xlabel("time t (s)")
    axs[0].set_title("Wheel slips (the same in every run: exogenous functions of time; slippery patch 5-15 s shaded)")
    for ax in axs:
        shade_patch(ax)
        ax.legend(loc="best")
    return save(fig, figdir, "slips.png")


def fig_paths(ex, title, tr, figdir, settings_text):
    """Per setting: the whole run, and a zoom on the last seconds around D."""
    fig, axs = plt.subplots(2, 2, figsize=(11, 9.2), gridspec_kw={"width_ratios": [1.35, 1]})
    for row, (setting, label) in enumerate([("paper", "paper settings"), ("improved", "improved settings")]):
        a, f = tr[(ex, setting, "asmc")], tr[(ex, setting, "fl")]
        ca = COLORS["asmc"] if setting == "paper" else COLORS["asmc_i"]
        cf = COLORS["fl"] if setting == "paper" else COLORS["fl_i"]
        for col in range(2):
            ax = axs[row][col]
            # The zoom shows the last 5 s only (the circle is run 1.6 times).
            ma = a["t"] >= (a["t"][-1] - 5.0 if col == 1 else -1.0)
            mf = f["t"] >= (f["t"][-1] - 5.0 if col == 1 else -1.0)
            ax.plot(a["x_D"][ma], a["y_D"][ma], "--", color=COLORS["D"], lw=1.6, label="target D")
            ax.plot(a["x_P"][ma], a["y_P"][ma], color=ca, label="P, SRWNN-ASMC")
            ax.plot(f["x_P"][mf], f["y_P"][mf], color=cf, label="P, baseline (feedback linearisation)")
            if col == 0:
                ax.plot(a["x_D"][0], a["y_D"][0], "ko", ms=5, label="D at t = 0")
                ax.plot(a["x_P"][0], a["y_P"][0], "s", color="0.3", ms=5, label="P at t = 0")
                ax.set_title("%s, %s" % (title, label) + ("" if setting == "paper" else ":\n" + settings_text),
                             fontsize=9.5)
                ax.set_aspect("equal", adjustable="datalim")
            else:
                # Zoom: a 0.6 m window around D over the last seconds, with D's
                # positions at whole seconds marked, and where P was then.
                t = a["t"]
                k = int(np.argmin(np.abs(t - (t[-1] - 2.0))))
                cx, cy = a["x_D"][k], a["y_D"][k]
                ax.set_xlim(cx - 0.3, cx + 0.3)
                ax.set_ylim(cy - 0.3, cy + 0.3)
                ax.set_aspect("equal", adjustable="box")
                for d, c in ((a, ca), (f, cf)):
                    ax.plot([d["x_D"][k], d["x_P"][k]], [d["y_D"][k], d["y_P"][k]], ":", color=c, lw=1)
                    ax.plot(d["x_P"][k], d["y_P"][k], "o", color=c, ms=4)
                ax.plot(cx, cy, "ko", ms=4)
                ax.set_title("zoom: the last 5 s in a 0.6 m window\n(dots: D and P at t = %.0f s)" % t[k],
                             fontsize=9.5)
            ax.set_xlabel("x (m)")
            ax.set_ylabel("y (m)")
            ax.legend(loc="best", fontsize=7.5)
    fig.tight_layout()
    return save(fig, figdir, "%s_paths.png" % ex)


def fig_errors(ex, title, tr, figdir):
    fig, axs = plt.subplots(3, 1, figsize=(9.5, 8), sharex=True)
    variants = [("paper", "asmc", "ASMC, paper settings", COLORS["asmc"], "-"),
                ("paper", "fl", "baseline, paper settings", COLORS["fl"], "-"),
                ("improved", "asmc", "ASMC, improved settings", COLORS["asmc_i"], "-"),
                ("improved", "fl", "baseline, improved gains", COLORS["fl_i"], "--")]
    for setting, ctrl, label, color, ls in variants:
        d = tr[(ex, setting, ctrl)]
        axs[0].plot(d["t"], d["e1"], ls, color=color, label=label)
        axs[1].plot(d["t"], d["e2"], ls, color=color, label=label)
        axs[2].semilogy(d["t"], np.maximum(np.hypot(d["e1"], d["e2"]), 1e-7), ls, color=color, label=label)
    e0 = tr[(ex, "paper", "asmc")]
    axs[0].set_ylim(-0.3, 0.3)
    axs[1].set_ylim(-0.3, 0.3)
    axs[0].set_ylabel("e₁ (m)")
    axs[1].set_ylabel("e₂ (m)")
    axs[2].set_ylabel("|e| = |p_D − p_P| (m)")
    axs[2].set_xlabel("time t (s)")
    axs[0].set_title("%s: position error in the body frame (y clipped to ±0.3 m; it starts at e = (%.1f, %.1f) m)"
                     % (title, e0["e1"][0], e0["e2"][0]))
    axs[2].set_title("|e| on a log scale")
    for i, ax in enumerate(axs):
        shade_patch(ax, "slippery patch (5-15 s)" if i == 0 else None)
    axs[0].legend(loc="upper right", ncol=2)
    return save(fig, figdir, "%s_errors.png" % ex)


def fig_torques(ex, title, tr, figdir, tau_max):
    fig, axs = plt.subplots(2, 2, figsize=(11, 6.4), gridspec_kw={"width_ratios": [1, 2.2]})
    for row, (setting, label) in enumerate([("paper", "paper settings"), ("improved", "improved settings")]):
        d = tr[(ex, setting, "asmc")]
        t = d["t"]
        for col in range(2):
            ax = axs[row][col]
            ax.plot(t, d["tau_R"], label="τ_R (right wheel)")
            ax.plot(t, d["tau_L"], label="τ_L (left wheel)")
            if col == 0:
                ax.set_xlim(0, 2)
                ax.set_title("%s, ASMC, %s: first 2 s" % (title, label))
            else:
                m = t >= 1.0
                lim = 1.15 * max(np.abs(d["tau_R"][m]).max(), np.abs(d["tau_L"][m]).max())
                ax.set_xlim(1, t[-1])
                ax.set_ylim(-lim, lim)
                ax.set_title("after the first second (zoomed)")
                shade_patch(ax)
            if setting == "improved" and col == 0 and math.isfinite(tau_max):
                ax.axhline(tau_max, color="0.4", ls=":", lw=1, label="±τ_max")
                ax.axhline(-tau_max, color="0.4", ls=":", lw=1)
            ax.set_ylabel("torque (N m)")
            ax.legend(loc="best")
    axs[1][0].set_xlabel("time t (s)")
    axs[1][1].set_xlabel("time t (s)")
    return save(fig, figdir, "%s_torques.png" % ex)


def fig_network(ex, title, tr, figdir):
    fig, axs = plt.subplots(3, 2, figsize=(11, 8), sharex=True)
    for col, (setting, label) in enumerate([("paper", "paper settings"), ("improved", "improved settings")]):
        d = tr[(ex, setting, "asmc")]
        t = d["t"]
        m = t >= 2.0
        for row, i in enumerate(("1", "2")):
            ax = axs[row][col]
            ax.plot(t, d["f" + i], color="0.2", lw=1.6, label="true f%s(x), eq. (23)" % i)
            ax.plot(t, d["fhat" + i], "--", color=COLORS["asmc"] if setting == "paper" else COLORS["asmc_i"],
                    label="network estimate f̂%s" % i)
            both = np.concatenate([d["f" + i][m], d["fhat" + i][m]])
            lo, hi = np.percentile(both, 0.5), np.percentile(both, 99.5)
            pad = 0.15 * (hi - lo + 1e-9)
            ax.set_ylim(lo - pad, hi + pad)
            ax.set_ylabel("f%s (m/s²)" % i)
            ax.set_title("%s: f%s and its estimate (y range: t ≥ 2 s)" % (label, i))
            shade_patch(ax)
            ax.legend(loc="best")
        ax = axs[2][col]
        ax.plot(t, d["w_norm"], color="tab:purple")
        ax.set_ylabel("‖Ŵ‖ (both networks)")
        ax.set_xlabel("time t (s)")
        ax.set_title("%s: weight norm" % label)
        shade_patch(ax)
    fig.suptitle("%s: the networks' estimate f̂ against the true f(x) of eq. (23)" % title, y=1.0)
    fig.tight_layout()
    return save(fig, figdir, "%s_network.png" % ex)


def fig_k_sweep(ks, sweep, figdir):
    fig, axs = plt.subplots(1, 3, figsize=(13, 4.2))
    for ex, title in EXAMPLES:
        for setting, ls, mk in (("paper", "-", "o"), ("improved", "--", "s")):
            pts = sweep[setting][ex]
            s = [pts[k]["s10"] * 1000 for k in ks]
            e = [pts[k]["e10"] * 1000 for k in ks]
            pk = [pts[k]["row"]["max_torque#"] for k in ks]
            pa = [pts[k]["row"]["max_torque_after#"] for k in ks]
            c = COLORS["asmc"] if ex == "line" else COLORS["fl"]
            lab = "%s, %s" % (title.split(" (")[1][:-1], setting)
            axs[0].loglog(ks, s, ls, marker=mk, color=c, label=lab)
            axs[1].loglog(ks, e, ls, marker=mk, color=c, label=lab)
            if setting == "paper":
                axs[2].loglog(ks, pk, ls, marker=mk, color=c, label="max |τ|, " + lab)
                axs[2].loglog(ks, pa, ":", marker=mk, color=c, label="max |τ| after 1 s, " + lab)
    kk = np.array(ks, dtype=float)
    ref = sweep["paper"]["line"][ks[0]]["s10"] * 1000
    axs[0].loglog(kk, ref * kk[0] / kk, color="0.6", lw=1, label="∝ 1/K (the trend of the bound (39))")
    axs[0].set_ylabel("mean |s| over the last 10 s (mm/s)")
    axs[1].set_ylabel("mean |e| over the last 10 s (mm)")
    axs[2].set_ylabel("torque (N m)")
    axs[0].set_title("sliding vector s")
    axs[1].set_title("position error e")
    axs[2].set_title("torque, paper settings")
    for ax in axs:
        ax.set_xlabel("gain K (K = diag(K, K))")
        ax.set_xticks(ks)
        ax.set_xticklabels([str(k) for k in ks])
        ax.minorticks_off()
        ax.legend(loc="best", fontsize=7.5)
        plain_log_labels(ax)
    fig.suptitle("Sweep of K (40 s runs): paper settings (solid) and improved settings (dashed)", y=1.02)
    fig.tight_layout()
    return save(fig, figdir, "k_sweep.png")


def plain_log_labels(ax):
    """Plain numbers on a log y axis; minor labels too when it spans less than a decade."""
    fmt = matplotlib.ticker.FuncFormatter(lambda v, _: "%g" % v)
    ax.yaxis.set_major_formatter(fmt)
    lo, hi = ax.get_ylim()
    if lo > 0 and hi / lo < 10:
        ax.yaxis.set_minor_formatter(fmt)
    else:
        ax.yaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())


def fig_gamma_sigma(gam, sig, figdir):
    fig, axs = plt.subplots(2, 2, figsize=(11, 7), sharex="col")
    for col, (name, pts, symbol, paper) in enumerate([("gamma", gam, "Γ", 0.005), ("sigma", sig, "σ", 0.15)]):
        for ex, title in EXAMPLES:
            c = COLORS["asmc"] if ex == "line" else COLORS["fl"]
            xs = sorted(pts[ex])
            ok = [x for x in xs if pts[ex][x]["row"]["status"] == "ok"]
            bad = [x for x in xs if x not in ok]
            axs[0][col].plot(ok, [pts[ex][x]["e10"] * 1000 for x in ok], "-o", color=c, label=ex)
            axs[1][col].plot(ok, [pts[ex][x]["row"]["max_torque#"] for x in ok], "-o", color=c,
                             label="max |τ|, " + ex)
            axs[1][col].plot(ok, [pts[ex][x]["row"]["max_torque_after#"] for x in ok], ":s", color=c,
                             label="max |τ| after 1 s, " + ex)
            for x in bad:
                for r in range(2):
                    axs[r][col].axvline(x, color=c, ls="--", lw=1,
                                        label=("%s %s" % (ex, outcome(pts[ex][x]["row"])))
                                        if r == 0 else None)
        for r in range(2):
            ax = axs[r][col]
            if name == "gamma":
                ax.set_xscale("log")
            else:
                ax.set_xscale("symlog", linthresh=0.01)
            ax.set_yscale("log")
            ax.axvline(paper, color="0.5", lw=6, alpha=0.25, label="the paper's value" if r == 0 else None)
            ax.legend(loc="best", fontsize=7.5)
            plain_log_labels(ax)
        axs[0][col].set_ylabel("mean |e| over the last 10 s (mm)")
        axs[1][col].set_ylabel("torque (N m)")
        axs[1][col].set_xlabel(symbol)
        axs[0][col].set_title("sweep of %s (the paper's other settings)" % symbol)
    fig.tight_layout()
    return save(fig, figdir, "gamma_sigma_sweep.png")


# ---------------------------------------------------------------- gallery --
GALLERY_TRAJ = [("line", "line"), ("circle", "circle"), ("figure8", "figure-eight")]
ROBOT_NAMES = {"turtlebot3_burger": "TurtleBot3 Burger", "kobuki": "Kobuki", "pioneer3dx": "Pioneer 3-DX",
               "mir100": "MiR100", "husky": "Husky (skid steer)", "jackal": "Jackal (skid steer)"}
SKID_CONTROLLERS = ["asmc", "fl", "fl-i", "backstepping", "smc", "pure-pursuit"]


def read_urdf(path):
    """r, b (half the wheel separation), total mass and the drive motors of a gallery URDF.

    The drive wheels are the continuous joints with a <limit effort velocity>
    (the motors; casters have none); r is the radius of the wheel's collision
    cylinder, b half the distance of the two wheel joints; the mass is the sum
    of every link's <inertial> mass."""
    root = ET.parse(path).getroot()
    links = {l.get("name"): l for l in root.findall("link")}
    mass = sum(float(m.get("value")) for l in links.values() for m in l.findall("inertial/mass"))
    wheels = []
    for j in root.findall("joint"):
        lim = j.find("limit")
        if j.get("type") != "continuous" or lim is None or lim.get("effort") is None:
            continue
        xyz = [float(v) for v in (j.find("origin").get("xyz") if j.find("origin") is not None else "0 0 0").split()]
        child = links[j.find("child").get("link")]
        cyl = child.find("collision/geometry/cylinder")
        wheels.append({"y": xyz[1], "x": xyz[0], "r": float(cyl.get("radius")),
                       "stall": float(lim.get("effort")), "speed": float(lim.get("velocity"))})
    left = [w for w in wheels if w["y"] > 0]
    right = [w for w in wheels if w["y"] < 0]
    if not left or len(left) != len(right) or len(left) + len(right) != len(wheels):
        die("%s: %d joints with a motor <limit>, not the same number on each side" % (path, len(wheels)))
    # b: half the track; a skid-steer robot's side drives its n wheels together (the loader's
    # stall torque, docs/URDF.md "The drive motors"): n times a joint's.
    n = len(left)
    b = 0.5 * (sum(w["y"] for w in left) / n - sum(w["y"] for w in right) / n)
    # The equivalent drive's half track chi b (RobotParameters::icr_expansion, docs/MODEL.md 17):
    # the root of the quasi-static spin's yaw moment, by bisection, independently of the C++.
    xm = sum(w["x"] for w in left) / n
    xs = [w["x"] - xm for w in left]
    chi = 1.0
    if n > 1:
        lo, hi = b, b + max(x * x for x in xs) / b
        for _ in range(200):
            mid = 0.5 * (lo + hi)
            f = sum((b * mid - (x * x + b * b)) / math.hypot(mid - b, x) for x in xs if math.hypot(mid - b, x) > 0)
            lo, hi = (mid, hi) if f < 0 else (lo, mid)
        chi = 0.5 * (lo + hi) / b
    return {"r": left[0]["r"], "b": b, "mass": mass, "stall": n * left[0]["stall"], "speed": left[0]["speed"],
            "per_side": n, "chi": chi}


def fig_gallery(robots, gtr, figdir):
    """One row per robot, one column per path: target D and P of both controllers."""
    fig, axs = plt.subplots(len(robots), len(GALLERY_TRAJ), figsize=(13, 3.6 * len(robots)))
    for i, (robot, info) in enumerate(robots):
        for j, (ex, title) in enumerate(GALLERY_TRAJ):
            ax = axs[i][j]
            a, f = gtr[(robot, ex, "asmc")], gtr[(robot, ex, "fl")]
            # The baseline wide and pale underneath, the ASMC thin on top: the
            # two paths are often within a few mm of each other.
            ax.plot(f["x_P"], f["y_P"], color=COLORS["fl"], lw=3.0, alpha=0.55, label="P, baseline (FL)")
            ax.plot(a["x_P"], a["y_P"], color=COLORS["asmc"], lw=1.1, label="P, SRWNN-ASMC")
            ax.plot(a["x_D"], a["y_D"], "--", color=COLORS["D"], lw=1.2, label="target D")
            ax.plot(a["x_D"][0], a["y_D"][0], "ko", ms=4, label="D at t = 0")
            ax.plot(a["x_P"][0], a["y_P"][0], "s", color="0.3", ms=4, label="P at t = 0")
            ax.set_aspect("equal", adjustable="datalim")
            ra = one(info["rows"], traj=ex, controller="asmc")
            rf = one(info["rows"], traj=ex, controller="fl")
            ax.set_title("%s, %s (%.0f s)\nsteady error: ASMC %s mm, FL %s mm" % (
                info["name"], title, a["t"][-1], mm(ra["steady_error#"]), mm(rf["steady_error#"])), fontsize=9.5)
            ax.set_xlabel("x (m)")
            ax.set_ylabel("y (m)")
            if i == 0 and j == 0:
                ax.legend(loc="best", fontsize=7.5)
    fig.suptitle("The gallery robots with the defaults (--fit-robot auto: the paper's paths scaled to each robot; "
                 "each panel in its own metres)", y=1.0)
    fig.tight_layout()
    return save(fig, figdir, "gallery_paths.png")


# ----------------------------------------------------------------- MuJoCo --
# The runs of figures.sh's MuJoCo grid: batches mujoco_<floor>_<part>.csv with
# their traces (every 10 ms) in traces/<batch>/, and one wmr_sim trace at every
# control period (traces/mujoco_circle_improved6_asmc.csv).
MJ_FLOORS = [("mu08", "μ 0.8, band μ 0.15"), ("mu3", "μ 3, no band")]
MJ_TRAJ = [("line", "line"), ("circle", "circle"), ("figure8", "figure-eight")]
# (key, label, batch part, controller, tau_max in the summary)
MJ_VARIANTS = [
    ("asmc_paper", "ASMC, paper settings (no limit)", "paper", "asmc", "inf"),
    ("asmc_paper6", "ASMC, paper settings, τ_max 6", "paper", "asmc", "6"),
    ("asmc_improved6", "ASMC, improved settings, τ_max 6", "improved", "asmc", "6"),
    ("fl", "fl (the paper's baseline), τ_max 6", "baselines", "fl", "6"),
    ("fl-i", "fl-i, τ_max 6", "baselines", "fl-i", "6"),
    ("backstepping", "backstepping, τ_max 6", "baselines", "backstepping", "6"),
    ("smc", "smc, τ_max 6", "baselines", "smc", "6"),
]
MJ_COLORS = {"asmc_paper6": "tab:blue", "asmc_improved6": "tab:green", "fl": "tab:orange", "fl-i": "tab:red",
             "backstepping": "tab:purple", "smc": "tab:brown"}


def mj_band(trace):
    """The default low-friction band, as scenario.cpp's patch_band computes it:
    the target's x at t = 10 s and 12 s, sorted, widened to at least 0.2 m."""
    t = trace["t"]
    xa = float(trace["x_D"][int(np.argmin(np.abs(t - 10.0)))])
    xb = float(trace["x_D"][int(np.argmin(np.abs(t - 12.0)))])
    x0, x1 = min(xa, xb), max(xa, xb)
    if x1 - x0 < 0.2:
        mid = 0.5 * (x0 + x1)
        x0, x1 = mid - 0.1, mid + 0.1
    return x0, x1


def mj_on_band(trace, band):
    """The time intervals in which the axle midpoint M is over the band."""
    on = (trace["x_M"] >= band[0]) & (trace["x_M"] <= band[1])
    t = trace["t"]
    out, start = [], None
    for i, v in enumerate(on):
        if v and start is None:
            start = t[i]
        if not v and start is not None:
            out.append((start, t[i]))
            start = None
    if start is not None:
        out.append((start, t[-1]))
    return out


def mj_shade_intervals(ax, intervals, label):
    for i, (a, b) in enumerate(intervals):
        ax.axvspan(a, b, color="0.8", alpha=0.6, lw=0, label=label if i == 0 else None)


def mj_slip_peaks(trace):
    """Peak |slip speed| after the first second: longitudinal (either wheel) and lateral (m/s)."""
    m = trace["t"] >= 1.0
    if not m.any():
        return float("nan"), float("nan")
    lon = np.nanmax(np.maximum(np.abs(trace["slip_rate_R"][m]), np.abs(trace["slip_rate_L"][m])))
    return float(lon), float(np.nanmax(np.abs(trace["slip_rate_lat"][m])))


def mj_load(D):
    """{(floor, traj, variant): {"row", "trace" (or None), "slip_lon", "slip_lat"}}, the τ_max 20 run, the band."""
    out = {}
    batches = {}
    for floor, _ in MJ_FLOORS:
        for part in ("paper", "improved", "baselines"):
            name = "mujoco_%s_%s" % (floor, part)
            batches[(floor, part)] = (name, read_rows(os.path.join(D, name + ".csv")))

    def load(name, r):
        path = os.path.join(D, "traces", name, "scenario_%06d.csv" % int(r["index"]))
        tr = read_trace(path) if os.path.exists(path) and os.path.getsize(path) > 0 else None
        lon, lat = mj_slip_peaks(tr) if tr is not None and len(tr["t"]) > 1 else (float("nan"), float("nan"))
        return {"row": r, "trace": tr, "slip_lon": lon, "slip_lat": lat}

    for floor, _ in MJ_FLOORS:
        for ex, _ in MJ_TRAJ:
            for key, _, part, ctrl, tau in MJ_VARIANTS:
                name, rows = batches[(floor, part)]
                rs = [r for r in pick(rows, traj=ex, controller=ctrl) if float(r["tau_max"]) == float(tau)]
                if len(rs) != 1:
                    die("%s: %d rows for %s %s tau_max %s, expected 1" % (name, len(rs), ex, ctrl, tau))
                out[(floor, ex, key)] = load(name, rs[0])
    t20 = load("mujoco_mu08_improved_tau20", one(read_rows(os.path.join(D, "mujoco_mu08_improved_tau20.csv")),
                                                    traj="circle"))
    bands = {}
    for ex, _ in MJ_TRAJ:
        tr = next((out[(f, ex, k)]["trace"] for f, _ in MJ_FLOORS for k, *_ in MJ_VARIANTS
                   if out[(f, ex, k)]["trace"] is not None and out[(f, ex, k)]["trace"]["t"][-1] >= 12.0), None)
        if tr is None:
            die("no MuJoCo trace of the %s reaches t = 12 s (the band's default needs the target at 10 s and 12 s)" % ex)
        bands[ex] = mj_band(tr)
    return out, t20, bands


def mj_short_outcome(r):
    if r["status"] == "diverged":
        return "diverged at %.1f s" % r["diverged_at#"]
    return r["status"]


def mj_rank(d):
    """Order for 'better': ok before lost before diverged, then the steady error."""
    r = d["row"]
    s = r["steady_error#"]
    return ({"ok": 0, "lost": 1}.get(r["status"], 2), s if s == s else float("inf"))


def fig_mujoco_paths(M, bands, figdir):
    fig, axs = plt.subplots(1, 2, figsize=(12, 5.6))
    keys = ["asmc_paper6", "asmc_improved6", "fl-i", "backstepping"]
    for ax, (floor, ftitle) in zip(axs, MJ_FLOORS):
        ref = M[(floor, "circle", "asmc_improved6")]["trace"]
        if floor == "mu08":
            ax.axvspan(bands["circle"][0], bands["circle"][1], color="0.8", alpha=0.6, lw=0,
                       label="band μ 0.15, x in [%.2f, %.2f] m" % bands["circle"])
        ax.plot(ref["x_D"], ref["y_D"], "--", color=COLORS["D"], lw=1.4, label="target D")
        for k in keys:
            d = M[(floor, "circle", k)]
            if d["trace"] is None:
                continue
            label = next(l for kk, l, *_ in MJ_VARIANTS if kk == k)
            ax.plot(d["trace"]["x_P"], d["trace"]["y_P"], color=MJ_COLORS[k], lw=1.1,
                    label="P, %s: %s mm" % (label, mm(d["row"]["steady_error#"])))
        ax.plot(ref["x_P"][0], ref["y_P"][0], "s", color="0.3", ms=5, label="P at t = 0")
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_title("MuJoCo, circle, floor %s (40 s; steady error in the legend)" % ftitle)
        ax.legend(loc="lower left", fontsize=7)
    fig.tight_layout()
    return save(fig, figdir, "mujoco_paths.png")


def fig_mujoco_errors(M, bands, figdir):
    fig, axs = plt.subplots(3, 1, figsize=(10, 9), sharex=True)
    keys = ["asmc_paper6", "asmc_improved6", "fl", "fl-i", "backstepping", "smc"]
    for ax, (ex, title) in zip(axs, MJ_TRAJ):
        ref = M[("mu08", ex, "asmc_improved6")]["trace"]
        if ref is not None:
            mj_shade_intervals(ax, mj_on_band(ref, bands[ex]), "M over the band (improved ASMC's run)")
        for k in keys:
            d = M[("mu08", ex, k)]
            if d["trace"] is None:
                continue
            label = next(l for kk, l, *_ in MJ_VARIANTS if kk == k)
            t = d["trace"]
            ax.semilogy(t["t"], np.maximum(np.hypot(t["e1"], t["e2"]), 1e-6), color=MJ_COLORS[k], lw=1.0, label=label)
        ax.set_ylabel("|e| (m)")
        ax.set_title("MuJoCo, %s, floor μ 0.8 with the band μ 0.15 at x in [%.2f, %.2f] m" % ((title,) + bands[ex]))
    axs[0].legend(loc="upper right", fontsize=7.5, ncol=2)
    axs[-1].set_xlabel("time t (s)")
    fig.tight_layout()
    return save(fig, figdir, "mujoco_errors.png")


def fig_mujoco_slip(tr, band, figdir):
    fig, axs = plt.subplots(2, 1, figsize=(10, 6.4), sharex=True)
    on = mj_on_band(tr, band)
    m = tr["t"] >= 1.0
    for ax in axs:
        mj_shade_intervals(ax, on, "M over the band (x in [%.2f, %.2f] m)" % band)
        for key, label in (("slip_rate_R", "slip_rate_R (right wheel, longitudinal)"),
                           ("slip_rate_L", "slip_rate_L (left wheel, longitudinal)"),
                           ("slip_rate_lat", "slip_rate_lat (lateral)")):
            ax.plot(tr["t"], tr[key], lw=0.9, label=label)
        ax.set_ylabel("slip speed (m/s)")
    lim = 1.15 * max(np.nanmax(np.abs(tr[k][m])) for k in ("slip_rate_R", "slip_rate_L", "slip_rate_lat"))
    axs[1].set_ylim(-lim, lim)
    axs[1].set_xlim(0, tr["t"][-1])
    axs[0].set_title("MuJoCo, circle, floor μ 0.8 with the band μ 0.15: the measured slip speeds "
                     "(improved ASMC, τ_max 6; every 1 ms)")
    axs[1].set_title("the same, y range of t ≥ 1 s")
    axs[0].legend(loc="upper right", fontsize=7.5)
    axs[1].set_xlabel("time t (s)")
    fig.tight_layout()
    return save(fig, figdir, "mujoco_slip.png")


def mujoco_section(D, figdir, figs):
    """The MuJoCo figures, and RESULTS.md's lines on them (templates/results-mujoco.md)."""
    M, t20, bands = mj_load(D)
    sim = read_trace(os.path.join(D, "traces", "mujoco_circle_improved6_asmc.csv"))
    # Cross-check: the wmr_sim trace (1 kHz) and the batch row are the same run.
    row = M[("mu08", "circle", "asmc_improved6")]["row"]
    duration = float(row["duration"])
    _, e5 = tail_means(sim, 5.0, duration)
    sim_rel = abs(e5 - row["steady_error#"]) / row["steady_error#"]
    if sim_rel > 0.05:
        die("MuJoCo circle improved ASMC: mean |e| over the last 5 s is %.6g in the wmr_sim trace but %.6g in the "
            "wmr_batch row" % (e5, row["steady_error#"]))
    sim_lon, sim_lat = mj_slip_peaks(sim)
    on = mj_on_band(sim, bands["circle"])
    figs["mujoco_paths"] = fig_mujoco_paths(M, bands, figdir)
    figs["mujoco_errors"] = fig_mujoco_errors(M, bands, figdir)
    figs["mujoco_slip"] = fig_mujoco_slip(sim, bands["circle"], figdir)

    def cell(d):
        r = d["row"]
        return "%s / %s / %s (%s), %s" % (mm(r["steady_error#"]), g3(r["max_torque_after#"]),
                                          g3(d["slip_lon"]), g3(d["slip_lat"]), mj_short_outcome(r))

    rows = []
    for floor, ftitle in MJ_FLOORS:
        for key, label, *_ in MJ_VARIANTS:
            rows.append([ftitle, label] + [cell(M[(floor, ex, key)]) for ex, _ in MJ_TRAJ])
    tab = table(["floor", "controller"] +
                ["%s: steady error (mm) / max \\|τ\\| after 1 s (N m) / peak slip speed after 1 s, longitudinal "
                 "(lateral) (m/s), outcome" % t for _, t in MJ_TRAJ], rows)

    # The verdict, per (floor, path) case: 6 cases.
    cases = [(f, ex) for f, _ in MJ_FLOORS for ex, _ in MJ_TRAJ]
    n = len(cases)

    def beats(a, b):
        return mj_rank(a) < mj_rank(b)

    def rng(key_or_fn):
        v = [(key_or_fn(c) if callable(key_or_fn) else M[c + (key_or_fn,)])["row"]["steady_error#"] for c in cases]
        v = finite(v)
        if not v:
            return "n/a"
        return mm(min(v)) if mm(min(v)) == mm(max(v)) else "%s-%s" % (mm(min(v)), mm(max(v)))

    def n_ok(key):
        return sum(M[c + (key,)]["row"]["status"] == "ok" for c in cases)

    paper6_vs_fl = sum(beats(M[c + ("asmc_paper6",)], M[c + ("fl",)]) for c in cases)
    improved_vs_fl = sum(beats(M[c + ("asmc_improved6",)], M[c + ("fl",)]) for c in cases)
    improved_vs_fli = sum(beats(M[c + ("asmc_improved6",)], M[c + ("fl-i",)]) for c in cases)
    improved_vs_bs = sum(beats(M[c + ("asmc_improved6",)], M[c + ("backstepping",)]) for c in cases)
    paper6_vs_fli = sum(beats(M[c + ("asmc_paper6",)], M[c + ("fl-i",)]) for c in cases)
    paper6_vs_bs = sum(beats(M[c + ("asmc_paper6",)], M[c + ("backstepping",)]) for c in cases)
    div_nolimit = sum(M[c + ("asmc_paper",)]["row"]["status"] == "diverged" for c in cases)
    r20 = t20["row"]
    r6 = M[("mu08", "circle", "asmc_improved6")]["row"]
    slip6 = M[("mu08", "circle", "asmc_improved6")]["slip_lon"]
    band = {"band_%s_%d" % (ex, i): "%.2f" % bands[ex][i] for ex in ("line", "circle", "figure8") for i in (0, 1)}
    return render_block(
        "results-mujoco.md", table=tab, n=n,
        advantage=("the advantage holds" if paper6_vs_fl == n else "the advantage does not hold" if paper6_vs_fl == 0
                   else "the advantage holds in %d of %d cases only" % (paper6_vs_fl, n)),
        paper6_vs_fl=paper6_vs_fl, paper6_range=rng("asmc_paper6"), fl_range=rng("fl"),
        improved_range=rng("asmc_improved6"), improved_vs_fl=improved_vs_fl, fli_range=rng("fl-i"),
        backstepping_range=rng("backstepping"), paper6_vs_fli=paper6_vs_fli, paper6_vs_bs=paper6_vs_bs,
        improved_vs_fli=improved_vs_fli, improved_vs_bs=improved_vs_bs, div_nolimit=div_nolimit,
        lost_in_others="" if n_ok("asmc_paper") else " and are lost in the others",
        outcome_tau20=mj_short_outcome(r20), steady_tau20=mm(r20["steady_error#"]),
        after1s_tau20=g3(r20["max_torque_after#"]), slip_tau20=g3(t20["slip_lon"]),
        outcome_tau6=mj_short_outcome(r6), steady_tau6=mm(r6["steady_error#"]),
        after1s_tau6=g3(r6["max_torque_after#"]), slip_tau6=g3(slip6),
        comparison=((": the same steady error" if mm(r20["steady_error#"]) == mm(r6["steady_error#"]) else "") +
                    (", a peak slip speed %s times lower" % g3(t20["slip_lon"] / slip6) if t20["slip_lon"] > slip6
                     else "")),
        sim_agree_pct="%.2g" % (100 * sim_rel), sim_slip_lon=g3(sim_lon), sim_slip_lat=g3(sim_lat),
        on_band=", ".join("%.1f-%.1f s" % iv for iv in on) if on else "no interval",
        fig_paths=figs["mujoco_paths"], fig_errors=figs["mujoco_errors"], fig_slip=figs["mujoco_slip"], **band)


# ------------------------------------------------------- skid steer --
# figures.sh's batch skid_steer.csv: the gallery's skid-steer robots on the
# friction plant and MuJoCo, three paths, every controller, the defaults.
def skid_steer_section(D):
    """RESULTS.md lines: the skid-steer robots where the floor decides the skid."""
    rows = read_rows(os.path.join(D, "skid_steer.csv"))
    robots = []
    for r in rows:
        name = os.path.basename(r["robot"]).replace(".urdf", "")
        r["robot_name"] = name
        if name not in robots:
            robots.append(name)
    body, okc, total = [], 0, 0
    for name in robots:
        for plant in ("friction", "mujoco"):
            for ex, title in GALLERY_TRAJ:
                cells = [ROBOT_NAMES.get(name, name), plant, title]
                for ctrl in SKID_CONTROLLERS:
                    hit = [r for r in rows if r["robot_name"] == name and r["plant"] == plant and r["traj"] == ex
                           and r["controller"] == ctrl]
                    if len(hit) != 1:
                        die("skid_steer: %d rows for %s %s %s %s" % (len(hit), name, plant, ex, ctrl))
                    r = hit[0]
                    total += 1
                    okc += r["status"] == "ok"
                    cells.append("%s, %s" % (r["status"], mm(r["steady_error#"])))
                body.append(cells)
    return render_block("results-skid-steer.md", controllers=",".join(SKID_CONTROLLERS), n_ok=okc, n_runs=total,
                        table=table(["robot", "plant", "path"] + SKID_CONTROLLERS, body))


# ------------------------------------------------------- MuJoCo gallery --
# figures.sh's batches mujoco_gallery_<robot>.csv: each gallery robot on
# --plant mujoco, circle (scaled by --fit-robot auto), every controller, with
# the stall torque as --tau-max and without.
MJG_CONTROLLERS = [("asmc", "SRWNN-ASMC"), ("fl", "fl"), ("fl-i", "fl-i"), ("backstepping", "backstepping"),
                   ("smc", "smc")]


def mujoco_gallery_section(D, robots_dir, robots):
    """RESULTS.md lines: the gallery robots on MuJoCo (templates/results-mujoco-gallery.md)."""
    rows = []
    for robot in robots:
        info = read_urdf(os.path.join(robots_dir, robot + ".urdf"))
        runs = read_rows(os.path.join(D, "mujoco_gallery_%s.csv" % robot))
        for ctrl, label in MJG_CONTROLLERS:
            limited = [r for r in pick(runs, controller=ctrl) if r["tau_max"] != "inf"]
            if len(limited) != 1 or not close(limited[0]["tau_max#"], info["stall"], 1e-9):
                die("mujoco_gallery_%s: %s: no single run with --tau-max = the stall torque %g N m" %
                    (robot, ctrl, info["stall"]))
            free = one(runs, controller=ctrl, tau_max="inf")
            cells = [ROBOT_NAMES.get(robot, robot) + " (stall %s N m)" % g3(info["stall"]), label]
            for r in (limited[0], free):
                cells.append("%s, %s" % (mm(r["steady_error#"]), mj_short_outcome(r)))
            rows.append(cells)
    tab = table(["robot", "controller", "τ_max = stall torque: steady error (mm), outcome",
                 "no torque limit (`--tau-max inf`): steady error (mm), outcome"], rows)
    same = sum(r[2] == r[3] for r in rows)
    lost = [r for r in rows if ", ok" not in r[2] or ", ok" not in r[3]]
    not_ok = ("Every run settles." if not lost else
              "Not ok: %s. The circle crosses the default band once per lap: at the paper's rate from about 10 s to "
              "15 s and again at 35-40 s, the last 5 s, in which a run must stay below the settle threshold and the "
              "steady error is measured (docs/MUJOCO.md, \"The gallery robots\")."
              % ", ".join(sorted({"%s %s" % (r[0].split(" (")[0], r[1]) for r in lost})))
    return render_block("results-mujoco-gallery.md", table=tab, n_same=same, n_runs=len(rows), not_ok=not_ok)


# ---------------------------------------------------------------- traction --
# figures.sh's traction runs (issue 16): batches traction_<plant>.csv and
# traction_<plant>_improved.csv (friction, mujoco; line, circle, figure-eight;
# the default floor mu 0.8 with the mu 0.15 band; the paper's tau_d; no torque
# limit; --traction on,off), the wmr_sim traces of the ASMC on the circle
# (traces/traction/<plant>_circle_asmc_<on|off>.csv) and the agreement runs
# (traces/traction/agree_<plant>_<traj>_<ctrl>_<tau_max>.csv, 10 s).
TR_PLANTS = [("friction", "friction-limited plant (`--plant friction`)"), ("mujoco", "MuJoCo (`--plant mujoco`)")]
TR_TRAJ = MJ_TRAJ
# (key, label, batch suffix, controller)
TR_CTRL = [
    ("asmc", "asmc (paper gains)", "", "asmc"),
    ("asmc_improved", "asmc, improved settings without τ_max", "_improved", "asmc"),
    ("asmc-paper", "asmc-paper (never traction control)", "", "asmc-paper"),
    ("fl", "fl", "", "fl"),
    ("fl-i", "fl-i", "", "fl-i"),
    ("backstepping", "backstepping", "", "backstepping"),
    ("smc", "smc", "", "smc"),
]
TR_BASELINES = ("fl", "fl-i", "backstepping", "smc")


def tr_load(D):
    """{(plant, traj, ctrl key, "on"/"off"): summary row}."""
    out = {}
    for plant, _ in TR_PLANTS:
        for suffix in ("", "_improved"):
            rows = read_rows(os.path.join(D, "traction_%s%s.csv" % (plant, suffix)))
            for key, _, suf, ctrl in TR_CTRL:
                if suf != suffix:
                    continue
                for ex, _ in TR_TRAJ:
                    for on in ("on", "off"):
                        out[(plant, ex, key, on)] = one(rows, traj=ex, controller=ctrl, traction=on)
    return out


def tr_outcome(r):
    if r["status"] == "diverged":
        why = r.get("failure", "")
        return "**diverged** at %.3f s%s" % (r["diverged_at#"], (": " + why) if why else "")
    return r["status"] if r["status"] == "ok" else "**%s**" % r["status"]


def tr_cell(plant, r):
    support = ("pitch %s°" % g3(math.degrees(r["max_abs_pitch#"])) if plant == "mujoco"
               else "min load %s N" % g3(r["min_normal_load#"]))
    if plant == "mujoco":
        support += ", min load %s N" % g3(r["min_normal_load#"])
    return "%s / %s, %s / %s / %s, %s" % (mm(r["steady_error#"]), g3(r["max_slip_after_1s#"]),
                                          g3(r["mean_slip_after_1s#"]), support, g3(r["max_abs_torque#"]),
                                          tr_outcome(r))


def fig_traction(plant, title, on, off, figdir, why=("", "")):
    """why: wmr_sim's DIVERGED text of each run (or "")."""
    fig, axs = plt.subplots(3, 2, figsize=(12, 8.6), sharex=True)
    for col, (name, tr) in enumerate((("traction control on", on), ("traction control off", off))):
        t = tr["t"]
        mk = dict(marker="o", ms=3) if len(t) < 50 else {}  # a run that ended at once: its few samples as dots
        ax = axs[0][col]
        ax.plot(t, tr["slip_rate_R"], lw=0.9, label="slip_rate_R", **mk)
        ax.plot(t, tr["slip_rate_L"], lw=0.9, label="slip_rate_L", **mk)
        ax.plot(t, tr["slip_rate_lat"], lw=0.9, label="slip_rate_lat", **mk)
        ax.axhline(0.5, color="0.4", ls=":", lw=0.9, label="±0.5 m/s (the goal after 1 s)")
        ax.axhline(-0.5, color="0.4", ls=":", lw=0.9)
        ax.set_ylabel("slip speed (m/s)")
        ax.set_title("%s, circle, ASMC, %s (ends at %.2f s)%s" % (title, name, t[-1], ("\n" + why[col]) if why[col] else ""),
                     fontsize=9)
        ax = axs[1][col]
        ax.plot(t, tr["tau_R"], lw=0.9, label="τ_R", **mk)
        ax.plot(t, tr["tau_L"], lw=0.9, label="τ_L", **mk)
        ax.set_ylabel("torque (N m)")
        ax = axs[2][col]
        for k, lab in (("load_R", "N_R"), ("load_L", "N_L"), ("load_caster", "N_caster")):
            if k in tr and np.isfinite(tr[k]).any():
                ax.plot(t, tr[k], lw=0.9, label=lab, **mk)
        ax.axhline(0, color="black", lw=0.8)
        ax.set_ylabel("normal load (N)")
        ax.set_xlabel("time t (s)")
        for a in axs[:, col]:
            a.legend(loc="upper right", fontsize=7)
    # The y range of the slip speeds: that of t >= 1 s, so the start's spin does not flatten the rest.
    for col, tr in enumerate((on, off)):
        m = tr["t"] >= 1.0
        if m.any():
            lim = max(0.6, 1.15 * max(np.nanmax(np.abs(tr[k][m])) for k in ("slip_rate_R", "slip_rate_L", "slip_rate_lat")))
            axs[0][col].set_ylim(-lim, lim)
    fig.tight_layout()
    return save(fig, figdir, "traction_%s.png" % plant)


def tr_pose_diff(D, ex, ctrl, lim, on):
    """|Δp_M| (m), |Δθ| (rad) between the friction and the paper's plant at the last row, and the
    friction run's last time (shorter: it diverged)."""
    a = read_trace(os.path.join(D, "traces", "traction", "agree_friction_%s_%s_%s_%s.csv" % (ex, ctrl, lim, on)))
    b = read_trace(os.path.join(D, "traces", "traction", "agree_paper_%s_%s_%s.csv" % (ex, ctrl, lim)))
    ta = np.atleast_1d(a["t"])
    if len(ta) != len(np.atleast_1d(b["t"])):
        return float("nan"), float("nan"), float(ta[-1])
    dp = math.hypot(a["x_M"][-1] - b["x_M"][-1], a["y_M"][-1] - b["y_M"][-1])
    dth = abs(a["theta"][-1] - b["theta"][-1])
    return dp, dth, float(ta[-1])


def traction_section(D, figdir, figs):
    """The traction figures, and RESULTS.md's lines on them (templates/results-traction.md)."""
    T = tr_load(D)
    for plant, title in TR_PLANTS:
        on = read_trace(os.path.join(D, "traces", "traction", "%s_circle_asmc_on.csv" % plant))
        off = read_trace(os.path.join(D, "traces", "traction", "%s_circle_asmc_off.csv" % plant))
        why = []
        for v in ("on", "off"):
            log = os.path.join(D, "traces", "traction", "%s_circle_asmc_%s.log" % (plant, v))
            m = re.search(r"(DIVERGED at t = [^,]*)", open(log).read()) if os.path.exists(log) else None
            why.append(m.group(1) if m else "")
        figs["traction_" + plant] = fig_traction(plant, title.split(" (")[0], on, off, figdir, why)

    tabs = {}
    for plant, title in TR_PLANTS:
        rows = []
        for key, label, *_ in TR_CTRL:
            for on in ("on", "off"):
                rows.append([label, on] + [tr_cell(plant, T[(plant, ex, key, on)]) for ex, _ in TR_TRAJ])
        support = "peak \\|pitch\\| (°), min normal load (N)" if plant == "mujoco" else "min normal load (N)"
        tabs[plant] = table(["controller", "traction"] +
                            ["%s: steady error (mm) / slip speed after 1 s, peak, mean (m/s) / %s / peak \\|τ\\| "
                             "(N m), outcome" % (t, support) for _, t in TR_TRAJ], rows)

    # The goals, with traction control on (asmc-paper never has it: left out of the goals).
    with_tc = [k for k, *_ in TR_CTRL if k != "asmc-paper"]
    cases = [(p, ex) for p, _ in TR_PLANTS for ex, _ in TR_TRAJ]
    runs_on = [(p, ex, k, T[(p, ex, k, "on")]) for p, ex in cases for k in with_tc]
    bad = [(p, ex, k, r) for p, ex, k, r in runs_on if r["status"] != "ok"]

    def name(p, ex, k):
        return "%s %s %s" % (p, dict(TR_TRAJ)[ex], k)

    def diagnose(p, ex, k, r):
        """What the run's trace (the improved ASMC's batch keeps them) shows: the share of t >= 1 s with a
        wheel off the floor (load 0), the peak wheel speed, the peak pitch."""
        if k != "asmc_improved":
            return ""
        path = os.path.join(D, "traces", "traction", "%s_improved" % p, "scenario_%06d.csv" % int(r["index"]))
        if not os.path.exists(path) or os.path.getsize(path) == 0:
            return ""
        t = read_trace(path)
        m = t["t"] >= 1.0
        lift = (np.minimum(t["load_R"], t["load_L"]) <= 0)[m]
        first = t["t"][m][np.argmax(lift)] if lift.any() else float("nan")
        return (" (its trace: a wheel's normal load is 0 in %.0f%% of t ≥ 1 s, first at %.1f s; wheel speed up to "
                "%s rad/s, the lifted wheel spun by τ_d while traction control holds its command near 0; peak "
                "pitch %s°)" % (100.0 * lift.mean(), first, g3(float(np.nanmax(np.abs(np.concatenate(
                    [t["phidot_R"], t["phidot_L"]]))))), g3(math.degrees(r["max_abs_pitch#"]))))

    F = {}  # the fields of templates/results-traction.md
    F.update(goal1="met" if not bad else "missed", n_on_ok=len(runs_on) - len(bad), n_on=len(runs_on),
             n_controllers=len(with_tc),
             goal1_not_ok="" if not bad else "; not ok: " + "; ".join(
                 "%s: %s%s" % (name(p, ex, k), tr_outcome(r).replace("**", ""), diagnose(p, ex, k, r))
                 for p, ex, k, r in bad))
    off_bad = sum(T[(p, ex, k, "off")]["status"] != "ok" for p, ex in cases for k in with_tc)
    F["n_off_bad"] = off_bad

    g2_rows = []
    g2_met = 0
    for p, ex in cases:
        a = T[(p, ex, "asmc", "on")]
        ai = T[(p, ex, "asmc_improved", "on")]
        best_base = min((T[(p, ex, b, "on")] for b in TR_BASELINES),
                        key=lambda r: (r["status"] != "ok", r["steady_error#"] if r["steady_error#"] == r["steady_error#"] else float("inf")))
        bb = next(b for b in TR_BASELINES if T[(p, ex, b, "on")] is best_base)
        ok = a["status"] == "ok" and best_base["steady_error#"] == best_base["steady_error#"] and \
            a["steady_error#"] < best_base["steady_error#"] or (a["status"] == "ok" and best_base["status"] != "ok")
        g2_met += ok
        g2_rows.append("%s %s: asmc %s mm (improved %s mm) against the best baseline %s %s mm%s" % (
            p, dict(TR_TRAJ)[ex], mm(a["steady_error#"]), mm(ai["steady_error#"]), bb, mm(best_base["steady_error#"]),
            "" if ok or not (a["steady_error#"] == a["steady_error#"] and best_base["steady_error#"] == best_base["steady_error#"])
            else " (%.1fx)" % (a["steady_error#"] / best_base["steady_error#"])))
    imp_met = 0
    for p, ex in cases:
        ai = T[(p, ex, "asmc_improved", "on")]
        imp_met += ai["status"] == "ok" and all(
            T[(p, ex, b, "on")]["status"] != "ok" or ai["steady_error#"] < T[(p, ex, b, "on")]["steady_error#"]
            for b in TR_BASELINES)
    F.update(goal2="met" if g2_met == len(cases) else "missed", n_goal2=g2_met, n_cases=len(cases),
             goal2_cases="; ".join(g2_rows), n_improved_best=imp_met)

    slips = [(r["max_slip_after_1s#"], name(p, ex, k)) for p, ex, k, r in runs_on if r["max_slip_after_1s#"] == r["max_slip_after_1s#"]]
    over = sorted([s for s in slips if s[0] >= 0.5], reverse=True)
    F.update(goal3="met" if not over else "missed", slip_peak=g3(max(slips)[0]) if slips else "n/a",
             slip_peak_run=max(slips)[1] if slips else "", n_slip_under=len(slips) - len(over), n_slip=len(slips),
             slip_over="" if not over else "; over: " + ", ".join("%s %s m/s" % (n_, g3(v)) for v, n_ in over),
             slip_peak_off=g3(fmax([T[(p, ex, k, "off")]["max_slip_after_1s#"] for p, ex in cases for k in with_tc])))

    def loads(p, on):
        v = [(T[(p, ex, k, on)]["min_normal_load#"], name(p, ex, k)) for ex, _ in TR_TRAJ for k in with_tc]
        return [x for x in v if x[0] == x[0]]

    fl_on, mj_on = loads("friction", "on"), loads("mujoco", "on")
    zero = [x for x in fl_on + mj_on if x[0] <= 0]
    tipped = [(p, ex, k, r) for p, ex, k, r in runs_on if r.get("failure")]
    pitch_on = fmax([T[(p, ex, k, "on")]["max_abs_pitch#"] for p, ex in cases if p == "mujoco" for k in with_tc])
    pitch_off = fmax([T[(p, ex, k, "off")]["max_abs_pitch#"] for p, ex in cases if p == "mujoco" for k in with_tc])
    F.update(goal4="met" if not zero and not tipped else "missed",
             load_friction=g3(min(fl_on)[0]) if fl_on else "n/a", load_friction_run=min(fl_on)[1] if fl_on else "",
             load_mujoco=g3(min(mj_on)[0]) if mj_on else "n/a", load_mujoco_run=min(mj_on)[1] if mj_on else "",
             n_tipped=len(tipped), pitch_on=g3(math.degrees(pitch_on)), pitch_off=g3(math.degrees(pitch_off)))
    mjt = read_trace(os.path.join(D, "traces", "traction", "mujoco_circle_asmc_on.csv"))
    mm_ = mjt["t"] >= 1.0
    zero_share = float((np.minimum(np.minimum(mjt["load_R"], mjt["load_L"]), mjt["load_caster"])[mm_] <= 0).mean())
    F.update(pitch_circle=g3(math.degrees(T[("mujoco", "circle", "asmc", "on")]["max_abs_pitch#"])),
             zero_share="%.1f" % (100.0 * zero_share))
    tipped_off = [(p, ex, k) for p, ex in cases for k in with_tc if T[(p, ex, k, "off")].get("failure")]
    F["n_tipped_off"] = len(tipped_off)

    # Agreement 1: friction plant against MuJoCo, the same runs.
    agree_rows = []
    ratios = []
    for key, label, *_ in TR_CTRL:
        for on in ("on", "off"):
            cells = [label, on]
            for ex, _ in TR_TRAJ:
                a, b = T[("friction", ex, key, on)], T[("mujoco", ex, key, on)]
                cells.append("%s (%s) / %s (%s)" % (mm(a["steady_error#"]), a["status"], mm(b["steady_error#"]),
                                                    b["status"]))
                if a["status"] == "ok" and b["status"] == "ok":
                    ratios.append(a["steady_error#"] / b["steady_error#"])
            agree_rows.append(cells)
    F["table_agree"] = table(["controller", "traction"] + ["%s: steady error (mm), friction / MuJoCo" % t
                                                           for _, t in TR_TRAJ], agree_rows)
    both_ok = len(ratios)
    F.update(n_pairs=both_ok, ratio_median=g3(float(np.median(ratios))) if ratios else "n/a",
             ratio_min=g3(min(ratios)) if ratios else "n/a", ratio_max=g3(max(ratios)) if ratios else "n/a")

    # Agreement 2: friction plant at mu 3 against the paper's plant with slip off.
    rows2 = []
    variants = [("inf", "off"), ("inf", "on"), ("6", "off")]
    worst = {v: 0.0 for v in variants}
    ended = {v: 0 for v in variants}
    for ex, t in TR_TRAJ:
        for ctrl in ("asmc", "fl"):
            cells = [t, ctrl]
            for v in variants:
                dp, dth, tend = tr_pose_diff(D, ex, ctrl, *v)
                if dp == dp:
                    worst[v] = max(worst[v], dp)
                    cells.append("%s mm, %s mrad" % (mm(dp), g3(1e3 * dth)))
                else:
                    ended[v] += 1
                    cells.append("n/a: the friction run diverged at %.3f s" % (tend + 1e-3))
            rows2.append(cells)
    F["table_agree_high_mu"] = table(["path", "controller", "no torque limit, traction off: \\|Δp_M\\|, \\|Δθ\\| at t = 10 s",
                                      "no torque limit, traction on (friction plant): \\|Δp_M\\|, \\|Δθ\\|",
                                      "`--tau-max 6`, traction off: \\|Δp_M\\|, \\|Δθ\\|"], rows2)

    def worst_text(v):
        n_ = len(TR_TRAJ) * 2
        if ended[v] == n_:
            return "every friction run diverged"
        return "largest %s mm%s" % (mm(worst[v]), "" if not ended[v] else " (%d of %d friction runs diverged)" % (ended[v], n_))

    F.update(agree_inf_off=worst_text(("inf", "off")), agree_inf_on=worst_text(("inf", "on")),
             agree_6_off=worst_text(("6", "off")))
    for plant, _ in TR_PLANTS:
        F["table_" + plant] = tabs[plant]
        F["fig_" + plant] = figs["traction_" + plant]
    return render_block("results-traction.md", **F)


# ------------------------------------------------------------------- main --
def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--data", required=True)
    ap.add_argument("--figures", required=True)
    ap.add_argument("--results", required=True)
    ap.add_argument("--readme", required=True)
    ap.add_argument("--robots", required=True, help="the gallery's URDF directory (data/robots)")
    ap.add_argument("--only-traction", metavar="OUT.md",
                    help="only the traction section: its figures, and its RESULTS.md text to OUT.md "
                         "(--results and --readme untouched)")
    a = ap.parse_args()
    D = a.data
    os.makedirs(a.figures, exist_ok=True)
    if a.only_traction:
        figs = {}
        tr_results = traction_section(D, a.figures, figs)
        with open(a.only_traction, "w") as f:
            f.write(tr_results + "\n")
        print("make_figures: %d figures in %s, %s" % (len(figs), a.figures, a.only_traction))
        return

    with open(a.readme) as f:
        readme = f.read()
    if BEGIN not in readme or END not in readme or readme.index(BEGIN) > readme.index(END):
        die("%s lacks the markers %s and %s (in this order) between which the results go" % (a.readme, BEGIN, END))

    settings = dict(line.strip().split("=", 1) for line in open(os.path.join(D, "settings.txt")) if "=" in line)
    tau_max = float(settings["TAU_MAX"])
    improved_text = "K = %s, Λ = %s, Γ = %s, σ = %s, input scale [%s], τ_max = %s N m" % (
        settings["K"], settings["LAMBDA"], settings["GAMMA"], settings["SIGMA"],
        settings["INPUT_SCALE"].replace(" ", ", "), settings["TAU_MAX"])
    improved_flags = "`--gain-k %s --lambda %s --gamma %s --sigma %s --input-scale %s --tau-max %s`" % (
        settings["K"], settings["LAMBDA"], settings["GAMMA"], settings["SIGMA"], settings["INPUT_SCALE"],
        settings["TAU_MAX"])

    # Traces.
    tr = {}
    for ex, _ in EXAMPLES:
        for setting in ("paper", "improved"):
            for ctrl in ("asmc", "fl"):
                tr[(ex, setting, ctrl)] = read_trace(os.path.join(D, "traces", "%s_%s_%s.csv" % (ex, setting, ctrl)))

    B = {name: read_rows(os.path.join(D, name + ".csv")) for name in (
        "paper", "improved", "slips_off", "disturbance_off", "mhat_exact", "encoders", "improved_slips_off",
        "improved_disturbance_off", "improved_mhat_exact", "improved_encoders", "improved_encoders_slips_off",
        "improved_no_limit", "paper_init",
        "improved_paper_init", "wavelets", "sweep_k", "sweep_gamma", "sweep_sigma", "sweep_k_improved",
        "random_paper", "random_improved")}
    OAT = [("gain-k", "K", "gain_k1"), ("lambda", "Λ", "lambda1"), ("gamma", "Γ", "gamma"), ("sigma", "σ", "sigma"),
           ("input-scale", "input scale", None), ("tau-max", "τ_max (N m)", "tau_max"),
           ("product-nodes", "product nodes", "product_nodes")]
    for knob, _, _ in OAT:
        B["oat_" + knob] = read_rows(os.path.join(D, "oat_%s.csv" % knob))
    duration = float(B["paper"][0]["duration"])

    # Cross-checks: the wmr_sim traces and the wmr_batch rows describe the same runs.
    worst = 0.0
    for ex, _ in EXAMPLES:
        for setting in ("paper", "improved"):
            for ctrl in ("asmc", "fl"):
                row = one(B[setting], traj=ex, controller=ctrl)
                _, e5 = tail_means(tr[(ex, setting, ctrl)], 5.0, duration)
                rel = abs(e5 - row["steady_error#"]) / row["steady_error#"]
                worst = max(worst, rel)
                if rel > 0.05:
                    die("%s %s %s: mean |e| over the last 5 s is %.6g in the wmr_sim trace (100 Hz) but %.6g in "
                        "the wmr_batch row (1 kHz)" % (ex, setting, ctrl, e5, row["steady_error#"]))

    # Sweeps with their traces: mean |s| and |e| over the last 10 s.
    def sweep_points(name, column):
        pts = {}
        rows = B[name]
        for r in rows:
            trace = os.path.join(D, "traces", name, "scenario_%06d.csv" % int(r["index"]))
            d = {"row": r, "s10": float("nan"), "e10": float("nan"), "s5": float("nan")}
            if r["status"] != "diverged":  # a lost run has its tail too; a diverged one stops early
                t = read_trace(trace)
                d["s10"], d["e10"] = tail_means(t, 10.0, duration)
                d["s5"], _ = tail_means(t, 5.0, duration)
            pts.setdefault(r["traj"], {})[float(r[column])] = d
        return pts

    ksw = {"paper": sweep_points("sweep_k", "gain_k1"), "improved": sweep_points("sweep_k_improved", "gain_k1")}
    gsw = sweep_points("sweep_gamma", "gamma")
    ssw = sweep_points("sweep_sigma", "sigma")
    ks = sorted(ksw["paper"]["line"])
    ks_int = [int(k) if float(k).is_integer() else k for k in ks]
    for setting in ksw:
        for ex in ksw[setting]:
            ksw[setting][ex] = {int(k) if float(k).is_integer() else k: v for k, v in ksw[setting][ex].items()}

    # Figures.
    figs = {}
    figs["slips"] = fig_slips(tr[("line", "paper", "asmc")], a.figures)
    for ex, title in EXAMPLES:
        figs[ex + "_paths"] = fig_paths(ex, title, tr, a.figures, improved_text)
        figs[ex + "_errors"] = fig_errors(ex, title, tr, a.figures)
        figs[ex + "_torques"] = fig_torques(ex, title, tr, a.figures, tau_max)
        figs[ex + "_network"] = fig_network(ex, title, tr, a.figures)
    figs["k_sweep"] = fig_k_sweep(ks_int, ksw, a.figures)
    figs["gamma_sigma"] = fig_gamma_sigma(gsw, ssw, a.figures)

    # Gallery: the robots' numbers from their URDF (b checked against wmr_sim's
    # fit-robot line, the motors against wmr_batch's summary), the runs from
    # wmr_batch, the paths from wmr_sim.
    gallery = []
    gtr = {}
    gworst = 0.0
    for robot in [l.strip() for l in open(os.path.join(D, "gallery.txt")) if l.strip()]:
        info = read_urdf(os.path.join(a.robots, robot + ".urdf"))
        info["name"] = ROBOT_NAMES.get(robot, robot)
        info["rows"] = read_rows(os.path.join(D, "gallery_%s.csv" % robot))
        info["fit"] = {}
        for ex, _ in GALLERY_TRAJ:
            for ctrl in ("asmc", "fl"):
                base = os.path.join(D, "traces", "gallery", "%s_%s_%s" % (robot, ex, ctrl))
                gtr[(robot, ex, ctrl)] = read_trace(base + ".csv")
                log = open(base + ".log").read()
                m = re.search(r"fit-robot: (.*)", log)
                info["fit"][(ex, ctrl)] = m.group(1) if m else "(no fit: Table 1's robot)"
                mb = re.search(r"\(b ([0-9.e+-]+) m /", log)
                if mb and not close(float(mb.group(1)), info["chi"] * info["b"], 0.01):
                    die("%s: b is %s m in wmr_sim's fit-robot line, %g m (chi %g times b) in the URDF" % (
                        robot, mb.group(1), info["chi"] * info["b"], info["chi"]))
                row = one(info["rows"], traj=ex, controller=ctrl)
                if not (close(row["motor_stall_torque#"], info["stall"], 1e-9) and
                        close(row["motor_no_load_speed#"], info["speed"], 1e-9)):
                    die("%s: the motors in wmr_batch's summary (%s N m, %s rad/s) are not the URDF's (%g, %g)" % (
                        robot, row["motor_stall_torque"], row["motor_no_load_speed"], info["stall"], info["speed"]))
                if row["status"] != "diverged":
                    _, e5 = tail_means(gtr[(robot, ex, ctrl)], 5.0, float(row["duration"]))
                    gworst = max(gworst, abs(e5 - row["steady_error#"]) / row["steady_error#"])
        gallery.append((robot, info))
    figs["gallery"] = fig_gallery(gallery, gtr, a.figures)
    mujoco_results = mujoco_section(D, a.figures, figs)
    mjg_results = mujoco_gallery_section(D, a.robots, [robot for robot, _ in gallery])
    tr_results = traction_section(D, a.figures, figs)

    # ---- tables
    def gallery_table(ctrl):
        rows = []
        for robot, info in gallery:
            cells = [info["name"], "%g" % info["r"], "%.4g" % info["b"], "%.2f" % info["mass"],
                     "%.4g / %.4g" % (info["stall"], info["speed"])]
            for ex, _ in GALLERY_TRAJ:
                r = one(info["rows"], traj=ex, controller=ctrl)
                lim = r["max_torque#"] >= r["torque_limit#"] * (1 - 1e-9)
                cells.append("%s / %s%s / %s, %s" % (
                    mm(r["steady_error#"]), g3(r["max_torque#"]), " (limit)" if lim else "",
                    g3(r["max_wheel_speed#"]), outcome(r)))
            rows.append(cells)
        return table(["robot", "r (m)", "b (m)", "mass (kg)", "motor limits (stall N m / no-load rad/s)"] +
                     ["%s: steady error (mm) / peak \\|τ\\| (N m) / peak wheel speed (rad/s), outcome" % t
                      for _, t in GALLERY_TRAJ], rows)

    def gallery_fit():
        """What `--fit-robot auto` did: wmr_sim's fit-robot line per robot and path (ASMC)."""
        return "\n".join("%s %s: %s" % (robot, ex, info["fit"][(ex, "asmc")])
                         for robot, info in gallery for ex, _ in GALLERY_TRAJ)

    def main_table():
        rows = []
        for ex, title in EXAMPLES:
            for setting, ctrl, label in (("paper", "asmc", "SRWNN-ASMC, paper settings"),
                                         ("paper", "fl", "baseline (feedback linearisation), paper settings"),
                                         ("improved", "asmc", "SRWNN-ASMC, improved settings"),
                                         ("improved", "fl", "baseline, improved gains (same K, Λ, τ_max)")):
                rows.append([title, label] + metric_cells(one(B[setting], traj=ex, controller=ctrl)))
        return table(["example", "controller"] + METRIC_HEADER, rows)

    ablations = [("paper settings", "paper"), ("slips off (`--slip none`)", "slips_off"),
                 ("disturbance off (`--disturbance none`)", "disturbance_off"),
                 ("Mhat = M (`--mhat-ratio 1`)", "mhat_exact"),
                 ("ζ̇ from encoders only (`--zeta-dot encoders`)", "encoders")]
    ablations_i = [("improved settings", "improved"), ("improved, slips off", "improved_slips_off"),
                   ("improved, disturbance off", "improved_disturbance_off"),
                   ("improved, Mhat = M", "improved_mhat_exact"),
                   ("improved, ζ̇ from encoders only", "improved_encoders"),
                   ("improved, ζ̇ from encoders only, slips off", "improved_encoders_slips_off"),
                   ("improved without the torque limit (`--tau-max inf`)", "improved_no_limit")]

    def ablation_pivot(items):
        head = ["variant"]
        for ex, _ in EXAMPLES:
            head += ["%s ASMC" % ex, "%s baseline" % ex]
        rows = []
        for label, name in items:
            cells = [label]
            for ex, _ in EXAMPLES:
                for ctrl in ("asmc", "fl"):
                    r = one(B[name], traj=ex, controller=ctrl)
                    cells.append(mm(r["steady_error#"]) if r["status"] == "ok" else
                                 "%s (%s)" % (mm(r["steady_error#"]), r["status"]) if r["status"] == "lost" else
                                 r["status"])
            rows.append(cells)
        return table(head, rows)

    def ablation_full(items):
        rows = []
        for label, name in items:
            for ex, title in EXAMPLES:
                for ctrl in ("asmc", "fl"):
                    rows.append([label, ex, "ASMC" if ctrl == "asmc" else "baseline"] +
                                metric_cells(one(B[name], traj=ex, controller=ctrl)))
        return table(["variant", "example", "controller"] + METRIC_HEADER, rows)

    INIT_CONTROLLERS = (("asmc-paper", "the paper's law alone (asmc-paper)"),
                        ("asmc", "with the any-start supervisor (asmc)"))

    def seed_list(rows):
        seeds = [r["seed"] for r in rows]
        return ", ".join(seeds[:8]) + (", ..." if len(seeds) > 8 else "")

    def init_summary(name):
        out = {}
        for ctrl, _ in INIT_CONTROLLERS:
            for ex, _ in EXAMPLES:
                rows = pick(B[name], traj=ex, controller=ctrl)
                div = [r for r in rows if r["status"] == "diverged"]
                lost = [r for r in rows if r["status"] == "lost"]
                ok = [r for r in rows if r["status"] != "diverged"]  # the survivors: ok or lost
                out[(ctrl, ex)] = {
                    "n": len(rows), "div": len(div), "lost": len(lost),
                    "div_seeds": seed_list(div),
                    "lost_seeds": seed_list(lost),
                    "div_t": (fmin(r["diverged_at#"] for r in div), fmax(r["diverged_at#"] for r in div)) if div else None,
                    "ok_e": sorted(finite(r["steady_error#"] for r in ok)),
                    "ok_peak": fmax(r["max_torque#"] for r in ok) if ok else float("nan"),
                    "ok_after": fmax(r["max_torque_after#"] for r in ok) if ok else float("nan"),
                }
        return out

    pinit = init_summary("paper_init")
    pinit_i = init_summary("improved_paper_init")
    n_init = pinit[("asmc", "line")]["n"]

    def init_table():
        rows = []
        for label, s in (("paper settings", pinit), ("improved settings", pinit_i)):
            for ctrl, ctitle in INIT_CONTROLLERS:
                for ex, title in EXAMPLES:
                    d = s[(ctrl, ex)]
                    rows.append([
                        label, ctitle, title, "%d of %d" % (d["div"], d["n"]),
                        ("seeds %s, at t = %.2f-%.2f s" % (d["div_seeds"], d["div_t"][0], d["div_t"][1]))
                        if d["div"] else "-",
                        ("%d (seed%s %s)" % (d["lost"], "s" if d["lost"] > 1 else "", d["lost_seeds"])) if d["lost"] else "0",
                        ("%s-%s" % (mm(d["ok_e"][0]), mm(d["ok_e"][-1]))) if d["ok_e"] else "n/a",
                        g3(d["ok_peak"]), g3(d["ok_after"])])
        return table(["settings", "controller", "example", "diverged", "which / when",
                      "of them lost (finite, never settled)",
                      "survivors (ok or lost): " + STEADY + ", mm (min-max)", "survivors: max \\|τ\\| (N m)",
                      "survivors: max \\|τ\\| after 1 s (N m)"], rows)

    def k_table(setting):
        head = ["K"]
        for ex, _ in EXAMPLES:
            head += ["%s: outcome" % ex, "%s: mean \\|s\\| last 10 s (mm/s)" % ex,
                     "%s: mean \\|e\\| last 10 s (mm)" % ex,
                     "%s: max \\|e\\| after 5 s (mm)" % ex, "%s: max \\|τ\\| (N m)" % ex,
                     "%s: max \\|τ\\| after 1 s (N m)" % ex]
        rows = []
        for k in ks_int:
            cells = [str(k)]
            for ex, _ in EXAMPLES:
                p = ksw[setting][ex][k]
                r = p["row"]
                cells += [outcome(r), mm(p["s10"]), mm(p["e10"]), mm(r["max_error_after#"]), g3(r["max_torque#"]),
                          g3(r["max_torque_after#"])]
            rows.append(cells)
        return table(head, rows)

    def gs_table(pts, symbol):
        head = [symbol]
        for ex, _ in EXAMPLES:
            head += ["%s: outcome" % ex, "%s: mean \\|s\\| last 10 s (mm/s)" % ex,
                     "%s: mean \\|e\\| last 10 s (mm)" % ex,
                     "%s: max \\|τ\\| (N m)" % ex, "%s: max \\|τ\\| after 1 s (N m)" % ex]
        rows = []
        for x in sorted(pts["line"]):
            cells = ["%g" % x]
            for ex, _ in EXAMPLES:
                p = pts[ex][x]
                r = p["row"]
                cells += [outcome(r), mm(p["s10"]), mm(p["e10"]), g3(r["max_torque#"]), g3(r["max_torque_after#"])]
            rows.append(cells)
        return table(head, rows)

    def wavelet_table():
        rows = []
        for r in B["wavelets"]:
            rows.append([r["traj"], r["product_nodes"],
                         "[%s]" % ", ".join("%g" % r["input_scale%d#" % i] for i in range(1, 5)),
                         mm(r["steady_error#"]), g3(r["max_torque_after#"]), g3(r["max_weight_norm#"])])
        return table(["example", "product nodes", "input scale [v₁, v₂, κ₁, κ₂]", STEADY + ", mm",
                      "max \\|τ\\| after 1 s (N m)", "max ‖Ŵ‖"], rows)

    def oat_table():
        rows = []
        for knob, label, col in OAT:
            rs = B["oat_" + knob]
            values = []
            for r in rs:
                v = ("[%s]" % ", ".join(r["input_scale%d" % i] for i in range(1, 5))) if col is None else r[col]
                if v not in values:
                    values.append(v)
            for v in values:
                def match(r):
                    return (("[%s]" % ", ".join(r["input_scale%d" % i] for i in range(1, 5))) if col is None
                            else r[col]) == v
                cells = ["%s = %s" % (label, v)]
                for ex, _ in EXAMPLES:
                    r = [x for x in rs if x["traj"] == ex and match(x)][0]
                    if r["status"] == "diverged":
                        cells += [outcome(r), "n/a", "n/a"]
                        continue
                    lim = r["max_torque_after#"] >= r["torque_limit#"] * (1 - 1e-9)
                    cells += [mm(r["steady_error#"]) + ("" if r["status"] == "ok" else " (%s)" % r["status"]),
                              g3(r["max_torque_after#"]) + (" (on the limit)" if lim else ""),
                              g3(r["max_torque#"])]
                rows.append(cells)
        head = ["knob (others: improved settings)"]
        for ex, _ in EXAMPLES:
            head += ["%s: %s, mm" % (ex, STEADY), "%s: max \\|τ\\| after 1 s (N m)" % ex,
                     "%s: max \\|τ\\| (N m)" % ex]
        return table(head, rows)

    def random_table():
        rows = []
        for label, name in (("paper settings", "random_paper"), ("improved settings", "random_improved")):
            for ex in ("line", "circle", "figure8"):
                rs = [r for r in B[name] if r["traj"] == ex]
                ok = [r for r in rs if r["status"] == "ok"]
                n_div = sum(r["status"] == "diverged" for r in rs)
                n_lost = sum(r["status"] == "lost" for r in rs)
                e = sorted(finite(r["steady_error#"] for r in ok))
                rows.append([label, ex, str(len(rs)), str(len(ok)), str(n_lost), str(n_div),
                             mm(float(np.median(e))) if e else "n/a", mm(e[-1]) if e else "n/a",
                             g3(fmax(r["max_torque_after#"] for r in ok)),
                             g3(fmax(r["max_torque#"] for r in ok))])
        return table(["settings", "trajectory", "scenarios", "ok", "lost", "diverged",
                      "ok runs: median " + STEADY + ", mm", "ok runs: worst " + STEADY + ", mm",
                      "ok runs: worst max \\|τ\\| after 1 s (N m)", "ok runs: worst max \\|τ\\| (N m)"], rows)

    # ---- the numbers the text quotes
    P = {(ex, c): one(B["paper"], traj=ex, controller=c) for ex, _ in EXAMPLES for c in ("asmc", "fl")}
    I = {(ex, c): one(B["improved"], traj=ex, controller=c) for ex, _ in EXAMPLES for c in ("asmc", "fl")}
    NL = {ex: one(B["improved_no_limit"], traj=ex, controller="asmc") for ex, _ in EXAMPLES}
    DO = {(ex, c): one(B["disturbance_off"], traj=ex, controller=c) for ex, _ in EXAMPLES for c in ("asmc", "fl")}
    SO = {(ex, c): one(B["slips_off"], traj=ex, controller=c) for ex, _ in EXAMPLES for c in ("asmc", "fl")}
    ENC_I = {ex: one(B["improved_encoders"], traj=ex, controller="asmc") for ex, _ in EXAMPLES}
    ENC_I0 = {ex: one(B["improved_encoders_slips_off"], traj=ex, controller="asmc") for ex, _ in EXAMPLES}
    aim_met = all(I[(ex, "asmc")]["steady_error#"] < 0.005 and I[(ex, "asmc")]["max_torque_after#"] < 10
                  for ex, _ in EXAMPLES)
    wl = B["wavelets"]
    pn_same = all(len({r["steady_error"] for r in wl if r["traj"] == ex and
                       r["input_scale1"] == s1 and r["input_scale3"] == s3}) == 1
                  for ex, _ in EXAMPLES for s1, s3 in {(r["input_scale1"], r["input_scale3"]) for r in wl})

    vs = [tr[(ex, st, "asmc")] for ex, _ in EXAMPLES for st in ("paper", "improved")]
    vmax = max(max(np.abs(d["phidot_R"]).max(), np.abs(d["phidot_L"]).max()) for d in vs)
    late = [np.concatenate([np.abs(d["phidot_R"][d["t"] >= 5]), np.abs(d["phidot_L"][d["t"] >= 5])]) for d in vs]
    vlo, vhi = min(x.min() for x in late), max(x.max() for x in late)

    def k_claims(setting):
        out = []
        for ex, title in EXAMPLES:
            pts = ksw[setting][ex]
            ks_ok = [k for k in ks_int if pts[k]["row"]["status"] == "ok"]  # a diverged or lost run has no steady state
            dropped = [k for k in ks_int if k not in ks_ok]
            if len(ks_ok) < 2:
                continue
            k0, k1 = ks_ok[0], ks_ok[-1]
            s = [pts[k]["s10"] for k in ks_ok]
            e = [pts[k]["e10"] for k in ks_ok]
            mono_s = all(s[i + 1] < s[i] for i in range(len(s) - 1))
            mono_e = all(e[i + 1] < e[i] for i in range(len(e) - 1))
            slope = np.polyfit(np.log(ks_ok), np.log(s), 1)[0]
            out.append({"dropped": dropped, "setting": setting,
                "ex": ex, "title": title, "k0": k0, "k1": k1, "s0": s[0], "s1": s[-1], "e0": e[0], "e1": e[-1],
                "mono_s": mono_s, "mono_e": mono_e, "slope": slope,
                "pk0": pts[k0]["row"]["max_torque#"], "pk1": pts[k1]["row"]["max_torque#"],
                "pa0": pts[k0]["row"]["max_torque_after#"], "pa1": pts[k1]["row"]["max_torque_after#"],
                "ma0": pts[k0]["row"]["max_error_after#"], "ma1": pts[k1]["row"]["max_error_after#"],
                "E0": pts[k0]["row"]["energy#"], "E1": pts[k1]["row"]["energy#"],
                "emin_k": ks_ok[int(np.argmin(e))], "emin": min(e)})
        return out

    kc = k_claims("paper")
    kci = k_claims("improved")

    def k_bullets(claims, setting_label):
        return "\n".join(render_block(
            "results-k-claim.md", title=c["title"], setting=setting_label,
            dropped=("".join(" (K = %s %s: left out)" % (k, ksw[c["setting"]][c["ex"]][k]["row"]["status"])
                             for k in c["dropped"])) if c["dropped"] else "",
            k0=c["k0"], k1=c["k1"], k_factor="%.0f" % (c["k1"] / c["k0"]), s0=mm(c["s0"]), s1=mm(c["s1"]),
            s_mono="monotonically" if c["mono_s"] else "not monotonically", s_slope="%.2f" % c["slope"],
            e0=mm(c["e0"]), e1=mm(c["e1"]), e_mono="monotonically" if c["mono_e"] else "not monotonically",
            e_min=mm(c["emin"]), e_min_k=c["emin_k"], max_e0=mm(c["ma0"]), max_e1=mm(c["ma1"]),
            peak0=g3(c["pk0"]), peak1=g3(c["pk1"]), peak_factor="%.1f" % (c["pk1"] / c["pk0"]),
            after0=g3(c["pa0"]), after1=g3(c["pa1"]), energy0=g3(c["E0"]), energy1=g3(c["E1"])) for c in claims)

    def k_verdict():
        slow = all(c["slope"] > -0.8 for c in kc)
        not_mono = any(not (c["mono_s"] and c["mono_e"]) for c in kc)
        fast = "; ".join("%s %s-%s mm for K = %s-%s" % (
            c["ex"], mm(min(ksw["improved"][c["ex"]][k]["e10"] for k in ks_int[1:])),
            mm(max(ksw["improved"][c["ex"]][k]["e10"] for k in ks_int[1:])), ks_int[1], c["k1"]) for c in kci)
        k6 = 6 if 6 in ks_int else ks_int[1]
        grow = ", ".join("%.1f× on the %s" % (ksw["paper"][c["ex"]][c["k1"]]["row"]["max_torque#"] /
                                               ksw["paper"][c["ex"]][k6]["row"]["max_torque#"], c["ex"]) for c in kc)
        per_k = [ksw["paper"][ex][k]["row"]["max_torque#"] / k for ex, _ in EXAMPLES for k in ks_int if k >= k6]
        prop = bool(per_k) and all(
            close(ksw["paper"][ex][k]["row"]["max_torque#"] / k, ksw["paper"][ex][k6]["row"]["max_torque#"] / k6)
            for ex, _ in EXAMPLES for k in ks_int if k >= k6)
        if prop:
            torque = ("the peak torque grows in proportion to K: from K = %s to %s (%.0f×) it grows %s, since "
                      "from K = %s on the peak is the first step's torque, Mhat h⁻¹ (−K s(0))" % (
                          k6, ks_int[-1], ks_int[-1] / k6, grow, k6))
        else:
            torque = "the peak torque grows with K: from K = %s to %s (%.0f×) it grows %s" % (
                k6, ks_int[-1], ks_int[-1] / k6, grow)
        if slow or not_mono:
            head = ("- *Not supported:* \"s can be made arbitrarily small by raising K\". At the paper's Γ the "
                    "steady |s| and |e| fall with K %s%s, while %s. " % (
                        "more slowly than 1/K" if slow else "about like 1/K",
                        " and not monotonically" if not_mono else "", torque))
        else:
                head = ("- *Supported:* the steady |s| falls about like 1/K, as the bound (39) says; but %s. " % torque)
        return head + (
            "The bound (39) holds b_δ, the networks' residual, fixed; it is not: a larger K leaves a smaller s "
            "to drive the tuning law (30), so the networks learn less. With fast adaptation (improved settings) "
            "the steady error is set by the adaptation, not by K: %s." % fast)

    gamma_ok_max = max(x for ex, _ in EXAMPLES for x, p in gsw[ex].items() if p["row"]["status"] == "ok")
    gx = sorted(gsw["line"])
    g_lo, g_hi = gx[0], max(x for x in gx if all(gsw[ex][x]["row"]["status"] == "ok" for ex, _ in EXAMPLES))
    sig_ref = 0.15
    sig_dev = max(abs(ssw[ex][x]["e10"] / ssw[ex][sig_ref]["e10"] - 1) for ex, _ in EXAMPLES for x in ssw[ex]
                  if x <= 1.5 and ssw[ex][x]["row"]["status"] == "ok")
    sig_top = max(ssw["line"])
    gamma_div = sorted({"%g" % x for ex, _ in EXAMPLES for x, p in gsw[ex].items() if p["row"]["status"] != "ok"})

    def pct(a_, b_):
        return "%.0f×" % (a_ / b_) if b_ > 0 else "∞"

    def e0(ex):
        """The initial position error |e(0)| of the paper run's trace (m)."""
        t = tr[(ex, "paper", "asmc")]
        return "%.2f" % math.hypot(t["e1"][0], t["e2"][0])

    def init_fields(prefix, s_):
        return {"%s%s_%s_%s" % (prefix, "ap" if ctrl == "asmc-paper" else "a", ex, k): s_[(ctrl, ex)][k]
                for ctrl in ("asmc-paper", "asmc") for ex, _ in EXAMPLES for k in ("div", "lost")}

    def se(d, ex, c=None):
        return mm((d[(ex, c)] if c else d[ex])["steady_error#"])

    wl_line, wl_circle = (one(B["wavelets"], traj=ex, product_nodes=1, input_scale1="0.1",
                              input_scale3="0.01") for ex in ("line", "circle"))
    F = {}  # the fields of templates/results.md
    F.update(init_fields("init_", pinit))
    F.update(init_fields("init_i_", pinit_i))
    for k in ("init_i_ap_line_lost", "init_i_ap_circle_lost", "init_i_a_line_lost", "init_i_a_circle_lost"):
        del F[k]  # the text does not quote them
    F.update(
        trace_agree_pct="%.2g" % (100 * worst), examples_table=main_table(),
        p_line_asmc=se(P, "line", "asmc"), p_circle_asmc=se(P, "circle", "asmc"),
        p_line_fl=se(P, "line", "fl"), p_circle_fl=se(P, "circle", "fl"),
        p_line_ratio=pct(P[("line", "fl")]["steady_error#"], P[("line", "asmc")]["steady_error#"]),
        p_circle_ratio=pct(P[("circle", "fl")]["steady_error#"], P[("circle", "asmc")]["steady_error#"]),
        p_line_peak=g3(P[("line", "asmc")]["max_torque#"]), p_circle_peak=g3(P[("circle", "asmc")]["max_torque#"]),
        e0_line=e0("line"), e0_circle=e0("circle"),
        p_after=g3(max(P[("line", "asmc")]["max_torque_after#"], P[("circle", "asmc")]["max_torque_after#"])),
        improved_flags=improved_flags, i_line_asmc=se(I, "line", "asmc"), i_circle_asmc=se(I, "circle", "asmc"),
        i_line_after=g3(I[("line", "asmc")]["max_torque_after#"]),
        i_circle_after=g3(I[("circle", "asmc")]["max_torque_after#"]),
        i_peak=g3(max(I[("line", "asmc")]["max_torque#"], I[("circle", "asmc")]["max_torque#"])),
        aim="**met**" if aim_met else "**not met**", i_line_fl=se(I, "line", "fl"), i_circle_fl=se(I, "circle", "fl"),
        n_init=n_init,
        init_ap_line_pct=g3(100.0 * pinit[("asmc-paper", "line")]["div"] / n_init),
        init_ap_circle_pct=g3(100.0 * pinit[("asmc-paper", "circle")]["div"] / n_init),
        gamma_factor="%g" % (float(settings["GAMMA"]) / 0.005), oat_table=oat_table(),
        ablation_pivot=ablation_pivot(ablations + ablations_i), ablation_full=ablation_full(ablations + ablations_i),
        init_table=init_table(), k_table_paper=k_table("paper"), k_table_improved=k_table("improved"),
        gamma_ok_max=g3(gamma_ok_max),
        p_ratio_min=pct(min(P[(ex, "fl")]["steady_error#"] / P[(ex, "asmc")]["steady_error#"] for ex, _ in EXAMPLES), 1),
        p_ratio_max=pct(max(P[(ex, "fl")]["steady_error#"] / P[(ex, "asmc")]["steady_error#"] for ex, _ in EXAMPLES), 1),
        k_claims_paper=k_bullets(kc, "paper settings"), k_verdict=k_verdict(),
        so_line_asmc=se(SO, "line", "asmc"), so_circle_asmc=se(SO, "circle", "asmc"),
        so_line_fl=se(SO, "line", "fl"), so_circle_fl=se(SO, "circle", "fl"),
        do_line_asmc=se(DO, "line", "asmc"), do_circle_asmc=se(DO, "circle", "asmc"),
        do_line_fl=se(DO, "line", "fl"), do_circle_fl=se(DO, "circle", "fl"),
        do_baseline_better="; without it the baseline is better than the ASMC on the %s" % " and the ".join(
            ex for ex, _ in EXAMPLES if DO[(ex, "fl")]["steady_error#"] < DO[(ex, "asmc")]["steady_error#"])
        if any(DO[(ex, "fl")]["steady_error#"] < DO[(ex, "asmc")]["steady_error#"] for ex, _ in EXAMPLES) else "",
        gamma_lo="%g" % g_lo, gamma_hi="%g" % g_hi,
        gamma_lo_line=mm(gsw["line"][g_lo]["e10"]), gamma_hi_line=mm(gsw["line"][g_hi]["e10"]),
        gamma_lo_circle=mm(gsw["circle"][g_lo]["e10"]), gamma_hi_circle=mm(gsw["circle"][g_hi]["e10"]),
        gamma_lo_peak=g3(max(gsw[ex][g_lo]["row"]["max_torque#"] for ex, _ in EXAMPLES)),
        gamma_hi_peak=g3(max(gsw[ex][g_hi]["row"]["max_torque#"] for ex, _ in EXAMPLES)),
        gamma_diverged=", ".join(gamma_div) if gamma_div else "none",
        sigma_dev_pct="%.0f" % (100 * sig_dev), sigma_top="%g" % sig_top,
        sigma_top_line=mm(ssw["line"][sig_top]["e10"]), sigma_top_circle=mm(ssw["circle"][sig_top]["e10"]),
        product_nodes="1, 4 and 16 product nodes give bit-for-bit the same metrics" if pn_same else
        "the number of product nodes changes the metrics a little",
        enc_line=se(ENC_I, "line"), enc_circle=se(ENC_I, "circle"),
        enc_noslip_line=se(ENC_I0, "line"), enc_noslip_circle=se(ENC_I0, "circle"),
        nl_line_peak=g3(NL["line"]["max_torque#"]), nl_circle_peak=g3(NL["circle"]["max_torque#"]),
        k_claims_improved=k_bullets(kci, "improved settings"),
        gamma_table=gs_table(gsw, "Γ"), sigma_table=gs_table(ssw, "σ"),
        v_max="%.0f" % vmax, v_lo="%.1f" % vlo, v_hi="%.1f" % vhi,
        product_nodes_wavelet="1, 4 and 16 product nodes give bit-for-bit the same metrics" if pn_same else
        "the number of product nodes changes the metrics only a little",
        wl_line=mm(wl_line["steady_error#"]), wl_circle=mm(wl_circle["steady_error#"]),
        wavelet_table=wavelet_table(), gallery_asmc=gallery_table("asmc"), gallery_fl=gallery_table("fl"),
        gallery_fit=gallery_fit(), gallery_agree_pct="%.2g" % (100 * gworst),
        skid_steer=skid_steer_section(D), mujoco=mujoco_results, mujoco_gallery=mjg_results, traction=tr_results,
        random_table=random_table())
    path = os.path.join(D, "provenance.txt")  # scripts/provenance.sh via figures.sh
    F["provenance"] = "\n".join(provenance_of(read_kv(path) if os.path.exists(path) else {}))
    F.update(("fig_" + k, v) for k, v in figs.items() if not k.startswith(("mujoco_", "traction_")))
    results = render("results.md", **F)
    # The README's results section is short (issue 21: the README is a tutorial of at most 300 lines): the
    # table of Examples 1 and 2, quoted from docs/RESULTS.md, which holds every other table and figure.
    readme_part = render("readme-results.md", examples_table=F["examples_table"], improved_flags=improved_flags)

    with open(a.results, "w") as f:
        f.write(results)
    start = readme.index(BEGIN) + len(BEGIN)
    stop = readme.index(END)
    new = readme[:start] + "\n\n" + readme_part + "\n" + readme[stop:]
    tmp = a.readme + ".tmp"
    with open(tmp, "w") as f:
        f.write(new)
    os.replace(tmp, a.readme)
    print("make_figures: %d figures in %s, %s, %s" % (len(figs), a.figures, a.results, a.readme))


if __name__ == "__main__":
    main()
