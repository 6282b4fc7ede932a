#!/usr/bin/env bash
# Shared set-up of jobs/demo.sh and tests/run.sh (source it; do not run it):
#   - installs the Debian packages slosh6 needs that are missing (the one package list);
#   - picks a Python that has h5py, numpy and matplotlib (a pyenv python3 on PATH may not);
#   - lets OpenMPI run as root (CI containers) and oversubscribe cores;
#   - configures and builds slosh6 (Release) in $SLOSH6_BUILD (default: build/).
# Afterwards: SLOSH6_ROOT, SLOSH6_BUILD, SLOSH6_BIN, SLOSH6_PYTHON are set.

SLOSH6_PACKAGES="cmake make g++ pkg-config petsc-dev libhdf5-openmpi-dev libeigen3-dev \
libopenmpi-dev openmpi-bin libgtest-dev libyaml-cpp-dev python3-h5py python3-numpy \
python3-matplotlib"

SLOSH6_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
SLOSH6_BUILD=${SLOSH6_BUILD:-$SLOSH6_ROOT/build}
SLOSH6_JOBS=${SLOSH6_JOBS:-$(nproc)}

slosh6_install_packages() {
  local missing=() p
  for p in $SLOSH6_PACKAGES; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "slosh6 set-up: installing ${missing[*]}" >&2
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -q
  # petsc-dev's postinst may print a harmless update-alternatives error.
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${missing[@]}"
}

slosh6_find_python() {
  local py
  for py in /usr/bin/python3 "$(command -v python3 || true)"; do
    if [ -x "$py" ] && "$py" -c "import h5py, numpy, matplotlib" 2>/dev/null; then
      SLOSH6_PYTHON=$py
      return 0
    fi
  done
  echo "slosh6 set-up: no python3 with h5py, numpy and matplotlib found" >&2
  return 1
}

slosh6_build() {
  mkdir -p "$SLOSH6_BUILD"
  cmake -S "$SLOSH6_ROOT" -B "$SLOSH6_BUILD" -DCMAKE_BUILD_TYPE=Release \
        -DSLOSH6_PYTHON="$SLOSH6_PYTHON" > "$SLOSH6_BUILD/configure.log" 2>&1 ||
    { cat "$SLOSH6_BUILD/configure.log" >&2; return 1; }
  cmake --build "$SLOSH6_BUILD" -j "$SLOSH6_JOBS"
  SLOSH6_BIN=$SLOSH6_BUILD/src/slosh6
}

export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_rmaps_base_oversubscribe=1
# OpenMPI's shared-memory transport (btl vader), unless the caller chose otherwise: every
# message by copy through shared memory, up to 32 KB in one fragment. Its defaults send
# messages above 4 KB by a single copy between the processes (CMA, process_vm_readv),
# which on a virtual machine costs about 10 us a message: a ghost exchange of one field
# on two ranks took 16.9 us at 32 x 16 x 32 cells (12 KB a side) and 41.5 us at
# 64 x 32 x 64 (48 KB), against 4.8 and 17.9 us with these settings (README, "Measured
# figures"). Ranks on other nodes are not concerned.
export OMPI_MCA_btl_vader_single_copy_mechanism=${OMPI_MCA_btl_vader_single_copy_mechanism:-none}
export OMPI_MCA_btl_vader_eager_limit=${OMPI_MCA_btl_vader_eager_limit:-32768}

slosh6_install_packages
slosh6_find_python
slosh6_build
