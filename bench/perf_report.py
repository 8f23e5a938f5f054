#!/usr/bin/env python3
"""Write docs/PERFORMANCE.md from the raw results of scripts/perf-report.sh.

Reads, in --results: machine.txt, verify_format.txt, peer_check.txt, bits.txt,
wall.txt, hyperfine.json (optional), time_v.txt, bench.{cur,base}.json,
cg.{cur,base}.<case>.<n> (callgrind outputs), plain_ref_agree.txt and head.ref / baseline.ref.
The document's text is in scripts/figures/templates/performance*.md (performance.md is the
document with ${name} placeholders, the others its optional paragraphs), filled by docgen.render;
the tables, the figures and the verdicts are computed here and passed as fields.
Only the standard library is used.
"""
import argparse
import json
import os
import re
import statistics
import sys
from collections import defaultdict

# The one provenance, number format and prose templates of the generated documents (scripts/figures/docgen.py).
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "scripts", "figures"))
import docgen  # noqa: E402

CASES = {
    "asmc1": "ASMC N_v = 1, circle, true f logged (the CSV run's loop)",
    "asmc1-notruef": "ASMC N_v = 1, circle, true f not computed",
    "asmc1-paper-law": "the same, the paper's law alone (no supervisor, traction control compiled out)",
    "asmc1-float": "ASMC N_v = 1, circle, float",
    "asmc4-figure8": "ASMC N_v = 4, figure-eight",
    "fl": "feedback linearisation, circle",
    "rk4-ours": "open-loop plant step, our Rk4",
    "rk4-odeint": "open-loop plant step, Boost.Odeint runge_kutta4",
    "csv-circle": "simulate with CSV rows (circle), per step incl. one row",
    "csv-circle-float": "the same in float",
    "sim-default": "`wmr_sim --traj circle` as shipped (the default run; no CSV rows)",
    "sim-paper": "`wmr_sim --traj circle --preset paper` as shipped (no CSV rows)",
    "plain-ref": "the plain reference of the `--preset paper` run (bench/plain_reference.cpp; whole process)",
}


# The figures callgrind makes the same on every run of the same binary, libm and
# inputs (single-threaded cases: the CSV cases' second thread waits, so their
# counts vary by a few instructions and are not checked). The document carries
# them in a comment line that --verify compares with a fresh run. The whole-process
# counts of separate programs (sim-default, sim-paper and the plain reference they
# are set against, plain-ref) are not in it: --verify reruns the library loop only.
DETERMINISTIC = ["asmc1", "asmc1-notruef", "asmc1-paper-law", "asmc1-float", "asmc4-figure8", "fl", "rk4-ours", "rk4-odeint"]
MARK = "<!-- perf-report:deterministic "


def libm_variants(res, which="cur", case="asmc1-notruef", n1=2000, n2=40000):
    """The libm functions the ASMC steps run (between step n1 and n2): glibc picks the variants
    of sin/cos/exp by CPU feature, so they name the code the counts were made with."""
    p1, p2 = (os.path.join(res, f"cg.{which}.{case}.{n}") for n in (n1, n2))
    if not (os.path.exists(p1) and os.path.exists(p2)):
        return []
    s1, _, _ = parse_callgrind(p1)
    s2, _, _ = parse_callgrind(p2)
    return sorted({fn for (o, fn), v in s2.items() if o and "libm.so" in o and v > s1.get((o, fn), 0)})


def deterministic_block(cg_cur, res, n2):
    data = {"cases": {c: round(cg_cur[c]["total"], 2) for c in DETERMINISTIC if cg_cur.get(c)},
            "libm": libm_variants(res, n2=n2)}
    return MARK + json.dumps(data, sort_keys=True) + " -->"


def verify(doc, cg_cur, res):
    """Exit status 0 when every stated deterministic figure equals this run's, 1 when one differs."""
    text = read(doc)
    line = next((l for l in text.split("\n") if l.startswith(MARK)), None)
    if line is None:
        print(f"perf-report --verify: {doc} has no deterministic figures (regenerate it: scripts/perf-report.sh)")
        return 1
    stated = json.loads(line[len(MARK):-len(" -->")])
    libm_now = libm_variants(res)
    if libm_now != stated["libm"]:
        print(f"perf-report --verify: not comparable here: this machine's libm runs {libm_now}, the document's "
              f"ran {stated['libm']} (glibc chooses by CPU); nothing checked")
        return 0
    bad = 0
    for c, v in sorted(stated["cases"].items()):
        now = cg_cur.get(c)
        got = round(now["total"], 2) if now else None
        ok = got is not None and abs(got - v) <= 0.01
        bad += not ok
        print(f"perf-report --verify: {c}: stated {v} instructions per step, measured {got}: {'ok' if ok else 'DIFFERS'}")
    if bad:
        print(f"perf-report --verify: {bad} figure(s) of {doc} are not this tree's: regenerate it (scripts/perf-report.sh)")
    return 1 if bad else 0


def read(path, default=""):
    try:
        with open(path) as f:
            return f.read()
    except OSError:
        return default


# ---- callgrind -----------------------------------------------------------------------

