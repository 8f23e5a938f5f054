#!/usr/bin/env python3
"""Write docs/PERFORMANCE.md from the raw results of scripts/perf-report.sh.

Reads, in --results: machine.txt, verify_format.txt, peer_check.txt, bits.txt,
wall.txt, hyperfine.json (optional), time_v.txt, bench.{cur,base}.json,
cg.{cur,base}.<case>.<n> (callgrind outputs), plain_ref_agree.txt and head.ref / baseline.ref.
Only the standard library is used.
"""
import argparse
import json
import os
import re
import statistics
import sys
from collections import defaultdict

# The one provenance and number format of the generated documents (scripts/figures/docgen.py).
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


def plain_reference_section(w, cg, res, n1, n2):
    """The shipped wmr_sim against the plain reference (issue 27), all from this run's counts."""
    ref = cg["cur"].get("plain-ref")
    if not ref:
        return
    w("## Against a plain reference")
    w("")
    w("`bench/plain_reference.cpp` is `wmr_sim --traj circle --preset paper` written as a careful engineer ports")
    w("the paper's simulation to C: one C++17 file of scalar code and fixed arrays (no Eigen, no library header),")
    w("the same equations in the same evaluation order, the same libm calls (the slips' mid-points by the addition")
    w("theorems, tau_d's sin/cos shared with the slips', one sincos per heading) and the same projections of the")
    w("weights, so its trajectory is the shipped binary's (below). It leaves out what the shipped binary does")
    w("besides the paper's step: the CSV writer (the counted runs write no rows either), the metrics and the")
    w("outcome, the truth's second tracking computation (with exact sensors the controller's e and s are the")
    w("truth's), every fault check (finite inputs and outputs, a stale input, h's regularisation), traction")
    w("control, motors and the torque limit, and the any-start supervisor (it stops if the target leaves the")
    w("law's domain, which the paper's run never does): the ratios are the cost of that generality and")
    w("bookkeeping on the paper's run, not of other arithmetic.")
    w("")
    w("Instructions per step counted as the `wmr_sim` rows are, in the same run: callgrind on the whole process,")
    w(f"(I({n2:,} steps) - I({n1:,})) / {n2 - n1:,} (`wmr_plain_reference {n1 / 1000:g}` and "
      f"`wmr_plain_reference {n2 / 1000:g}`; `wmr_sim ... --duration {n1 / 1000:g}` and `{n2 / 1000:g}`, no CSV rows).")
    w("")
    w("| program | instructions per step | libm | rest | ratio to the reference | rest: ratio |")
    w("|---|---|---|---|---|---|")
    rows = [("the plain reference (bench/plain_reference.cpp)", ref),
            ("`wmr_sim --traj circle --preset paper` as shipped", cg["cur"].get("sim-paper")),
            ("`wmr_sim --traj circle` as shipped (the default run: the tuned gains and the torque limit on the same "
             "equations)", cg["cur"].get("sim-default")),
            ("the library's own loop on the same scenario, the paper's law alone (`wmr_probe asmc1-paper-law`: "
             "ClosedLoop without the tools' metrics; no supervisor, traction control compiled out, true f not "
             "computed)", cg["cur"].get("asmc1-paper-law"))]
    ref_rest = ref["total"] - ref["libm"]
    for label, x in rows:
        if not x:
            continue
        rest = x["total"] - x["libm"]
        w(f"| {label} | {x['total']:.0f} | {x['libm']:.0f} | {rest:.0f} | {x['total'] / ref['total']:.2f}x | "
          f"{rest / ref_rest:.2f}x |" if ref_rest > 0 else
          f"| {label} | {x['total']:.0f} | {x['libm']:.0f} | {rest:.0f} | {x['total'] / ref['total']:.2f}x | - |")
    w("")
    calls = ", ".join(f"{k} {v:.2f}" for k, v in sorted(ref["libm_calls"].items(), key=lambda kv: -kv[1]) if v >= 0.01)
    if calls:
        w(f"libm calls per step of the reference: {calls}.")
    agree = plain_ref_agreement(res)
    if agree:
        nonzero = [(c, d) for c, d, _ in agree if d != 0]
        cols = len(agree)
        if not nonzero:
            w(f"Its trajectory in this run: over the whole 40 s ({agree[0][2]:,} rows) its {cols} columns (t, x_D, ..., "
              f"tau_L) are bit-identical to wmr_sim's first {cols}; ctest \"bench: the plain reference "
              f"(bench/plain_reference.cpp) tracks wmr_sim --traj circle --preset paper within 1e-9\" checks 5 s.")
        else:
            w(f"Its trajectory in this run: over the whole 40 s ({agree[0][2]:,} rows), the largest |difference| "
              f"from wmr_sim's first {cols} columns: " + ", ".join(f"{c} {d:.2g}" for c, d in nonzero) +
              " (every other column bit-identical); ctest \"bench: the plain reference (bench/plain_reference.cpp) "
              "tracks wmr_sim --traj circle --preset paper within 1e-9\" checks 5 s.")
    elif agree == []:
        w("Its trajectory in this run: its CSV and wmr_sim's have different layouts (a defect).")
    w("")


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

    L = []
    w = L.append
    w("# Performance")
    w("")
    w("Generated by `scripts/perf-report.sh` (do not edit by hand: rerun it). Numbers are from one")
    w("session on the machine below; the baseline column is the tree at the baseline commit, built")
    w("with the same bench/ sources and run in the same session, so the ratios compare like with like.")
    w("The machine is shared with other work: wall times are medians (and minima) of repeated runs.")
    w("")
    w(f"- tree: `{head}`" + (f", baseline: `{base_ref}`" if has_base else ", no baseline"))
    par = read(os.path.join(res, "parallel.txt")).split()
    if len(par) == 2:
        one, two = float(par[0]), float(par[1])
        w(f"- second CPU: two copies of a fixed loop side by side took {two / one:.2f}x one copy's time "
          f"({'free' if two / one < 1.3 else 'busy with other work: the helper thread could not run in parallel'})")
    build = {}
    for line in read(os.path.join(res, "build.txt")).split("\n"):
        if "=" in line:
            k, v = line.split("=", 1)
            build[k.strip()] = v.strip()
    prov_file = os.path.join(res, "provenance.txt")
    prov = docgen.read_kv(prov_file) if os.path.exists(prov_file) else {}
    mhz = f"{machine[2]} MHz" if machine and len(machine) > 2 else ""
    for line in docgen.provenance_lines(prov, run=f"measured {build.get('date', '?')}" + (f", {mhz}" if mhz else "")):
        w(line)
    if machine and len(machine) > 4:
        w(f"- load when the report started: `{machine[4].strip()}`")
    if build:
        w(f"- build (read from the build tree): CMAKE_BUILD_TYPE `{build.get('build_type', '?')}`; "
          f"wmr_probe's compile flags `{build.get('probe_flags', '?')}`; wmr_bench's `{build.get('bench_flags', '?')}`")
    w("- Google Benchmark and Boost.Odeint: the Debian packages (scripts/install-deps.sh).")
    if bench_context(os.path.join(res, "bench.cur.json")).get("library_build_type") == "debug":
        w("  Google Benchmark reports its own library as built as DEBUG; the timed code is built as listed above.")
    w("")

    # ---- goals
    w("## Against the goals")
    w("")
    w("| what | baseline | now | ratio | goal |")
    w("|---|---|---|---|---|")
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
    w("")
    if hyper:
        w(f"Whole process (`hyperfine -N`, includes process start, loading the URDF and committing the {mb}")
        w("file: the rename over the previous output, and with `--fsync` the `fsync` before it; wmr_sim's")
        w("reported wall time stops before the commit (apps/wmr_sim.cpp). `--fsync` is opt-in since 9132d3a;")
        w("a baseline older than that always calls `fsync`. The start-up rows run 1 ms (one step and one row:")
        w("the process, its libraries, the URDF, the commit); the last row writes to tmpfs (`/dev/shm`):")
        w("")
        w("| command | mean | sd | min |")
        w("|---|---|---|---|")
        for k, r in hyper.items():
            w(f"| {k} | {r['mean'] * 1e3:.1f} ms | {r['stddev'] * 1e3:.1f} ms | {r['min'] * 1e3:.1f} ms |")
        w("")
    if rss:
        w(f"Peak resident memory of `wmr_sim --traj circle`: {int(rss.group(1)) / 1024:.1f} MiB (`/usr/bin/time -v`).")
        w("")

    plain_reference_section(w, cg, res, a.n1, a.n2)

    # ---- correctness
    w("## Results")
    w("")
    bits = [line.split("|") for line in read(os.path.join(res, "bits.txt")).strip().split("\n")]
    bits = [p for p in bits if len(p) >= 6]
    compared = [p for p in bits if p[3]]
    if compared:
        n_same = sum(p[2] == p[3] for p in compared)
        n_zero = sum(p[2] != p[3] and len(p) > 6 and p[6].split(" ")[0] == "0" for p in compared)
        w(f"Of {len(compared)} CSVs, {n_same} are byte-identical to the baseline's"
          + (f"; {n_zero} differ in bytes but not in any value of the baseline's columns (columns were appended)"
             if n_zero else "") + ".")
    w("SHA-256 of the CSVs (`--robot data/wmr.urdf`) and the largest")
    w("difference of any CSV value from the baseline's (relative to the largest |value| of its column):")
    w("")
    w("| case | arguments | rows | bytes | sha256 (now) | = baseline | max difference (relative) |")
    w("|---|---|---|---|---|---|---|")
    for p in bits:
        same = "-" if not p[3] else ("yes" if p[2] == p[3] else "no")
        diff = p[6] if len(p) > 6 and p[6] else "-"
        w(f"| {p[0]} | `{p[1]}` | {int(p[4]) - 1} + header | {p[5]} | `{p[2][:16]}...` | {same} | {diff} |")
    w("")
    vf = read(os.path.join(res, "verify_format.txt")).strip().split("\n")
    w(f"- Number formatting: {vf[-1] if vf and vf[-1] else '`wmr_verify_format`: not run'} (format_double / format_float against")
    w("  std::to_chars byte for byte: random bit patterns, magnitudes 1e-30..1e17, the CSV range, integers,")
    w("  dyadic fractions, powers of 2 and 10 and their neighbours, subnormals, extremes, the buffer-size")
    w("  contract; bench/verify_format.cpp, also ctest \"bench: format_double/format_float equal std::to_chars\").")
    w("  `wmr_verify_format --float-exhaustive` checks all 2^32 floats; this script does not run it (at ea22d9e")
    w("  it took about 9 minutes and found 0 mismatches).")
    pc = read(os.path.join(res, "peer_check.txt")).strip()
    w(f"- Integrator peer (ctest \"bench: ours and odeint RK4 agree\"): {pc if pc else 'not run'}")
    w("")

    # ---- benchmarks table
    w("## Benchmarks (Google Benchmark, medians)")
    w("")
    w("Per-item times are CPU time per step / call / row (the `BM_Scenario_*` rows are wall time per run and,")
    w("in brackets, CPU of all threads per run).")
    w("")
    w("| benchmark | baseline | now | now / baseline |" if has_base else "| benchmark | now |")
    w("|---|---|---|---|" if has_base else "|---|---|")
    order = list(cur.keys())
    for name in order:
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
            w(f"| {name} | {fmt_ns(v_base)}{extra_base} | {fmt_ns(v_now)}{extra_now} | {ratio(v_now, v_base)} |")
        else:
            w(f"| {name} | {fmt_ns(v_now)}{extra_now} |")
    w("")
    w("Same-run ratios of the integrator peers (ours / odeint): " + ", ".join(
        f"{label} {ratio(item_ns(cur.get(x), 'step'), item_ns(cur.get(y), 'step'))}"
        for label, x, y in [("slipping plant", "BM_Rk4_Ours/1000", "BM_Rk4_Odeint/1000"),
                            ("plant without slip and tau_d", "BM_Rk4_Ours_NoSlip/1000", "BM_Rk4_Odeint_NoSlip/1000"),
                            ("cheap linear system (stepper overhead)", "BM_Rk4_Ours_Linear/1000",
                             "BM_Rk4_Odeint_Linear/1000")]) + ".")
    w("Both steppers reach the plant through the same out-of-line wrapper (`PlantSystem`, bench/bench_common.hpp):")
    w("handed the plant itself, GCC inlined all four evaluations into our `do_step` inside the benchmark loop")
    w("and spilled (about 6 % slower there, measured at ea22d9e), while odeint's layers kept it out of line.")
    w("The state after 40,000 steps agrees to round-off (the peer check above): our final weighted sum is")
    w("x + dt/6 (k1 + 2 (k2 + k3) + k4) (include/wmr/rk4.hpp), odeint's x + dt/6 k1 + dt/3 k2 + dt/3 k3 + dt/6 k4.")
    rt = ratio(item_ns(cur.get("BM_Rk4_Ours/1000"), "step"), item_ns(cur.get("BM_Rk4_Odeint/1000"), "step"))
    if ro and rp:
        more = rp["total"] / ro["total"]
        w(f"Odeint's loop executes {more:.2f}x our instructions per step on the slipping plant (callgrind, above);")
        w(f"in time ours / odeint is {rt}. Odeint's last stage is at t_k + dt, not at (k+1) dt: where the two")
        w("differ in the last bit, the next step's first stage misses the plant's cache and evaluates the slips")
        w("directly.")
    w("")

    # ---- scaling
    w("## Scaling")
    w("")
    w("Cost against the number of wavelets (SRWNN product nodes N_v; each network has 4 + 13 N_v weights),")
    w("CPU time per step, and the increment per added node relative to N_v = 1:")
    w("")
    w("| N_v | controller step | per added node | closed-loop step (ASMC + RK4 plant) | per added node |")
    w("|---|---|---|---|---|")
    ctl = {n: item_ns(cur.get(f"BM_Controller_Asmc<double, {n}>"), "step") for n in (1, 2, 4, 8, 16)}
    cl_names = {1: "BM_ClosedLoop_Asmc1/40000", 2: "BM_ClosedLoop_AsmcN<2>/40000", 4: "BM_ClosedLoop_AsmcN<4>/40000",
                8: "BM_ClosedLoop_AsmcN<8>/40000", 16: "BM_ClosedLoop_Asmc16/40000"}
    cl = {n: item_ns(cur.get(name), "step") for n, name in cl_names.items()}
    for n in (1, 2, 4, 8, 16):
        def inc(tab):
            if n == 1 or tab.get(n) is None or tab.get(1) is None:
                return "-"
            return fmt_ns((tab[n] - tab[1]) / (n - 1))
        w(f"| {n} | {fmt_ns(ctl.get(n))} | {inc(ctl)} | {fmt_ns(cl.get(n))} | {inc(cl)} |")
    w("")
    w("A constant increment per added node is linear growth in the number of wavelets.")
    w("")
    w("Whole simulation (circle, ASMC, no CSV) per simulated second against the duration: constant means")
    w("no drift and no state that grows with time.")
    w("")
    w("| duration | wall per run | CPU per run | CPU per simulated second |")
    w("|---|---|---|---|")
    for d in (10, 100, 1000):
        b = cur.get(f"BM_Scenario_Circle_NoCsv_Seconds/{d}/real_time")
        cpu_ns = float(b["cpu_ms_all_threads"]) * 1e6 if b and "cpu_ms_all_threads" in b else None
        w(f"| {d} s | {fmt_ns(bench_time(b, real=True))} | {fmt_ns(cpu_ns)} | "
          f"{fmt_ns(cpu_ns / d if cpu_ns is not None else None)} |")
    w("")
    bt = read(os.path.join(res, "batch_time.txt")).split()
    if len(bt) >= 5:
        el, us, sy, pct, ncpu = bt[0], bt[1], bt[2], bt[3], bt[4]
        w(f"Batch runner: `wmr_batch --traj line,circle --seed 1..20` (40 scenarios of 40 s) took {el} s elapsed,")
        w(f"{us} s user + {sy} s system: {pct} CPU on {ncpu} cores (100% = one core busy).")
        w("")
    mc = monte_carlo(res)
    if mc and mc["rows"] > 0:
        w(f"Monte Carlo (issue 27): `wmr_batch {mc['args']}` runs {mc['rows']:,} scenarios of 40 s, each with its own")
        w(f"start pose, sensor-noise seed and disturbance scale ({mc['distinct']:,} distinct summary rows; {mc['ok']:,} ok),")
        w(f"in {mc['elapsed']:.1f} s elapsed, {mc['user']:.1f} s user + {mc['sys']:.1f} s system ({mc['pct']} CPU on "
          f"{mc['cpus']} cores; peak resident memory {mc['rss_mib']:.1f} MiB): {1e3 * mc['user'] / mc['rows']:.1f} ms of "
          f"CPU per scenario. The goal, 60 s on 2 cores, is "
          + ("met." if mc['elapsed'] <= 60 else f"missed by {mc['elapsed'] - 60:.1f} s ({100 * (mc['elapsed'] / 60 - 1):.0f} %)."))
        w(f"Reproducible: the first of 50 shards run alone on one thread (`--shard 1/50 --jobs 1`) gives "
          + (f"the same {mc['shard']:,} rows, byte for byte." if mc['shard'] else "**other rows** (a defect)."))
        w("")

    # ---- callgrind
    w("## Instructions per step (callgrind)")
    w("")
    w(f"`wmr_probe CASE N` runs N steps; instructions per step = (I({a.n2}) - I({a.n1})) / {a.n2 - a.n1}, so")
    w(f"start-up cancels; the figures are over steps {a.n1:,}-{a.n2:,}. libm = instructions spent in libm.so (the")
    w("functions are named below).")
    w("")
    w("| case | baseline | now | now: libm | now: rest |" if has_base else "| case | now | libm | rest |")
    w("|---|---|---|---|---|" if has_base else "|---|---|---|---|")
    for c, label in CASES.items():
        x, y = cg["cur"].get(c), cg["base"].get(c)
        if not x:
            continue
        if has_base:
            w(f"| {label} | {y['total']:.0f} | {x['total']:.0f} | {x['libm']:.0f} | {x['total'] - x['libm']:.0f} |"
              if y else f"| {label} | - | {x['total']:.0f} | {x['libm']:.0f} | {x['total'] - x['libm']:.0f} |")
        else:
            w(f"| {label} | {x['total']:.0f} | {x['libm']:.0f} | {x['total'] - x['libm']:.0f} |")
    w("")
    if cs:
        calls = ", ".join(f"{k} {v:.2f}" for k, v in sorted(cs["libm_calls"].items(), key=lambda kv: -kv[1]) if v >= 0.01)
        w(f"libm calls per ASMC step now: {calls}" +
          (("; baseline: " + ", ".join(f"{k} {v:.2f}" for k, v in sorted(bs["libm_calls"].items(), key=lambda kv: -kv[1])
                                       if v >= 0.01)) if bs else "") + ".")
        w("")
        w("Where the ASMC step's instructions go now (self cost per step, the 12 largest functions above 20):")
        w("")
        w("| instructions | function |")
        w("|---|---|")
        for d, (ob, fn) in cs["top"]:
            fn = re.sub(r"\(.*", "(...)", fn or "?")
            w(f"| {d:.0f} | `{fn}` ({os.path.basename(ob or '?')}) |")
        w("")

    # ---- floor
    w("## The floor")
    w("")
    lf = cur.get("BM_LibmFloor_Asmc1/40000")
    step_now = item_ns(cur.get("BM_ClosedLoop_Asmc1/40000"), "step")
    lf_ns = item_ns(lf, "step")
    ch = {}  # stage-shift chains: scalar -> (fraction chained, longest run, direct evaluations, steps)
    for line in read(os.path.join(res, "chains.txt")).split("\n"):
        p = line.split()
        if len(p) == 5:
            ch[p[0]] = (float(p[1]), int(p[2]), int(p[3]), int(p[4]))
    if cs and sum(cs["libm_calls"].values()) > 0:
        w(f"A libm call costs {cs['libm'] / sum(cs['libm_calls'].values()):.0f} instructions on average here "
          "(libm instructions over libm calls per ASMC step, above); the design fixes how many a step")
        w("makes. Per ASMC step now:")
    else:
        w("The design fixes how many libm calls a step makes. Per ASMC step now:")
    w("")
    w("- sin and cos of 4 distinct headings (state x_k and RK4 stages 2-4): the measurement carries x_k's")
    w("  (Measurement::heading_cs), so the controller, the truth and RK4's first stage share one sincos;")
    w("- sin and cos of the reference (circle: 0.25 t);")
    direct = (f"{ch['double'][2] / ch['double'][3]:.2f} direct evaluations per step (`wmr_probe shift-chains`, "
              "below)") if "double" in ch else "at most one direct evaluation per step"
    w(f"- 6 sin/cos pairs and 2 tanh per direct evaluation of the slips, {direct}: RK4's last stage is at")
    w("  (k+1) dt, the next step's t_k, bit for bit, and the mid-point t_k + dt/2 comes from t_k by the addition")
    w("  theorems with no libm call, as does t_(k+1) when it is the mid-point plus dt/2 exactly;")
    w("- tau_d's sin(0.5 t) and cos(0.4 t) are the slip's own sin/cos of the same bits, so they cost nothing;")
    w("- 8 exp (2 networks x 4 wavelets).")
    w("")
    w("Before the deliberate change of 166e25f the slips needed 2.33 direct evaluations per step (t_k, t_k + dt/2,")
    w("t_k + dt, and (k+1) dt when it differs from t_k + dt in the last bit). Own sin/cos/exp kernels: see")
    w("\"Not done\".")
    w("")
    if lf_ns and step_now:
        w(f"`BM_LibmFloor_Asmc1` makes the calls of this list with one direct slip evaluation every step "
          f"(bench/bench_wmr.cpp): **{fmt_ns(lf_ns)} per step**, "
          f"against {fmt_ns(step_now)} for the whole closed-loop step ({100 * lf_ns / step_now:.0f} %). "
          f"The rest, {fmt_ns(step_now - lf_ns)}, is the arithmetic of the plant (4 RHS evaluations), the two")
        w("networks (forward pass, Jacobian, weight update, projections), the tracking output (twice: the")
        w("controller's and the truth's) and the bookkeeping; in instructions it is the \"rest\" column above.")
    if cs:
        w(f"In instructions: libm is {cs['libm']:.0f} of {cs['total']:.0f} per step ({100 * cs['libm'] / cs['total']:.0f} %).")
    w("")
    c_row = item_ns(cur.get("BM_CsvRow"), "row")
    if c_row and step_now:
        w(f"A CSV run does one step and one row per millisecond of simulated time: {fmt_ns(step_now)} + "
          f"{fmt_ns(c_row)} = {fmt_ns(step_now + c_row)} of CPU per step, {40000 * (step_now + c_row) / 1e6:.0f} ms of "
          "CPU for the 40 s circle run. With a second CPU,")
        w("simulate splits the rows between the loop and a helper thread (see \"What changed\"); split evenly,")
        w(f"the wall time would be (step + row) / 2 x 40,000 = {20000 * (step_now + c_row) / 1e6:.0f} ms plus the "
          f"write(2) calls of {mb} (the measured wall times are in the first table).")
        w("")
    # ---- the friction plant across the gallery
    fr = friction_gallery(res)
    if fr:
        w("## The friction plant across the gallery")
        w("")
        w("Instructions per control period of `wmr_sim --traj circle --plant friction` and of the same run on the "
          "paper's plant (`--plant paper`), each robot of data/ fitted as wmr_sim fits it (callgrind, whole process, "
          "(I(6,000 steps) - I(2,000)) / 4,000, no CSV rows). The friction plant steps with RK4 where at most 4 "
          "substeps keep it stable (Table 1: 3) and with ROS2 at 4 substeps a millisecond otherwise, halving a "
          "substep where a wheel breaks loose (docs/MODEL.md 13.1; before ROS2, RK4 needed 194 substeps for "
          "Kobuki: about 850,000 instructions a step). Goal (issue 27): at most 4 times the paper plant's.")
        w("")
        w("| robot | friction plant | paper plant | ratio | goal <= 4x |")
        w("|---|---|---|---|---|")
        for name, f, p_, r in fr:
            w(f"| {name} | {f:,.0f} | {p_:,.0f} | {r:.2f}x | {'met' if r <= 4 else 'missed'} |")
        w("")
    # ---- MuJoCo beside the analytic plant
    w("## MuJoCo plant: time per control period")
    w("")
    mj = read(os.path.join(res, "mujoco.txt")).split()
    if len(mj) == 3:
        mj_ms, an_ms, periods = float(mj[0]), float(mj[1]), int(float(mj[2]))
        w(f"`wmr_sim --traj circle --tau-max 6 -o FILE` (wmr_sim's own wall line, medians of 3 runs, "
          f"{periods:,} control periods of 1 ms, CSV row included): `--plant mujoco` {mj_ms:.1f} ms, "
          f"**{1000 * mj_ms / periods:.1f} us per period**; the analytic plant (default) {an_ms:.1f} ms, "
          f"**{1000 * an_ms / periods:.2f} us per period** ({mj_ms / an_ms:.0f}x).")
    else:
        w("Skipped: this build has no MuJoCo plant (`--plant mujoco`; install libmujoco-dev libqhull-dev).")
    w("")
    # ---- stage-shift chains (the claim about drift, measured)
    text = STATIC_TEXT
    miss = sum((k * 0.001) + 0.001 != (k + 1) * 0.001 for k in range(40000))  # same IEEE double arithmetic
    text = text.replace("KDT_MISS", f"for {miss:,} of the 40,000 steps of a 40 s run at dt = 1 ms")
    text = text.replace("LIBM_NOW", f"{cs['libm']:.0f}" if cs else "(not measured in this run)")
    fo, fs = item_ns(cur.get("BM_Format_Ours_Float"), "value"), item_ns(cur.get("BM_Format_StdToChars_Float"), "value")
    text = text.replace("FLOAT_FMT", f"`format_float` takes {ratio(fo, fs)} the time of `std::to_chars(float)` in this run"
                        if fo and fs else "`format_float` against `std::to_chars(float)`: not measured in this run")
    if ch:
        parts = [f"{k}: {100 * v[0]:.0f} % of the steps of a 40 s run reach t_(k+1) by a second shift, "
                 f"in runs of up to {v[1]} steps ({v[2]:,} direct evaluations in {v[3]:,} steps)" for k, v in ch.items()]
        drift = ("and each step's first stage starts from the value cached at t_k. When (k+1) dt has exactly the bits\n"
                 "of (t_k + dt/2) + dt/2, the last stage is reached by a second shift from the mid-point, and the next\n"
                 "step starts from that shifted value: shifts chain until a step's t_(k+1) misses and is evaluated\n"
                 "directly (`wmr_probe shift-chains`, " + "; ".join(parts) + "). Within a chain the\n"
                 "rounding differences of the addition theorems add up over its length; the tests bound the result\n"
                 "(above).")
        text = text.replace(DRIFT_SENTENCE, drift)
    else:
        text = text.replace(DRIFT_SENTENCE, "and shifts can chain from step to step (not measured in this run).")
    w(text)
    w("")
    w(deterministic_block(cg["cur"], res, a.n2))
    with open(a.out, "w") as f:
        f.write("\n".join(L) + "\n")


