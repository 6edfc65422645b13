#!/bin/bash
# The runs of verification/FE.md "Loss of stability of the discrete problem": the default FE scene
# with [output] eigenvalues = 6 and the changes of each run, one rank each, into
# OUT (default out/eigen). Usage: verification/fe/eigen_runs.sh [OUT] [RUN...]
# (RUN: none_h1 weak_h1 none_h05 weak_h05 none_W10H40_h1 none_W20H40_h1 none_h2 none_W20H40_h2 none_W40H80_h2 none_W80H160_h2
#  eigenmode_h1 none_h1_fine weak_h1_arc; default all). The analysis onset of the same reading:
#  sed -e 's/^nu0 = 0.25 .*/nu0 = 0.4/' -e 's/^spin = "continuum".*/spin = "none"/' scenes/default.toml > an.toml
#  build/release/shearband run an.toml --out OUT/analysis --no-plots   (summary.json "onset")
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
out=${1:-out/eigen}
shift || true
exe=${SHEARBAND_FE:-$here/build/release/runtime/fe/shearband-fe}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_mpi_yield_when_idle=1
mkdir -p "$out"
declare -A changes=(
  [none_h1]='imperfection="none" strain_max=0.2'
  [weak_h1]=''
  [none_h05]='imperfection="none" strain_max=0.2 h=0.5'
  [weak_h05]='h=0.5'
  [none_W10H40_h1]='imperfection="none" strain_max=0.2 H=40.0 weak_y=20.0'
  [none_W20H40_h1]='imperfection="none" strain_max=0.2 W=20.0 H=40.0 weak_y=20.0'
  [none_W40H80_h2]='imperfection="none" strain_max=0.15 W=40.0 H=80.0 weak_y=40.0 h=2.0 vtu_every=0'
  [none_W20H40_h2]='imperfection="none" strain_max=0.2 W=20.0 H=40.0 weak_y=20.0 h=2.0'
  [none_h2]='imperfection="none" strain_max=0.2 h=2.0'
  [none_W80H160_h2]='imperfection="none" strain_max=0.11 W=80.0 H=160.0 weak_y=80.0 h=2.0 vtu_every=0'
  [eigenmode_h1]='imperfection="eigenmode"'
  [none_h1_fine]='imperfection="none" strain_max=0.16 strain_step=0.001'
  [weak_h1_arc]='control="auto" stop_after_band=false void_ratio_limit="extrapolate" arc_steps_max=40'
)
runs=("$@")
[ ${#runs[@]} -eq 0 ] && runs=(none_h1 weak_h1 none_h05 weak_h05 none_W10H40_h1 none_W20H40_h1 none_h2 none_W20H40_h2 none_W40H80_h2 none_W80H160_h2 eigenmode_h1 none_h1_fine weak_h1_arc)
for n in "${runs[@]}"; do
  [ -n "${changes[$n]+x}" ] || { echo "eigen_runs.sh: unknown run '$n' (allowed: ${!changes[*]})" >&2; exit 2; }
  scene="$out/$n.toml"
  sed -e 's|^# eigenvalues = 0 |eigenvalues = 6 |' "$here/scenes/fe_default.toml" > "$scene"
  for kv in ${changes[$n]}; do
    sed -i "s|^${kv%%=*} = [^#]*|${kv%%=*} = ${kv#*=} |" "$scene"
  done
  mpirun -np 1 "$exe" "$scene" --out "$out/$n" > "$out/$n.log" 2>&1
done
