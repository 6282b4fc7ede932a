#!/usr/bin/env bash
# Validation of the tank CFD solver at refined grids (not a test: it reports errors and
# observed orders; the CI-resolution checks are the ctest cases labelled validation).
#   jobs/validation/run.sh [OUTPUT_DIR]     (default: out/validation)
# Each case of input/tank runs at two or three cell sizes on 2 ranks; the errors against
# theory and the observed orders go to OUTPUT_DIR/results.md (postproc/tank_validation.py).
set -euo pipefail
source "$(dirname "$0")/../setup.sh"
out=${1:-$SLOSH6_ROOT/out/validation}
mkdir -p "$out"
: > "$out/results.md"
case_runs() {  # case deck cell-sizes...
  local case=$1 deck=$2
  shift 2
  local dirs=()
  for h in "$@"; do
    local dir="$out/$case/h$h"
    echo "== $case, h = $h" >&2
    mpiexec -n 2 --oversubscribe "$SLOSH6_BIN" tank "$SLOSH6_ROOT/input/tank/$deck" \
      --set "tank.cfd.cell_size=$h" --output "$dir" 2>&1 | tail -1 >&2
    dirs+=("$dir")
  done
  "$SLOSH6_PYTHON" "$SLOSH6_ROOT/postproc/tank_validation.py" "$case" "${dirs[@]}" \
    --markdown "$out/results.md"
}
case_runs hydrostatic_box hydrostatic_box.yaml 0.0625 0.03125
case_runs slosh_box slosh_box.yaml 0.0625 0.03125 0.015625
case_runs slosh_cylinder slosh_cylinder.yaml 0.0375 0.025 0.01875
case_runs static_drop static_drop.yaml 0.0015625 0.00078125
case_runs meniscus_cylinder meniscus_cylinder.yaml 0.00125 0.000625
case_runs spinup_cylinder spinup_cylinder.yaml 0.025 0.0125
echo "results: $out/results.md" >&2
