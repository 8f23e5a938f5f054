#!/usr/bin/env bash
# embedded-report.sh [--check] [BUILD_DIR]
#
# Cross-builds the firmware example (firmware/, cmake/arm-none-eabi.cmake,
# Release) for the Cortex-M4F, M7, M3 and M0+ (WMR_ARM_CPU; build dirs
# BUILD_DIR, BUILD_DIR-m7, BUILD_DIR-m3, BUILD_DIR-m0plus; and the M4F in a
# user's set-up, WMR_FW_SETUP=user over the whole 40 s run: BUILD_DIR-user), runs the first
# three under QEMU (qemu-system-arm -M mps2-an386 / mps2-an500 / mps2-an385
# -semihosting -icount shift=10) and regenerates the measured section of
# docs/EMBEDDED.md (between the embedded-report markers). At its head: the
# commit (and whether the tree is dirty), the compiler, the flags read from
# the build (flags.make), CPU, board and the machine. The main report is the
# Cortex-M4F's:
#   * flash and RAM of the image (arm-none-eabi-size), split by object file
#     from the linker map: the controller's own code, the baseline, the plant,
#     the application, startup, libm, newlib-nano's libc, libgcc; and the
#     controller and the plant each with the library members they pull in
#     (from the map's cross-reference table);
#   * the stack: static frames (-fstack-usage) summed along the call graph
#     (-fcallgraph-info=su) of the controller and plant steps, and the depth
#     measured on the target with a painted stack;
#   * zero heap: no malloc/free/_sbrk in the image (and no heap region);
#   * instructions per call, read from SysTick around each call, and the
#     worst case of the controller step over the adversarial probes (every
#     fault path, any heading);
# then a table of the M7, M3 (same measurements) and M0+ (code size only:
# no QEMU board).
# --check: print the report, leave docs/EMBEDDED.md alone.
# --verify: build and measure again and exit 1 when any figure of the measured
#   section differs from docs/EMBEDDED.md's (QEMU's -icount counts, sizes and
#   stack depths are deterministic for a given toolchain): every line but the
#   provenance (date, commit, machine) must be equal. Exit 0 when they are, or
#   when this machine's cross compiler or QEMU is another version than the
#   document's (not comparable: said). CI runs it.
# Environment: WMR_CORE_INCLUDE_DIR=<dir> measures a patched copy of the core
# headers instead of include/ (to try a proposed core change).
# Needs: cmake, gcc-arm-none-eabi, libnewlib-arm-none-eabi,
# libstdc++-arm-none-eabi-newlib, qemu-system-arm, awk.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
check=0
verify=0
if [ "${1:-}" = "--check" ]; then
  check=1
  shift
elif [ "${1:-}" = "--verify" ]; then
  check=1
  verify=1
  shift
fi
build=${1:-$root/build-emb-report}
doc=$root/docs/EMBEDDED.md
for t in arm-none-eabi-gcc arm-none-eabi-size arm-none-eabi-nm qemu-system-arm cmake awk; do
  command -v "$t" >/dev/null || { echo "embedded-report: $t not found (scripts/install-deps.sh gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm)" >&2; exit 1; }
done

core=${WMR_CORE_INCLUDE_DIR:-$root/include}
build_fw() {  # cpu dir [cmake -D...]
  local cpu=$1 dir=$2
  shift 2
  mkdir -p "$dir"
  rm -f "$dir/CMakeCache.txt"  # a fresh configuration: the flags are the toolchain file's of this tree, not a cached older one's
  cmake -S "$root/firmware" -B "$dir" -DCMAKE_TOOLCHAIN_FILE="$root/cmake/arm-none-eabi.cmake" \
    -DCMAKE_BUILD_TYPE=Release -DWMR_ARM_CPU="$cpu" -DWMR_CORE_INCLUDE_DIR="$core" "$@" >"$dir/report-configure.log" 2>&1 ||
    { cat "$dir/report-configure.log"; exit 1; }
  cmake --build "$dir" --parallel 2 >"$dir/report-build.log" 2>&1 || { cat "$dir/report-build.log"; exit 1; }
}
run_fw() {  # board dir
  qemu-system-arm -M "$1" -nographic -semihosting -icount shift=10 -kernel "$2/wmr_fw.elf" </dev/null >"$2/qemu-output.txt" 2>&1 ||
    { cat "$2/qemu-output.txt"; echo "embedded-report: the firmware failed under QEMU $1" >&2; exit 1; }
  grep -q '^PASS$' "$2/qemu-output.txt" || { cat "$2/qemu-output.txt"; exit 1; }
}
build_fw cortex-m4f "$build"
build_fw cortex-m7 "$build-m7"
build_fw cortex-m3 "$build-m3"
build_fw cortex-m0plus "$build-m0plus"
# A user's set-up (firmware/src/app.hpp): wmr::Asmc<float>, the heading as an angle, the whole 40 s run.
build_fw cortex-m4f "$build-user" -DWMR_FW_SETUP=user -DWMR_FW_DURATION_MS=40000
run_fw mps2-an386 "$build"
run_fw mps2-an386 "$build-user"
run_fw mps2-an500 "$build-m7"
run_fw mps2-an385 "$build-m3"
elf=$build/wmr_fw.elf
map=$build/wmr_fw.map
objdir=$build/CMakeFiles/wmr_fw.dir/src
out=$build/qemu-output.txt

