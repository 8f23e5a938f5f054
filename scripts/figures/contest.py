#!/usr/bin/python3
"""The tables, figure and text of the contest (scripts/contest.sh, issue 23).

Reads --data (the tuned settings, the trial logs, the held-out and sensitivity
summaries, provenance.txt), writes --doc (docs/CONTEST.md), --figure and the
README block between <!-- contest:begin --> and <!-- contest:end --> of
--readme. Every number of the text comes from the runs.

Definitions (written into the document too): a cell is one condition on one
path, its figure the median steady error of its scenarios (the same draws for
every controller); the best of a cell is the lowest median, and a controller
within 2% of it ties (every tied controller counts as best); a failure is a run
whose status is not ok. The spread of a cell is its smallest and largest run.
"""
import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from docgen import mm, num, provenance_lines, read_kv  # noqa: E402  (one provenance, one format)

BEGIN, END = "<!-- contest:begin -->", "<!-- contest:end -->"
TIE = 0.02        # medians within 2% tie
WITHIN = 1.2      # the goal: within 1.2 times the best in every cell
TWO_THIRDS = 2.0 / 3.0
PATHS = ("line", "circle", "figure8")


def die(msg):
    sys.stderr.write("contest.py: error: %s\n" % msg)
    sys.exit(1)


def read_rows(path):
    """A summary (or concatenated summaries: repeated header lines skipped)."""
    rows, header = [], None
    with open(path, newline="") as f:
        for rec in csv.reader(f):
            if header is None:
                header = rec
                continue
            if rec == header:
                continue
            rows.append(dict(zip(header, rec)))
    if not rows:
        die("%s has no rows" % path)
    return rows


def steady(r):
    v = num(r["steady_error"])
    return v if r["status"] == "ok" or math.isfinite(v) else float("inf")


def toml_values(path):
    out = []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith("#") or line.startswith("controller"):
                continue
            k, v = line.split(" = ", 1)
            out.append((k, v))
    return out


def log_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def summary(rows):
    s = [steady(r) for r in rows]
    finite = [x for x in s if math.isfinite(x)]
    return {
        "n": len(rows),
        "fail": sum(1 for r in rows if r["status"] != "ok"),
        "median": float(np.median(s)) if s else float("nan"),
        "p95": float(np.percentile(s, 95, method="inverted_cdf")) if s else float("nan"),
        "peak": max(num(r["max_abs_torque"]) for r in rows),
        "energy": float(np.mean([num(r["energy"]) for r in rows if math.isfinite(num(r["energy"]))] or [float("nan")])),
        "worst": max(finite) if finite else float("nan"),
    }


def cells_of(rows, ctrl, cells):
    """{(ctrl, cell): its rows} for every cell; dies on a cell without rows."""
    out = {}
    for key in cells:
        rs = [r for r in rows if (r["tag"], r["traj"]) == key]
        if not rs:
            die("%s: no held-out rows for %s" % (ctrl, key))
        out[(ctrl, key)] = rs
    return out


def score(per_cell, ctrls, cells):
    """Per cell its best median; per controller the cells it is best in (ties within TIE), the cells
    within WITHIN times the best, and its worst ratio to the best."""
    best_of, wins, within, worst = {}, {c: 0 for c in ctrls}, {c: 0 for c in ctrls}, {c: 0.0 for c in ctrls}
    for key in cells:
        med = {c: summary(per_cell[(c, key)])["median"] for c in ctrls}
        b = min(med.values())
        best_of[key] = b
        for c in ctrls:
            ratio = med[c] / b if b > 0 else (1.0 if med[c] == b else float("inf"))
            worst[c] = max(worst[c], ratio)
            if ratio <= 1 + TIE:
                wins[c] += 1
            if ratio <= WITHIN:
                within[c] += 1
    return best_of, wins, within, worst


