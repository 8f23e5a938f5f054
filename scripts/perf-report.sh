#!/usr/bin/env bash
# Regenerate docs/PERFORMANCE.md: build the benchmarks (Release, own build
# directory), check that the fast number formatting equals std::to_chars, check
# that the CSVs are bit-identical to the baseline's, time wmr_sim and the Google
# Benchmark suite for this tree and the baseline in the same session, count
# instructions per step with callgrind (averaged over a whole 40 s run), time the
# MuJoCo plant beside the analytic one when built, count chained stage shifts,
# record commit, compiler and flags read from the build, and write the document.
# The shipped wmr_sim's counts are set against a plain reference of the paper's
# circle run (bench/plain_reference.cpp, issue 27), counted the same way.
#
#   scripts/perf-report.sh [--build DIR] [--baseline REF | --no-baseline]
#                          [--repetitions N] [--out FILE] [--keep]
#
#   --build DIR      build directory of this tree (default build-perf)
#   --baseline REF   git ref to compare with (default 49e65d5, the last commit
#                    before performance round 2, issue 14); it is exported with
#                    `git archive` into a temporary directory (no git state
#                    changes) and built with this tree's bench/
#   --no-baseline    only this tree
#   --repetitions N  benchmark repetitions (default 5; medians are reported)
#   --out FILE       default docs/PERFORMANCE.md
#   --keep           keep the temporary directory (raw results) and say where
#   --verify         no timing and no baseline: count the single-threaded cases'
#                    instructions again (callgrind, ~1 minute) and exit 1 when one
#                    differs from the figure docs/PERFORMANCE.md states (the
#                    comment line perf-report:deterministic at its end), 0 when all
#                    agree or when this machine's libm runs other variants than
#                    the document's (glibc picks them by CPU: not comparable)
#
# Needs (installed through scripts/install-deps.sh when missing): cmake, g++,
# libbenchmark-dev, libboost-dev, valgrind, python3, hyperfine, git (for the baseline). Builds with -j2 only:
# the machine is shared. Takes about 10 minutes with the baseline.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
build="$root/build-perf"
baseline_ref=49e65d5
reps=5
out="$root/docs/PERFORMANCE.md"
keep=0
verify=0
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build=$(realpath -m "$2"); shift 2 ;;
    --baseline) baseline_ref=$2; shift 2 ;;
    --no-baseline) baseline_ref=""; shift ;;
    --repetitions) reps=$2; shift 2 ;;
    --out) out=$(realpath -m "$2"); shift 2 ;;
    --keep) keep=1; shift ;;
    --verify) verify=1; baseline_ref=""; shift ;;
    -h|--help) sed -n '2,30p' "$0"; exit 0 ;;
    *) echo "perf-report: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

"$(dirname "$0")/install-deps.sh" libbenchmark-dev libboost-dev valgrind python3 hyperfine git time
for tool in cmake valgrind callgrind_annotate python3 sha256sum; do
  command -v "$tool" >/dev/null || { echo "perf-report: '$tool' not found" >&2; exit 2; }
done

tmp=$(mktemp -d "${TMPDIR:-/tmp}/wmr-perf.XXXXXX")
if [ "$keep" -eq 1 ]; then
  trap 'rm -f /dev/shm/wmr-perf-h.csv; echo "perf-report: raw results kept in $tmp" >&2' EXIT
else
  trap 'rm -rf "$tmp"; rm -f /dev/shm/wmr-perf-h.csv' EXIT
fi
res="$tmp/results"
mkdir -p "$res"
log() { echo "perf-report: $*" >&2; }

targets=(wmr_sim wmr_batch wmr_bench wmr_probe wmr_verify_format wmr_plain_reference)
build_tree() {  # src build cmake-option targets...
  cmake -S "$1" -B "$2" -DCMAKE_BUILD_TYPE=Release -DWMR_BUILD_BENCHMARKS=ON "$3" >"$res/cmake.$(basename "$2").log"
  cmake --build "$2" -j2 --target "${@:4}" >"$res/build.$(basename "$2").log" 2>&1 ||
    { tail -30 "$res/build.$(basename "$2").log" >&2; exit 1; }
}

