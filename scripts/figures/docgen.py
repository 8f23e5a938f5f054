"""What every generator of the documents shares (issue 21 item 7): the provenance of a run as
scripts/provenance.sh records it and the one way the documents write it, the one way they
format a number, and their prose: the documents' static text lives in template files under
scripts/figures/templates/, filled by render(). Imported by make_figures.py, robustness.py,
contest.py and bench/perf_report.py.
"""
import math
import os
import string

TEMPLATES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "templates")


# -------------------------------------------------------------- templates --
class TemplateError(Exception):
    """A template and its fields do not match: a placeholder without a value, a value without a
    placeholder, or a stray `$` (write a literal dollar as `$$`)."""


def render(name, **fields):
    """The template scripts/figures/templates/NAME filled with FIELDS and returned as text (its
    bytes as written, the last newline included). The convention is Python's string.Template: a
    placeholder is `${name}` (or `$name`), `$$` is a literal `$`; everything else is the document's
    text as it is written out. Every placeholder must get a field and every field must have a
    placeholder: either mismatch raises TemplateError naming the template and the placeholder."""
    path = os.path.join(TEMPLATES, name)
    with open(path, encoding="utf-8") as f:
        text = f.read()
    tmpl = string.Template(text)
    used = []
    for m in tmpl.pattern.finditer(text):
        if m.group("invalid") is not None:
            line = text.count("\n", 0, m.start("invalid")) + 1
            raise TemplateError("template %s, line %d: a `$` that starts no placeholder (a literal `$` is `$$`)"
                                % (path, line))
        key = m.group("named") or m.group("braced")
        if key and key not in used:
            used.append(key)
    missing = [k for k in used if k not in fields]
    if missing:
        raise TemplateError("template %s: placeholder ${%s} has no value (fields given: %s)"
                            % (path, missing[0], ", ".join(sorted(fields)) or "none"))
    unused = sorted(k for k in fields if k not in used)
    if unused:
        raise TemplateError("template %s: field %s has no placeholder ${%s} in the template"
                            % (path, unused[0], unused[0]))
    return tmpl.substitute({k: str(v) for k, v in fields.items()})


def render_block(name, **fields):
    """render() without its last newline: a block that fills a placeholder of another template
    (a section of a document, one bullet repeated per item)."""
    text = render(name, **fields)
    return text[:-1] if text.endswith("\n") else text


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