DRIFT_SENTENCE = """and there is no recurrence: every step starts from a direct evaluation, so nothing drifts."""

STATIC_TEXT = r"""
## What changed

### Part 1: bit-identical (commit `ea22d9e`)

Measured for ea22d9e, on the tree before it, with callgrind (`valgrind --tool=callgrind` on `wmr_sim --traj circle --duration 10`):
57 % of the baseline's instructions were `std::to_chars(double)` (about 560 per number, 24 numbers
a row), 12 % `sincos`, the rest the plant, the two networks and the tracking output.

| file | change |
|---|---|
| `src/wmr/io/number_format.cpp` | `format_double` / `format_float` take a fast path (the Schubfach method: one 64x128-bit product, the interval ends by exact addition, round-to-odd comparisons; digits 16 at a time in SSE2 lanes; the result laid out in registers and stored without reloads) for finite normal values below 2^53 (float 2^24) that are not non-integral powers of two; everything else, and any case the fast path cannot decide exactly (an endpoint within 2^-69 of an integer that is not one), goes to `std::to_chars`. The output is byte-for-byte `std::to_chars`' (shortest round trip, shorter of fixed and scientific, ties to fixed), checked by `wmr_verify_format`. `CsvWriter::field` formats straight into its buffer (`format_double_in_field`: it reserves `kMaxNumberChars` per field). Build with `-DWMR_CSV_STD_TO_CHARS_ONLY` to use `std::to_chars` alone. |
| `src/wmr/tools/scenario.cpp` | the CSV row values are handed in chunks of 512 rows to a helper thread that formats them into the writer while the loop runs (4 chunks in rotation, one mutex lock per chunk), when the run writes at least 1,024 rows, the process may run on at least 2 CPUs (its affinity mask) and no other `simulate` runs in the process (a batch already fills the cores); otherwise, and if no thread can be started, the rows are formatted in the loop as before. Measured at ea22d9e: with the second CPU busy with other work the two threads share one CPU and the run was about 7 % slower than formatting in the loop; with it free, the run took about half the time. A row costs more than a step, so the helper alone would be the bottleneck (max(step, row) x 40,000): when it already has a filled chunk waiting, the loop formats the chunk it just filled itself, into memory (a `CsvWriter` over a string), and the helper writes those bytes in their turn (`src/wmr/tools/row_pipeline.hpp`). The writer is only touched by one thread at a time and every row is written, in order, before `simulate` returns: the bytes are the same (ctest "wmr_sim: the CSV with a helper thread is the CSV formatted in the loop", tests/cli/threaded_csv.sh: runs with 2 CPUs against the same runs pinned to one). The stop hook (SIGINT, `--realtime` pacing) is still polled before every step by the loop itself. |
| `src/wmr/io/csv_writer.hpp` | `CsvWriter(std::string&)`: the same rows into memory; `rows_formatted_elsewhere()` hands such bytes to the file writer in order. |
| `include/wmr/plant.hpp` | `SlippingWmr::heading(theta)`: (cos, sin) of the last heading, cached by its bit pattern; used by the measurement, RK4's first stage (same state) and the truth's p_P, e and f (`truth.hpp`). `exogenous(t)` lets tau_d reuse the slip profile's sin/cos of arguments with the same bits. |
| `include/wmr/types.hpp` | `SinCosMemo<Scalar, N>`: sin/cos pairs of one instant, found again by the argument's bit pattern. |
| `include/wmr/slip.hpp` | `SlipProfile::operator()(t, memo)`: the same evaluation, also recording its 6 sin/cos pairs. |
| `include/wmr/disturbance.hpp` | `Disturbance::operator()(t, memo)`: takes sin/cos of an argument found in the memo from there. |
| `include/wmr/tracking.hpp` | `compute_tracking(cfg, m, ref, ts, status, c, s)` overload taking cos/sin of the heading; the old signature forwards to it. |
| `include/wmr/closed_loop.hpp` (now `truth.hpp`) | p_P and the true f use the plant's cached heading instead of recomputing cos/sin of the same heading. |

Why the shared sin/cos are the same bits: a cached value is only reused for an argument with the same
bit pattern (so -0 and +0, or NaNs, never mix), and libm is a pure function. GCC turns a sin/cos pair
of one argument into one `sincos` call; glibc's `sincos` gave exactly `sin` and `cos` when checked at ea22d9e
for 520 million double arguments, including every slip and tau_d argument of 20,000 s of simulation,
and for every float (no test repeats this check).

At ea22d9e the public API only grew: `SlippingWmr::heading`, the memo overloads of the slip profile and the
disturbance, the `compute_tracking` overload and `SinCosMemo`; every existing call compiles as before.

### Part 2: a deliberate numerical change (commit `166e25f`)

The profile after part 1 (measured at 166e25f's parent, recorded in 9df0709) showed the slip profile's libm
calls as the largest item left: 14 of the 20 sincos and all tanh of a step, for 2.33 direct evaluations
per step. Two changes remove most of them (the count now: "The floor"):

| file | change |
|---|---|
| `include/wmr/rk4.hpp` | `do_step(sys, x, t, dt, t_next)`: the last stage at `t_next`; `do_step(sys, x, t, dt)` is `t_next = t + dt`, bit for bit as before. `SlippingSimulator` passes (k+1) dt from its integer step count, which is the next step's t_k exactly (k dt + dt is not, KDT_MISS), so the next step's first stage and measurement hit the plant's cache. |
| `include/wmr/slip.hpp`, `disturbance.hpp` | the evaluation split into `phase(t)` (the sin, cos and tanh), `sample(phase)` (arithmetic), and `shift(h)` / `advance(phase, t, shift)`: the phases at t + h from those at t by sin(a+b) = sin a cos b + cos a sin b, cos(a+b) = cos a cos b - sin a sin b, tanh(a+b) = (tanh a + tanh b)/(1 + tanh a tanh b), with no libm call. A repeating window that wraps within the shift is evaluated directly. `operator()(t)` is `sample(phase(t))`, bit for bit as before. |
| `include/wmr/plant.hpp` | `set_stage_shift(h)`: a time equal to the cached one plus h is reached by `advance()`; `SlippingSimulator` sets h = dt/2 (RK4's mid-point), so the firmware example (`examples/01_controller_step`, a `SlippingSimulator`) does too. Off by default: a plant stepped by hand behaves as before. |

What it changes: each mid-point value is within a few ulp of direct evaluation (the arguments w(t + h)
and wt + wh round differently; tests/core/test_slip.cpp, "phases advanced by the addition theorems agree with direct evaluation", bounds it: slip rates 5e-13, accelerations 5e-12 over 1 h of time),
and there is no recurrence: every step starts from a direct evaluation, so nothing drifts. At 166e25f the
40 s CSVs moved by at most 2e-13 and every metric of docs/RESULTS.md kept its printed digits.

### Part 3: issue 14 (second round)

Bit-identical (the golden circle CSV: ctest "wmr_sim: the paper's Example 2 (golden circle CSV, sha256) and --write-config / --config round trip"):

| file | change |
|---|---|
| `include/wmr/tracking.hpp`, `simulator.hpp` | `Measurement` carries (cos, sin) of its heading (`heading_cs`, `heading_of`, `has_heading`), filled by `SlippingSimulator::measure()` from the plant's cache; `compute_tracking` uses them only while `wrap_heading(pose[2])` has exactly the bits of `heading_of` (a filter that moves the heading makes it compute its own): the controller's sincos goes. |
| `include/wmr/plant.hpp`, `disturbance.hpp`, `slip.hpp` | tau_d's sin/cos are taken from the slip phase of the same frequency, matched once at construction, instead of a `SinCosMemo` fill and search at every direct evaluation; `SlipProfile::sample` skips the scale products when the scale is 1. |
| `include/wmr/closed_loop.hpp`, `truth.hpp` | on a logged step the true f is completed after `advance()` from RK4's first stage (`SlippingSimulator::first_stage_wheel_acceleration()`, the same function of the same values as `true_wheel_acceleration`) instead of evaluating eq. (13) again. |
| `src/wmr/io/atomic_output.cpp` | `fsync` before the rename only with `--fsync` (opt-in); the write-then-rename stays. |

Tried and not kept (measured at eb1073f): skipping `exp` where it underflows to exactly 0 (argument below -746 in double,
-104 in float): on the circle only 1.5 % (double) and 2.5 % (float) of the wavelet exps underflow,
and the comparison cost more than it saved (+11 instructions per double step, +8 per float step).

A deliberate numerical change, float only (`srwnn.hpp`, `flush_tiny`): values of magnitude below 2^-96
(wavelet exps, their products, the Jacobian's products, the weights after each update) are set to 0,
in the core rather than by the CPU's flush-to-zero mode (tests/core/test_float.cpp, "float: no subnormal weight or wavelet on the hot path (the core's flush, whatever the FTZ mode)"). Measured at f50161a: before it, 2.8 %
of the float weights and 3.1 % of the wavelet values of the circle run were subnormal. On
`wmr_sim --traj circle --scalar float` the CSV was byte-identical to the one before (max |difference|
of e and tau: 0); measured at eb1073f, the 40 s float closed loop took 0.82x the CPU time in a same-session Google Benchmark
comparison (instructions grow by about 240 per step: callgrind counts instructions, not the
micro-code assists that subnormal operands cost). Double is untouched.

### Part 4: issue 27, the shipped binary (bit-identical)

The report now counts `wmr_sim` as a user runs it (the "sim-default" and "sim-paper" rows above),
beside the library's own loop (`wmr_probe`). Measured at the commit that made the change (callgrind,
steps 2,000-40,000, no CSV rows): the shipped binary did 5,421 instructions a step (default run) and
5,464 (`--preset paper`), about 500 more than the library loop, because GCC's default inline limits
left parts of the step out of line in `src/wmr/tools/registry.cpp`, where the closed loop is
instantiated for every controller and scalar. That file alone is now compiled with the limits raised
(`CMakeLists.txt`, GCC and `CMAKE_BUILD_TYPE=Release` only, the build type the README's commands get by
default): 5,061 and 5,074, every CSV byte-identical (five runs compared); the file takes about 35 s longer to
compile. Other build types (Debian's `None`, RelWithDebInfo), clang, and a user's own program that includes the
headers do not get it: marking the functions callgrind shows out of line `WMR_INLINE` (types.hpp) would reach
them too, and is left for the next round.

### Part 5: issue 27 item 3, the friction plant's stiff wheels (a deliberate numerical change)

Where explicit RK4 would need more than 4 substeps a control period to stay stable (a light wheel:
194 for Kobuki, 53 for MiR100, 31 for TurtleBot3, 16 for Pioneer), the friction plant now steps with
ROS2, a linearly implicit Rosenbrock-W method, at 4 substeps a millisecond with the contact forces'
Jacobian, halving a substep where its error estimate passes 1e-4 m/s (docs/MODEL.md 13.1). Table 1's
robot keeps RK4 (3 substeps), and its friction-plant CSVs are byte-identical. Measured against the
RK4 build before it over 135 runs (the 9 robots of data/, the line, the circle and the figure-eight,
asmc, fl-i, backstepping, smc and pure-pursuit, each at its defaults): every outcome the same, the
steady errors within 0.51% (0.18% among the runs that end `ok`), the 135 runs' wall time 146 s ->
22 s. The table "The friction plant across the gallery" gives the cost per step.

### Part 6: issue 27 item 3, the friction plant's four-wheel robots (bit-identical, commit `5c0d336`)

Husky and Jackal cost 4.89 and 4.80 times the paper plant's control period after Part 5 (eight
contacts, each a sqrt, a tanh and a Jacobian). The same bits for fewer instructions: a ROS2
substep's support check is the next substep's own RHS loads (one check a period remains); cos/sin
of the heading and tau_d(t) are computed once for a value (the first RHS of a period shares the
last refresh's); the contact Jacobian G^T D G and the product Mass k skip G's and Mass's exact
zeros, and only the lower triangle the Cholesky factorisation reads is filled; no wheel's floor is
looked up while the robot is farther from the low-friction band than its wheels reach. 33
friction-plant CSVs (the 9 robots x line, circle, figure-eight, and fl-i and backstepping on the
band for Husky, Jackal and Kobuki) are byte-identical to the build before.

### Part 7: issue 27 item 2, the phases a Monte Carlo's scenarios share (bit-identical)

The slips' and tau_d's sin, cos and tanh depend on time and on the profiles' frequencies and windows
only, not on the robot's state, the amplitudes or the scales (`include/wmr/exogenous_recording.hpp`):
every scenario of a plan over start poses, noise seeds, gains or disturbance scales evaluates the same
ones. `wmr_batch` (`src/wmr/tools/shared_exogenous.hpp`) records them once per phase key, on the key's
second sighting (a copy of the model evaluated at the RK4 stages' times, about what one run's slips and
tau_d cost, outside the lock), and every later paper-plant run of that key replays them read-only from
any thread: 2 entries a step, 160 B each in double (12.8 MB for 40 s), at most 64 MB in all. A copy of
a recording plant never records. A replaying plant computes on from the
first time that differs (an earlier end, a reset, another dt), from the phases the recording had there,
so it is exact in every case; no result of one scenario is used for another. Measured at the commit that
made the change, on 12 scenarios of the Monte Carlo below (callgrind, `--jobs 1`): 2,737,790,750 ->
2,395,477,029 instructions (-12.5 %); the 1,000-scenario plan on 2 cores took 11.4 s -> 10.5 s (-8 %), the
rows byte-identical. The cost where nothing replays (runs that end early, or a key met twice): one
recording per key, at most 64 MB in all, about 0.2 s of CPU per batch at worst (`--dt 0.0002 --duration
40 --disturbance-scale 1,1.5`, two runs that diverge early: 0.18 s -> 0.34 s, 6.8 MB -> 69.5 MB peak).
Tests: ctest "a replayed recording steps as computing
does, bit for bit" (float and double: other amplitudes, scales, start and torques, past the recording's
end, after a reset, a wrap of a repeating window), "run: sharing the exogenous phases ... changes no
byte of the summary" (40 scenarios over scales, starts, durations, dt, float and double, slip on and off).

## Not done

- Reuse the controller's tracking state for the truth's e and s (about 300 instructions a step, measured at eb1073f):
  only valid when the controller saw the exact measurement and computed its tracking state at this
  step with the truth's geometry; the loop would have to read the controller's state, which the
  controller interface (controller_concept.hpp) keeps out of the loop so far.
- Own sin/cos/exp kernels instead of glibc's (Cody-Waite reduction and minimax polynomials, the same bits on every platform, newlib included):
  glibc's calls are LIBM_NOW instructions of a step now; a numerical change of its own, with an accuracy proof per function, left for a later issue.
- The formatter spent about 310 instructions a number at ea22d9e (std::to_chars: 560), spread over many
  small steps. A faster float path: FLOAT_FMT.
- The heading cache cost about 60 instructions per step (measured at ea22d9e) where nothing hits it (an open-loop plant
  without slip); in the closed loop it saves a sincos and more.
- Start the disk write-out during the run (`sync_file_range`) so the final `fsync` waits for less:
  tried at 9df0709, the `fsync` fell from 32 to 20 ms but the run itself slowed by 10-20 ms on this 2-CPU
  machine (the kernel's write-out competes for the CPUs), so the whole process was no faster.
- Other numerical changes: the RK4 sum as Boost.Odeint associates it, FMA contraction
  (`-ffp-contract=fast`) and `-march=native` (machine-dependent results), or a CSV form other than the
  shortest round trip (for example `%.17g`, which the spec rules out).

## Number formatting: std::to_chars against the hand-written formatter

Issue #9 asked whether `src/wmr/io/number_format.cpp`'s hand-written shortest-digit formatter
(~500 lines, plus `wmr_verify_format` and its tests) is worth keeping over plain
`std::to_chars`, which writes the same bytes: keep it only if a whole process is more than
10 % faster with it. Measured by hand for 04020c0 (this script does not rerun it), 2026-12-16:

- command: `wmr_sim --robot data/wmr.urdf --traj circle -o FILE`, FILE on disk (ext4 on
  `/dev/vda`, so the commit's `fsync` is real) and on tmpfs (`/dev/shm`); whole processes
  timed from spawn to exit, the two variants alternating, 2 warm-up rounds, then 20 or 40
  runs each; medians
- variants: the same commit built twice, Release, once as is and once with
  `-DWMR_CSV_STD_TO_CHARS_ONLY` (only `std::to_chars`); both write the same CSV (same sha256)
- machine: x86_64, AMD EPYC, 2 cores shared with other work (load average about 1 during
  the runs below), g++ (Debian 12.2.0-14+deb12u1) 12.2.0, libstdc++'s `std::to_chars`

| output | runs | hand-written, median | std::to_chars, median | ratio |
|---|---|---|---|---|
| disk | 20 | 74.3 ms | 78.6 ms | 1.06 |
| disk | 40 | 74.4 ms | 80.0 ms | 1.08 |
| disk | 40 | 81.4 ms | 89.8 ms | 1.10 |
| tmpfs | 20 | 53.4 ms | 61.1 ms | 1.14 |
| tmpfs | 40 | 54.8 ms | 61.9 ms | 1.13 |
| tmpfs | 40 | 60.1 ms | 69.6 ms | 1.16 |
| disk, `--scalar float` | 20 | 62.5 ms | 63.3 ms | 1.01 |
| tmpfs, `--scalar float` | 20 | 49.8 ms | 48.3 ms | 0.97 |

Three more rounds of 40 while other builds loaded the machine (load average about 5, every
time roughly doubled) gave ratios 1.08-1.20 on disk and 1.09-1.19 on tmpfs.

Decision: **kept**. `std::to_chars` makes the double run 6-10 % slower with the output on
disk and 13-16 % slower on tmpfs, so the formatter is worth more than the 10 % bar at least
where the write itself costs little; for `--scalar float` it is worth nothing. At 04020c0 it moved unchanged from the CSV writer's source file (then csv.cpp) to `number_format.cpp`;
`CsvWriter` calls it through `format_double_in_field` so the fast path keeps storing whole
words into the row buffer (the split build's wall time equals the old one's: ratio 0.98-1.00
on tmpfs in the same rounds).

## How to reproduce

    scripts/perf-report.sh                    # this tree and the baseline, writes docs/PERFORMANCE.md
    scripts/perf-report.sh --no-baseline      # this tree only
    cmake -S . -B build-perf -DCMAKE_BUILD_TYPE=Release -DWMR_BUILD_BENCHMARKS=ON
    cmake --build build-perf -j2 --target wmr_bench wmr_probe wmr_verify_format wmr_sim wmr_plain_reference
    build-perf/bin/wmr_bench --benchmark_filter=Rk4      # ours against Boost.Odeint
    build-perf/bin/wmr_verify_format --float-exhaustive  # every float against std::to_chars
    valgrind --tool=callgrind build-perf/bin/wmr_probe asmc1 40000
    valgrind --tool=callgrind build-perf/bin/wmr_plain_reference 40  # the plain reference, whole process

Benchmarks never assert times. With `WMR_BUILD_BENCHMARKS=ON` and tests on, ctest also runs two quick
checks (bench/CMakeLists.txt): "bench: format_double/format_float equal std::to_chars" (`--count 2000000`)
and "bench: ours and odeint RK4 agree" (agreement to round-off on the same grid); with the tests alone
already, "bench: the plain reference (bench/plain_reference.cpp) tracks wmr_sim --traj circle --preset
paper within 1e-9" (tests/cli/plain_reference.sh: 5 s, every one of the 14 columns).
"""

if __name__ == "__main__":
    raise SystemExit(main())