log "building this tree in $build"
build_tree "$root" "$build" -DWMR_BUILD_APPS=ON "${targets[@]}"
cur="$build/bin"

if [ "$verify" -eq 1 ]; then
  log "verify: callgrind of the deterministic cases"
  n1=2000; n2=40000
  # The cases perf_report.py checks (its DETERMINISTIC list: one list, read here).
  for c in $(cd "$root/bench" && python3 -B -c 'import perf_report; print(" ".join(perf_report.DETERMINISTIC))'); do
    for n in $n1 $n2; do
      valgrind --tool=callgrind --callgrind-out-file="$res/cg.cur.$c.$n" "$cur/wmr_probe" "$c" "$n" \
        >/dev/null 2>"$res/cg.cur.$c.$n.log" || { cat "$res/cg.cur.$c.$n.log" >&2; exit 1; }
    done
  done
  python3 "$root/bench/perf_report.py" --results "$res" --n1 $n1 --n2 $n2 --verify "$out"
  exit $?
fi

base=""
if [ -n "$baseline_ref" ]; then
  log "exporting and building baseline $baseline_ref"
  mkdir -p "$tmp/base-src"
  git -C "$root" archive "$baseline_ref" | tar -x -C "$tmp/base-src"
  rm -rf "$tmp/base-src/bench"
  cp -r "$root/bench" "$tmp/base-src/bench"
  build_tree "$tmp/base-src" "$tmp/base-build" -DWMR_BUILD_TESTS=OFF wmr_sim wmr_bench wmr_probe
  base="$tmp/base-build/bin"
  git -C "$root" rev-parse --short "$baseline_ref" >"$res/baseline.ref"
fi
git -C "$root" rev-parse --short HEAD >"$res/head.ref" 2>/dev/null || echo "?" >"$res/head.ref"
# What was measured, read from the tree and the build (not typed): commit, compiler, flags.
flags_of() {  # the CXX_FLAGS, CXX_DEFINES of a target's flags.make
  local f="$build/$1/flags.make"
  [ -f "$f" ] && sed -n 's/^CXX_FLAGS = //p; s/^CXX_DEFINES = //p' "$f" | tr '\n' ' ' | sed 's/ *$//' || echo "?"
}
{ echo "date = $(date -u '+%Y-%m-%d %H:%M UTC')"
  echo "commit = $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo '?')"
  if [ -n "$(git -C "$root" status --porcelain --untracked-files=no 2>/dev/null)" ]; then echo "dirty = yes"; else echo "dirty = no"; fi
  cxx=$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build/CMakeCache.txt")
  echo "compiler = $cxx: $("$cxx" --version | head -1)"
  echo "build_type = $(sed -n 's/^CMAKE_BUILD_TYPE:[A-Z]*=//p' "$build/CMakeCache.txt")"
  echo "probe_flags = $(flags_of bench/CMakeFiles/wmr_probe.dir)"
  echo "bench_flags = $(flags_of bench/CMakeFiles/wmr_bench.dir)"
} >"$res/build.txt"
"$root/scripts/provenance.sh" "$root" "$build" >"$res/provenance.txt"  # the documents' one provenance (docgen.py)
{ grep -m1 'model name' /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//'; nproc; grep -m1 MHz /proc/cpuinfo | cut -d: -f2- | sed 's/^ *//';
  g++ --version | head -1; uptime; } >"$res/machine.txt"
# Is the second CPU free? Two copies of a fixed loop, one after the other and side by side.
python3 - >"$res/parallel.txt" <<'PY'
import subprocess, time
code = "s=0\nfor i in range(3000000): s+=i*i\n"
t0 = time.time(); subprocess.run(["python3", "-c", code]); one = time.time() - t0
t0 = time.time(); ps = [subprocess.Popen(["python3", "-c", code]) for _ in range(2)]; [p.wait() for p in ps]
print(f"{one:.3f} {time.time() - t0:.3f}")
PY

