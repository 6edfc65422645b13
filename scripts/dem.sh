#!/usr/bin/env bash
# The DEM validation (issue 13): YADE periodic biaxial runs and the model side by side at matched
# parameters; writes verification/DEM.md and its PNGs in verification/dem/.
#
# Usage: scripts/dem.sh [--report-only] [--walled | --walled-only] [OUTDIR]   (default OUTDIR: out/dem)
#   1. runs verification/dem/periodic_biaxial.py under `nice -n 10 yade -n -x` for each case (side by side)
#      below into OUTDIR/<case> (run.json, series.csv, sliding_bins.csv, interactions.csv);
#      --report-only skips this and uses the runs already in OUTDIR (or, when OUTDIR has none,
#      the committed ones in verification/dem/runs);
#      --walled also runs the walled specimen (verification/dem/walled_biaxial.py, case walled,
#      WALLED_N discs, default 12000), measures its band (verification/reports/dem_band.py) and runs the FE at
#      its geometry (shearband-fe, SHEARBAND_FE); the report includes it whenever
#      verification/dem/runs/walled exists (the band measures and the FE results are kept there);
#      --walled-only: the walled case only, the periodic cases from OUTDIR or the committed runs;
#   2. copies each run's run.json, series.csv, sliding_bins.csv to verification/dem/runs/<case>
#      (small; interactions.csv stays in OUTDIR) and runs /usr/bin/python3 -m verification.reports.dem_report,
#      which runs the model (`shearband path`, `shearband eval`) and writes the report.
# Environment: SHEARBAND (default build/release/shearband), YADE (default yade),
# GT_REPORT_PYTHON (default /usr/bin/python3, needs matplotlib).
# Cost: the periodic cases 2000 discs each, the walled one 12000 discs; the wall times are in verification/DEM.md.
# Exit status: 0 written; 1 a missing program; 2 a run or the report failed.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
report_only=0
walled=0
periodic=1
while [ $# -gt 0 ]; do
  case "$1" in
    --report-only) report_only=1; shift ;;
    --walled) walled=1; shift ;;
    --walled-only) walled=1; periodic=0; shift ;;
    *) break ;;
  esac
done
outdir="${1:-out/dem}"
bin="${SHEARBAND:-build/release/shearband}"
yade="${YADE:-yade}"
py="${GT_REPORT_PYTHON:-/usr/bin/python3}"
if [ ! -x "$bin" ]; then
  echo "dem: $bin is not built (cmake --preset release && cmake --build --preset release)" >&2; exit 1
fi
if [ "$report_only" = 0 ] && ! command -v "$yade" > /dev/null; then
  echo "dem: yade not found (./scripts/setup.sh --profile dem)" >&2; exit 1
fi
# case name and its arguments: the paper's stiffnesses and mu = 0.5 (MODEL.md §2), R = 5 mm ±15 %;
# the confinement p0 (default of the script) is the model's isotropic stress at nu0 = 0.25 with
# (3.2) as printed; the preparation friction sets the density.
cases=("dense:--n 2000 --seed 1 --mu_prep 0.1"
       "loose:--n 2000 --seed 2 --mu_prep 0.5")
mkdir -p "$outdir"
runs=()
# the periodic cases run side by side, one core each (issue 13: both in <= 20 minutes on 2 cores)
pids=()
if [ "$report_only" = 0 ] && [ "$periodic" = 1 ]; then
  for c in "${cases[@]}"; do
    name="${c%%:*}"; args="${c#*:}"
    echo "dem: case $name: yade periodic_biaxial.py $args"
    # shellcheck disable=SC2086
    nice -n 10 "$yade" -n -x verification/dem/periodic_biaxial.py --out "$outdir/$name" $args \
      > "$outdir.$name.log" 2>&1 &
    pids+=("$!")
  done
  t0=$(date +%s)
  k=0
  for c in "${cases[@]}"; do
    name="${c%%:*}"
    if ! wait "${pids[$k]}"; then
      tail -n 20 "$outdir.$name.log" >&2; echo "dem: case $name failed" >&2; exit 2
    fi
    k=$((k + 1))
  done
  echo "dem: the periodic cases took $(( $(date +%s) - t0 )) s side by side"
fi
for c in "${cases[@]}"; do
  name="${c%%:*}"
  src="$outdir/$name"
  if [ ! -f "$src/run.json" ]; then src="verification/dem/runs/$name"; fi
  if [ ! -f "$src/run.json" ]; then echo "dem: no run for case $name in $outdir or verification/dem/runs" >&2; exit 2; fi
  if [ "$src" != "verification/dem/runs/$name" ]; then
    mkdir -p "verification/dem/runs/$name"
    cp "$src/run.json" "$src/series.csv" "$src/sliding_bins.csv" "verification/dem/runs/$name/"
  fi
  runs+=("verification/dem/runs/$name")
done
# the walled specimen (the band): WALLED_N discs (default 12000) to 15 % axial strain, then the band
# measure (verification/reports/dem_band.py) on its snapshots and the FE at the same geometry and matched
# parameters (shearband-fe, 2 ranks); the raw snapshots stay in OUTDIR, the measures go to
# verification/dem/runs/walled (small).
if [ "$report_only" = 0 ] && [ "$walled" = 1 ]; then
  wn="${WALLED_N:-12000}"
  echo "dem: case walled: yade walled_biaxial.py --n $wn --seed 3 --strain 0.15"
  if ! nice -n 10 "$yade" -n -x verification/dem/walled_biaxial.py --out "$outdir/walled" --n "$wn" --seed 3 \
       --strain 0.15 > "$outdir.walled.log" 2>&1; then
    tail -n 20 "$outdir.walled.log" >&2; echo "dem: case walled failed" >&2; exit 2
  fi
fi
if [ "$walled" = 1 ] && [ -f "$outdir/walled/run.json" ]; then
  w=verification/dem/runs/walled
  mkdir -p "$w/fe"
  cp "$outdir/walled/run.json" "$outdir/walled/series.csv" "$w/"
  "$py" -m verification.reports.dem_band "$outdir/walled" "$w" || exit 2
  fe="${SHEARBAND_FE:-$(dirname "$bin")/runtime/fe/shearband-fe}"
  if [ ! -x "$fe" ]; then echo "dem: $fe is not built (the FE comparison needs it)" >&2; exit 1; fi
  "$py" -m verification.reports.dem_walled_report fe-scene "$w" > "$outdir/walled_fe.toml" || exit 2
  echo "dem: FE at the walled specimen's geometry: mpirun -np 2 $fe $outdir/walled_fe.toml"
  if ! OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun -np 2 "$fe" "$outdir/walled_fe.toml" \
       --out "$outdir/walled_fe" --no-plots > "$outdir.walled_fe.log" 2>&1; then
    tail -n 20 "$outdir.walled_fe.log" >&2; echo "dem: the FE run failed" >&2; exit 2
  fi
  cp "$outdir/walled_fe/summary.json" "$outdir/walled_fe/load_displacement.csv" "$outdir/walled_fe.toml" "$w/fe/"
  "$py" -m verification.reports.dem_walled_report fe-band "$outdir/walled_fe" "$w/fe/fe_band.json" || exit 2
fi
if [ -f verification/dem/runs/walled/run.json ]; then runs+=("verification/dem/runs/walled"); fi
"$py" -m verification.reports.dem_report "$bin" verification/DEM.md verification/dem "${runs[@]}" || exit 2
