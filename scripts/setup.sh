#!/usr/bin/env bash
# Installs the Debian packages this project needs, only those that are missing,
# and says what it installs. Safe to run repeatedly.
#   ./scripts/setup.sh                 the base profile: what `shearband run` and its tests need
#   ./scripts/setup.sh --profile fe    base + deal.II (libdeal.ii-dev, ~2 min): shearband-fe, its tests
#   ./scripts/setup.sh --profile dem   base + YADE (yade, ~1 min): the DEM validation (verification/dem)
#   ./scripts/setup.sh --profile fenicsx base + DOLFINx 0.5 (python3-dolfinx, ~30 s): examples/fenicsx, its tests
#   ./scripts/setup.sh --profile test  everything the whole test suite runs (= fe + dem + fenicsx)
#   ./scripts/setup.sh --profile all   every optional dependency (fe + dem + fenicsx)
set -euo pipefail
profile=base
while [ $# -gt 0 ]; do
  case "$1" in
    --profile) profile="${2:-}"; shift 2 || { echo "setup: --profile needs a value" >&2; exit 2; } ;;
    --profile=*) profile="${1#--profile=}"; shift ;;
    -h|--help) sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "setup: unknown argument '$1' (allowed: --profile base|fe|dem|fenicsx|test|all)" >&2; exit 2 ;;
  esac
done
# clang and libclang-rt-dev (libFuzzer, the sanitizer runtimes of clang): the fuzz preset only.
# pybind11-dev, python3-dev, python3-numpy: the Python module (python/); python3-pytest: its tests.
pkgs=(g++ cmake pkg-config libginac-dev libcln-dev libeigen3-dev libboost-dev
      libmpfr-dev catch2 libtomlplusplus-dev libcli11-dev python3-matplotlib
      clang libclang-rt-dev pybind11-dev python3-dev python3-numpy python3-pytest)
# Optional profiles. fe: deal.II 9.4 with MPI, p4est, PETSc (MUMPS) and Trilinos (runtime/fe).
fe_pkgs=(libdeal.ii-dev)
# dem: YADE 2023.02a (discrete elements, run as `yade -n -x`; its python is /usr/bin/python3).
dem_pkgs=(yade)
# fenicsx: DOLFINx 0.5.2 with MPI and PETSc (MUMPS) for /usr/bin/python3 (examples/fenicsx).
fenicsx_pkgs=(python3-dolfinx)
case "$profile" in
  base) ;;
  fe) pkgs+=("${fe_pkgs[@]}") ;;
  dem) pkgs+=("${dem_pkgs[@]}") ;;
  fenicsx) pkgs+=("${fenicsx_pkgs[@]}") ;;
  test|all) pkgs+=("${fe_pkgs[@]}" "${dem_pkgs[@]}" "${fenicsx_pkgs[@]}") ;;
  *) echo "setup: unknown profile '$profile' (allowed: base, fe, dem, fenicsx, test, all)" >&2; exit 2 ;;
esac
missing=()
for p in "${pkgs[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#pkgs[@]} required Debian packages of profile $profile are installed"
  exit 0
fi
echo "setup: installing missing Debian packages: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "setup: installed ${missing[*]}"
