#!/usr/bin/env python3
"""check_names.py: fail when a document names something that does not exist.

  check_names.py ROOT [--app NAME=PROGRAM]... [FILE.md ...]

Reads README.md, docs/*.md and examples/*/README* under ROOT (or the files
given) and checks, in every inline code span (`...`) and every line of a
fenced shell block:

  * a repository path (`include/...`, `src/...`, `apps/...`, `scripts/...`,
    `tests/...`, `data/...`, `docs/...`, `examples/...`, `cmake/...`,
    `python/...`, `bench/...`, `firmware/...`) exists (a glob must match);
    a bare source file name (`asmc.hpp`, `scenario.cpp`) exists somewhere
    in the repository; a placeholder file name in capitals
    (`data/robots/ROBOT.urdf`) needs its directory;
  * a `--flag` given to wmr_sim, wmr_batch or wmr_plot (the command names the
    app) is in that app's --help; a span that is only flags (`--gain-k 24`)
    must name flags of one of the apps (or of another program, listed in
    other_flags.txt beside this script);
  * a C++ name `Name::member` or `wmr::Name` is a word of include/ or src/
    (or firmware/, for the firmware example's `fw::` names; `Name::member`:
    `member` occurs in a file where `Name` occurs); CMake targets
    (`wmr::tools`) are looked up in CMakeLists.txt and cmake/ too;

and every relative Markdown link or image ([text](docs/MODEL.md)) names a
file of the repository. Names of work announced but not landed yet are in
pending_names.txt beside this script (allowed while missing; a note says when
one exists and can leave the list).

Each problem is one line FILE:LINE: ...; exit 1 if there is any. stdlib only.
"""
import glob
import os
import re
import subprocess
import sys

PREFIXES = ("include/", "src/", "apps/", "scripts/", "tests/", "data/", "docs/", "examples/", "cmake/", "python/",
            "bench/", "firmware/")
SOURCE_EXT = (".hpp", ".cpp", ".h", ".py", ".sh", ".cmake")
APPS = ("wmr_sim", "wmr_batch", "wmr_plot")
# Namespaces and programs that are not this project's: their names are not checked.
FOREIGN = {"std", "Eigen", "boost", "Catch", "CLI", "toml", "pybind11", "py", "np", "os", "mj", "benchmark",
           "testing", "sys", "plt", "mjr", "mjv", "tinyxml2", "urdfdom"}
FLAG = re.compile(r"(?<![\w-])--[a-z][a-z0-9]*(?:-[a-z0-9]+)*")
CHAIN = re.compile(r"\b[A-Za-z_]\w*(?:<[^`<>]*(?:<[^`<>]*>[^`<>]*)*>)?(?:::[A-Za-z_]\w*)+")
LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")


def repo_files(root):
    try:
        out = subprocess.run(["git", "-C", root, "ls-files", "--cached", "--others", "--exclude-standard"],
                             capture_output=True, text=True, check=True).stdout
        files = [f for f in out.splitlines() if f]
    except (OSError, subprocess.CalledProcessError):
        files = []
        for d, dirs, names in os.walk(root):
            dirs[:] = [x for x in dirs if not x.startswith(".") and not x.startswith("build")]
            files += [os.path.relpath(os.path.join(d, n), root) for n in names]
    return [f for f in files if os.path.exists(os.path.join(root, f))]


def help_flags(program):
    cmd = [sys.executable, program] if program.endswith("wmr_plot") else [program]
    r = subprocess.run(cmd + ["--help"], capture_output=True, text=True)
    text = r.stdout + r.stderr
    flags = set(FLAG.findall(text))
    if r.returncode != 0 or not flags:
        sys.exit("check_names: %s --help failed (exit %d)" % (program, r.returncode))
    return flags