def parse_callgrind(path):
    """Self cost per (object, function), call counts per callee, and the total."""
    names = {"ob": {}, "fn": {}, "fl": {}}
    space = {"ob": "ob", "cob": "ob", "fn": "fn", "cfn": "fn", "fl": "fl", "fi": "fl", "fe": "fl", "cfi": "fl",
             "cfl": "fl"}
    self_cost = defaultdict(int)
    calls = defaultdict(int)
    ob = fn = cfn = cob = None
    skip_next = False
    total = 0
    with open(path) as f:
        for line in f:
            line = line.rstrip("\n")
            if not line:
                continue
            m = re.match(r"^(ob|cob|fn|cfn|fl|fi|fe|cfi|cfl)=(.*)$", line)
            if m:
                key, rest = m.groups()
                sp = space[key]
                mm = re.match(r"^\((\d+)\)(?: (.*))?$", rest)
                if mm:
                    ident, name = mm.groups()
                    if name is not None:
                        names[sp][ident] = name
                    name = names[sp].get(ident, ident)
                else:
                    name = rest
                if key == "ob":
                    ob = name
                    cob = None
                elif key == "fn":
                    fn = name
                    cob = None
                elif key == "cob":
                    cob = name
                elif key == "cfn":
                    cfn = name
                continue
            if line.startswith("calls="):
                calls[(ob, cob or ob, cfn)] += int(line.split("=")[1].split()[0])
                skip_next = True
                continue
            if line.startswith("totals:") or line.startswith("summary:"):
                total = int(line.split()[1])
                continue
            if line[0] in "0123456789+-*":
                parts = line.split()
                if len(parts) >= 2:
                    cost = int(parts[-1])
                    if skip_next:  # the inclusive cost of the call just named
                        skip_next = False
                        cob = None  # cob= applies to one call only
                    else:
                        self_cost[(ob, fn)] += cost
    return self_cost, calls, total


def friction_gallery(res):
    """[(robot, friction per step, paper per step, ratio)] from perf-report.sh's friction gallery, or []."""
    path = os.path.join(res, "friction_robots.txt")
    if not os.path.exists(path):
        return []
    out = []
    for name in read(path).split():
        f = per_step(res, "cur", f"fr-{name}-friction", 2000, 6000)
        p = per_step(res, "cur", f"fr-{name}-paper", 2000, 6000)
        if f and p:
            out.append((name, f["total"], p["total"], f["total"] / p["total"]))
    return out


def startup_total(res, which):
    """Instructions of the whole 1 ms wmr_sim run (perf-report.sh's cg.WHICH.startup), or None."""
    path = os.path.join(res, f"cg.{which}.startup")
    if not os.path.exists(path):
        return None
    return parse_callgrind(path)[2]


def monte_carlo(res):
    """perf-report.sh's mc_time.txt as a dict, or None."""
    path = os.path.join(res, "mc_time.txt")
    if not os.path.exists(path):
        return None
    lines = read(path).strip().split("\n")
    t = lines[0].split()
    if len(t) < 5:
        return None
    d = {"elapsed": float(t[0]), "user": float(t[1]), "sys": float(t[2]), "pct": t[3], "rss_mib": int(t[4]) / 1024,
         "rows": 0, "distinct": 0, "ok": 0, "cpus": "?", "shard": None, "args": ""}
    for line in lines[1:]:
        p = line.split()
        if not p:
            continue
        if p[0] in ("rows", "distinct", "ok"):
            d[p[0]] = int(p[1])
        elif p[0] == "cpus":
            d["cpus"] = p[1]
        elif p[0] == "shard1":
            d["shard"] = int(p[2]) if p[1] == "same" else None
        elif p[0] == "args":
            d["args"] = " ".join(p[1:])
    return d


def plain_ref_agreement(res):
    """[(column, largest |reference - wmr_sim|, rows)] from perf-report.sh's plain_ref_agree.txt; None when
    missing, [] when the layouts differ."""
    text = read(os.path.join(res, "plain_ref_agree.txt")).strip()
    if not text:
        return None
    out = []
    for line in text.split("\n"):
        p = line.split()
        if len(p) != 3:
            return []
        out.append((p[0], float(p[1]), int(p[2])))
    return out


def after_head(rows):
    """Table rows for a placeholder right after the table's head line: each row on a line of its own,
    no line at all when there is no row."""
    return "".join("\n" + r for r in rows)


