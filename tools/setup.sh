#!/usr/bin/env bash
# Installs every Debian 12 package that tensorloom's build and tests need.
# Non-interactive and idempotent: packages already present are skipped by apt.
# Works as root (no sudo needed) and as a user with sudo.
#
#   tools/setup.sh            build + test dependencies
#   tools/setup.sh --fixtures also the writers of tests/data/ (VTK, FreeFEM, dolfinx, meshio),
#                             needed only to regenerate its files
#   tools/setup.sh --fuzz     also clang and its libFuzzer runtime, for tools/fuzz.sh
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config clang-format python3
  libembree-dev libopenimageio-dev openimageio-tools libopenexr-dev openexr
  libcgal-dev libgmp-dev libmpfr-dev libeigen3-dev libtbb-dev zlib1g-dev libpng-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  nlohmann-json3-dev libcli11-dev libfmt-dev
  libcairo2-dev fonts-dejavu-core poppler-utils librsvg2-bin
  libhdf5-dev libnetcdf-dev libexodusii-dev libxxhash-dev
  chromium
  python3-dev python3-numpy pybind11-dev python3-pytest python3-meshio
)
for option in "$@"; do
  case "$option" in
    --fixtures) packages+=(python3-vtk9 freefem++ libfreefem++ python3-dolfinx
                           python3-netcdf4 python3-h5py) ;;
    --fuzz) packages+=(clang libclang-rt-14-dev) ;;
    *) echo "tools/setup.sh: unknown option $option (use --fixtures or --fuzz)" >&2; exit 2 ;;
  esac
done

if [[ $(id -u) -eq 0 ]]; then
  as_root=()
elif command -v sudo >/dev/null 2>&1; then
  as_root=(sudo)
else
  echo "tools/setup.sh: run as root or install sudo" >&2
  exit 1
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "tools/setup.sh: all ${#packages[@]} packages already installed"
  exit 0
fi

echo "tools/setup.sh: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -qq
"${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