class Words:
    """Which files of a corpus hold a word (lazy, cached)."""

    def __init__(self, root, dirs, extra=()):
        self.texts = {}
        for d in dirs:
            for path in glob.glob(os.path.join(root, d, "**", "*"), recursive=True):
                if os.path.isfile(path) and path.endswith((".hpp", ".cpp", ".h", ".txt", ".cmake", ".in")):
                    with open(path, encoding="utf-8", errors="replace") as f:
                        self.texts[path] = f.read()
        for p in extra:
            if os.path.isfile(os.path.join(root, p)):
                with open(os.path.join(root, p), encoding="utf-8", errors="replace") as f:
                    self.texts[os.path.join(root, p)] = f.read()
        self.cache = {}

    def files(self, word):
        if word not in self.cache:
            w = re.compile(r"(?<![\w])" + re.escape(word) + r"(?![\w])")
            self.cache[word] = {p for p, t in self.texts.items() if w.search(t)}
        return self.cache[word]


def spans(text):
    """(line number, code text, is_shell_line) of every inline code span and fenced shell line."""
    out = []
    fence = None
    for n, line in enumerate(text.split("\n"), 1):
        m = re.match(r"^\s*(```+|~~~+)\s*([\w+-]*)", line)
        if m:
            if fence is None:
                fence = (m.group(1), m.group(2).lower())
            elif m.group(1).startswith(fence[0][:3]):
                fence = None
            continue
        if fence is not None:
            if fence[1] in ("", "sh", "bash", "shell", "console"):
                out.append((n, line.split(" #")[0], True))
            continue
        for c in re.findall(r"(?<!`)`([^`]+)`(?!`)", line):
            out.append((n, c, False))
    return out


def links(text):
    out = []
    fence = False
    for n, line in enumerate(text.split("\n"), 1):
        if re.match(r"^\s*(```|~~~)", line):
            fence = not fence
            continue
        if fence:
            continue
        line = re.sub(r"`[^`]*`", "", line)
        for target in LINK.findall(line):
            out.append((n, target))
    return out


def commands(code):
    """The shell commands of a code text: (program, the command's words)."""
    out = []
    for seg in re.split(r"&&|\|\||[|;]|\$\(", code):
        words = seg.strip().split()
        while words and re.match(r"^[A-Za-z_]\w*=", words[0]):
            words = words[1:]  # VAR=value prefixes
        if words:
            out.append((os.path.basename(words[0]), words))
    return out


