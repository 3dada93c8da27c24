#!/usr/bin/env bash
# deps.sh -- install the Debian packages wetadhesion needs, skipping those
# already present (idempotent, non-interactive).  Used by `make deps`.
set -euo pipefail
PKGS=(
  gcc make git pkg-config
  gmsh libgmsh-dev getdp
  libhdf5-dev hdf5-tools libinih-dev libjansson-dev check
  libpetsc-real-dev libopenblas-dev liblapack-dev libfftw3-dev
  python3-meshio python3-h5py python3-matplotlib python3-numpy python3-scipy
  slurmctld slurmd slurm-client munge
)
missing=()
for p in "${PKGS[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "deps: all ${#PKGS[@]} packages present"
  exit 0
fi
echo "deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null; then SUDO=sudo; else
    echo "deps: not root and no sudo: install ${missing[*]} by hand" >&2; exit 1
  fi
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
