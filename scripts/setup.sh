#!/usr/bin/env bash
# Installs the Debian packages this project needs, only those that are missing,
# and says what it installs. Safe to run repeatedly.
set -euo pipefail
# clang and libclang-rt-dev (libFuzzer, the sanitizer runtimes of clang): the fuzz preset only.
# pybind11-dev, python3-dev, python3-numpy: the Python module (python/); python3-pytest: its tests.
pkgs=(g++ cmake pkg-config libginac-dev libcln-dev libeigen3-dev libboost-dev
      libmpfr-dev catch2 libtomlplusplus-dev libcli11-dev python3-matplotlib
      clang libclang-rt-dev pybind11-dev python3-dev python3-numpy python3-pytest)
missing=()
for p in "${pkgs[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#pkgs[@]} required Debian packages are installed"
  exit 0
fi
echo "setup: installing missing Debian packages: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "setup: installed ${missing[*]}"
