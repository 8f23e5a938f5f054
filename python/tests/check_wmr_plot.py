"""ctest: wmr_plot renders a short wmr_sim run and a comparison as PNGs of the
expected size, and refuses bad files with one error line and exit 2.
Usage: check_wmr_plot.py WMR_PLOT WMR_SIM WORKDIR (exit 77: matplotlib missing, skipped)."""
import os
import shutil
import struct
import subprocess
import sys

plot, sim, work = sys.argv[1:4]
try:
    import matplotlib  # noqa: F401
except ImportError:
    print("SKIP: Debian's python3-matplotlib is not installed (scripts/install-deps.sh installs it)")
    sys.exit(77)

shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
WIDTH, HEIGHT = 1500, 1000


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    assert head[:8] == b"\x89PNG\r\n\x1a\n" and head[12:16] == b"IHDR", f"{path}: not a PNG"
    return struct.unpack(">II", head[16:24])


def check_png(path):
    assert os.path.getsize(path) > 10000, f"{path}: only {os.path.getsize(path)} bytes"
    size = png_size(path)
    assert size == (WIDTH, HEIGHT), f"{path}: {size[0]}x{size[1]} px, expected {WIDTH}x{HEIGHT}"


def run(*args):
    return subprocess.run([sys.executable, plot, *args], capture_output=True, text=True)


a, b = os.path.join(work, "asmc.csv"), os.path.join(work, "fl.csv")
subprocess.run([sim, "--duration", "3", "--log-every", "5", "-o", a], check=True, capture_output=True)
subprocess.run([sim, "--duration", "3", "--log-every", "5", "--controller", "fl", "-o", b], check=True,
               capture_output=True)

p = run(a)  # default output: beside the CSV
assert p.returncode == 0, p.stderr
check_png(os.path.join(work, "asmc.png"))
p = run(a, "-o", os.path.join(work, "one.png"))
assert p.returncode == 0, p.stderr
check_png(os.path.join(work, "one.png"))
p = run("--compare", a, b, "-o", os.path.join(work, "cmp.png"))
assert p.returncode == 0, p.stderr
check_png(os.path.join(work, "cmp.png"))

# An f that was not logged (empty fields) is left out, not an error.
with open(a) as f:
    lines = f.read().splitlines()
cols = lines[0].split(",")
i1, i2 = cols.index("f1"), cols.index("f2")
rows = []
for line in lines[1:]:
    r = line.split(",")
    r[i1] = r[i2] = ""
    rows.append(",".join(r))
empty_f = os.path.join(work, "empty_f.csv")
with open(empty_f, "w") as f:
    f.write("\n".join([lines[0]] + rows) + "\n")
p = run(empty_f, "-o", os.path.join(work, "empty_f.png"))
assert p.returncode == 0, p.stderr
check_png(os.path.join(work, "empty_f.png"))

# Bad files: one error line naming the file, exit 2, no PNG.
bad = {
    "missing.csv": None,
    "empty.csv": "",
    "not_wmr.csv": "a,b,c\n1,2,3\n",
    "header_only.csv": lines[0] + "\n",
    "short_row.csv": lines[0] + "\n1,2,3\n",
    "text.csv": lines[0] + "\n" + lines[1].replace(lines[1].split(",")[1], "abc", 1) + "\n",
    "binary.csv": b"\xff\xfe\x00garbage",
}
for name, content in bad.items():
    path = os.path.join(work, name)
    if content is not None:
        with open(path, "wb") as f:
            f.write(content.encode() if isinstance(content, str) else content)
    out = os.path.join(work, name + ".png")
    for args in ([path, "-o", out], ["--compare", a, path, "-o", out]):
        p = run(*args)
        err = p.stderr.strip().splitlines()
        assert p.returncode == 2, (name, p.returncode, p.stderr)
        assert len(err) == 1 and err[0].startswith("wmr_plot: error: ") and name in err[0], (name, p.stderr)
        assert not os.path.exists(out), name
p = run()
assert p.returncode == 2 and "usage" in p.stderr


