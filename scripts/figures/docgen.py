"""What every generator of the documents shares (issue 21 item 7): the provenance of a run as
scripts/provenance.sh records it and the one way the documents write it, and the one way they
format a number. Imported by make_figures.py, robustness.py, contest.py and bench/perf_report.py.
"""
import math


# ------------------------------------------------------------ provenance --
def read_kv(path):
    """key=value lines (provenance.txt: scripts/provenance.sh, plus what the study appends)."""
    out = {}
    with open(path) as f:
        for line in f:
            if "=" in line:
                k, v = line.rstrip("\n").split("=", 1)
                out[k] = v
    return out


def provenance_lines(prov, run=""):
    """The run's commit, compiler and flags (read from the build) and machine, as the documents'
    bullet list; `run` (how the runs were made: threads, seconds) ends the machine's line."""
    if not prov:
        return ["- provenance: not recorded (a run older than scripts/provenance.sh)"]
    return ["- commit: `%s` (%s tree)" % (prov.get("commit", "?"), prov.get("tree", "?")),
            "- compiler: `%s` (%s), build type %s, CMAKE_CXX_FLAGS_RELEASE `%s`; wmr_batch compiled with `%s`"
            % (prov.get("cxx", "?"), prov.get("cxx_version", "?"), prov.get("build_type") or "n/a",
               prov.get("cxx_flags_release", "?"), prov.get("compile_flags", "?").strip()),
            "- machine: %s, %s, %s cores%s" % (prov.get("machine", "?"), prov.get("cpu", "?"), prov.get("cores", "?"),
                                               "; " + run if run else "")]


# ------------------------------------------------------------ formatting --
def num(v):
    """A summary's field as a number: an empty field (a metric that does not exist) or text is NaN."""
    try:
        return float(v) if v != "" else float("nan")
    except (TypeError, ValueError):
        return float("nan")


def g3(x):
    """Three significant digits without trailing zeros (0.0123, 1.5, 12.3, 123; 1234 whole);
    'n/a' for a metric that does not exist (NaN), 'inf' / '-inf'."""
    if x != x:
        return "n/a"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    if x == 0:
        return "0"
    if abs(x) >= 1000:
        return "%.0f" % x
    return "%g" % float("%.3g" % x)


def mm(x):
    """Metres written as millimetres, g3."""
    return g3(x * 1000) if x == x else "n/a"