# ---- correctness of the fast paths --------------------------------------------------
log "format check"
"$cur/wmr_verify_format" --count 1000000 >"$res/verify_format.txt"
log "peer check"
"$cur/wmr_bench" --wmr_check_only >"$res/peer_check.txt"

# ---- bit identity ------------------------------------------------------------------------
cases=("circle|--traj circle" "line|--traj line" "fl|--controller fl" "float|--scalar float"
       "figure8-pn4|--traj figure8 --product-nodes 4")
robot="$root/data/wmr.urdf"
: >"$res/bits.txt"
for c in "${cases[@]}"; do
  name=${c%%|*}; args=${c#*|}
  # shellcheck disable=SC2086
  "$cur/wmr_sim" $args --robot "$robot" -o "$tmp/cur-$name.csv" 2>/dev/null
  h_cur=$(sha256sum "$tmp/cur-$name.csv" | cut -c1-64)
  h_base=""
  if [ -n "$base" ]; then
    # shellcheck disable=SC2086
    "$base/wmr_sim" $args --robot "$robot" -o "$tmp/base-$name.csv" 2>/dev/null
    h_base=$(sha256sum "$tmp/base-$name.csv" | cut -c1-64)
  fi
  diff=""
  if [ -n "$h_base" ] && [ "$h_cur" != "$h_base" ]; then  # largest difference of any value, relative to its column
    diff=$(python3 - "$tmp/cur-$name.csv" "$tmp/base-$name.csv" <<'PY'
import csv, sys
a, b = (list(csv.reader(open(f))) for f in sys.argv[1:3])
if len(a) != len(b) or a[0][:len(b[0])] != b[0]:
    print("different layout"); sys.exit()
# Columns added at the end since the baseline (README: later columns come after the first 25)
# are left out: the comparison is over the baseline's columns.
note = f" over the baseline's {len(b[0])} of {len(a[0])} columns" if len(a[0]) > len(b[0]) else ""
worst, where = 0.0, ""
for j, col in enumerate(b[0]):
    x = [float(r[j]) for r in a[1:]]; y = [float(r[j]) for r in b[1:]]
    scale = max(max(abs(v) for v in x), 1e-300)
    d = max(abs(u - v) for u, v in zip(x, y))
    if d / scale > worst:
        worst, where = d / scale, f"{d:.2g} in {col} ({d / scale:.2g})"
print((where or "0") + note)
PY
)
  fi
  echo "$name|$args|$h_cur|$h_base|$(wc -l <"$tmp/cur-$name.csv")|$(stat -c %s "$tmp/cur-$name.csv")|$diff" >>"$res/bits.txt"
done

# ---- wmr_sim wall time (its own "wall" line: the run, without URDF loading and fsync) -------
log "timing wmr_sim"
: >"$res/wall.txt"
for i in $(seq 1 9); do
  for which in cur base; do
    [ "$which" = base ] && [ -z "$base" ] && continue
    bin=$cur; [ "$which" = base ] && bin=$base
    for c in "circle|--traj circle" "float|--scalar float" "fl|--controller fl"; do
      name=${c%%|*}; args=${c#*|}
      # shellcheck disable=SC2086
      w=$("$bin/wmr_sim" $args --robot "$robot" -o "$tmp/t.csv" 2>&1 | sed -n 's/.*wall \([0-9.]*\) ms.*/\1/p')
      echo "$which $name $w" >>"$res/wall.txt"
    done
    if command -v taskset >/dev/null; then  # one CPU: the CSV rows are formatted in the loop
      w=$(taskset -c 0 "$bin/wmr_sim" --traj circle --robot "$robot" -o "$tmp/t.csv" 2>&1 |
          sed -n 's/.*wall \([0-9.]*\) ms.*/\1/p')
      echo "$which circle-1cpu $w" >>"$res/wall.txt"
    fi
  done
done
if command -v hyperfine >/dev/null; then
  hf=(hyperfine -N -w 2 -r 10 --export-json "$res/hyperfine.json"
      -n current "$cur/wmr_sim --traj circle --robot $robot -o $tmp/h.csv"
      -n "current, --fsync" "$cur/wmr_sim --traj circle --robot $robot --fsync -o $tmp/h.csv")
  [ -n "$base" ] && hf+=(-n baseline "$base/wmr_sim --traj circle --robot $robot -o $tmp/h.csv")
  # Start-up: a 1 ms run (one step, one row): the process, its libraries, the URDF, the commit.
  hf+=(-n "current, start-up (--duration 0.001)" "$cur/wmr_sim --traj circle --duration 0.001 --robot $robot -o $tmp/s.csv")
  [ -n "$base" ] &&
    hf+=(-n "baseline, start-up (--duration 0.001)" "$base/wmr_sim --traj circle --duration 0.001 --robot $robot -o $tmp/s.csv")
  if [ -d /dev/shm ] && [ -w /dev/shm ]; then
    hf+=(-n "current, output on tmpfs" "$cur/wmr_sim --traj circle --robot $robot -o /dev/shm/wmr-perf-h.csv")
  fi
  # One CPU (issue 27's goal: 76 ms): the rows are formatted in the loop, no helper thread.
  if command -v taskset >/dev/null; then
    hf+=(-n "current, one CPU (taskset -c 0)" "taskset -c 0 $cur/wmr_sim --traj circle --robot $robot -o $tmp/h.csv")
  fi
  "${hf[@]}" >"$res/hyperfine.txt" 2>&1 || { cat "$res/hyperfine.txt" >&2; exit 1; }
fi
/usr/bin/time -v "$cur/wmr_sim" --traj circle --robot "$robot" -o "$tmp/t.csv" 2>"$res/time_v.txt" >/dev/null
# The batch runner's use of the cores: 40 scenarios of 40 s on all CPUs
# (elapsed, user, system seconds and CPU percent of the whole process).
/usr/bin/time -f "%e %U %S %P" "$cur/wmr_batch" --traj line,circle --seed 1..20 -o "$tmp/b.csv" \
  2>&1 >/dev/null | tail -n 1 >"$res/batch_time.txt"
nproc >>"$res/batch_time.txt"
# The Monte Carlo of issue 27: 10,000 distinct 40 s scenarios (start pose, sensor noise seed and
# disturbance scale drawn), all CPUs; then the first of 50 shards run alone must give the same
# rows (bit-identical, whatever the threads), and every row must be distinct.
mc_args=(--sample 10000 --sample-seed 1 --start-x -1:1 --start-y -1:1 --start-theta -0.5:0.5
         --pose-noise 0.001 --noise-seed 1..1000000 --disturbance-scale 0.5:1.5)
log "Monte Carlo: wmr_batch ${mc_args[*]}"
/usr/bin/time -o "$res/mc_time.txt" -f "%e %U %S %P %M" "$cur/wmr_batch" "${mc_args[@]}" -o "$tmp/mc.csv" \
  >/dev/null 2>"$tmp/mc.err" || { cat "$tmp/mc.err" >&2; log "the Monte Carlo run failed"; exit 1; }
"$cur/wmr_batch" "${mc_args[@]}" --shard 1/50 --jobs 1 -o "$tmp/mc1.csv" 2>"$tmp/mc.err" ||
  { cat "$tmp/mc.err" >&2; log "the Monte Carlo's first shard failed"; exit 1; }
{
  echo "rows $(($(wc -l <"$tmp/mc.csv") - 1))"
  echo "distinct $(tail -n +2 "$tmp/mc.csv" | cut -d, -f2- | sort -u | wc -l)"
  if cmp -s "$tmp/mc1.csv" <(head -n "$(wc -l <"$tmp/mc1.csv")" "$tmp/mc.csv"); then echo "shard1 same $(($(wc -l <"$tmp/mc1.csv") - 1))"; else echo "shard1 differs"; fi
  echo "ok $(grep -c ',ok,' "$tmp/mc.csv" || true)"
  echo "cpus $(nproc)"
} >>"$res/mc_time.txt"
echo "args ${mc_args[*]}" >>"$res/mc_time.txt"
# Start-up instructions: a 1 ms run, whole process (callgrind counts the dynamic loader too).
for which in cur base; do
  [ "$which" = base ] && [ -z "$base" ] && continue
  bin=$cur; [ "$which" = base ] && bin=$base
  valgrind --tool=callgrind --callgrind-out-file="$res/cg.$which.startup" "$bin/wmr_sim" --traj circle \
    --duration 0.001 --robot "$robot" -o "$tmp/s.csv" >/dev/null 2>"$res/cg.$which.startup.log" ||
    { cat "$res/cg.$which.startup.log" >&2; log "callgrind of the $which start-up run failed"; exit 1; }
done

# ---- Google Benchmark ------------------------------------------------------------------------
log "benchmarks (current)"
gb=(--benchmark_repetitions="$reps" --benchmark_report_aggregates_only=true --benchmark_min_time=0.2)
"$cur/wmr_bench" "${gb[@]}" --benchmark_out="$res/bench.cur.json" --benchmark_out_format=json >"$res/bench.cur.txt" 2>&1
if [ -n "$base" ]; then
  log "benchmarks (baseline)"
  "$base/wmr_bench" "${gb[@]}" --benchmark_out="$res/bench.base.json" --benchmark_out_format=json >"$res/bench.base.txt" 2>&1
fi

# ---- callgrind: instructions per step = (I(n2) - I(n1)) / (n2 - n1) ----------------------------
log "callgrind"
n1=2000; n2=40000  # (I(40000) - I(2000)) / 38000: the whole 40 s run, start-up cancelled
probe_cases=(asmc1 asmc1-notruef asmc1-paper-law asmc1-float asmc4-figure8 fl rk4-ours rk4-odeint csv-circle csv-circle-float)
for which in cur base; do
  [ "$which" = base ] && [ -z "$base" ] && continue
  bin=$cur; [ "$which" = base ] && bin=$base
  for c in "${probe_cases[@]}"; do
    for n in $n1 $n2; do
      valgrind --tool=callgrind --callgrind-out-file="$res/cg.$which.$c.$n" "$bin/wmr_probe" "$c" "$n" \
        >/dev/null 2>"$res/cg.$which.$c.$n.log"
    done
  done
done

# ---- wmr_sim as a user runs it (issue 27): the shipped binary, the default run and --preset paper,
# without CSV rows (--log-every beyond the run), instructions per step over the same steps.
sim_cases=("sim-default|--traj circle" "sim-paper|--traj circle --preset paper")
for which in cur base; do
  [ "$which" = base ] && [ -z "$base" ] && continue
  bin=$cur; [ "$which" = base ] && bin=$base
  for sc in "${sim_cases[@]}"; do
    c=${sc%%|*} args=${sc#*|}
    for n in $n1 $n2; do
      # A run the binary refuses (a baseline without --preset) is not a measurement: its files go.
      # shellcheck disable=SC2086
      valgrind --tool=callgrind --callgrind-out-file="$res/cg.$which.$c.$n" "$bin/wmr_sim" $args --robot "$robot" \
        --duration "$(awk "BEGIN { print $n / 1000 }")" --log-every 100000000 -o "$tmp/sim-$c.csv" \
        >/dev/null 2>"$res/cg.$which.$c.$n.log" || rm -f "$res/cg.$which.$c.$n1" "$res/cg.$which.$c.$n2"
    done
  done
done

# ---- the plain reference (bench/plain_reference.cpp, issue 27): sim-paper's scenario written plainly, counted the
# same way (whole process, the same n1, n2 steps), this tree only (it uses no library: a baseline's would be the same
# program). Then its 14 columns against wmr_sim --preset paper's over the whole 40 s run, from this build.
for n in $n1 $n2; do
  valgrind --tool=callgrind --callgrind-out-file="$res/cg.cur.plain-ref.$n" "$cur/wmr_plain_reference" \
    "$(awk "BEGIN { print $n / 1000 }")" >/dev/null 2>"$res/cg.cur.plain-ref.$n.log" ||
    { cat "$res/cg.cur.plain-ref.$n.log" >&2; log "callgrind of wmr_plain_reference failed"; exit 1; }
done
"$cur/wmr_plain_reference" 40 --csv >"$tmp/plain-ref.csv" 2>/dev/null
"$cur/wmr_sim" --traj circle --preset paper --robot "$robot" -o "$tmp/plain-sim.csv" 2>/dev/null
python3 - "$tmp/plain-ref.csv" "$tmp/plain-sim.csv" >"$res/plain_ref_agree.txt" <<'PY'
import sys
a, b = ([line.rstrip("\n").split(",") for line in open(f)] for f in sys.argv[1:3])
if len(a) != len(b) or b[0][:len(a[0])] != a[0]:
    print("layout differs"); sys.exit()
for j, col in enumerate(a[0]):  # the largest |reference - wmr_sim| of each column, over every row
    print(col, max(abs(float(x[j]) - float(y[j])) for x, y in zip(a[1:], b[1:])), len(a) - 1)
PY

# ---- the friction plant across the gallery (issue 27 item 3): instructions per step of wmr_sim's circle on
# the friction plant and on the paper's plant, for every robot, over steps 2,000-6,000, no CSV rows.
nf1=2000; nf2=6000
: >"$res/friction_robots.txt"
for urdf in "$root/data/wmr.urdf" "$root"/data/robots/*.urdf; do
  name=$(basename "$urdf" .urdf)
  echo "$name" >>"$res/friction_robots.txt"
  for plant in friction paper; do
    for n in $nf1 $nf2; do
      valgrind --tool=callgrind --callgrind-out-file="$res/cg.cur.fr-$name-$plant.$n" "$cur/wmr_sim" --traj circle \
        --plant "$plant" --robot "$urdf" --duration "$(awk "BEGIN { print $n / 1000 }")" --log-every 100000000 \
        -o "$tmp/fr.csv" >/dev/null 2>"$res/cg.cur.fr-$name-$plant.$n.log" || rm -f "$res/cg.cur.fr-$name-$plant.$n"
    done
  done
done

# ---- stage-shift chains (how often RK4's last stage is a second shift from the mid-point) --------
"$cur/wmr_probe" shift-chains 40000 >"$res/chains.txt"

# ---- MuJoCo beside the analytic plant (optional) -----------------------------------------------
: >"$res/mujoco.txt"
if "$cur/wmr_sim" --plant mujoco --duration 0.01 --tau-max 6 --robot "$robot" -o "$tmp/m.csv" >/dev/null 2>&1; then
  log "MuJoCo plant"
  walls_of() {  # median of 3 of wmr_sim's own wall line, args...
    for i in 1 2 3; do
      "$cur/wmr_sim" "$@" --robot "$robot" -o "$tmp/m.csv" 2>&1 | sed -n 's/.*wall \([0-9.]*\) ms.*/\1/p'
    done | sort -n | sed -n 2p
  }
  mj=$(walls_of --plant mujoco --traj circle --tau-max 6)
  an=$(walls_of --traj circle --tau-max 6)
  echo "$mj $an 40000" >"$res/mujoco.txt"
else
  log "MuJoCo plant not built: skipped"
fi

# ---- the document -------------------------------------------------------------------------------
log "writing $out"
mkdir -p "$(dirname "$out")"
python3 "$root/bench/perf_report.py" --results "$res" --n1 $n1 --n2 $n2 --out "$out"
log "done: $out"