# ---- provenance: commit, compiler, flags as the build wrote them, machine
commit=$(git -C "$root" rev-parse HEAD 2>/dev/null || echo unknown)
tree=clean
[ -z "$(git -C "$root" status --porcelain --untracked-files=no 2>/dev/null)" ] || tree="dirty (uncommitted changes)"
flags_of() { sed -n 's/^CXX_FLAGS = //p' "$1/CMakeFiles/wmr_fw.dir/flags.make"; }
cache_of() { sed -n "s/^$2:[A-Z]*=//p" "$1/CMakeCache.txt"; }
machine="$(uname -m), $(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo 2>/dev/null | head -n1), $(nproc) cores"

# ---- footprint: sizes by object from the map, closures from the cross reference
footprint_of() { awk '
  function hex(s,   i, v) { v = 0; s = tolower(substr(s, 3)); for (i = 1; i <= length(s); i++) v = v * 16 + index("0123456789abcdef", substr(s, i, 1)) - 1; return v }
  function base(p) { sub(/.*\//, "", p); return p }
  /^Linker script and memory map/ { inmap = 1; next }
  /^Cross Reference Table/ { inmap = 0; incref = 1; next }
  inmap && /^\.[A-Za-z_]/ { split($0, a, " "); out = a[1]; if (a[2] ~ /^0x/ && a[3] ~ /^0x/) {} ; next }
  inmap {
    line = $0
    if (pending != "") { line = pending " " line; pending = "" }
    n = split(line, f, " ")
    if (n == 1 && f[1] ~ /^\./) { pending = f[1]; next }
    if (n >= 4 && f[1] ~ /^\./ && f[2] ~ /^0x/ && f[3] ~ /^0x/) {
      sz = hex(f[3]); o = base(f[4])
      if (sz == 0) next
      if (out == ".text" || out == ".rodata" || out == ".isr_vector" || out == ".ARM.exidx" || out == ".ARM.extab" || out == ".init_array") flash[o] += sz
      else if (out == ".data") { flash[o] += sz; ram[o] += sz }
      else if (out == ".bss") ram[o] += sz
      objs[o] = 1
    }
    next
  }
  incref && NF == 2 && $0 !~ /^ / { sym = $1; def[sym] = base($2); next }
  incref && NF == 1 && sym != "" { refs[sym] = refs[sym] " " base($1); next }
  function group(o) {
    if (o ~ /^controller\.cpp/) return "controller"
    if (o ~ /^baseline\.cpp/) return "baseline"
    if (o ~ /^plant\.cpp/) return "plant"
    if (o ~ /^(main|format)\.cpp/) return "app"
    if (o ~ /^(startup|port)_/) return "startup"
    if (o ~ /^libm\.a/) return "libm"
    if (o ~ /^libc/) return "libc"
    if (o ~ /^libgcc/) return "libgcc"
    if (o ~ /^libstdc/) return "libstdcxx"
    return "other"
  }
  function closure(roots,   s, changed, k, n, r, i, d, fl, rl) {
    delete in_set; n = split(roots, rl, " "); for (i = 1; i <= n; i++) in_set[rl[i]] = 1; changed = 1
    while (changed) {
      changed = 0
      for (s in def) {
        d = def[s]
        if (d in in_set || d !~ /\(/) continue
        n = split(refs[s], r, " ")
        for (i = 1; i <= n; i++) if (r[i] in in_set) { in_set[d] = 1; changed = 1; break }
      }
    }
    fl = 0; for (k in in_set) fl += flash[k]
    return fl
  }
  END {
    for (o in objs) { g = group(o); gf[g] += flash[o]; gr[g] += ram[o]; tf += flash[o]; tr += ram[o] }
    split("controller baseline plant app startup libm libc libgcc libstdcxx other", order, " ")
    for (i = 1; i <= 10; i++) printf "%s %d %d\n", order[i], gf[order[i]], gr[order[i]]
    printf "total %d %d\n", tf, tr
    printf "controller_closure %d 0\n", closure("controller.cpp.obj")
    libs = ""; for (k in in_set) if (k ~ /\(/) { m = k; sub(/.*\(lib_a-/, "", m); sub(/.*\(/, "", m); sub(/\.o\)$/, "", m); libs = libs " " m }
    printf "controller_libs %s\n", libs
    printf "plant_closure %d 0\n", closure("plant.cpp.obj")
    libs = ""; for (k in in_set) if (k ~ /\(/) { m = k; sub(/.*\(lib_a-/, "", m); sub(/.*\(/, "", m); sub(/\.o\)$/, "", m); libs = libs " " m }
    printf "plant_libs %s\n", libs
    printf "both_closure %d 0\n", closure("controller.cpp.obj plant.cpp.obj")
  }' "$1"; }
footprint=$(footprint_of "$map")
fp() { echo "$footprint" | awk -v k="$1" -v c="$2" '$1 == k { print $c }'; }
read -r text data bss < <(arm-none-eabi-size "$elf" | awk 'NR == 2 { print $1, $2, $3 }')
stack_reserved=$(awk '/^ *0x[0-9a-f]+ +STACK_SIZE = 0x/ { print $NF; exit }' "$map")
stack_reserved=$((stack_reserved))

# ---- heap: nothing that allocates is linked
heap_syms=$(arm-none-eabi-nm "$elf" | awk '{ print $NF }' | grep -E '^(malloc|_malloc_r|free|_free_r|calloc|realloc|_sbrk|_sbrk_r|_Znwj|_Znaj)$' || true)
[ -z "$heap_syms" ] && heap="none: no malloc, free, _sbrk or operator new in the image; the linker script has no heap region" ||
  heap="LINKED: $heap_syms"

# ---- stack: static frames along the call graph
static_stack() {  # root-symbol -> "bytes|library functions reached"
  cat "$objdir"/*.ci | awk -v root="$1" '
    function strip(t) { sub(/^.*:/, "", t); return t }
    /^node:/ {
      t = $0; sub(/.*title: "/, "", t); sub(/".*/, "", t); t = strip(t)
      l = $0
      if (match(l, /[0-9]+ bytes \(/)) { fr = substr(l, RSTART, RLENGTH); sub(/ bytes.*/, "", fr); if (!(t in frame) || fr + 0 > frame[t]) frame[t] = fr + 0 }
      else if (!(t in frame)) ext[t] = 1
    }
    /^edge:/ {
      s = $0; sub(/.*sourcename: "/, "", s); sub(/".*/, "", s); s = strip(s)
      d = $0; sub(/.*targetname: "/, "", d); sub(/".*/, "", d); d = strip(d)
      if (!((s, d) in seen)) { seen[s, d] = 1; nc[s]++; callee[s, nc[s]] = d }
    }
    function depth(f,   i, best, v) {
      if (f in memo) return memo[f]
      if (f in busy) return 0
      busy[f] = 1
      if (!(f in frame)) { lib[f] = 1; memo[f] = 0; return 0 }
      best = 0
      for (i = 1; i <= nc[f]; i++) { v = depth(callee[f, i]); if (v > best) best = v }
      memo[f] = frame[f] + best
      return memo[f]
    }
    END { d = depth(root); l = ""; for (f in lib) if (f !~ /^__builtin/) l = l " " f; print d "|" l }'
}
ctl_static=$(static_stack _ZN2fw15controller_stepERKN3wmr11MeasurementIfEERKNS0_15TrajectoryPointIfEERNS0_13ControlOutputIfEE)
plant_static=$(static_stack _ZN2fw10plant_stepERKN5Eigen6MatrixIfLi2ELi1ELi0ELi2ELi1EEE)
bl_static=$(static_stack _ZN2fw13baseline_stepERKN3wmr11MeasurementIfEERKNS0_15TrajectoryPointIfEERNS0_13ControlOutputIfEE)
for v in "$ctl_static" "$plant_static" "$bl_static"; do  # a renamed step function: its frame would read 0
  case $v in 0\|*) echo "embedded-report: a step function was not found in the call graph (renamed?)" >&2; exit 1 ;; esac
done
su_frame() { cat "$objdir"/*.su | grep -F "$1" | awk -F'\t' '{ print $2 }' | sort -n | tail -1; }

val() { awk -v k="$1" -v f="$2" '$0 ~ "^" k " " { n = split($0, a, " "); for (i = 1; i < n; i++) if (a[i] == f) { print a[i + 1]; exit } }' "$out"; }
cost() { awk -v w="$1" -v f="$2" '$1 == "cost" && $2 == w { for (i = 3; i < NF; i++) if ($i == f) { print $(i + 1); exit } }' "${3:-$out}"; }
stackv() { awk -v w="$1" '$1 == "stack" && $2 == w { print $4; exit }' "${2:-$out}"; }
worst() { awk '$1 == "worst" && $3 == "instructions" { print $4; exit }' "${1:-$out}"; }
worst_input() { awk '$1 == "worst" && $3 == "instructions" { sub(/.* input /, ""); print; exit }' "${1:-$out}"; }
worst_flags() { awk '$1 == "worst" && $3 == "instructions" { for (i = 1; i < NF; i++) if ($i == "flags") { print $(i + 1); exit } }' "${1:-$out}"; }
ok() { if [ "$1" -le "$2" ]; then echo "met"; else awk -v v="$1" -v l="$2" 'BEGIN { printf "**missed** by %d (%.0f %%)", v - l, 100 * (v - l) / l }'; fi; }

ctl_mean=$(cost controller_step mean); ctl_max=$(cost controller_step max); ctl_min=$(cost controller_step min)
ctl_stack=$(stackv controller_step)
ctl_worst=$(worst); ctl_worst_input=$(worst_input); ctl_worst_stack=$(stackv controller_step_worst_case)
ctl_stack_any=$((ctl_stack > ctl_worst_stack ? ctl_stack : ctl_worst_stack))
ctl_far=$(cost controller_step_unwrapped_heading mean); ctl_far_stack=$(stackv controller_step_unwrapped_heading)
code_ctl=$(fp controller 2); code_plant=$(fp plant 2)
code_both=$((code_ctl + code_plant))
code_both_libs=$(fp both_closure 2)
kb() { awk -v b="$1" 'BEGIN { printf "%.1f KB", b / 1024 }'; }
pct() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.1f %%", 100 * a / b }'; }
budget_168=$(awk -v i="$ctl_max" 'BEGIN { printf "%.1f %%", 100 * i / 168000 }')
gcc_v=$(arm-none-eabi-gcc -dumpversion)
qemu_v=$(qemu-system-arm --version | head -1 | sed 's/QEMU emulator version //')

# ---- the other CPUs: the same step, its worst case, stack, code
cpu_row() {  # dir label
  local d=$1 o=$1/qemu-output.txt fpt c p size st sw
  fpt=$(footprint_of "$d/wmr_fw.map")
  c=$(echo "$fpt" | awk '$1 == "controller" { print $2 }'); p=$(echo "$fpt" | awk '$1 == "plant" { print $2 }')
  size=$(arm-none-eabi-size "$d/wmr_fw.elf" | awk 'NR == 2 { print $1 + $2 }')
  if [ -f "$o" ]; then
    st=$(stackv controller_step "$o"); sw=$(stackv controller_step_worst_case "$o")
    echo "| $2 | $(cost controller_step mean "$o") | $(cost controller_step max "$o") | $(worst "$o") ($(worst_input "$o")) | $((st > sw ? st : sw)) | $(kb $((c + p))) ($c B + $p B) | $size |"
  else
    echo "| $2 | built only | | | | $(kb $((c + p))) ($c B + $p B) | $size |"
  fi
}
refgen_lines=$(awk '/^refgen circle/ { sub(/^refgen circle /, ""); printf "* %s\n", $0 }' "$out")

# ---- the user's set-up (M4F): the figures issue 27 sets goals for
uout=$build-user/qemu-output.txt
ufp=$(footprint_of "$build-user/wmr_fw.map")
ufpv() { echo "$ufp" | awk -v k="$1" -v c="$2" '$1 == k { print $c }'; }
u_mean=$(cost controller_step mean "$uout"); u_max=$(cost controller_step max "$uout"); u_min=$(cost controller_step min "$uout")
u_worst=$(worst "$uout"); u_worst_input=$(worst_input "$uout")
u_probes=$(awk '$1 == "worst" && $3 == "instructions" { print $6; exit }' "$uout")
u_st=$(stackv controller_step "$uout"); u_sw=$(stackv controller_step_worst_case "$uout")
u_stack=$((u_st > u_sw ? u_st : u_sw))
u_code=$(ufpv controller 2); u_closure=$(ufpv controller_closure 2)
u_libs=$(echo "$ufp" | awk '$1 == "controller_libs" { for (i = 2; i <= NF; i++) printf " %s", $i }')
u_summary=$(awk '/^summary / { sub(/^summary /, ""); print; exit }' "$uout")
u_run=$(awk '/^wmr-fw:/ { sub(/^wmr-fw: /, ""); print; exit }' "$uout")

report=$(cat <<EOF
<!-- embedded-report:begin (generated by scripts/embedded-report.sh; do not edit by hand) -->
Measured on $(date -u +%Y-%m-%d) at commit \`$commit\` ($tree), core headers
${WMR_CORE_INCLUDE_DIR:-include/ of the work tree}, on $machine.
Compiler: arm-none-eabi-gcc $gcc_v, newlib-nano; QEMU $qemu_v (-icount shift=10).
Build type $(cache_of "$build" CMAKE_BUILD_TYPE); CPU \`WMR_ARM_CPU=$(cache_of "$build" WMR_ARM_CPU)\`, board mps2-an386; the flags
the firmware's objects were compiled with (read from the build, CMakeFiles/wmr_fw.dir/flags.make):
\`$(flags_of "$build")\`.
The run: $(awk '/^wmr-fw:/ { sub(/^wmr-fw: /, ""); print; exit }' "$out").
Counter self-check: $(awk '/^counter:/ { sub(/^counter: /, ""); print; exit }' "$out").

**Against the goals** (Cortex-M4F)

| goal | measured | |
| --- | --- | --- |
| ASMC controller step: mean <= 1,500 instructions | mean $ctl_mean, max $ctl_max (min $ctl_min) instructions over the 6 s run; max = $budget_168 of a 1 ms step at 168 MHz if 1 instruction took 1 cycle | $(ok "$ctl_mean" 1500) |
| worst case (any fault path, any heading) <= 2,000 instructions | $ctl_worst instructions over $(awk '$1 == "worst" && $3 == "instructions" { print $6; exit }' "$out") adversarial probes, at: $ctl_worst_input (status $(worst_flags)); fault bits exercised by the probes: $(awk '/^worst controller_step fault flags exercised/ { print $NF; exit }' "$out") | $(ok "$ctl_worst" 2000) |
| its stack <= 512 B | $ctl_stack B measured in the run (painted stack, every 10th step), $ctl_worst_stack B over the probes; static $(echo "$ctl_static" | cut -d'|' -f1) B own frames + libm | $(ok "$ctl_stack_any" 512) |
| controller's and plant's code <= 12 KB | $(kb "$code_both") ($(kb "$code_ctl") controller + $(kb "$code_plant") plant, their own objects: flash incl. constants); with every libm/libc/libgcc member either pulls in, $(kb "$code_both_libs") | $(ok "$code_both" 12288) |
| zero heap | $heap | met |
| (robustness) the same step with an unwrapped heading of 12,566 rad (2,000 turns) | $ctl_far instructions, $ctl_far_stack B stack (see "The heading") | |

**As a user builds it** (Cortex-M4F, the goals of issue 27; \`WMR_FW_SETUP=user\`: the type the README
and the examples name, \`wmr::Asmc<float>\`, traction control compiled in and off in the paper's
configuration, and a heading sensor that reports an angle, so the controller computes its cos and sin;
measured over the whole 40 s run. The table above is the paper set-up's: the traction-free type, the
plant's cos/sin handed over, 6 s.) The run: $u_run. Tracking: $u_summary.

| goal | measured | |
| --- | --- | --- |
| controller step, mean <= 1,800 instructions | mean $u_mean, max $u_max (min $u_min) over the 40 s run | $(ok "$u_mean" 1800) |
| a stated bound <= 2,100 instructions | no bound is stated: the largest count seen is $u_worst, a maximum over $u_probes adversarial probes (every fault path, any heading; at: $u_worst_input), not a bound (Debian has no WCET analyser) | **missed**: no bound; $(awk -v v="$u_worst" 'BEGIN { if (v <= 2100) print "the maximum over probes is within 2,100"; else printf "the maximum over probes is above it by %d (%.0f %%)", v - 2100, 100 * (v - 2100) / 2100 }') |
| controller plus the libraries it pulls in <= 10 KB | $(kb "$u_closure") ($u_code B its own object; pulled in:$u_libs) | $(ok "$u_closure" 10240) |
| its stack <= 400 B | $u_stack B (painted stack: every 10th step of the run, and the probes) | $(ok "$u_stack" 400) |

**Other CPUs** (same sources, Release; controller_step instructions over the 6 s run, the worst case over the same probes, the deepest stack of both, code of the controller's and plant's own objects, image flash = text + data)

| CPU (board) | mean | max | worst case (any fault path, any heading) | stack (B) | controller + plant code | image flash (B) |
| --- | ---: | ---: | --- | ---: | --- | ---: |
$(cpu_row "$build" "Cortex-M4F (mps2-an386)")
$(cpu_row "$build-m7" "Cortex-M7 (mps2-an500)")
$(cpu_row "$build-m3" "Cortex-M3 (mps2-an385, soft float)")
$(cpu_row "$build-m0plus" "Cortex-M0+ (no QEMU board, soft float)")

Flags: M7 \`$(flags_of "$build-m7" | awk '{ print $1, $2, $3, $4 }')\`, M3 \`$(flags_of "$build-m3" | awk '{ print $1, $2, $3 }')\`,
M0+ \`$(flags_of "$build-m0plus" | awk '{ print $1, $2, $3 }')\`, the rest as the M4F's.

**The reference for long runs** (wmr::ReferenceGenerator<float>, circle, dt 1 ms, seek to k; 64 points over one turn from each; error against a double reference from the exact k; M4F instructions of point()):

$refgen_lines

**Flash and RAM** (\`arm-none-eabi-size\`: text $text, data $data, bss $bss; flash = text + data = $((text + data)) B,
RAM = data + bss = $((data + bss)) B of which $stack_reserved B is the reserved main stack)

| part | flash (B) | RAM (B) |
| --- | ---: | ---: |
| controller: SRWNN-ASMC float, circle reference (controller.cpp) | $(fp controller 2) | $(fp controller 3) |
| baseline: feedback linearisation (baseline.cpp) | $(fp baseline 2) | $(fp baseline 3) |
| plant: slipping robot + RK4 (plant.cpp) | $(fp plant 2) | $(fp plant 3) |
| application: loop, statistics, formatting (main.cpp, format.cpp) | $(fp app 2) | $(fp app 3) |
| startup, vector table, semihosting (startup_mps2.cpp, port_mps2.cpp) | $(fp startup 2) | $(fp startup 3) |
| libm (newlib) | $(fp libm 2) | $(fp libm 3) |
| libc (newlib-nano: memcpy, memset, strlen, errno) | $(fp libc 2) | $(fp libc 3) |
| libgcc (soft-float double for init and printing, 64-bit division) | $(fp libgcc 2) | $(fp libgcc 3) |
| main stack (reserved) | 0 | $stack_reserved |
| **total** | $(fp total 2) | $(( $(fp total 3) + stack_reserved )) |
| controller with what it pulls in from the libraries | $(fp controller_closure 2) | |
| plant with what it pulls in from the libraries | $(fp plant_closure 2) | |
| controller and plant with what they pull in (union) | $(fp both_closure 2) | |

The controller pulls in:$(echo "$footprint" | awk '$1 == "controller_libs" { for (i = 2; i <= NF; i++) printf " %s", $i }').
The plant pulls in:$(echo "$footprint" | awk '$1 == "plant_libs" { for (i = 2; i <= NF; i++) printf " %s", $i }').
No printf: the firmware formats its own lines (format.cpp). RAM of the objects: $(awk '/^ram / { sub(/^ram /, ""); print; exit }' "$out") bytes.

**Stack** (bytes below the caller's stack pointer)

| call | measured on the target | static: own frames along the call graph (-fstack-usage, -fcallgraph-info) | library functions below it |
| --- | ---: | ---: | --- |
| controller_step (ASMC) | $ctl_stack | $(echo "$ctl_static" | cut -d'|' -f1) (Asmc::step $(su_frame 'Asmc<Scalar, ProductNodes>::step') B, compute_tracking $(su_frame 'compute_tracking') B) | $(echo "$ctl_static" | cut -d'|' -f2) |
| baseline_step | $(stackv baseline_step) | $(echo "$bl_static" | cut -d'|' -f1) | $(echo "$bl_static" | cut -d'|' -f2) |
| plant_step (RK4 of the plant) | $(stackv plant_step) | $(echo "$plant_static" | cut -d'|' -f1) | $(echo "$plant_static" | cut -d'|' -f2) |
| deepest libm call: arguments up to 1e4 / huge (1e30) | $(awk '/^stack libm/ { print $6 " / " $11; exit }' "$out") | | |

**Instructions per call** (SysTick ticks / 25.6, minus the empty window; $(cost controller_step over) of the steps
measured, every 10th probed the stack instead)

| call | min | mean | max |
| --- | ---: | ---: | ---: |
$(awk '$1 == "cost" && $2 !~ /^libm$/ { printf "| %s | %s | %s | %s |\n", $2, $5, $7, $9 }
       $1 == "cost" && $2 == "libm" { printf "| libm %s (4 typical arguments, incl. ~4 instructions of volatile load/store) | %s | | %s |\n", $3, $6, $8 }' "$out")
| controller_step, worst case (any fault path, any heading; $(awk '$1 == "worst" && $3 == "instructions" { print $6; exit }' "$out") probes) | | | $ctl_worst |
<!-- embedded-report:end -->
EOF
)

if [ "$verify" -eq 1 ]; then
  section() {  # the measured section without its provenance lines (the first two)
    awk '/<!-- embedded-report:begin/ { on = 1; n = 0; next } /<!-- embedded-report:end/ { on = 0 }
         on { if (++n > 2) print }'
  }
  stated=$(section <"$doc")
  now=$(printf '%s\n<!-- embedded-report:end -->\n' "$report" | section)
  tools_line() { grep -m1 '^Compiler: ' || true; }
  if [ "$(printf '%s\n' "$stated" | tools_line)" != "$(printf '%s\n' "$now" | tools_line)" ]; then
    echo "embedded-report --verify: not comparable here: $(printf '%s\n' "$now" | tools_line) vs the document's $(printf '%s\n' "$stated" | tools_line); nothing checked"
    exit 0
  fi
  if [ "$stated" = "$now" ]; then
    echo "embedded-report --verify: every figure of $doc's measured section is this tree's ($(printf '%s\n' "$now" | wc -l) lines)"
    exit 0
  fi
  echo "embedded-report --verify: $doc's measured section is not this tree's (< stated, > measured now):"
  diff <(printf '%s\n' "$stated") <(printf '%s\n' "$now") || true
  echo "embedded-report --verify: regenerate it with scripts/embedded-report.sh"
  exit 1
fi

echo "$report"
if [ "$check" -eq 0 ]; then
  if [ ! -f "$doc" ] || ! grep -q '<!-- embedded-report:begin' "$doc"; then
    echo "embedded-report: $doc has no embedded-report markers" >&2
    exit 1
  fi
  tmp=$(mktemp)
  printf '%s\n' "$report" >"$build/report.md"
  awk -v rep="$build/report.md" '
    /<!-- embedded-report:begin/ { while ((getline l < rep) > 0) print l; skip = 1; next }
    /<!-- embedded-report:end/ { skip = 0; next }
    !skip { print }' "$doc" >"$tmp"
  mv "$tmp" "$doc"
  echo "embedded-report: updated $doc"
fi
