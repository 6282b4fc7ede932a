#!/usr/bin/env bash
# slosh6 tank continues from its checkpoint as if it had not stopped:
#   stopped at its end time and restarted to a later one (2 ranks), killed (SIGKILL) and
#   stopped (SIGTERM) at an arbitrary moment (1 rank): the restarted history equals the
#   uninterrupted run's bitwise, row for row, and the XDMF lists every snapshot once.
#   Bitwise, not to a tolerance: the same state gives the same operations; a piece of
#   state left out shows as a difference (without the pressure history the wall moment
#   differs by 3e-8 relative after 30 steps, without the wall layers similarly).
#   A checkpoint that cannot continue the run (none, not a checkpoint, another grid, a
#   time past the deck's end, another tank) is bad input: exit 2; other physics (a
#   property, the motion or its type) gets a warning.
# usage: tank_restart.sh SLOSH6_BINARY DECK PYTHON MPIEXEC
set -uo pipefail
bin=$1 deck=$2 python=$3 mpiexec=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

compare() {  # $1, $2: run directories whose histories and last snapshots must be equal
  "$python" - "$1" "$2" <<'PY' || exit 1
import re, sys
import h5py
import numpy as np
a, b = sys.argv[1], sys.argv[2]
with h5py.File(f"{a}/tank.h5", "r") as fa, h5py.File(f"{b}/tank.h5", "r") as fb:
    for name in fa["tank"]:
        x, y = fa["tank"][name][:], fb["tank"][name][:]
        assert x.shape == y.shape, f"{name}: {x.shape} rows uninterrupted, {y.shape} restarted"
        assert np.array_equal(x, y), f"{name}: differs by {np.abs(x - y).max()}"
    rows = fa["tank/time"].shape[0]
times = lambda d: re.findall(r'<Time Value="([0-9.e+-]+)"', open(f"{d}/fields.xdmf").read())
assert times(a) == times(b), f"snapshots {times(a)} against {times(b)}"
last = f"fields/fields_{len(times(a)) - 1:05d}.h5"
with h5py.File(f"{a}/{last}", "r") as fa, h5py.File(f"{b}/{last}", "r") as fb:
    for name in ("c", "p", "face_u_x", "face_u_y", "face_u_z"):
        assert np.array_equal(fa[name][:], fb[name][:]), f"{last}:/{name} differs"
print(f"{b}: {rows} rows and {len(times(b))} snapshots equal to the uninterrupted run's")
PY
}

run() {  # $1: ranks, $2: output directory, further arguments to slosh6 tank
  local ranks=$1 out=$2
  shift 2
  "$mpiexec" -n "$ranks" --oversubscribe "$bin" tank "$deck" --set simulation.field_interval=0.1 \
    --output "$out" "$@" 2>>"$out.log"
}

# Stopped at its end time, restarted to a later one, on 2 ranks.
run 2 "$work/whole" --set simulation.end_time=0.3 || fail "uninterrupted run"
run 2 "$work/split" --set simulation.end_time=0.15 || fail "first half"
run 2 "$work/split" --set simulation.end_time=0.3 --restart || fail "restart"
compare "$work/whole" "$work/split"

# Killed or stopped at an arbitrary moment, on 1 rank, a checkpoint after every interval.
"$bin" tank "$deck" --set simulation.end_time=0.6 --set simulation.field_interval=0.1 \
  --output "$work/whole1" 2>/dev/null || fail "uninterrupted 1-rank run"