def main(argv):
    args = list(argv)
    if not args:
        sys.exit(__doc__)
    root = os.path.abspath(args.pop(0))
    apps, docs = {}, []
    while args:
        a = args.pop(0)
        if a == "--app":
            name, _, prog = args.pop(0).partition("=")
            apps[name] = prog
        else:
            docs.append(os.path.abspath(a))
    if not docs:
        docs = [os.path.join(root, "README.md")] + sorted(glob.glob(os.path.join(root, "docs", "*.md"))) + sorted(
            glob.glob(os.path.join(root, "examples", "*", "README*")))
    flags = {name: help_flags(prog) for name, prog in apps.items()}
    any_flag = set().union(*flags.values()) if flags else set()
    pending = set()
    here = os.path.dirname(os.path.abspath(__file__))
    if os.path.exists(os.path.join(here, "pending_names.txt")):
        for line in open(os.path.join(here, "pending_names.txt"), encoding="utf-8"):
            line = line.split("#")[0].strip()
            if line:
                pending.add(line)
    other_flags = set()
    if os.path.exists(os.path.join(here, "other_flags.txt")):
        for line in open(os.path.join(here, "other_flags.txt"), encoding="utf-8"):
            if line.strip() and not line.startswith("#"):
                other_flags.add(line.split()[0])

    files = repo_files(root)
    fileset = set(files)
    dirset = {os.path.dirname(f) for f in files}
    for f in list(dirset):
        while f:
            f = os.path.dirname(f)
            dirset.add(f)
    basenames = {os.path.basename(f) for f in files}
    cxx = Words(root, ["include", "src", "firmware"])
    cxx_and_cmake = Words(root, ["include", "src", "firmware", "cmake"], extra=["CMakeLists.txt"])

    problems = []
    used_pending = set()

    def exists(path):
        path = path.rstrip("/")
        if any(ch in path for ch in "*?["):
            return bool(glob.glob(os.path.join(root, path)))
        return path in fileset or path in dirset or os.path.exists(os.path.join(root, path))

    def bad(doc, n, msg, name):
        if name in pending:
            used_pending.add(name)
            return
        problems.append("%s:%d: %s" % (os.path.relpath(doc, root), n, msg))

    for doc in docs:
        with open(doc, encoding="utf-8") as f:
            text = f.read()
        for n, code, shell in spans(text):
            # 1. Paths.
            for tok in re.split(r"[\s,()=\"'<>]+", code):
                tok = tok.strip(".,:;`")
                tok = re.sub(r":\d+(-\d+)?$", "", tok)  # file:LINE
                if not tok or "://" in tok:
                    continue
                if tok.startswith(PREFIXES):
                    stem = os.path.splitext(os.path.basename(tok))[0]
                    if re.match(r"^[A-Z][A-Z0-9_]*$", stem) and exists(os.path.dirname(tok)):
                        continue  # a placeholder (data/robots/ROBOT.urdf): its directory exists
                    if not exists(tok):
                        bad(doc, n, "`%s`: no such file or directory" % tok, tok)
                elif "/" not in tok and tok.endswith(SOURCE_EXT) and re.match(r"^[\w.+-]+$", tok):
                    if tok not in basenames:
                        bad(doc, n, "`%s`: no file of that name in the repository" % tok, tok)
            # 2. Flags of the apps.
            if flags:
                for prog, words in commands(code):
                    if prog in APPS:
                        if prog not in flags:
                            continue
                        for w in words[1:]:
                            for fl in FLAG.findall(w) if w.startswith("--") else []:
                                if fl not in flags[prog]:
                                    bad(doc, n, "`%s`: %s has no such option (not in its --help)" % (fl, prog), fl)
                    elif prog.startswith("--") and not shell:
                        for w in words:
                            for fl in FLAG.findall(w) if w.startswith("--") else []:
                                if fl not in any_flag and fl not in other_flags:
                                    bad(doc, n, "`%s`: no app has this option (not in any --help)" % fl, fl)
            # 3. C++ names.
            if shell:
                continue
            for chain in CHAIN.findall(code):
                parts = [re.sub(r"<.*", "", p) for p in re.split(r"::(?![^<]*>)", chain)]
                parts = [p for p in parts if p]
                if not parts or parts[0] in FOREIGN:
                    continue
                if parts[0] == "wmr":
                    parts = parts[1:]
                    if len(parts) == 1:
                        if not cxx_and_cmake.files(parts[0]):
                            bad(doc, n, "`%s`: `%s` is not a name of include/, src/ or the CMake files"
                                % (chain, parts[0]), chain)
                        continue
                if not parts:
                    continue
                where = cxx.files(parts[0])
                if not where:
                    bad(doc, n, "`%s`: `%s` does not occur in include/ or src/" % (chain, parts[0]), chain)
                    continue
                for member in parts[1:]:
                    inside = cxx.files(member) & where
                    if not inside:
                        bad(doc, n, "`%s`: `%s` does not occur where `%s` does (include/, src/)"
                            % (chain, member, parts[0]), chain)
                        break
                    where = inside
        # 4. Links.
        for n, target in links(text):
            if re.match(r"^[a-z][a-z0-9+.-]*:", target) or target.startswith("#"):
                continue  # an address outside (a citation) or an anchor
            path = target.split("#")[0]
            if not path:
                continue
            full = os.path.normpath(os.path.join(os.path.dirname(doc), path))
            if not os.path.exists(full):
                bad(doc, n, "link `%s`: no such file" % target, target)

    for name in sorted(pending - used_pending):
        print("check_names: note: pending name %r is not named by any document, or exists now: "
              "remove it from tests/docs/pending_names.txt" % name)
    for p in problems:
        print(p)
    if problems:
        print("check_names: %d name(s) in the documents do not exist (fix the document, or its generator)"
              % len(problems))
        return 1
    print("check_names: %d documents, every path, flag, C++ name and link exists" % len(docs))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
