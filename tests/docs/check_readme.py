#!/usr/bin/env python3
"""check_readme.py ROOT: README.md is a short tutorial that quotes, never copies.

  * README.md has at most 300 lines (issue 21);
  * every block of README.md between <!-- generated:NAME begin --> and
    <!-- generated:NAME end --> is, byte for byte, the block of the same name
    in one document of docs/ (a generated one: its generator writes the
    markers);
  * every document of docs/ (docs/*.md) is linked from README.md (its index).

Exit 1 with one line per problem. stdlib only.
"""
import glob
import os
import re
import sys

MAX_LINES = 300
BLOCK = re.compile(r"<!-- generated:([\w.-]+) begin -->\n(.*?)<!-- generated:\1 end -->", re.S)


def blocks(text):
    return {m.group(1): m.group(2) for m in BLOCK.finditer(text)}


def main(root):
    problems = []
    readme_path = os.path.join(root, "README.md")
    readme = open(readme_path, encoding="utf-8").read()
    n = readme.count("\n") + (0 if readme.endswith("\n") else 1)
    if n > MAX_LINES:
        problems.append("README.md: %d lines, more than %d: move the detail to a document of docs/" % (n, MAX_LINES))
    if readme.count("generated:") != 2 * len(blocks(readme)):
        problems.append("README.md: a <!-- generated:NAME begin/end --> marker without its pair")
    sources = {}
    docs = sorted(glob.glob(os.path.join(root, "docs", "*.md")))
    for d in docs:
        for name, body in blocks(open(d, encoding="utf-8").read()).items():
            sources.setdefault(name, []).append((d, body))
    for name, body in blocks(readme).items():
        if name not in sources:
            problems.append("README.md: generated:%s: no document of docs/ has this block (quote a generated "
                            "document's block, markers included)" % name)
            continue
        if not any(b == body for _, b in sources[name]):
            problems.append("README.md: generated:%s differs from %s: copy the block again (it was regenerated)"
                            % (name, ", ".join(os.path.relpath(d, root) for d, _ in sources[name])))
    for d in docs:
        rel = os.path.relpath(d, root)
        if "(" + rel + ")" not in readme and "(" + rel + "#" not in readme:
            problems.append("README.md: its index does not link %s" % rel)
    for p in problems:
        print(p)
    if problems:
        return 1
    print("check_readme: README.md has %d lines, %d quoted block(s) equal their source, every document is indexed"
          % (n, len(blocks(readme))))
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    sys.exit(main(os.path.abspath(sys.argv[1])))