def paired(a, b):
    """asmc's runs `a` against the same draws `b` without the wavelet layer: the largest and the median
    |difference| of the steady error (mm), the largest relative to the larger (%), outcomes that differ."""
    if len(a) != len(b):
        die("a paired comparison of %d runs against %d" % (len(a), len(b)))
    pairs = [(steady(x), steady(y)) for x, y in zip(a, b)]
    diffs = [abs(x - y) for x, y in pairs if math.isfinite(x) and math.isfinite(y)]
    rel = [abs(x - y) / max(x, y) for x, y in pairs if math.isfinite(x) and math.isfinite(y) and max(x, y) > 0]
    differ = sum(1 for x, y in zip(a, b) if x["status"] != y["status"])
    return {"max_mm": max(diffs) * 1e3 if diffs else float("nan"), "max_pct": 100 * max(rel) if rel else 0.0,
            "median_mm": float(np.median(diffs)) * 1e3 if diffs else float("nan"), "differ": differ,
            "verdict": ("adds nothing measurable" if (max(rel) if rel else 0) < 0.01 and differ == 0
                        else "changes the runs")}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--data", required=True)
    ap.add_argument("--doc", required=True)
    ap.add_argument("--figure", required=True)
    ap.add_argument("--readme", required=True)
    ap.add_argument("--controllers", required=True)
    args = ap.parse_args()
    ctrls = args.controllers.split()
    d = args.data
    prov = read_kv(os.path.join(d, "provenance.txt"))
    tune_s = {}
    with open(os.path.join(d, "tune-seconds.csv")) as f:
        for line in f:
            c, s = line.strip().split(",")
            tune_s[c] = float(s)

    tuned = {c: read_rows(os.path.join(d, "heldout-tuned-%s.csv" % c)) for c in ctrls}
    default = {c: read_rows(os.path.join(d, "heldout-default-%s.csv" % c)) for c in ctrls}
    logs = {c: log_rows(os.path.join(d, "trials-%s.csv" % c)) for c in ctrls}
    settings = {c: toml_values(os.path.join(d, "tuned-%s.toml" % c)) for c in ctrls}

    # Cells: (condition, path) in the order of the runs.
    cells = []
    for r in tuned[ctrls[0]]:
        key = (r["tag"], r["traj"])
        if key not in cells:
            cells.append(key)
    per_cell = {}
    for c in ctrls:
        per_cell.update(cells_of(tuned[c], c, cells))
    n_cells = len(cells)
    best_of, wins, within, worst_ratio = score(per_cell, ctrls, cells)
    S = {c: summary(tuned[c]) for c in ctrls}
    D = {c: summary(default[c]) for c in ctrls}
    focus = "asmc" if "asmc" in ctrls else ctrls[0]
    top = max(ctrls, key=lambda c: (wins[c], -S[c]["median"]))
    goal_wins = wins[focus] >= TWO_THIRDS * n_cells
    goal_within = within[focus] == n_cells
    goal_fail = S[focus]["fail"] == 0
    # The goal's tuning: asmc from the paper's settings, when it ran (else the contest's own).
    paper_log = os.path.join(d, "trials-asmc-from-paper.csv")
    from_paper = focus == "asmc" and os.path.exists(paper_log)
    L = log_rows(paper_log) if from_paper else logs[focus]
    start_med, best_row = num(L[0]["median_steady"]), min(L, key=lambda r: num(r["cost"]))
    train_gain = start_med / num(best_row["median_steady"]) if num(best_row["median_steady"]) > 0 else float("inf")
    train_fail = int(best_row["runs"]) - int(best_row["ok"])

    # ---- the figure: held-out steady errors per controller, tuned and defaults (log scale).
    fig, ax = plt.subplots(figsize=(9, 4.2))
    pos, data, labels, colors = [], [], [], []
    for i, c in enumerate(ctrls):
        for j, (rows, col) in enumerate(((default[c], "tab:gray"), (tuned[c], "tab:blue"))):
            v = [max(steady(r), 1e-6) for r in rows]
            v = [min(x, 100.0) for x in v]
            pos.append(3 * i + j)
            data.append(np.array(v) * 1e3)
            colors.append(col)
        labels.append(c)
    bp = ax.boxplot(data, positions=pos, widths=0.8, whis=(5, 95), showfliers=True, patch_artist=True,
                    flierprops={"markersize": 2})
    for patch, col in zip(bp["boxes"], colors):
        patch.set_facecolor(col)
        patch.set_alpha(0.55)
    ax.set_yscale("log")
    ax.set_xticks([3 * i + 0.5 for i in range(len(ctrls))])
    ax.set_xticklabels(labels)
    ax.set_ylabel("held-out steady error (mm)")
    ax.set_title("Held-out set (%d cells x %s scenarios): defaults (grey) and tuned (blue); whiskers 5-95%%"
                 % (n_cells, prov.get("per_cell", "?")))
    fig.tight_layout()
    fig.savefig(args.figure, metadata={"Software": None})
    plt.close(fig)

    # ---- the document.
    M = []
    M.append("# The contest: every controller tuned alike, judged on scenarios it never saw\n")
    M.append("Generated by `scripts/contest.sh` (`scripts/figures/contest.py`); do not edit by hand: every number "
             "here comes from the run recorded below.\n")
    M.append("\n".join(provenance_lines(prov, "run time %s s (every tuning and evaluation on %s threads)"
                                        % (prov.get("seconds", "?"), prov.get("jobs", "?")))) + "\n")
    M.append("## Outcome\n")
    verdict = ("`%s` has the lowest median steady error (ties within %d%%) in %d of %d held-out cells (goal: %d), is "
               "within %.1f times the best in %d of %d (goal: all; its worst cell is %.2f times the best) and fails "
               "%d of %d held-out runs (goal: 0). The most cells go to `%s` (%d of %d)."
               % (focus, round(TIE * 100), wins[focus], n_cells, math.ceil(TWO_THIRDS * n_cells), WITHIN,
                  within[focus], n_cells, worst_ratio[focus], S[focus]["fail"], S[focus]["n"], top, wins[top],
                  n_cells))
    M.append(verdict + "\n")
    M.append("On the training set the tuner took `%s`'s median steady error from %s mm (%s) to %s mm "
             "(%.1f times lower; goal: 10), with %d of %s runs not ok (%d at the start), in %.0f s on %s threads "
             "(goal: under 15 minutes); the same budget as every controller's.\n" % (
                 focus, mm(start_med), "the paper's settings" if from_paper else "its defaults",
                 mm(num(best_row["median_steady"])), train_gain, train_fail, best_row["runs"],
                 int(L[0]["runs"]) - int(L[0]["ok"]),
                 tune_s.get("asmc-from-paper" if from_paper else focus, float("nan")), prov.get("jobs", "?")))
    if from_paper:
        fp_set = toml_values(os.path.join(d, "tuned-asmc-from-paper.toml"))
        M.append("From the paper's settings the tuner found %s; the defaults (the contest's start) are an earlier "
                 "tuning's, and the contest tunes from them.\n" % ", ".join(
                     "`%s %s`" % (k, "%.4g" % float(v)) for k, v in fp_set))
    M.append("## Set-up\n")
    M.append("- **Training set**: [`data/contest/train.toml`](../data/contest/train.toml), %s scenarios drawn at "
             "random: the three paths, pose noise (none or 1 mm / 1 mrad), the measured or the estimated pose rate, "
             "the paper's disturbance or 1.25 times it, no measurement delay or 10 ms, no actuation delay or 5 ms, "
             "the paper's plant or the friction plant (mu 0.8 with the low-friction band), starts within 0.5 m and "
             "0.5 rad of the paper's, path sizes 0.8-1.25, seeds 1..999. The paper's disturbance peaks at 4 N m; "
             "1.5 times it (6 N m) exceeds the 5.62 N m a wheel of the Table 1 robot carries at mu 0.8 (the "
             "default torque limit), which no controller can track, so the hard case is 1.25 times (5 N m)." % best_row["runs"])
    M.append("- **Tuning**: `wmr_tune --controller NAME --budget %s --search-seed 1` for every controller: the same "
             "budget, the same training set, the same cost ([TUNING.md](TUNING.md)); each tunes its own gains "
             "(the options its registry entry names) over their tuning intervals ([CLI.md](CLI.md), column "
             "`tuned`). Earlier runs with intervals of a decade either side of each default put the best of `fl`, "
             "`fl-i`, `smc`, `backstepping` and `pure-pursuit` at an end of an interval; those intervals were "
             "widened (gain-k to 600, lambda to 50, gain-ki 0.008 to 8000, the Kanayama gains to 200, 2000 and 600, "
             "wheel-kp from 0.05, wheel-ki 1 to 1e4) so that no baseline is held back by its bounds. A setting at an end of its interval is marked "
             "`|`. Every tuning starts from the controller's defaults at the commit above."
             % prov.get("budget", "?"))
    M.append("- **Held-out set**: 7 conditions x 3 paths = %d cells of %s scenarios each, drawn with other sample "
             "seeds and seeds 1000..1999 (no scenario of the training set; start poses and path sizes drawn anew), "
             "the same draws for every controller. Conditions: nominal, pose noise 1 mm / 1 mrad with the estimated "
             "pose rate, 1.25 times the disturbance, 10 ms and 20 ms of measurement delay, 10 ms of actuation "
             "delay, the friction plant." % (n_cells, prov.get("per_cell", "?")))
    M.append("- **Ties**: medians within %d%% of the cell's best count as best for each. **Failure**: a run whose "
             "status is not `ok` (lost, diverged, tipped, infeasible).\n" % round(TIE * 100))
    M.append("## Tuned settings\n")
    M.append("| controller | tuned settings | training cost: defaults -> tuned | training median steady error (mm): "
             "defaults -> tuned | training runs not ok | tuning time (s) |")
    M.append("|---|---|---|---|---|---|")
    for c in ctrls:
        lg = logs[c]
        b = min(lg, key=lambda r: num(r["cost"]))
        def at_end(k):
            u = num(b.get("u_" + k, "nan"))
            return " \\|" if u in (0.0, 1.0) else ""
        sets = ", ".join("`%s %s`%s" % (k, "%.4g" % float(v), at_end(k)) for k, v in settings[c])
        M.append("| `%s` | %s | %.3f -> %.3f | %s -> %s | %d -> %d | %.0f |" % (
            c, sets, num(lg[0]["cost"]), num(b["cost"]), mm(num(lg[0]["median_steady"])), mm(num(b["median_steady"])),
            int(lg[0]["runs"]) - int(lg[0]["ok"]), int(b["runs"]) - int(b["ok"]), tune_s.get(c, float("nan"))))
    M.append("")
    M.append("## Held-out results per controller\n")
    M.append("Over all %d held-out runs of each controller; tuned, and (in brackets) at the defaults the tuning "
             "started from (the commit above's).\n" % S[ctrls[0]]["n"])
    M.append("| controller | cells best | within 1.2x best | median steady (mm) | 95th percentile (mm) | peak "
             "torque (N m) | mean energy (N^2 m^2 s) | not ok |")
    M.append("|---|---|---|---|---|---|---|---|")
    for c in ctrls:
        M.append("| `%s` | %d | %d | %s (%s) | %s (%s) | %.3g (%.3g) | %.4g (%.4g) | %d (%d) |" % (
            c, wins[c], within[c], mm(S[c]["median"]), mm(D[c]["median"]), mm(S[c]["p95"]), mm(D[c]["p95"]),
            S[c]["peak"], D[c]["peak"], S[c]["energy"], D[c]["energy"], S[c]["fail"], D[c]["fail"]))
    M.append("")
    M.append("![held-out steady errors](figures/%s)\n" % os.path.basename(args.figure))
    M.append("## Every cell\n")
    M.append("Median steady error of the cell's runs in mm, tuned settings; **bold**: best (ties within %d%%); "
             "below it the smallest and largest run; `!N`: N runs not ok.\n" % round(TIE * 100))
    M.append("| condition | path | " + " | ".join("`%s`" % c for c in ctrls) + " |")
    M.append("|---|---|" + "---|" * len(ctrls))
    for key in cells:
        out = []
        for c in ctrls:
            s = summary(per_cell[(c, key)])
            v = [steady(r) for r in per_cell[(c, key)]]
            t = mm(s["median"])
            if s["median"] <= best_of[key] * (1 + TIE):
                t = "**%s**" % t
            t += " <br>%s-%s" % (mm(min(v)), mm(max(v)))
            if s["fail"]:
                t += " !%d" % s["fail"]
            out.append(t)
        M.append("| %s | %s | %s |" % (key[0], key[1], " | ".join(out)))
    M.append("")
    M.append("## Sensitivity of each tuned setting at +-20%\n")
    M.append("Each tuned value times 0.8 and 1.2, the others kept, on the nominal and friction-plant scenarios of "
             "the three paths (%s each): the median steady error relative to the tuned settings' on the same "
             "scenarios, and runs not ok.\n" % prov.get("per_cell", "?"))
    M.append("| controller | setting | x0.8 | x1.2 |")
    M.append("|---|---|---|---|")
    for c in ctrls:
        path = os.path.join(d, "sensitivity-%s.csv" % c)
        if not os.path.exists(path):
            continue
        rows = read_rows(path)
        base = [r for r in rows if r["tag"] == "reference"]
        if not base:
            die("%s: no reference rows" % path)
        base_med = summary(base)["median"]
        keys = []
        for r in rows:
            if r["tag"] == "reference":
                continue
            k = r["tag"].rsplit("*", 1)[0]
            if k not in keys:
                keys.append(k)
        for k in keys:
            cells_txt = []
            for f in ("0.8", "1.2"):
                rs = [r for r in rows if r["tag"] == "%s*%s" % (k, f)]
                s = summary(rs)
                cells_txt.append("%.2f%s" % (s["median"] / base_med if base_med > 0 else float("nan"),
                                             " (!%d)" % s["fail"] if s["fail"] else ""))
            M.append("| `%s` | `%s` | %s | %s |" % (c, k, cells_txt[0], cells_txt[1]))
    M.append("")
    M.append("The reference is the tuned settings on the same draws (a ratio near 1: the setting is flat there; "
             "below 1: the tuned value is not the best on these scenarios, which the training set did not see).\n")
    # The wavelets: asmc against asmc-linear, separately tuned, and asmc's settings without the wavelet layer.
    if "asmc" in ctrls and "asmc-linear" in ctrls:
        M.append("## The wavelets: `asmc` against `asmc-linear`\n")
        M.append("`asmc-linear` is `asmc` without the SRWNN's wavelet layer (only the network's linear part adapts). "
                 "Tuned separately with the same budget: `asmc` best in %d cells, median %s mm, %d not ok; "
                 "`asmc-linear` best in %d, median %s mm, %d not ok." % (
                     wins["asmc"], mm(S["asmc"]["median"]), S["asmc"]["fail"], wins["asmc-linear"],
                     mm(S["asmc-linear"]["median"]), S["asmc-linear"]["fail"]))
        abl_path = os.path.join(d, "heldout-ablation.csv")
        if os.path.exists(abl_path):
            a, b = tuned["asmc"], read_rows(abl_path)
            p = paired(a, b)
            M.append("With the same settings (`asmc`'s tuned ones) and the same %d held-out draws, removing the wavelet "
                     "layer changes the steady error by at most %.3g mm (%.2g%% of the larger), the median paired "
                     "difference is %.3g mm, and %d outcomes differ: the wavelet layer %s here. Its inputs stay where "
                     "every wavelet is close to zero (docs/MODEL.md 16)." % (
                         len(a), p["max_mm"], p["max_pct"], p["median_mm"], p["differ"], p["verdict"]))
        M.append("")
    matched = [c for c in ("asmc", "fl-i") if os.path.exists(os.path.join(d, "heldout-matched-%s.csv" % c))]
    if matched:
        M.append("## A training set with the held-out set's mix\n")
        M.append("The training set above draws every condition at even odds, so most of its scenarios carry "
                 "several at once (pose noise, delay and the friction plant together), while the held-out set "
                 "judges one condition at a time. To see whether that mismatch decides the outcome, %s were tuned "
                 "again with the same budget, cost and search seed on [`data/contest/train-matched.toml`]"
                 "(../data/contest/train-matched.toml): %s scenarios, each of the held-out set's six conditions "
                 "drawn with its held-out frequency (1 in 7), the same starts, path sizes and seeds as the training "
                 "set above. They are judged on the same held-out draws, in the field above with %s replaced by "
                 "these tunings (the others keep theirs).\n" % (
                     " and ".join("`%s`" % c for c in matched),
                     log_rows(os.path.join(d, "matched-trials-%s.csv" % matched[0]))[0]["runs"],
                     " and ".join("`%s`" % c for c in matched)))
        m_per_cell = dict(per_cell)
        m_rows = {}
        for c in matched:
            m_rows[c] = read_rows(os.path.join(d, "heldout-matched-%s.csv" % c))
            m_per_cell.update(cells_of(m_rows[c], c, cells))
        _, m_wins, m_within, m_worst = score(m_per_cell, ctrls, cells)
        M.append("| controller | tuned on the matched set | cells best | within 1.2x best | worst cell / best | "
                 "median steady (mm) | 95th percentile (mm) | not ok | tuning time (s) |")
        M.append("|---|---|---|---|---|---|---|---|---|")
        for c in matched:
            ms = summary(m_rows[c])
            sets = ", ".join("`%s %s`" % (k, "%.4g" % float(v))
                             for k, v in toml_values(os.path.join(d, "matched-tuned-%s.toml" % c)))
            M.append("| `%s` | %s | %d | %d | %.2f | %s | %s | %d | %.0f |" % (
                c, sets, m_wins[c], m_within[c], m_worst[c], mm(ms["median"]), mm(ms["p95"]), ms["fail"],
                tune_s.get("matched-" + c, float("nan"))))
        M.append("")
        if focus in matched:
            M.append("With this training set `%s` is best in %d of %d cells (%d with the training set above) and "
                     "within %.1f times the best in %d; the most cells go to `%s` (%d). The contest's verdict and "
                     "the defaults stay those of the training set above, which was fixed before these runs.\n" % (
                         focus, m_wins[focus], n_cells, wins[focus], WITHIN, m_within[focus],
                         max(ctrls, key=lambda c: (m_wins[c], -summary([r for k in cells for r in m_per_cell[(c, k)]])[
                             "median"])), max(m_wins.values())))
    b_ctrls = [c for c in ("asmc", "asmc-linear") if os.path.exists(os.path.join(d, "heldout-bearing-%s.csv" % c))]
    if b_ctrls:
        M.append("## The wavelets with work to do: bearing friction\n")
        M.append("Item 4 of the issue: work for the networks that is nonlinear in the state. Every wheel of the plant "
                 "gets bearing friction that no controller models, `--bearing-viscous 0.05 --bearing-coulomb 0.3` "
                 "(tau_f = 0.05 phidot + 0.3 tanh(phidot / 0.1 rad/s) N m, docs/MODEL.md 19: about 5%% of the Table 1 "
                 "robot's 5.62 N m torque limit each at its wheels' 5 rad/s), on the training set above and on the "
                 "held-out draws above. %s tuned on it with the same budget:\n" % " and ".join("`%s`" % c for c in b_ctrls))
        M.append("| controller | tuned with bearing friction | held-out median steady (mm) | 95th percentile (mm) | "
                 "not ok | tuning time (s) |")
        M.append("|---|---|---|---|---|---|")
        for c in b_ctrls:
            bs = summary(read_rows(os.path.join(d, "heldout-bearing-%s.csv" % c)))
            sets = ", ".join("`%s %s`" % (k, "%.4g" % float(v))
                             for k, v in toml_values(os.path.join(d, "bearing-tuned-%s.toml" % c)))
            M.append("| `%s` | %s | %s | %s | %d | %.0f |" % (c, sets, mm(bs["median"]), mm(bs["p95"]), bs["fail"],
                                                           tune_s.get("bearing-" + c, float("nan"))))
        M.append("")
        probes = [sc for sc in ("tuned", "1", "0.3", "0.1")
                  if os.path.exists(os.path.join(d, "wavelets-%s-asmc.csv" % sc))]
        if probes:
            M.append("The wavelet layer alone: `asmc`'s settings tuned with bearing friction, run with and without the "
                     "layer (`asmc-linear`) on the same held-out draws with bearing friction; at the tuned input scale, "
                     "and at smaller ones that bring the inputs into the wavelets' range (their translations and "
                     "dilations start in [0, 1]), with Gamma raised by the square of the scale's ratio so that the "
                     "linear part a^T x adapts as fast as at the tuned scale:\n")
            M.append("| input scale | `asmc` median (mm) | without the wavelets (mm) | largest paired difference (mm) | "
                     "largest / larger run | outcomes that differ |")
            M.append("|---|---|---|---|---|---|")
            for sc in probes:
                a = read_rows(os.path.join(d, "wavelets-%s-asmc.csv" % sc))
                b = read_rows(os.path.join(d, "wavelets-%s-asmc-linear.csv" % sc))
                p = paired(a, b)
                M.append("| %s | %s | %s | %.3g | %.2g%% | %d |" % (
                    sc, mm(summary(a)["median"]), mm(summary(b)["median"]), p["max_mm"], p["max_pct"], p["differ"]))
            M.append("")
    with open(args.doc, "w") as f:
        f.write("\n".join(M))

    # ---- the registry's defaults (ControllerTraits::defaults, src/wmr/tools/registry.cpp), as C++.
    with open(os.path.join(d, "registry-defaults.txt"), "w") as f:
        for c in ctrls:
            f.write("%s: {%s}\n" % (c, ", ".join('{"%s", "%s"}' % (k, repr(float(v))) for k, v in settings[c])))

    # ---- the README block.
    with open(args.readme) as f:
        text = f.read()
    if BEGIN not in text or END not in text:
        die("%s lacks %s and %s" % (args.readme, BEGIN, END))
    R = ["", "**The contest** ([CONTEST.md](docs/CONTEST.md)): every controller tuned by `wmr_tune` with the same "
         "budget on one training set, judged on %d held-out cells. %s" % (n_cells, verdict), ""]
    new = text[:text.index(BEGIN) + len(BEGIN)] + "\n".join(R) + text[text.index(END):]
    with open(args.readme, "w") as f:
        f.write(new)


if __name__ == "__main__":
    main()
