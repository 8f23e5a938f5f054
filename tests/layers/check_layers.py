#!/usr/bin/env python3
"""The include layers (docs/LAYOUT.md): a file includes only its own layer and those below it, and
the project's headers form no include circle.

  core    include/wmr/*.hpp            Eigen and the standard library only
  io      src/wmr/io                   core
  urdf    src/wmr/urdf                 core, io
  mujoco  src/wmr/mujoco               core, io
  tools   src/wmr/tools                core, io, urdf, mujoco
  tune    src/wmr/tune                 core, io, urdf, mujoco, tools (wmr_tune's search, NLopt)
  (apps/, python/, bench/, examples/ may include any layer; firmware/ the core only)
  tests/<layer>/  the tests of a layer: that layer and those below, also through the helpers
                  of tests/support/ they include (tests/ mirrors the layers)

Usage: check_layers.py ROOT   (exit 1 naming every violation; --self-test checks the checker)
"""
import os
import re
import sys
import tempfile

LAYERS = ["core", "io", "urdf", "mujoco", "tools", "tune"]
ALLOWED = {
    "core": {"core"},
    "io": {"core", "io"},
    "urdf": {"core", "io", "urdf"},
    "mujoco": {"core", "io", "mujoco"},
    "tools": {"core", "io", "urdf", "mujoco", "tools"},
    "tune": {"core", "io", "urdf", "mujoco", "tools", "tune"},
    "firmware": {"core"},
}
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"', re.M)


def layer_of_file(rel):
    """The layer a source file belongs to, or None for consumers that may include anything."""
    parts = rel.split("/")
    if parts[0] == "include" and len(parts) >= 3 and parts[1] == "wmr":
        return "core"
    if parts[0] == "src" and len(parts) >= 4 and parts[1] == "wmr" and parts[2] in LAYERS:
        return parts[2]
    if parts[0] == "firmware":
        return "firmware"
    if parts[0] == "tests" and len(parts) >= 3 and parts[1] in LAYERS:
        return parts[1]
    return None


def layer_of_include(name, root):
    """The layer of an included project header ("wmr/tools/x.hpp" -> tools), or None (not ours)."""
    parts = name.split("/")
    if parts[0] != "wmr" or len(parts) < 2:
        return None, None
    if len(parts) >= 3 and parts[1] in LAYERS[1:]:
        return parts[1], os.path.join("src", name)
    if parts[1] == "version.hpp":  # generated into the build tree: the core's
        return "core", None
    return "core", os.path.join("include", name)


def support_includes(root, text):
    """The project headers the tests/support/ helpers named in `text` include, as (helper, include)."""
    out = []
    for inc in INCLUDE.findall(text):
        helper = os.path.join(root, "tests", "support", inc)
        if "/" not in inc and os.path.isfile(helper):
            with open(helper, encoding="utf-8", errors="replace") as fh:
                out += [(inc, i) for i in INCLUDE.findall(fh.read())]
    return out