for signal in KILL TERM; do
  out="$work/$signal"
  "$bin" tank "$deck" --set simulation.end_time=0.6 --set simulation.field_interval=0.1 \
    --set simulation.checkpoint_interval=1e-9 --output "$out" 2>/dev/null &
  pid=$!
  for _ in $(seq 1 300); do  # until the first checkpoint is there (up to 30 s)
    [ -f "$out/checkpoint.h5" ] && break
    sleep 0.1
  done
  sleep 0.3
  kill -$signal $pid
  wait $pid
  status=$?
  echo "SIG$signal: exit status $status"
  [ "$signal" = TERM ] && [ $status -ne 143 ] && [ $status -ne 0 ] && fail "SIGTERM exit $status"
  "$bin" tank "$deck" --set simulation.end_time=0.6 --set simulation.field_interval=0.1 \
    --output "$out" --restart 2>/dev/null || fail "restart after SIG$signal"
  compare "$work/whole1" "$out"
done

# Bad input: no checkpoint; a checkpoint of another grid.
"$bin" tank "$deck" --set simulation.end_time=0.3 --output "$work/none" --restart 2>"$work/none.log"
status=$?
[ $status -eq 2 ] && grep -q "checkpoint.h5: no checkpoint" "$work/none.log" ||
  fail "restart without a checkpoint: exit $status, $(cat "$work/none.log")"
"$bin" tank "$deck" --set simulation.end_time=0.3 --set tank.cfd.cell_size=0.0625 \
  --output "$work/whole1" --restart 2>"$work/grid.log"
status=$?
[ $status -eq 2 ] && grep -q "checkpoint.h5: written with cells along x 32" "$work/grid.log" ||
  fail "restart on another grid: exit $status, $(cat "$work/grid.log")"
"$bin" tank "$deck" --set simulation.end_time=0.1 --output "$work/whole1" --restart \
  2>"$work/past.log"
status=$?
[ $status -eq 2 ] && grep -q "past this deck's simulation.end_time" "$work/past.log" ||
  fail "restart past the end time: exit $status, $(cat "$work/past.log")"
mkdir -p "$work/junk" && echo junk >"$work/junk/checkpoint.h5"
"$bin" tank "$deck" --set simulation.end_time=0.3 --output "$work/junk" --restart 2>"$work/junk.log"
status=$?
[ $status -eq 2 ] && grep -q "not a slosh6 tank checkpoint" "$work/junk.log" ||
  fail "restart from a file that is no checkpoint: exit $status, $(cat "$work/junk.log")"
# Another tank on the same grid (box walls between grid planes: 20 x 12 x 20 cells for
# both widths): the checkpoint's fields belong to the other tank.
"$bin" tank "$deck" --set simulation.end_time=0.02 --set tank.cfd.cell_size=0.0625 \
  --set "tank.size=[0.98, 0.5, 1.0]" --output "$work/tank" 2>/dev/null || fail "0.98 m box"
"$bin" tank "$deck" --set simulation.end_time=0.05 --set tank.cfd.cell_size=0.0625 \
  --set "tank.size=[0.97, 0.5, 1.0]" --output "$work/tank" --restart 2>"$work/tank.log"
status=$?
[ $status -eq 2 ] && grep -q "written for another tank (tank_size_x: 0.98 -> 0.97)" \
  "$work/tank.log" || fail "restart on another tank: exit $status, $(cat "$work/tank.log")"
echo "bad restarts refused with exit 2"

# Other physics than the checkpointed run's: a warning naming the parameter, then the run.
"$bin" tank "$deck" --set simulation.end_time=0.6 --set tank.liquid.density=900 \
  --output "$work/whole1" --restart 2>"$work/changed.log" || fail "restart with a changed deck"
grep -q "warning: .*liquid_density: 1000 -> 900" "$work/changed.log" ||
  fail "no warning for the changed density: $(cat "$work/changed.log")"
"$bin" tank "$deck" --set simulation.end_time=0.6 --set motion.type=harmonic \
  --set "motion.axis=[1, 0, 0]" --set motion.amplitude=0.1 --set motion.frequency=1 \
  --output "$work/whole1" --restart 2>"$work/motion.log" || fail "restart with another motion"
grep -q "warning: .*motion_type: constant -> harmonic" "$work/motion.log" ||
  fail "no warning for the changed motion: $(cat "$work/motion.log")"
echo "changed physics named in a warning"
