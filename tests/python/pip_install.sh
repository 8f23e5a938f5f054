#!/usr/bin/env bash
# pip_install.sh SOURCE_DIR VERSION: the README's install line works offline on Debian 12
# (issue 25): a copy of the source tree (without build folders), a venv with Debian's
# site packages, `pip install --no-build-isolation .`, then from another folder: import wmr,
# its __version__ is CMake's project(VERSION), its default robot is the installed copy, a run
# works and equals the build tree's wmr.run bit for bit when WMR_BUILD_PYTHONPATH is given.
set -u
src=$1 version=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
/usr/bin/python3 -c "import venv, setuptools, wheel" 2> /dev/null ||
  { echo "SKIP: python3-venv, python3-setuptools or python3-wheel missing (scripts/install-deps.sh)"; exit 77; }
tar -C "$src" --exclude='./build*' --exclude='./.git' --exclude='./*.egg-info' -cf - . | tar -C "$work" -xf - ||
  fail "copying the tree"
mkdir "$work/tree" && (cd "$work" && find . -mindepth 1 -maxdepth 1 ! -name tree -exec mv {} tree/ \;)
/usr/bin/python3 -m venv --system-site-packages "$work/venv" || fail "python3 -m venv"
(cd "$work/tree" && "$work/venv/bin/pip" install --no-build-isolation --no-index . > "$work/pip.log" 2>&1) ||
  { tail -n 30 "$work/pip.log"; fail "pip install --no-build-isolation ."; }
mkdir "$work/elsewhere"
cd "$work/elsewhere" || exit 1
out=$("$work/venv/bin/python3" - <<PY
import wmr
assert wmr.__version__ == "$version", wmr.__version__
assert wmr.DEFAULT_ROBOT.startswith("$work/venv/"), wmr.DEFAULT_ROBOT
r = wmr.run("circle", "asmc", 2)
assert len(r["t"]) == 2000 and r["outcome"] in ("ok", "lost", "too-short"), r["outcome"]
print("ok", wmr.__version__, wmr.__file__)
PY
) || fail "the installed module: $out"
echo "$out"
if [ -n "${WMR_BUILD_PYTHONPATH:-}" ]; then
  PYTHONPATH=$WMR_BUILD_PYTHONPATH /usr/bin/python3 -c "
import wmr, numpy as np
np.save('$work/a.npy', wmr.run('figure8', 'fl-i', 3)['x_M'])" || fail "the build tree's module"
  "$work/venv/bin/python3" -c "
import wmr, numpy as np
assert np.array_equal(np.load('$work/a.npy'), wmr.run('figure8', 'fl-i', 3)['x_M']), 'differs from the build tree'" ||
    fail "the installed module's run differs from the build tree's"
fi
[ -z "$(ls -A "$src" | grep -e '\.egg-info$')" ] || fail "pip left an egg-info in the source tree"
echo "PASS: pip install . into a venv, import from another folder, version $version"
