#!/usr/bin/env bash
# scripts/contest.sh — issue 23's fair contest, from one command: every
# registered controller tuned by wmr_tune with the same budget on the same
# training set (data/contest/train.toml), then evaluated, tuned and at its
# defaults, on a held-out set none of whose scenarios the tuning saw (other
# seeds, other start poses and path sizes), 7 conditions x 3 paths = 21 cells
# of 5 scenarios each, the same 5 for every controller; then each tuned
# setting's sensitivity at +-20%.
#
# Writes docs/CONTEST.md, docs/figures/contest.png and the part of README.md
# between <!-- contest:begin --> and <!-- contest:end -->. Every number there
# comes from this run (scripts/figures/contest.py). About 20 minutes on 2 cores
# at the default budget (the run time is written into docs/CONTEST.md).
#
# Usage: scripts/contest.sh [--quick]
#   --quick (or WMR_CONTEST_QUICK=1): budget 8, 2 scenarios a cell, three
#   controllers, into a temporary directory (or WMR_CONTEST_OUT), without
#   touching docs/ or README.md: the ctest smoke test.
#
# Environment: WMR_BUILD_DIR (default build), WMR_JOBS (default 2),
# WMR_CONTEST_BUDGET (evaluations per controller, default 200), WMR_README.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${WMR_BUILD_DIR:-$root/build}
jobs=${WMR_JOBS:-2}
readme=${WMR_README:-$root/README.md}
quick=${WMR_CONTEST_QUICK:-0}
budget=${WMR_CONTEST_BUDGET:-200}
py=/usr/bin/python3

say() { echo "contest: $*" >&2; }
die() { echo "contest: error: $*" >&2; exit 1; }

for arg in "$@"; do
  case $arg in
    --quick) quick=1 ;;
    -h | --help) sed -n '2,22p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) die "unknown argument '$arg' (usage: scripts/contest.sh [--quick])" ;;
  esac
done
[[ $budget =~ ^[1-9][0-9]*$ ]] || die "WMR_CONTEST_BUDGET must be a whole number >= 1, not '$budget'"

bin=$build/bin
for p in wmr_tune wmr_batch; do
  [ -x "$bin/$p" ] || die "$bin/$p not found: build it first (cmake --build $build; wmr_tune needs libnlopt-dev)"
done

start_time=$(date +%s)
controllers=(asmc asmc-linear fl fl-i smc backstepping pure-pursuit)
per_cell=5
if [ "$quick" = 1 ]; then
  budget=8 per_cell=2 controllers=(asmc fl-i backstepping)
  if [ -n "${WMR_CONTEST_OUT:-}" ]; then
    out=$WMR_CONTEST_OUT
    mkdir -p "$out"
  else
    out=$(mktemp -d "${TMPDIR:-/tmp}/wmr-contest.XXXXXX")
    trap 'rm -rf "$out"' EXIT
  fi
  data=$out/data doc=$out/CONTEST.md figure=$out/contest.png readme_out=$out/README.md
  cp "$readme" "$readme_out"
else
  data=$build/contest-data doc=$root/docs/CONTEST.md figure=$root/docs/figures/contest.png readme_out=$readme
  grep -q '<!-- contest:begin -->' "$readme" || die "$readme has no <!-- contest:begin --> block"
