#!/usr/bin/env bash
# Benchmark of the tank CFD solver (not a test: it measures, it does not assert).
#   jobs/bench/run.sh [OUTPUT_DIR]          (default: out/bench)
# Runs the rectangular-tank slosh case (input/tank/slosh_box.yaml: 1.0 x 0.5 x 1.0 m box,
# water 0.5 m deep under air, first-mode release, 3 s, dt <= 0.005 s) on 32x16x32 and
# 64x32x64 cells, and the capsule slosh case (input/tank/bench_capsule.yaml) on 32^3,
# 64^3 and 96^3 cells of its bounding box, each on 1 and 2 ranks, and writes
# OUTPUT_DIR/results.md and OUTPUT_DIR/results.json: cell-steps per second per core,
# seconds per step by phase, pressure iterations per step, peak memory per cell, and for
# the box the slosh period and its decay rate (fits of the liquid centre of mass along x).
# SLOSH6_BENCH_QUICK=1 runs only the smaller grids; SLOSH6_BENCH_BOX and
# SLOSH6_BENCH_CAPSULE choose the grids ("32 64", "96", "" for none).
# SLOSH6_BENCH_REPEATS (default 2) runs each case that many times, the 1- and 2-rank runs
# of a grid alternating; the table gives the fastest repeat of each case and the range of
# all (other jobs on a shared machine only ever slow a run down). Every run is bound to
# cores: a 2-rank run one rank per core; the 1-rank runs of a repeat go on all cores at
# once, one bound to each (CASE-np1-cpuC): the cores of a virtual machine need not run at
# the same speed, nor at a constant one, and a 2-rank run goes at its slower core's.
set -euo pipefail
source "$(dirname "$0")/../setup.sh"
out=${1:-$SLOSH6_ROOT/out/bench}
mkdir -p "$out"
runs=()
repeats=${SLOSH6_BENCH_REPEATS:-2}
cores=$(nproc)
run() {  # name ranks repeat deck overrides...
  local name=$1 ranks=$2 repeat=$3 deck=$4
  shift 4
  local deck_path="$SLOSH6_ROOT/input/tank/$deck" dir
  if [ "$ranks" = 1 ]; then
    local pids=() core
    for core in $(seq 0 $((cores - 1))); do
      dir="$out/$name-np1-cpu$core-r$repeat"
      echo "== $name on 1 rank bound to core $core, repeat $repeat" >&2
      mpiexec -n 1 --oversubscribe --bind-to none taskset -c "$core" "$SLOSH6_BIN" tank \
        "$deck_path" "$@" --output "$dir" > "$dir.log" 2>&1 &
      pids+=("$!")
      runs+=("$dir")
    done
    for pid in "${pids[@]}"; do wait "$pid"; done
    for core in $(seq 0 $((cores - 1))); do tail -2 "$out/$name-np1-cpu$core-r$repeat.log" >&2; done
  else
    dir="$out/$name-np$ranks-r$repeat"
    echo "== $name on $ranks ranks, one per core, repeat $repeat" >&2
    mpiexec -n "$ranks" --oversubscribe --bind-to core "$SLOSH6_BIN" tank "$deck_path" "$@" \
      --output "$dir" 2>&1 | tail -2 >&2
    runs+=("$dir")
  fi
}
read -r -a sizes_box <<< "${SLOSH6_BENCH_BOX-32 64}"
read -r -a sizes_capsule <<< "${SLOSH6_BENCH_CAPSULE-32 64 96}"
if [ "${SLOSH6_BENCH_QUICK:-0}" = 1 ]; then sizes_box=(32); sizes_capsule=(32); fi
for n in "${sizes_box[@]}"; do
  for repeat in $(seq 1 "$repeats"); do
    for ranks in 1 2; do
      run "box-$n" "$ranks" "$repeat" slosh_box.yaml \
        --set "tank.cfd.cell_size=$(awk "BEGIN { print 1 / $n }")"
    done
  done
done
for n in "${sizes_capsule[@]}"; do
  for repeat in $(seq 1 "$repeats"); do
    for ranks in 1 2; do
      run "capsule-$n" "$ranks" "$repeat" bench_capsule.yaml --set "tank.cfd.cells=$((n * n * n))"
    done
  done
done
"$SLOSH6_PYTHON" "$SLOSH6_ROOT/postproc/bench_summary.py" "${runs[@]}" \
  --markdown "$out/results.md" --json "$out/results.json"
echo "results: $out/results.md" >&2
