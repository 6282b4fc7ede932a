#!/usr/bin/env bash
# A slosh6 tank run whose flow can no longer be advanced stops with exit 3, naming the
# fluid step, the time and the cause, and keeps what it has: the history up to the step
# that failed, the fields at that time as the last snapshot, and the checkpoint before it.
# No deck diverges on purpose (the time step follows the stability limits), so the run is
# restarted with a pressure solve held to fewer iterations than its steps need
# (-pressure_ksp_max_it 4: the steps of this case take 4 or 5); on 2 ranks, so that both
# ranks stop together rather than one waiting for the other (the test has a time limit).
# usage: tank_divergence.sh SLOSH6_BINARY DECK PYTHON MPIEXEC
set -uo pipefail
bin=$1 deck=$2 python=$3 mpiexec=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
out="$work/run"
"$mpiexec" -n 2 --oversubscribe "$bin" tank "$deck" --set simulation.end_time=0.1 \
  --set simulation.field_interval=0.05 --output "$out" 2>/dev/null || fail "first run"
cp -r "$out" "$work/good"
PETSC_OPTIONS="-pressure_ksp_max_it 4" "$mpiexec" -n 2 --oversubscribe -x PETSC_OPTIONS \
  "$bin" tank "$deck" --set simulation.end_time=1.0 --set simulation.field_interval=0.05 \
  --output "$out" --restart 2>"$work/log"
status=$?
[ "$status" = 3 ] || { cat "$work/log"; fail "exit status $status, expected 3 (diverged)"; }
message=$(grep -m1 '^error: ' "$work/log") || fail "no error message"
echo "$message"
pattern='^error: diverged in fluid step ([0-9]+) \(from t = ([0-9.]+) s\): pressure solve did not converge \(DIVERGED_ITS after 4 iterations'
[[ $message =~ $pattern ]] || fail "the message does not name the step, the time and the cause"
step=${BASH_REMATCH[1]} time=${BASH_REMATCH[2]}
# The same restart without the cap, to the time the failed step began: its converged
# solves are the capped run's (a solve that converges within 4 iterations is the same
# either way), so its last fields are what the failed run's last snapshot must hold.
# (Fields every 0.01 s: the failed step's start, a multiple of 0.005, needs a snapshot.)
"$mpiexec" -n 2 --oversubscribe "$bin" tank "$deck" --set simulation.end_time="$time" \
  --set simulation.field_interval=0.01 --output "$work/good" --restart 2>/dev/null ||
  fail "the run to t = $time without the cap"
"$python" - "$out" "$step" "$time" "$work/good" <<'PY' || exit 1
import re, sys
import h5py
import numpy as np
out, step, time, good = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), sys.argv[4]
interval = 0.005  # the deck's simulation.output_interval
assert time > 0.1 + 1e-9, f"failed in step {step} at t = {time}: the restarted run's first " \
    "steps should pass with 4 iterations, or the test no longer tests a failure mid-run"
with h5py.File(f"{out}/tank.h5", "r") as f:
    t = f["tank/time"][:]
# The rows of the intervals completed: the last ends at or before the failed step's start,
# less than an interval before it.
assert t[-1] <= time + 1e-9 and time - t[-1] < interval - 1e-9, \
    f"history ends at {t[-1]}, the step began at {time}"
snapshots = [float(x) for x in re.findall(r'<Time Value="([0-9.e+-]+)"', open(f"{out}/fields.xdmf").read())]
assert abs(snapshots[-1] - time) < 1e-9, f"last snapshot at {snapshots[-1]}, expected {time}"
assert len(snapshots) == len(set(snapshots)), f"a snapshot listed twice: {snapshots}"
def last_fields(run):
    xdmf = open(f"{run}/fields.xdmf").read()
    name = re.findall(r'Format="HDF">([^:<]+):/c<', xdmf)[-1]
    with h5py.File(f"{run}/{name}", "r") as f:
        return {k: f[k][()] for k in ("c", "kappa", "p", "u_x", "u_y", "u_z")}
failed, reference = last_fields(out), last_fields(good)
# The failed step's advection is undone: its snapshot is the state at the step's start.
# The two runs' last output time agrees to the 10 digits the message prints, so their
# last steps' dt may differ in the last bits: bound 1e-9 (measured: bitwise equal; with
# the advection not undone c differs by 0.009, kappa with it).
for k, v in reference.items():
    scale = max(1.0, float(np.abs(v).max()))
    worst = float(np.abs(failed[k] - v).max())
    assert worst <= 1e-9 * scale, f"{k} of the last snapshot differs from the state at " \
        f"t = {time} by {worst} (scale {scale}): the failed step left its mark"
with h5py.File(f"{out}/checkpoint.h5", "r") as f:
    at = f.attrs["time"]
assert abs(at - 0.1) < 1e-12, f"the checkpoint moved to t = {at}: it must stay the last good state"
print(f"history to t = {t[-1]}, last of {len(snapshots)} snapshots at t = {snapshots[-1]}, "
      f"checkpoint at t = {at}")
PY