fi
mkdir -p "$data"
rm -f "$data"/*.csv "$data"/*.toml

# 1. Tuning: the same training set and budget for every controller.
for c in "${controllers[@]}"; do
  say "tuning $c (budget $budget)"
  t0=$(date +%s.%N)
  "$bin/wmr_tune" --config "$root/data/contest/train.toml" --controller "$c" --budget "$budget" --search-seed 1 \
    --jobs "$jobs" -q -o "$data/tuned-$c.toml" --log "$data/trials-$c.csv"
  t1=$(date +%s.%N)
  echo "$c,$(awk "BEGIN { print $t1 - $t0 }")" >> "$data/tune-seconds.csv"
  # The defaults, as a settings file too (the controller alone).
  printf 'controller = "%s"\n' "$c" > "$data/default-$c.toml"
done

# The paper's ASMC settings tuned the same way (the issue's goal: at least 10 times lower in median
# steady error on the training set): asmc from K 6, Lambda 2, Gamma 0.005, sigma 0.15, unscaled inputs.
if printf '%s\n' "${controllers[@]}" | grep -qx asmc; then
  say "tuning asmc from the paper's settings (budget $budget)"
  t0=$(date +%s.%N)
  "$bin/wmr_tune" --config "$root/data/contest/train.toml" --controller asmc --gain-k 6 --lambda 2 --gamma 0.005 \
    --sigma 0.15 --input-scale 1 --budget "$budget" --search-seed 1 --jobs "$jobs" -q \
    -o "$data/tuned-asmc-from-paper.toml" --log "$data/trials-asmc-from-paper.csv"
  t1=$(date +%s.%N)
  echo "asmc-from-paper,$(awk "BEGIN { print $t1 - $t0 }")" >> "$data/tune-seconds.csv"
fi

# 2. The held-out set: 7 conditions x 3 paths, per_cell scenarios each, drawn with sample seeds
# and seeds (1000..1999) the training set does not use; the same draws for every controller.
# (The paper's disturbance peaks at 4 N m; 1.5 times it, 6 N m, exceeds the 5.62 N m a wheel of the
# Table 1 robot carries at mu 0.8, the default torque limit: no controller can track it. 1.25 times
# it, 5 N m, is the hard case.)
conditions=(
  "nominal|"
  "pose-noise|--pose-noise 0.001 --pose-rate estimated"
  "disturbance-x1.25|--disturbance-scale 1.25"
  "delay-10ms|--delay 10"
  "delay-20ms|--delay 20"
  "actuation-10ms|--actuation-delay 10"
  "friction|--plant friction"
)
paths=(line circle figure8)
held_out() {  # held_out SETTINGS.toml OUT.csv EXTRA...: every cell into one summary
  local settings=$1 csv=$2
  shift 2
  local first=1 ci=0
  for cond in "${conditions[@]}"; do
    local name=${cond%%|*} flags=${cond#*|}
    local pi=0
    for p in "${paths[@]}"; do
      # shellcheck disable=SC2086
      "$bin/wmr_batch" --config "$settings" --traj "$p" $flags "$@" --sample "$per_cell" \
        --sample-seed $((1000 + 10 * ci + pi)) --seed 1000..1999 --noise-seed 1000..1999 \
        --start-x -0.5:0.5 --start-y -0.5:0.5 --start-theta -0.5:0.5 --traj-scale 0.8:1.25 \
        --tag "$name" --jobs "$jobs" -q --progress 0 --header "$([ $first = 1 ] && echo always || echo never)" \
        -o - >> "$csv"
      first=0 pi=$((pi + 1))
    done
    ci=$((ci + 1))
  done
}
for c in "${controllers[@]}"; do
  say "held-out set: $c (tuned, defaults)"
  held_out "$data/tuned-$c.toml" "$data/heldout-tuned-$c.csv"
  held_out "$data/default-$c.toml" "$data/heldout-default-$c.csv"
done

# The wavelets alone: asmc's tuned settings run as asmc-linear (no wavelet layer) on the same draws.
if [ -f "$data/tuned-asmc.toml" ]; then
  sed 's/^controller = .*/controller = "asmc-linear"/' "$data/tuned-asmc.toml" > "$data/ablation.toml"
  held_out "$data/ablation.toml" "$data/heldout-ablation.csv"
fi

