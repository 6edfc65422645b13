#!/usr/bin/env bash
# The DEM validation (issue 13): YADE periodic biaxial runs and the model side by side at matched
# parameters; writes verification/DEM.md and its PNGs in verification/dem/.
#
# Usage: scripts/dem.sh [--report-only] [--walled] [OUTDIR]      (default OUTDIR: out/dem)
#   1. runs verification/dem/periodic_biaxial.py under `nice -n 10 yade -n -x` for each case
#      below into OUTDIR/<case> (run.json, series.csv, sliding_bins.csv, interactions.csv);
#      --report-only skips this and uses the runs already in OUTDIR (or, when OUTDIR has none,
#      the committed ones in verification/dem/runs);
#      --walled also runs the walled specimen (verification/dem/walled_biaxial.py, case walled;
#      experimental: at 1500 discs its preparation did not settle, see verification/DEM.md);
#      the report includes it whenever verification/dem/runs/walled exists;
#   2. copies each run's run.json, series.csv, sliding_bins.csv to verification/dem/runs/<case>
#      (small; interactions.csv stays in OUTDIR) and runs /usr/bin/python3 scripts/dem_report.py,
#      which runs the model (`shearband path`, `shearband eval`) and writes the report.
# Environment: SHEARBAND (default build/release/shearband), YADE (default yade),
# GT_REPORT_PYTHON (default /usr/bin/python3, needs matplotlib).
# Cost: about 2000 discs per case; see the wall times recorded in verification/DEM.md.
# Exit status: 0 written; 1 a missing program; 2 a run or the report failed.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
report_only=0
walled=0
while [ $# -gt 0 ]; do
  case "$1" in
    --report-only) report_only=1; shift ;;
    --walled) walled=1; shift ;;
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
for c in "${cases[@]}"; do
  name="${c%%:*}"; args="${c#*:}"
  if [ "$report_only" = 0 ]; then
    echo "dem: case $name: yade periodic_biaxial.py $args"
    # shellcheck disable=SC2086
    if ! nice -n 10 "$yade" -n -x verification/dem/periodic_biaxial.py --out "$outdir/$name" $args \
         > "$outdir.$name.log" 2>&1; then
      tail -n 20 "$outdir.$name.log" >&2; echo "dem: case $name failed" >&2; exit 2
    fi
  fi
  src="$outdir/$name"
  if [ ! -f "$src/run.json" ]; then src="verification/dem/runs/$name"; fi
  if [ ! -f "$src/run.json" ]; then echo "dem: no run for case $name in $outdir or verification/dem/runs" >&2; exit 2; fi
  if [ "$src" != "verification/dem/runs/$name" ]; then
    mkdir -p "verification/dem/runs/$name"
    cp "$src/run.json" "$src/series.csv" "$src/sliding_bins.csv" "verification/dem/runs/$name/"
  fi
  runs+=("verification/dem/runs/$name")
done
# the walled specimen: 1500 discs to 15 % axial strain (smaller than a clean band needs; 3000 did
# not finish its preparation in 8 minutes on the loaded development machine)
if [ "$report_only" = 0 ] && [ "$walled" = 1 ]; then
  echo "dem: case walled: yade walled_biaxial.py --n 1500 --seed 3 --strain 0.15"
  if ! nice -n 10 "$yade" -n -x verification/dem/walled_biaxial.py --out "$outdir/walled" --n 1500 --seed 3 \
       --strain 0.15 --snapshots 6 --outputs 60 > "$outdir.walled.log" 2>&1; then
    tail -n 20 "$outdir.walled.log" >&2; echo "dem: case walled failed" >&2; exit 2
  fi
fi
if [ -f "$outdir/walled/run.json" ]; then   # particle snapshots gzipped (about 0.2 MB each)
  mkdir -p verification/dem/runs/walled
  cp "$outdir/walled/run.json" "$outdir/walled/series.csv" verification/dem/runs/walled/
  for f in "$outdir"/walled/particles_*.csv; do gzip -9 -n -c "$f" > "verification/dem/runs/walled/$(basename "$f").gz"; done
fi
if [ -f verification/dem/runs/walled/run.json ]; then runs+=("verification/dem/runs/walled"); fi
"$py" scripts/dem_report.py "$bin" verification/DEM.md verification/dem "${runs[@]}" || exit 2