# A wmr_batch summary, told by its header: one figure (outcomes, ECDF, the swept axis).
batch = os.path.join(os.path.dirname(sim), "wmr_batch")
if os.path.exists(batch):
    summary = os.path.join(work, "summary.csv")
    subprocess.run([batch, "--controller", "asmc,fl", "--gain-k", "6,24", "--duration", "6", "-q", "-o", summary],
                   check=True, capture_output=True)
    p = run(summary, "-o", os.path.join(work, "summary.png"))
    assert p.returncode == 0, p.stderr
    assert png_size(os.path.join(work, "summary.png")) == (WIDTH, HEIGHT // 2)
    p = run(summary, "-o", os.path.join(work, "summary.svg"))
    assert p.returncode == 0 and open(os.path.join(work, "summary.svg"), "rb").read(5) == b"<?xml", p.stderr

# A long run (60,000 rows, more than MAX_POINTS): read decimated, drawn alike.
long_csv = os.path.join(work, "long.csv")
subprocess.run([sim, "--duration", "60", "-o", long_csv], check=True, capture_output=True)
p = run(long_csv, "-o", os.path.join(work, "long.png"))
assert p.returncode == 0, p.stderr
check_png(os.path.join(work, "long.png"))
os.unlink(long_csv)


# Outputs (issue 26 C, D, F): never an input, never a half-written PNG, the mode kept.
def refused(args, says):
    before = sorted(os.listdir(work))
    p = run(*args)
    err = p.stderr.strip().splitlines()
    assert p.returncode == 2, (args, p.returncode, p.stderr)
    assert len(err) == 1 and err[0].startswith("wmr_plot: error: ") and says in err[0], (args, p.stderr)
    assert sorted(os.listdir(work)) == before, (args, "files changed")


keep = open(a, "rb").read()
refused([a, "-o", a], "must end in .png, .pdf or .svg")
link = os.path.join(work, "link.png")
os.symlink(a, link)
refused([a, "-o", link], "it is the input")
refused(["--compare", b, a, "-o", link], "it is the input")
os.unlink(link)
refused([a, "-o", os.path.join(work, "x.jpg")], "must end in .png, .pdf or .svg")
# The format from the extension (issue 25): PDF and SVG bytes, not PNG bytes under another name.
for ext, magic in ((".pdf", b"%PDF-"), (".svg", b"<?xml")):
    out = os.path.join(work, "fmt" + ext)
    p = run(a, "-o", out)
    assert p.returncode == 0, p.stderr
    assert open(out, "rb").read(5) == magic, (ext, open(out, "rb").read(8))
# Standard input: the same PNG as from the file.
with open(a, "rb") as f:
    p = subprocess.run([sys.executable, plot, "-", "-o", os.path.join(work, "stdin.png")], stdin=f,
                       capture_output=True, text=True)
assert p.returncode == 0, p.stderr
check_png(os.path.join(work, "stdin.png"))
p = run("--compare", "-", "-", "-o", os.path.join(work, "twice.png"))
assert p.returncode == 2 and "once" in p.stderr, p.stderr
assert open(a, "rb").read() == keep
mode_png = os.path.join(work, "mode.png")
shutil.copy(os.path.join(work, "one.png"), mode_png)
os.chmod(mode_png, 0o640)
assert run(b, "-o", mode_png).returncode == 0
assert os.stat(mode_png).st_mode & 0o777 == 0o640, oct(os.stat(mode_png).st_mode)
check_png(mode_png)
# A write that fails (here a file-size limit of 64 KiB, below the PNG's size): exit 2,
# the previous PNG intact, no temporary left.
full = os.path.join(work, "full.png")
with open(full, "wb") as f:
    f.write(b"previous")
import resource
import signal


def small_files():
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # EFBIG instead of the signal
    resource.setrlimit(resource.RLIMIT_FSIZE, (64 * 1024, 64 * 1024))


before = sorted(os.listdir(work))
p = subprocess.run([sys.executable, plot, a, "-o", full], capture_output=True, text=True, preexec_fn=small_files)
assert p.returncode == 2 and "cannot write" in p.stderr, (p.returncode, p.stderr)
assert open(full, "rb").read() == b"previous", "the previous PNG was replaced"
assert sorted(os.listdir(work)) == before, "a temporary was left"
print("wmr_plot: 4 PNGs of", f"{WIDTH}x{HEIGHT} px,", len(bad), "bad files refused")