# 3. Sensitivity: each tuned value times 0.8 and 1.2 (the others kept), on the nominal and
# friction cells of the held-out set.
say "sensitivity at +-20%"
sensitivity_runs() {  # sensitivity_runs SETTINGS.toml TAG: the nominal and friction draws of the three paths
  for p in "${paths[@]}"; do
    for plant in paper friction; do
      "$bin/wmr_batch" --config "$1" --traj "$p" --plant "$plant" --sample "$per_cell" \
        --sample-seed $((5000 + ${#p})) --seed 1000..1999 --noise-seed 1000..1999 \
        --start-x -0.5:0.5 --start-y -0.5:0.5 --start-theta -0.5:0.5 --traj-scale 0.8:1.25 \
        --tag "$2" --jobs "$jobs" -q --progress 0 -o - --header always >> "$data/sensitivity-$c.csv"
    done
  done
}
for c in "${controllers[@]}"; do
  sensitivity_runs "$data/tuned-$c.toml" reference  # the same draws at the tuned settings
  while IFS= read -r line; do
    key=${line%% = *}
    value=${line#* = }
    for f in 0.8 1.2; do
      v=$("$py" -c "import sys; print(repr(float(sys.argv[1]) * float(sys.argv[2])))" "$value" "$f")
      sed "s|^$key = .*|$key = $v|" "$data/tuned-$c.toml" > "$data/sens.toml"
      sensitivity_runs "$data/sens.toml" "$key*$f"
    done
  done < <(grep -E '^[a-z0-9-]+ = [-0-9.e+]+$' "$data/tuned-$c.toml")
done
rm -f "$data/sens.toml"

# 4. The training set's mix: the two leaders tuned again, with the same budget, on a training set whose
# conditions come with the held-out set's frequencies (data/contest/train-matched.toml), and judged on the
# same held-out draws (docs/CONTEST.md, "A training set with the held-out set's mix").
for c in asmc fl-i; do
  printf '%s\n' "${controllers[@]}" | grep -qx "$c" || continue
  say "tuning $c on the matched training set (budget $budget)"
  t0=$(date +%s.%N)
  "$bin/wmr_tune" --config "$root/data/contest/train-matched.toml" --controller "$c" --budget "$budget" \
    --search-seed 1 --jobs "$jobs" -q -o "$data/matched-tuned-$c.toml" --log "$data/matched-trials-$c.csv"
  t1=$(date +%s.%N)
  echo "matched-$c,$(awk "BEGIN { print $t1 - $t0 }")" >> "$data/tune-seconds.csv"
  held_out "$data/matched-tuned-$c.toml" "$data/heldout-matched-$c.csv"
done

# 5. The wavelets with work to do (issue 23, item 4): bearing friction in every wheel, unmodelled by every
# controller (--bearing-viscous, --bearing-coulomb; docs/MODEL.md 19), in the training and the held-out set.
# asmc and asmc-linear tuned on it with the same budget; then asmc's tuned settings with and without the
# wavelet layer on the same draws, at its tuned input scale and at smaller ones (the wavelets' range).
bearing=(--bearing-viscous 0.05 --bearing-coulomb 0.3)
for c in asmc asmc-linear; do
  printf '%s\n' "${controllers[@]}" | grep -qx "$c" || continue
  say "tuning $c with bearing friction (budget $budget)"
  t0=$(date +%s.%N)
  "$bin/wmr_tune" --config "$root/data/contest/train.toml" "${bearing[@]}" --controller "$c" --budget "$budget" \
    --search-seed 1 --jobs "$jobs" -q -o "$data/bearing-tuned-$c.toml" --log "$data/bearing-trials-$c.csv"
  t1=$(date +%s.%N)
  echo "bearing-$c,$(awk "BEGIN { print $t1 - $t0 }")" >> "$data/tune-seconds.csv"
  held_out "$data/bearing-tuned-$c.toml" "$data/heldout-bearing-$c.csv" "${bearing[@]}"
done
if [ -f "$data/bearing-tuned-asmc.toml" ]; then
  for scale in tuned 1 0.3 0.1; do
    for c in asmc asmc-linear; do
      sed "s/^controller = .*/controller = \"$c\"/" "$data/bearing-tuned-asmc.toml" > "$data/probe.toml"
      if [ "$scale" != tuned ]; then  # Gamma times (tuned scale / scale)^2: the linear part a^T x adapts as fast
        st=$(sed -n 's/^input-scale = //p' "$data/probe.toml")
        g=$(sed -n 's/^gamma = //p' "$data/probe.toml")
        [ -n "$st" ] && [ -n "$g" ] || die "the bearing-friction tuning of asmc has no input-scale or gamma"
        g2=$("$py" -c "import sys; s, g, x = map(float, sys.argv[1:]); print(repr(g * (s / x) ** 2))" "$st" "$g" "$scale")
        sed -i -e "s/^input-scale = .*/input-scale = $scale/" -e "s/^gamma = .*/gamma = $g2/" "$data/probe.toml"
      fi
      held_out "$data/probe.toml" "$data/wavelets-$scale-$c.csv" "${bearing[@]}"
    done
  done
  rm -f "$data/probe.toml"
fi

end_time=$(date +%s)
"$root/scripts/provenance.sh" "$root" "$build" > "$data/provenance.txt"
echo "seconds=$((end_time - start_time))" >> "$data/provenance.txt"
echo "budget=$budget" >> "$data/provenance.txt"
echo "per_cell=$per_cell" >> "$data/provenance.txt"
echo "jobs=$jobs" >> "$data/provenance.txt"
"$py" "$root/scripts/figures/contest.py" --data "$data" --doc "$doc" --figure "$figure" --readme "$readme_out" \
  --controllers "${controllers[*]}"
if [ "$quick" = 1 ]; then  # the smoke test's checks: every table, the figure, the README block
  ncells=$(grep -c '^| [a-z0-9.-]* | \(line\|circle\|figure8\) |' "$doc" || true)
  [ "$ncells" -eq 21 ] || die "the report has $ncells cell rows, not 21"
  for c in "${controllers[@]}"; do
    grep -q "^| \`$c\` | " "$doc" || die "the report has no row for $c"
    [ "$(grep -c '' "$data/trials-$c.csv")" -eq $((budget + 1)) ] || die "the log of $c has not $budget trials"
  done
  [ -s "$figure" ] || die "no figure"
  grep -q 'held-out cells' "$readme_out" || die "the README block was not written"
  grep -q '^## A training set with the held-out set' "$doc" || die "the report has no matched-training section"
  grep -q '^## The wavelets with work to do' "$doc" || die "the report has no bearing-friction section"
fi
say "done in $((end_time - start_time)) s -> ${doc#"$root"/}"
