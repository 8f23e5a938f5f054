#!/usr/bin/python3
"""The tables, figure and text of the contest (scripts/contest.sh, issue 23).

Reads --data (the tuned settings, the trial logs, the held-out and sensitivity
summaries, provenance.txt), writes --doc (docs/CONTEST.md), --figure and the
README block between <!-- contest:begin --> and <!-- contest:end --> of
--readme. Every number of the text comes from the runs; the text itself is in
templates/contest*.md and templates/readme-contest.md (filled by docgen.render).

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
from docgen import mm, num, provenance_lines, read_kv, render, render_block  # noqa: E402
# (one provenance, one format; the prose in templates/contest*.md)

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

    # ---- the document: its prose in templates/contest*.md, the rows computed here.
    tie_pct = round(TIE * 100)
    verdict = render_block(
        "contest-verdict.md", focus=focus, tie_pct=tie_pct, wins=wins[focus], n_cells=n_cells,
        goal_wins=math.ceil(TWO_THIRDS * n_cells), within_factor="%.1f" % WITHIN, within_n=within[focus],
        worst_ratio="%.2f" % worst_ratio[focus], fails=S[focus]["fail"], n_runs=S[focus]["n"], top=top,
        top_wins=wins[top])
    from_paper_text = ""
    if from_paper:
        fp_set = toml_values(os.path.join(d, "tuned-asmc-from-paper.toml"))
        from_paper_text = render("contest-from-paper.md", settings=", ".join(
            "`%s %s`" % (k, "%.4g" % float(v)) for k, v in fp_set)) + "\n"
    tuned_rows = []
    for c in ctrls:
        lg = logs[c]
        b = min(lg, key=lambda r: num(r["cost"]))
        def at_end(k):
            u = num(b.get("u_" + k, "nan"))
            return " \\|" if u in (0.0, 1.0) else ""
        sets = ", ".join("`%s %s`%s" % (k, "%.4g" % float(v), at_end(k)) for k, v in settings[c])
        tuned_rows.append("| `%s` | %s | %.3f -> %.3f | %s -> %s | %d -> %d | %.0f |" % (
            c, sets, num(lg[0]["cost"]), num(b["cost"]), mm(num(lg[0]["median_steady"])), mm(num(b["median_steady"])),
            int(lg[0]["runs"]) - int(lg[0]["ok"]), int(b["runs"]) - int(b["ok"]), tune_s.get(c, float("nan"))))
    heldout_rows = []
    for c in ctrls:
        heldout_rows.append("| `%s` | %d | %d | %s (%s) | %s (%s) | %.3g (%.3g) | %.4g (%.4g) | %d (%d) |" % (
            c, wins[c], within[c], mm(S[c]["median"]), mm(D[c]["median"]), mm(S[c]["p95"]), mm(D[c]["p95"]),
            S[c]["peak"], D[c]["peak"], S[c]["energy"], D[c]["energy"], S[c]["fail"], D[c]["fail"]))
    cell_rows = []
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
        cell_rows.append("| %s | %s | %s |" % (key[0], key[1], " | ".join(out)))
    sens_rows = []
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
            sens_rows.append("| `%s` | `%s` | %s | %s |" % (c, k, cells_txt[0], cells_txt[1]))
    doc = render(
        "contest.md", verdict=verdict, from_paper=from_paper_text,
        provenance="\n".join(provenance_lines(prov, "run time %s s (every tuning and evaluation on %s threads)"
                                              % (prov.get("seconds", "?"), prov.get("jobs", "?")))),
        focus=focus, start=mm(start_med), start_from="the paper's settings" if from_paper else "its defaults",
        tuned=mm(num(best_row["median_steady"])), train_gain="%.1f" % train_gain, train_fail=train_fail,
        train_runs=best_row["runs"], start_fail=int(L[0]["runs"]) - int(L[0]["ok"]),
        tune_seconds="%.0f" % tune_s.get("asmc-from-paper" if from_paper else focus, float("nan")),
        jobs=prov.get("jobs", "?"), budget=prov.get("budget", "?"), n_cells=n_cells, per_cell=prov.get("per_cell", "?"),
        tie_pct=tie_pct, tuned_rows="\n".join(tuned_rows), n_runs=S[ctrls[0]]["n"], heldout_rows="\n".join(heldout_rows),
        figure=os.path.basename(args.figure), controllers=" | ".join("`%s`" % c for c in ctrls),
        controller_columns="---|" * len(ctrls), cell_rows="\n".join(cell_rows),
        sensitivity_rows="".join("\n" + r for r in sens_rows))
    sections = []  # each joined to the document by a newline
    # The wavelets: asmc against asmc-linear, separately tuned, and asmc's settings without the wavelet layer.
    if "asmc" in ctrls and "asmc-linear" in ctrls:
        ablation = ""
        abl_path = os.path.join(d, "heldout-ablation.csv")
        if os.path.exists(abl_path):
            a, b = tuned["asmc"], read_rows(abl_path)
            p = paired(a, b)
            ablation = "\n" + render_block(
                "contest-wavelets-ablation.md", n_draws=len(a), max_mm="%.3g" % p["max_mm"],
                max_pct="%.2g" % p["max_pct"], median_mm="%.3g" % p["median_mm"], n_differ=p["differ"],
                verdict=p["verdict"])
        sections.append(render(
            "contest-wavelets.md", asmc_wins=wins["asmc"], asmc_median=mm(S["asmc"]["median"]),
            asmc_fail=S["asmc"]["fail"], linear_wins=wins["asmc-linear"], linear_median=mm(S["asmc-linear"]["median"]),
            linear_fail=S["asmc-linear"]["fail"], ablation=ablation))
    matched = [c for c in ("asmc", "fl-i") if os.path.exists(os.path.join(d, "heldout-matched-%s.csv" % c))]
    if matched:
        m_per_cell = dict(per_cell)
        m_rows = {}
        for c in matched:
            m_rows[c] = read_rows(os.path.join(d, "heldout-matched-%s.csv" % c))
            m_per_cell.update(cells_of(m_rows[c], c, cells))
        _, m_wins, m_within, m_worst = score(m_per_cell, ctrls, cells)
        rows = []
        for c in matched:
            ms = summary(m_rows[c])
            sets = ", ".join("`%s %s`" % (k, "%.4g" % float(v))
                             for k, v in toml_values(os.path.join(d, "matched-tuned-%s.toml" % c)))
            rows.append("| `%s` | %s | %d | %d | %.2f | %s | %s | %d | %.0f |" % (
                c, sets, m_wins[c], m_within[c], m_worst[c], mm(ms["median"]), mm(ms["p95"]), ms["fail"],
                tune_s.get("matched-" + c, float("nan"))))
        text = render("contest-matched.md", controllers=" and ".join("`%s`" % c for c in matched),
                      train_runs=log_rows(os.path.join(d, "matched-trials-%s.csv" % matched[0]))[0]["runs"],
                      matched_rows="\n".join(rows))
        if focus in matched:
            text += "\n" + render(
                "contest-matched-focus.md", focus=focus, wins=m_wins[focus], n_cells=n_cells, wins_before=wins[focus],
                within_factor="%.1f" % WITHIN, within_n=m_within[focus],
                top=max(ctrls, key=lambda c: (m_wins[c], -summary([r for k in cells for r in m_per_cell[(c, k)]])[
                    "median"])), top_wins=max(m_wins.values()))
        sections.append(text)
    b_ctrls = [c for c in ("asmc", "asmc-linear") if os.path.exists(os.path.join(d, "heldout-bearing-%s.csv" % c))]
    if b_ctrls:
        rows = []
        for c in b_ctrls:
            bs = summary(read_rows(os.path.join(d, "heldout-bearing-%s.csv" % c)))
            sets = ", ".join("`%s %s`" % (k, "%.4g" % float(v))
                             for k, v in toml_values(os.path.join(d, "bearing-tuned-%s.toml" % c)))
            rows.append("| `%s` | %s | %s | %s | %d | %.0f |" % (c, sets, mm(bs["median"]), mm(bs["p95"]), bs["fail"],
                                                               tune_s.get("bearing-" + c, float("nan"))))
        text = render("contest-bearing.md", controllers=" and ".join("`%s`" % c for c in b_ctrls),
                      bearing_rows="\n".join(rows))
        probes = [sc for sc in ("tuned", "1", "0.3", "0.1")
                  if os.path.exists(os.path.join(d, "wavelets-%s-asmc.csv" % sc))]
        if probes:
            rows = []
            for sc in probes:
                a = read_rows(os.path.join(d, "wavelets-%s-asmc.csv" % sc))
                b = read_rows(os.path.join(d, "wavelets-%s-asmc-linear.csv" % sc))
                p = paired(a, b)
                rows.append("| %s | %s | %s | %.3g | %.2g%% | %d |" % (
                    sc, mm(summary(a)["median"]), mm(summary(b)["median"]), p["max_mm"], p["max_pct"], p["differ"]))
            text += "\n" + render("contest-bearing-probes.md", probe_rows="\n".join(rows))
        sections.append(text)
    with open(args.doc, "w") as f:
        f.write(doc + "".join("\n" + x for x in sections))

    # ---- the registry's defaults (ControllerTraits::defaults, src/wmr/tools/registry.cpp), as C++.
    with open(os.path.join(d, "registry-defaults.txt"), "w") as f:
        for c in ctrls:
            f.write("%s: {%s}\n" % (c, ", ".join('{"%s", "%s"}' % (k, repr(float(v))) for k, v in settings[c])))

    # ---- the README block.
    with open(args.readme) as f:
        text = f.read()
    if BEGIN not in text or END not in text:
        die("%s lacks %s and %s" % (args.readme, BEGIN, END))
    new = (text[:text.index(BEGIN) + len(BEGIN)] + "\n" + render("readme-contest.md", n_cells=n_cells, verdict=verdict)
           + text[text.index(END):])
    with open(args.readme, "w") as f:
        f.write(new)


if __name__ == "__main__":
    main()