def check(root):
    problems = []
    graph = {}
    for top in ("include", "src", "firmware", *("tests/" + l for l in LAYERS)):
        for dirpath, _, files in os.walk(os.path.join(root, top)):
            for f in files:
                if not f.endswith((".hpp", ".cpp", ".h", ".c")):
                    continue
                path = os.path.join(dirpath, f)
                rel = os.path.relpath(path, root).replace(os.sep, "/")
                mine = layer_of_file(rel)
                with open(path, encoding="utf-8", errors="replace") as fh:
                    text = fh.read()
                if rel.startswith("tests/"):
                    for helper, inc in support_includes(root, text):
                        theirs, _ = layer_of_include(inc, root)
                        if theirs is not None and theirs not in ALLOWED[mine]:
                            problems.append(f"{rel}: includes \"{inc}\" ({theirs}) through tests/support/{helper}, "
                                            f"above its layer ({mine})")
                for inc in INCLUDE.findall(text):
                    theirs, target = layer_of_include(inc, root)
                    if theirs is None:
                        continue
                    if mine is not None and theirs not in ALLOWED[mine]:
                        problems.append(f"{rel}: includes \"{inc}\" ({theirs}), above its layer ({mine})")
                    if target and os.path.exists(os.path.join(root, target)):
                        graph.setdefault(rel, set()).add(target)
                    elif target and mine is not None and not rel.startswith("firmware"):
                        problems.append(f"{rel}: includes \"{inc}\", which does not exist")
    # Include circles among the project's headers (depth-first search, colours).
    colour = {}
    stack = []

    def visit(n):
        colour[n] = 1
        stack.append(n)
        for m in sorted(graph.get(n, ())):
            if colour.get(m) == 1:
                cyc = stack[stack.index(m):] + [m]
                problems.append("include circle: " + " -> ".join(cyc))
            elif colour.get(m) is None:
                visit(m)
        stack.pop()
        colour[n] = 2

    for n in sorted(graph):
        if colour.get(n) is None:
            visit(n)
    return problems


def self_test():
    """The checker finds a layer violation and a circle in a tree made for it, and nothing in a clean one."""
    with tempfile.TemporaryDirectory() as d:
        os.makedirs(os.path.join(d, "include/wmr"))
        os.makedirs(os.path.join(d, "src/wmr/tools"))
        os.makedirs(os.path.join(d, "src/wmr/io"))
        w = lambda p, t: open(os.path.join(d, p), "w").write(t)
        w("include/wmr/a.hpp", '#include "wmr/b.hpp"\n')
        w("include/wmr/b.hpp", "#include <Eigen/Core>\n")
        w("src/wmr/io/x.hpp", '#include "wmr/a.hpp"\n')
        w("src/wmr/tools/t.hpp", '#include "wmr/io/x.hpp"\n#include "wmr/a.hpp"\n')
        assert check(d) == [], check(d)
        w("include/wmr/b.hpp", '#include "wmr/tools/t.hpp"\n')  # core -> tools: up a layer, and a circle
        found = check(d)
        assert any("above its layer" in p for p in found), found
        assert any("include circle" in p for p in found), found
        w("include/wmr/b.hpp", '#include "wmr/a.hpp"\n')  # a circle within the core
        found = check(d)
        assert any("include circle" in p for p in found) and not any("above" in p for p in found), found
        w("src/wmr/io/x.hpp", '#include "wmr/tools/t.hpp"\n')  # io -> tools
        assert any("src/wmr/io/x.hpp" in p and "above" in p for p in check(d)), check(d)
        w("src/wmr/io/x.hpp", '#include "wmr/a.hpp"\n')
        w("include/wmr/b.hpp", "#include <Eigen/Core>\n")
        os.makedirs(os.path.join(d, "tests/core"))
        os.makedirs(os.path.join(d, "tests/support"))
        w("tests/support/h.hpp", '#include "wmr/tools/t.hpp"\n')
        w("tests/core/test_a.cpp", '#include "wmr/a.hpp"\n')
        assert check(d) == [], check(d)
        w("tests/core/test_a.cpp", '#include "wmr/io/x.hpp"\n')  # a core test of an io header
        assert any("tests/core/test_a.cpp" in p and "above" in p for p in check(d)), check(d)
        w("tests/core/test_a.cpp", '#include "h.hpp"\n')  # ... or of tools, through a helper
        assert any("tests/core/test_a.cpp" in p and "tests/support/h.hpp" in p for p in check(d)), check(d)
    print("check_layers: self-test passed")


if __name__ == "__main__":
    if len(sys.argv) == 2 and sys.argv[1] == "--self-test":
        self_test()
        sys.exit(0)
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    found = check(sys.argv[1])
    for p in found:
        print("check_layers: " + p)
    if found:
        sys.exit(1)
    print("check_layers: every include stays in its layer or below, no circle")