def plain_reference_section(cg, res, n1, n2):
    """The shipped wmr_sim against the plain reference (issue 27), all from this run's counts
    (templates/performance-plain-reference.md); "" when the run has no reference."""
    ref = cg["cur"].get("plain-ref")
    if not ref:
        return ""
    rows = [("the plain reference (bench/plain_reference.cpp)", ref),
            ("`wmr_sim --traj circle --preset paper` as shipped", cg["cur"].get("sim-paper")),
            ("`wmr_sim --traj circle` as shipped (the default run: the tuned gains and the torque limit on the same "
             "equations)", cg["cur"].get("sim-default")),
            ("the library's own loop on the same scenario, the paper's law alone (`wmr_probe asmc1-paper-law`: "
             "ClosedLoop without the tools' metrics; no supervisor, traction control compiled out, true f not "
             "computed)", cg["cur"].get("asmc1-paper-law"))]
    ref_rest = ref["total"] - ref["libm"]
    table = []
    for label, x in rows:
        if not x:
            continue
        rest = x["total"] - x["libm"]
        table.append(f"| {label} | {x['total']:.0f} | {x['libm']:.0f} | {rest:.0f} | {x['total'] / ref['total']:.2f}x | "
                     f"{rest / ref_rest:.2f}x |" if ref_rest > 0 else
                     f"| {label} | {x['total']:.0f} | {x['libm']:.0f} | {rest:.0f} | {x['total'] / ref['total']:.2f}x | - |")
    calls = ", ".join(f"{k} {v:.2f}" for k, v in sorted(ref["libm_calls"].items(), key=lambda kv: -kv[1]) if v >= 0.01)
    agree = plain_ref_agreement(res)
    trajectory = ""
    if agree:
        nonzero = [(c, d) for c, d, _ in agree if d != 0]
        cols = len(agree)
        if not nonzero:
            agreement = f" its {cols} columns (t, x_D, ..., tau_L) are bit-identical to wmr_sim's first {cols}"
        else:
            agreement = (f", the largest |difference| from wmr_sim's first {cols} columns: "
                         + ", ".join(f"{c} {d:.2g}" for c, d in nonzero) + " (every other column bit-identical)")
        trajectory = docgen.render("performance-plain-reference-trajectory.md", rows=f"{agree[0][2]:,}",
                                   agreement=agreement)
    elif agree == []:
        trajectory = "Its trajectory in this run: its CSV and wmr_sim's have different layouts (a defect).\n"
    return docgen.render("performance-plain-reference.md", n1=f"{n1:,}", n2=f"{n2:,}", n_diff=f"{n2 - n1:,}",
                         s1=f"{n1 / 1000:g}", s2=f"{n2 / 1000:g}", rows=after_head(table),
                         libm_calls=docgen.render("performance-plain-reference-libm.md", calls=calls) if calls else "",
                         trajectory=trajectory)


def per_step(res, which, case, n1, n2):
    p1 = os.path.join(res, f"cg.{which}.{case}.{n1}")
    p2 = os.path.join(res, f"cg.{which}.{case}.{n2}")
    if not (os.path.exists(p1) and os.path.exists(p2)):
        return None
    s1, c1, t1 = parse_callgrind(p1)
    s2, c2, t2 = parse_callgrind(p2)
    n = float(n2 - n1)
    libm = sum(v for (o, _), v in s2.items() if o and "libm.so" in o) - sum(
        v for (o, _), v in s1.items() if o and "libm.so" in o)
    libm_calls = defaultdict(float)
    for key in set(c1) | set(c2):  # calls into libm from outside it
        caller, o, f = key
        if o and "libm.so" in o and not (caller and "libm.so" in caller):
            libm_calls[f or "?"] += (c2.get(key, 0) - c1.get(key, 0)) / n
    top = []
    for key in set(s1) | set(s2):
        d = (s2.get(key, 0) - s1.get(key, 0)) / n
        if d >= 20:
            top.append((d, key))
    top.sort(reverse=True)
    if t2 - t1 <= 0:  # not a measurement (a refused run)
        return None
    return {"total": (t2 - t1) / n, "libm": libm / n, "libm_calls": dict(libm_calls), "top": top[:12]}


# ---- benchmarks -----------------------------------------------------------------------------

def load_bench(path):
    """name -> median entry (dict) of a Google Benchmark JSON file."""
    try:
        with open(path) as f:
            data = json.load(f)
    except (OSError, ValueError):
        return {}
    out = {}
    for b in data.get("benchmarks", []):
        if b.get("aggregate_name", "median") != "median":
            continue
        out[b.get("run_name", b["name"])] = b
    return out


def bench_context(path):
    """The "context" object of a Google Benchmark JSON file ({} when missing)."""
    try:
        with open(path) as f:
            return json.load(f).get("context", {})
    except (OSError, ValueError, AttributeError):
        return {}


def csv_size(res, name="circle"):
    """(data rows, bytes) of a CSV of bits.txt, or None."""
    for line in read(os.path.join(res, "bits.txt")).strip().split("\n"):
        p = line.split("|")
        if len(p) >= 6 and p[0] == name:
            try:
                return int(p[4]) - 1, int(p[5])
            except ValueError:
                return None
    return None


def unit_ns(b):
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[b.get("time_unit", "ns")]
    return scale


def fmt_ns(ns):
    if ns is None:
        return "-"
    if ns >= 1e6:
        return f"{ns / 1e6:.1f} ms"
    if ns >= 1e4:
        return f"{ns / 1e3:.1f} us"
    if ns >= 1e3:
        return f"{ns / 1e3:.2f} us"
    return f"{ns:.1f} ns"


def item_ns(b, counter):
    """Per-item time from an inverted rate counter (seconds per item) in ns."""
    if b is None or counter not in b:
        return None
    return float(b[counter]) * 1e9


def bench_time(b, real=False):
    if b is None:
        return None
    return float(b["real_time" if real else "cpu_time"]) * unit_ns(b)


# ---- document -------------------------------------------------------------------------------

def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--results", required=True)
    ap.add_argument("--n1", type=int, required=True)
    ap.add_argument("--n2", type=int, required=True)
    ap.add_argument("--out")
    ap.add_argument("--verify", metavar="DOC", help="compare the deterministic figures DOC states with these results")
    a = ap.parse_args()
    if not a.out and not a.verify:
        ap.error("--out or --verify is needed")
    res = a.results

    machine = read(os.path.join(res, "machine.txt")).strip().split("\n")
    head = read(os.path.join(res, "head.ref")).strip()
    base_ref = read(os.path.join(res, "baseline.ref")).strip()
    has_base = bool(base_ref)
    cur = load_bench(os.path.join(res, "bench.cur.json"))
    base = load_bench(os.path.join(res, "bench.base.json")) if has_base else {}

    # wall times of wmr_sim
    walls = defaultdict(list)
    for line in read(os.path.join(res, "wall.txt")).split("\n"):
        p = line.split()
        if len(p) == 3 and p[2]:
            walls[(p[0], p[1])].append(float(p[2]))

    def wall(which, name, f=statistics.median):
        v = walls.get((which, name))
        return f(v) if v else None

    hyper = {}
    try:
        with open(os.path.join(res, "hyperfine.json")) as f:
            for r in json.load(f)["results"]:
                hyper[r["command"]] = r
    except (OSError, ValueError, KeyError):
        pass
    rss = re.search(r"Maximum resident set size \(kbytes\): (\d+)", read(os.path.join(res, "time_v.txt")))

    cg = {w: {c: per_step(res, w, c, a.n1, a.n2) for c in CASES} for w in ("cur", "base")}
    if a.verify:
        return verify(a.verify, cg["cur"], res)

    F = {}  # the fields of templates/performance.md
    run = [f"- tree: `{head}`" + (f", baseline: `{base_ref}`" if has_base else ", no baseline")]
    par = read(os.path.join(res, "parallel.txt")).split()
    if len(par) == 2:
        one, two = float(par[0]), float(par[1])
        run.append(f"- second CPU: two copies of a fixed loop side by side took {two / one:.2f}x one copy's time "
                   f"({'free' if two / one < 1.3 else 'busy with other work: the helper thread could not run in parallel'})")
    build = {}
    for line in read(os.path.join(res, "build.txt")).split("\n"):
        if "=" in line:
            k, v = line.split("=", 1)
            build[k.strip()] = v.strip()
    prov_file = os.path.join(res, "provenance.txt")
    prov = docgen.read_kv(prov_file) if os.path.exists(prov_file) else {}
    mhz = f"{machine[2]} MHz" if machine and len(machine) > 2 else ""
    run += docgen.provenance_lines(prov, run=f"measured {build.get('date', '?')}" + (f", {mhz}" if mhz else ""))
    if machine and len(machine) > 4:
        run.append(f"- load when the report started: `{machine[4].strip()}`")
    if build:
        run.append(f"- build (read from the build tree): CMAKE_BUILD_TYPE `{build.get('build_type', '?')}`; "
                   f"wmr_probe's compile flags `{build.get('probe_flags', '?')}`; wmr_bench's "
                   f"`{build.get('bench_flags', '?')}`")
    F["run"] = "\n".join(run)
    F["bench_debug"] = ("\n  Google Benchmark reports its own library as built as DEBUG; the timed code is built as listed above."
                        if bench_context(os.path.join(res, "bench.cur.json")).get("library_build_type") == "debug"
                        else "")

    # ---- goals
    G = []  # the rows of "Against the goals"
    w = G.append
    c_now, c_base = wall("cur", "circle"), wall("base", "circle")

    def ratio(x, y):
        return f"{x / y:.2f}x" if x and y else "-"

    size = csv_size(res)
    mb = f"{size[1] / 1e6:.0f} MB" if size else "? MB"
    rows_txt = f"{size[0]:,} CSV rows and a header, {mb}" if size else "CSV rows"
    w(f"| `wmr_sim --traj circle` (40,000 steps, {rows_txt}), its reported wall time, median "
      f"(min) | {fmt_ns(c_base * 1e6) if c_base else '-'} ({fmt_ns(wall('base', 'circle', min) * 1e6) if c_base else '-'}) "
      f"| {fmt_ns(c_now * 1e6) if c_now else '-'} ({fmt_ns(wall('cur', 'circle', min) * 1e6) if c_now else '-'}) "
      f"| {ratio(c_now, c_base)} | |")
    o_now, o_base = wall("cur", "circle-1cpu"), wall("base", "circle-1cpu")
    if o_now:
        w(f"| same on one CPU (`taskset -c 0`: rows formatted in the loop) | {fmt_ns(o_base * 1e6) if o_base else '-'} "
          f"| {fmt_ns(o_now * 1e6)} | {ratio(o_now, o_base)} | |")
    f_now, f_base = wall("cur", "float"), wall("base", "float")
    w(f"| same, `--scalar float` | {fmt_ns(f_base * 1e6) if f_base else '-'} | {fmt_ns(f_now * 1e6) if f_now else '-'} "
      f"| {ratio(f_now, f_base)} | |")
    l_now, l_base = wall("cur", "fl"), wall("base", "fl")
    w(f"| same, `--controller fl` | {fmt_ns(l_base * 1e6) if l_base else '-'} | {fmt_ns(l_now * 1e6) if l_now else '-'} "
      f"| {ratio(l_now, l_base)} | |")
    for name, label, counter, goal in [
        ("BM_ClosedLoop_Asmc1/40000", "closed-loop step, ASMC N_v = 1 (true f logged), CPU, mean over a whole 40 s run",
         "step", "350 ns"),
        ("BM_ClosedLoop_Asmc1_NoTrueF/40000", "closed-loop step, ASMC N_v = 1 (true f not computed), CPU, 40 s run",
         "step", "350 ns"),
        ("BM_ClosedLoop_Asmc1_Float/40000", "the same in float, CPU, 40 s run", "step", "<= double"),
        ("BM_Rk4_Ours/1000", "RK4 step on the slipping plant, CPU", "step", ""),
        ("BM_Format_Ours_Double", "one CSV number, format_double, CPU", "value", ""),
        ("BM_CsvRow", "one 25-field CSV row through CsvWriter, CPU", "row", ""),
    ]:
        now_v, base_v = item_ns(cur.get(name), counter), item_ns(base.get(name), counter)
        w(f"| {label} | {fmt_ns(base_v)} | {fmt_ns(now_v)} | {ratio(now_v, base_v)} | {goal} |")
    # Issue 27's whole-process goals (hyperfine -N, the minimum of its runs; the one-CPU run under taskset -c 0).
    for key, label, goal in [("current", "whole process, `wmr_sim --traj circle` writing its CSV to this disk "
                              "(hyperfine, minimum of 10 runs)", 57e-3),
                             ("current, one CPU (taskset -c 0)", "the same on one CPU (`taskset -c 0`)", 76e-3)]:
        h = hyper.get(key)
        if h:
            met = "met" if h["min"] <= goal else f"missed by {(h['min'] - goal) * 1e3:.1f} ms"
            w(f"| {label} | | {h['min'] * 1e3:.1f} ms | | <= {goal * 1e3:.0f} ms ({met}) |")
    cs = cg["cur"].get("asmc1")
    bs = cg["base"].get("asmc1")
    if cs:
        span = f"steps {a.n1:,}-{a.n2:,} of the 40 s run"
        w(f"| instructions per closed-loop step (ASMC N_v = 1, callgrind, {span}) | {bs['total']:.0f} | "
          f"{cs['total']:.0f} | {ratio(cs['total'], bs['total']) if bs else '-'} | 3,000 |" if bs else
          f"| instructions per closed-loop step (callgrind, {span}) | - | {cs['total']:.0f} | - | 3,000 |")
    pl_c, pl_b = cg["cur"].get("asmc1-paper-law"), cg["base"].get("asmc1-paper-law")
    if pl_c:
        w(f"| the same, the paper's law alone (later issues' additions off: no supervisor, traction control compiled "
          f"out; true f not computed) | {pl_b['total']:.0f} | {pl_c['total']:.0f} | "
          f"{ratio(pl_c['total'], pl_b['total'])} | 3,000 |" if pl_b else
          f"| the same, the paper's law alone (additions off, true f not computed) | - | {pl_c['total']:.0f} | - | 3,000 |")
    for case, label in [("sim-default", "`wmr_sim --traj circle` as a user runs it (the default run: the baseline's "
                                        "own defaults in the baseline column)"),
                        ("sim-paper", "`wmr_sim --traj circle --preset paper` as a user runs it")]:
        x, y = cg["cur"].get(case), cg["base"].get(case)
        if x:
            w(f"| instructions per step, {label}, no CSV rows (callgrind, steps {a.n1:,}-{a.n2:,}) | "
              f"{y['total']:.0f} | {x['total']:.0f} | {ratio(x['total'], y['total'])} | 3,300 |" if y else
              f"| instructions per step, {label}, no CSV rows (callgrind, steps {a.n1:,}-{a.n2:,}) | - | "
              f"{x['total']:.0f} | - | 3,300 |")
    fr = friction_gallery(res)
    if fr:
        worst = max(fr, key=lambda x: x[3])
        met = sum(1 for x in fr if x[3] <= 4)
        w(f"| friction plant / paper plant, instructions per step of `wmr_sim --traj circle` (no CSV rows, steps "
          f"2,000-6,000), the largest over the {len(fr)} robots of data/ (table below) | | {worst[3]:.2f}x "
          f"({worst[0]}) | | <= 4x ({met} of {len(fr)} met) |")
    st_c, st_b = startup_total(res, "cur"), startup_total(res, "base")
    if st_c:
        w(f"| instructions of a 1 ms `wmr_sim --traj circle` run (`--duration 0.001`: start-up, the process with "
          f"its libraries and the URDF; callgrind, whole process) | {f'{st_b:,}' if st_b else '-'} | {st_c:,} | "
          f"{ratio(st_c, st_b)} | |")
    mc = monte_carlo(res)
    if mc:
        w(f"| 10,000 distinct 40 s scenarios, `wmr_batch --sample 10000` (Monte Carlo below), elapsed on {mc['cpus']} "
          f"CPUs | | {mc['elapsed']:.1f} s | | <= 60 s ({'met' if mc['elapsed'] <= 60 else 'missed'}) |")
    csv_c, csv_b = cg["cur"].get("csv-circle"), cg["base"].get("csv-circle")
    if csv_c:
        w(f"| instructions per step of the CSV run (step + one row, all threads) | "
          f"{csv_b['total']:.0f} | {csv_c['total']:.0f} | {ratio(csv_c['total'], csv_b['total'])} | |" if csv_b else
          f"| instructions per step of the CSV run | - | {csv_c['total']:.0f} | - | |")
    o = item_ns(cur.get("BM_Rk4_Ours/1000"), "step")
    p = item_ns(cur.get("BM_Rk4_Odeint/1000"), "step")
    w(f"| ours / Boost.Odeint, RK4 step on the slipping plant (same run; ours as ClosedLoop calls it) | | "
      f"{fmt_ns(o)} / {fmt_ns(p)} | {ratio(o, p)} | <= 1 |")
    q = item_ns(cur.get("BM_Rk4_Ours_OdeintCalls/1000"), "step")
    if q:
        w(f"| the same, ours called as Odeint is (`do_step(sys, x, t, dt)`: the same evaluations) | | "
          f"{fmt_ns(q)} / {fmt_ns(p)} | {ratio(q, p)} | <= 1 |")
    ro, rp = cg["cur"].get("rk4-ours"), cg["cur"].get("rk4-odeint")
    if ro and rp:
        w(f"| ours / Boost.Odeint in instructions per RK4 step (callgrind) | | {ro['total']:.0f} / {rp['total']:.0f} "
          f"| {ratio(ro['total'], rp['total'])} | <= 1 |")
    F["goal_rows"] = "\n".join(G)
    F["whole_process"] = (docgen.render("performance-whole-process.md", mb=mb, rows=after_head(
        f"| {k} | {r['mean'] * 1e3:.1f} ms | {r['stddev'] * 1e3:.1f} ms | {r['min'] * 1e3:.1f} ms |"
        for k, r in hyper.items())) + "\n") if hyper else ""
    F["peak_memory"] = (docgen.render("performance-peak-memory.md", mib=f"{int(rss.group(1)) / 1024:.1f}") + "\n"
                        if rss else "")
    F["plain_reference"] = plain_reference_section(cg, res, a.n1, a.n2)

    # ---- correctness
    bits = [line.split("|") for line in read(os.path.join(res, "bits.txt")).strip().split("\n")]
    bits = [p for p in bits if len(p) >= 6]
    compared = [p for p in bits if p[3]]
    F["csvs_compared"] = ""
    if compared:
        n_zero = sum(p[2] != p[3] and len(p) > 6 and p[6].split(" ")[0] == "0" for p in compared)
        F["csvs_compared"] = docgen.render(
            "performance-csvs-compared.md", n=len(compared), n_same=sum(p[2] == p[3] for p in compared),
            appended=(f"; {n_zero} differ in bytes but not in any value of the baseline's columns (columns were "
                      "appended)" if n_zero else ""))
    csv_rows = []
    for p in bits:
        same = "-" if not p[3] else ("yes" if p[2] == p[3] else "no")
        diff = p[6] if len(p) > 6 and p[6] else "-"
        csv_rows.append(f"| {p[0]} | `{p[1]}` | {int(p[4]) - 1} + header | {p[5]} | `{p[2][:16]}...` | {same} | {diff} |")
    F["csv_rows"] = after_head(csv_rows)
    vf = read(os.path.join(res, "verify_format.txt")).strip().split("\n")
    F["verify_format"] = vf[-1] if vf and vf[-1] else "`wmr_verify_format`: not run"
    pc = read(os.path.join(res, "peer_check.txt")).strip()
    F["peer_check"] = pc if pc else "not run"

    # ---- benchmarks table
    B = []
    for name in cur:
        b_now = cur[name]
        b_base = base.get(name)
        counter = next((k for k in ("step", "row", "value") if k in b_now), None)
        if name.startswith("BM_Scenario"):
            v_now, v_base = bench_time(b_now, real=True), bench_time(b_base, real=True)
            extra_now = f" ({b_now.get('cpu_ms_all_threads', 0):.1f} ms CPU)"
            extra_base = f" ({b_base.get('cpu_ms_all_threads', 0):.1f} ms CPU)" if b_base else ""
        else:
            v_now, v_base = item_ns(b_now, counter), item_ns(b_base, counter)
            extra_now = extra_base = ""
        if has_base:
            B.append(f"| {name} | {fmt_ns(v_base)}{extra_base} | {fmt_ns(v_now)}{extra_now} | {ratio(v_now, v_base)} |")
        else:
            B.append(f"| {name} | {fmt_ns(v_now)}{extra_now} |")
    F["bench_table"] = ("| benchmark | baseline | now | now / baseline |\n|---|---|---|---|" if has_base else
                        "| benchmark | now |\n|---|---|") + after_head(B)
    F["peer_ratios"] = ", ".join(
        f"{label} {ratio(item_ns(cur.get(x), 'step'), item_ns(cur.get(y), 'step'))}"
        for label, x, y in [("slipping plant", "BM_Rk4_Ours/1000", "BM_Rk4_Odeint/1000"),
                            ("plant without slip and tau_d", "BM_Rk4_Ours_NoSlip/1000", "BM_Rk4_Odeint_NoSlip/1000"),
                            ("cheap linear system (stepper overhead)", "BM_Rk4_Ours_Linear/1000",
                             "BM_Rk4_Odeint_Linear/1000")])
    rt = ratio(item_ns(cur.get("BM_Rk4_Ours/1000"), "step"), item_ns(cur.get("BM_Rk4_Odeint/1000"), "step"))
    F["odeint_instructions"] = docgen.render("performance-odeint-instructions.md", more=f"{rp['total'] / ro['total']:.2f}",
                                             ratio=rt) if ro and rp else ""

    # ---- scaling
    ctl = {n: item_ns(cur.get(f"BM_Controller_Asmc<double, {n}>"), "step") for n in (1, 2, 4, 8, 16)}
    cl_names = {1: "BM_ClosedLoop_Asmc1/40000", 2: "BM_ClosedLoop_AsmcN<2>/40000", 4: "BM_ClosedLoop_AsmcN<4>/40000",
                8: "BM_ClosedLoop_AsmcN<8>/40000", 16: "BM_ClosedLoop_Asmc16/40000"}
    cl = {n: item_ns(cur.get(name), "step") for n, name in cl_names.items()}

    def inc(tab, n):
        if n == 1 or tab.get(n) is None or tab.get(1) is None:
            return "-"
        return fmt_ns((tab[n] - tab[1]) / (n - 1))
    F["wavelet_rows"] = "\n".join(f"| {n} | {fmt_ns(ctl.get(n))} | {inc(ctl, n)} | {fmt_ns(cl.get(n))} | {inc(cl, n)} |"
                                  for n in (1, 2, 4, 8, 16))
    D = []
    for d in (10, 100, 1000):
        b = cur.get(f"BM_Scenario_Circle_NoCsv_Seconds/{d}/real_time")
        cpu_ns = float(b["cpu_ms_all_threads"]) * 1e6 if b and "cpu_ms_all_threads" in b else None
        D.append(f"| {d} s | {fmt_ns(bench_time(b, real=True))} | {fmt_ns(cpu_ns)} | "
                 f"{fmt_ns(cpu_ns / d if cpu_ns is not None else None)} |")
    F["duration_rows"] = "\n".join(D)
    bt = read(os.path.join(res, "batch_time.txt")).split()
    F["batch"] = (docgen.render("performance-batch.md", elapsed=bt[0], user=bt[1], sys=bt[2], pct=bt[3], cpus=bt[4])
                  + "\n") if len(bt) >= 5 else ""
    F["monte_carlo"] = ""
    if mc and mc["rows"] > 0:
        F["monte_carlo"] = docgen.render(
            "performance-monte-carlo.md", args=mc["args"], rows=f"{mc['rows']:,}", distinct=f"{mc['distinct']:,}",
            ok=f"{mc['ok']:,}", elapsed=f"{mc['elapsed']:.1f}", user=f"{mc['user']:.1f}", sys=f"{mc['sys']:.1f}",
            pct=mc["pct"], cpus=mc["cpus"], rss_mib=f"{mc['rss_mib']:.1f}", cpu_ms=f"{1e3 * mc['user'] / mc['rows']:.1f}",
            goal=("met." if mc["elapsed"] <= 60 else
                  f"missed by {mc['elapsed'] - 60:.1f} s ({100 * (mc['elapsed'] / 60 - 1):.0f} %)."),
            shard=(f"the same {mc['shard']:,} rows, byte for byte." if mc["shard"] else "**other rows** (a defect).")) + "\n"

    # ---- callgrind
    F.update(n1=a.n1, n2=a.n2, n_diff=a.n2 - a.n1, n1_commas=f"{a.n1:,}", n2_commas=f"{a.n2:,}")
    C = []
    for c, label in CASES.items():
        x, y = cg["cur"].get(c), cg["base"].get(c)
        if not x:
            continue
        if has_base:
            C.append(f"| {label} | {y['total']:.0f} | {x['total']:.0f} | {x['libm']:.0f} | {x['total'] - x['libm']:.0f} |"
                     if y else f"| {label} | - | {x['total']:.0f} | {x['libm']:.0f} | {x['total'] - x['libm']:.0f} |")
        else:
            C.append(f"| {label} | {x['total']:.0f} | {x['libm']:.0f} | {x['total'] - x['libm']:.0f} |")
    F["callgrind_table"] = ("| case | baseline | now | now: libm | now: rest |\n|---|---|---|---|---|" if has_base else
                            "| case | now | libm | rest |\n|---|---|---|---|") + after_head(C)
    F["asmc_profile"] = ""
    if cs:
        def libm_calls(s):
            return ", ".join(f"{k} {v:.2f}" for k, v in sorted(s["libm_calls"].items(), key=lambda kv: -kv[1]) if v >= 0.01)
        F["asmc_profile"] = docgen.render(
            "performance-asmc-profile.md", calls=libm_calls(cs), baseline_calls="; baseline: " + libm_calls(bs) if bs else "",
            rows=after_head(f"| {d:.0f} | `{re.sub(r'[(].*', '(...)', fn or '?')}` ({os.path.basename(ob or '?')}) |"
                            for d, (ob, fn) in cs["top"])) + "\n"

    # ---- floor
    lf = cur.get("BM_LibmFloor_Asmc1/40000")
    step_now = item_ns(cur.get("BM_ClosedLoop_Asmc1/40000"), "step")
    lf_ns = item_ns(lf, "step")
    ch = {}  # stage-shift chains: scalar -> (fraction chained, longest run, direct evaluations, steps)
    for line in read(os.path.join(res, "chains.txt")).split("\n"):
        p = line.split()
        if len(p) == 5:
            ch[p[0]] = (float(p[1]), int(p[2]), int(p[3]), int(p[4]))
    F["floor_intro"] = (docgen.render_block("performance-floor-libm-cost.md",
                                            per_call=f"{cs['libm'] / sum(cs['libm_calls'].values()):.0f}")
                        if cs and sum(cs["libm_calls"].values()) > 0 else
                        "The design fixes how many libm calls a step makes.")
    F["direct"] = (f"{ch['double'][2] / ch['double'][3]:.2f} direct evaluations per step (`wmr_probe shift-chains`, "
                   "below)") if "double" in ch else "at most one direct evaluation per step"
    F["libm_floor"] = docgen.render(
        "performance-libm-floor.md", floor=fmt_ns(lf_ns), step=fmt_ns(step_now), percent=f"{100 * lf_ns / step_now:.0f}",
        rest=fmt_ns(step_now - lf_ns)) if lf_ns and step_now else ""
    F["libm_share"] = docgen.render("performance-libm-share.md", libm=f"{cs['libm']:.0f}", total=f"{cs['total']:.0f}",
                                    percent=f"{100 * cs['libm'] / cs['total']:.0f}") if cs else ""
    c_row = item_ns(cur.get("BM_CsvRow"), "row")
    F["csv_run"] = docgen.render(
        "performance-csv-run.md", step=fmt_ns(step_now), row=fmt_ns(c_row), sum=fmt_ns(step_now + c_row),
        run_ms=f"{40000 * (step_now + c_row) / 1e6:.0f}", split_ms=f"{20000 * (step_now + c_row) / 1e6:.0f}",
        mb=mb) + "\n" if c_row and step_now else ""
    # ---- the friction plant across the gallery
    F["friction_gallery"] = docgen.render("performance-friction-gallery.md", rows=after_head(
        f"| {name} | {f:,.0f} | {p_:,.0f} | {r:.2f}x | {'met' if r <= 4 else 'missed'} |"
        for name, f, p_, r in fr)) + "\n" if fr else ""
    # ---- MuJoCo beside the analytic plant
    mj = read(os.path.join(res, "mujoco.txt")).split()
    if len(mj) == 3:
        mj_ms, an_ms, periods = float(mj[0]), float(mj[1]), int(float(mj[2]))
        F["mujoco"] = docgen.render_block(
            "performance-mujoco.md", periods=f"{periods:,}", mujoco_ms=f"{mj_ms:.1f}",
            mujoco_us=f"{1000 * mj_ms / periods:.1f}", analytic_ms=f"{an_ms:.1f}",
            analytic_us=f"{1000 * an_ms / periods:.2f}", times=f"{mj_ms / an_ms:.0f}")
    else:
        F["mujoco"] = docgen.render_block("performance-mujoco-skipped.md")
    # ---- "What changed" and "Not done": the figures they quote from this run
    F["kdt_miss"] = f"{sum((k * 0.001) + 0.001 != (k + 1) * 0.001 for k in range(40000)):,}"  # same IEEE double arithmetic
    F["libm_now"] = f"{cs['libm']:.0f}" if cs else "(not measured in this run)"
    fo, fs = item_ns(cur.get("BM_Format_Ours_Float"), "value"), item_ns(cur.get("BM_Format_StdToChars_Float"), "value")
    F["float_fmt"] = (f"`format_float` takes {ratio(fo, fs)} the time of `std::to_chars(float)` in this run"
                      if fo and fs else "`format_float` against `std::to_chars(float)`: not measured in this run")
    if ch:  # the claim about drift, measured (stage-shift chains)
        F["drift"] = docgen.render_block("performance-drift.md", chains="; ".join(
            f"{k}: {100 * v[0]:.0f} % of the steps of a 40 s run reach t_(k+1) by a second shift, "
            f"in runs of up to {v[1]} steps ({v[2]:,} direct evaluations in {v[3]:,} steps)" for k, v in ch.items()))
    else:
        F["drift"] = "and shifts can chain from step to step (not measured in this run)."
    F["deterministic"] = deterministic_block(cg["cur"], res, a.n2)
    with open(a.out, "w") as f:
        f.write(docgen.render("performance.md", **F))


if __name__ == "__main__":
    raise SystemExit(main())
