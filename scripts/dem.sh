#!/usr/bin/env bash
# The DEM validation (issue 13): YADE periodic biaxial runs and the model side by side at matched
# parameters; writes verification/DEM.md and its PNGs in verification/dem/.
#
# Usage: scripts/dem.sh [--report-only | --runs-only] [--walled | --walled-only] [--laws | --laws-only] [OUTDIR]
#        (default OUTDIR: out/dem)
#   1. runs verification/dem/periodic_biaxial.py (`yade -n -x`, default priority) for each case below
#      (dense and loose, seeds 1..3; two at a time, one core each) into OUTDIR/<case> (run.json,
#      series.csv, sliding_bins.csv, interactions.csv); a case with OUTDIR/<case>/run.json is kept (delete
#      OUTDIR to run it again); --runs-only stops after the runs and their copies;
#      --report-only skips this and uses the runs already in OUTDIR (or, when OUTDIR has none,
#      the committed ones in verification/dem/runs);
#      --walled also runs the walled specimen (verification/dem/walled_biaxial.py, cases walled_s<seed>,
#      WALLED_N discs, default 12000, seeds WALLED_SEEDS, default 1 2 3; resumed where interrupted),
#      measures its band (verification/reports/dem_band.py) and runs the FE at the first seed's geometry
#      (shearband-fe, SHEARBAND_FE); the report includes every verification/dem/runs/walled_s<seed>
#      (the band measures and the FE results are kept there); with --runs-only it stops after the runs;
#      --walled-only: the walled case only, the periodic cases from OUTDIR or the committed runs;
#      --laws also runs the periodic cases under the other contact laws of LAWS.md (issue 22):
#      <law>_dense_s<seed> and <law>_loose_s<seed> for rolling_limit (eta_r 0.1) and hertz_mindlin
#      (glass: E_p 7e10, nu_p 0.25), seeds LAWS_SEEDS (default 1), to 15 % axial strain, into
#      LAWS_OUTDIR/<case> (default out/dem_laws; a case with run.json is kept); --laws-only: those
#      only (the paper law's from OUTDIR or the committed runs); the report includes every
#      verification/dem/runs/{rolling_limit,hertz_mindlin}_* (section "Other contact laws");
#   2. copies each run's run.json, series.csv, sliding_bins.csv to verification/dem/runs/<case>
#      (small; interactions.csv stays in OUTDIR) and runs /usr/bin/python3 -m verification.reports.dem_report,
#      which runs the model (`shearband path`, `shearband eval`) and writes the report.
# Environment: SHEARBAND (default build/release/shearband), YADE (default yade),
# GT_REPORT_PYTHON (default /usr/bin/python3, needs matplotlib).
# Cost: the periodic cases 2000 discs each, the walled ones 12000 discs; the wall times are in verification/DEM.md.
# Exit status: 0 written; 1 a missing program; 2 a run or the report failed.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
report_only=0
runs_only=0
walled=0
periodic=1
laws=0
while [ $# -gt 0 ]; do
  case "$1" in
    --report-only) report_only=1; shift ;;
    --runs-only) runs_only=1; shift ;;
    --walled) walled=1; shift ;;
    --walled-only) walled=1; periodic=0; shift ;;
    --laws) laws=1; shift ;;
    --laws-only) laws=1; periodic=0; shift ;;
    *) break ;;
  esac
done
outdir="${1:-out/dem}"
bin="${SHEARBAND:-build/release/shearband}"
yade="${YADE:-yade}"
py="${GT_REPORT_PYTHON:-/usr/bin/python3}"
if [ "$runs_only" = 0 ] && [ ! -x "$bin" ]; then
  echo "dem: $bin is not built (cmake --preset release && cmake --build --preset release)" >&2; exit 1
fi
if [ "$report_only" = 0 ] && ! command -v "$yade" > /dev/null; then
  echo "dem: yade not found (./scripts/setup.sh --profile dem)" >&2; exit 1
fi
# case name and its arguments: the paper's stiffnesses and mu = 0.5 (MODEL.md §2), R = 5 mm ±15 %;
# the confinement p0 (default of the script) is the model's isotropic stress at nu0 = 0.25 with
# (3.2) as printed; the preparation friction sets the density; 30 % axial strain, so that the
# critical state can be looked for after the peak (with rolling resistance near gamma = 0.2, issue 20).
cases=()
for seed in 1 2 3; do
  cases+=("dense_s$seed:--n 2000 --seed $seed --mu_prep 0.1 --strain 0.3"
          "loose_s$seed:--n 2000 --seed $seed --mu_prep 0.5 --strain 0.3")
done
# the other contact laws (issue 22): the same discs and test, law arguments of dem_common.ContactLaw;
# 15 % axial strain, past the paper law's dense peak (eps22 = -0.11); the report cuts the paper law's runs there too
# (dense under both laws first: they run two at a time)
law_cases=()
for seed in ${LAWS_SEEDS:-1}; do
  for prep in "dense:--mu_prep 0.1" "loose:--mu_prep 0.5"; do
    for law in "rolling_limit:--law rolling_limit --eta_r 0.1" "hertz_mindlin:--law hertz_mindlin --E_p 7e10 --nu_p 0.25"; do
      law_cases+=("${law%%:*}_${prep%%:*}_s$seed:--n 2000 --seed $seed ${prep#*:} --strain 0.15 ${law#*:}")
    done
  done
done
lawdir="${LAWS_OUTDIR:-out/dem_laws}"
mkdir -p "$outdir"
runs=()
# periodic cases (name:arguments) into DIR, two at a time, one core each (the machine has 2): the
# next case starts as soon as one ends; a case with DIR/<case>/run.json is kept
run_periodic() {
  local dir="$1"; shift
  local t0 c name args active=0
  t0=$(date +%s)
  for c in "$@"; do
    name="${c%%:*}"; args="${c#*:}"
    if [ -f "$dir/$name/run.json" ]; then echo "dem: case $name: finished before, kept"; continue; fi
    if [ "$active" -ge 2 ]; then
      wait -n || { echo "dem: a periodic case failed (logs $dir.*.log)" >&2; exit 2; }
      active=$((active - 1))
    fi
    echo "dem: case $name: yade periodic_biaxial.py $args (load $(cut -d' ' -f1-3 /proc/loadavg))"
    # shellcheck disable=SC2086
    "$yade" -n -x verification/dem/periodic_biaxial.py --out "$dir/$name" $args > "$dir.$name.log" 2>&1 &
    active=$((active + 1))
  done
  while [ "$active" -gt 0 ]; do
    wait -n || { echo "dem: a periodic case failed (logs $dir.*.log)" >&2; exit 2; }
    active=$((active - 1))
  done
  echo "dem: the periodic cases in $dir took $(( $(date +%s) - t0 )) s, two at a time (load $(cut -d' ' -f1-3 /proc/loadavg))"
}
if [ "$report_only" = 0 ] && [ "$periodic" = 1 ]; then
  run_periodic "$outdir" "${cases[@]}"
fi
if [ "$report_only" = 0 ] && [ "$laws" = 1 ]; then
  mkdir -p "$lawdir"
  run_periodic "$lawdir" "${law_cases[@]}"
  for c in "${law_cases[@]}"; do
    name="${c%%:*}"
    mkdir -p "verification/dem/runs/$name"
    cp "$lawdir/$name/run.json" "$lawdir/$name/series.csv" "$lawdir/$name/sliding_bins.csv" "verification/dem/runs/$name/"
  done
fi
# the periodic runs into verification/dem/runs (not for --walled-only --runs-only: they may be running)
if [ "$periodic" = 1 ] || [ "$runs_only" = 0 ]; then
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
fi
if [ "$runs_only" = 1 ] && [ "$walled" = 0 ]; then exit 0; fi
# every committed run under another law (issue 22)
for w in verification/dem/runs/rolling_limit_* verification/dem/runs/hertz_mindlin_*; do
  if [ -f "$w/run.json" ]; then runs+=("$w"); fi
done
# the walled specimen (the band): WALLED_N discs (default 12000) to 15 % axial strain, seeds
# WALLED_SEEDS (default 1 2 3), at most two at a time under nice -n 5; each run saves its state at
# every snapshot, and a run found interrupted (OUTDIR/walled_s<seed>/checkpoint.json) is resumed,
# a finished one (run.json) kept. Then the band measure (verification/reports/dem_band.py) on each run's
# snapshots and the FE at the first seed's geometry and matched parameters (shearband-fe, 2 ranks);
# the raw snapshots stay in OUTDIR, the measures go to verification/dem/runs/walled_s<seed> (small).
wseeds="${WALLED_SEEDS:-1 2 3}"
if [ "$report_only" = 0 ] && [ "$walled" = 1 ]; then
  wn="${WALLED_N:-12000}"
  active=0
  for seed in $wseeds; do
    d="$outdir/walled_s$seed"
    if [ -f "$d/run.json" ]; then echo "dem: walled_s$seed: finished before, kept"; continue; fi
    if [ -f "$d/checkpoint.json" ]; then
      wargs=(--resume "$d")
    else
      wargs=(--out "$d" --n "$wn" --seed "$seed" --strain 0.15)
    fi
    if [ "$active" -ge 2 ]; then
      wait -n || { echo "dem: a walled run failed (logs $outdir.walled_s*.log)" >&2; exit 2; }
      active=$((active - 1))
    fi
    echo "dem: case walled_s$seed: yade walled_biaxial.py ${wargs[*]} (load $(cut -d' ' -f1-3 /proc/loadavg))"
    nice -n 5 "$yade" -n -x verification/dem/walled_biaxial.py "${wargs[@]}" >> "$outdir.walled_s$seed.log" 2>&1 &
    active=$((active + 1))
  done
  while [ "$active" -gt 0 ]; do
    wait -n || { echo "dem: a walled run failed (logs $outdir.walled_s*.log)" >&2; exit 2; }
    active=$((active - 1))
  done
  if [ "$runs_only" = 1 ]; then exit 0; fi
fi
fe_done=0
for seed in $wseeds; do
  if [ "$walled" != 1 ] || [ ! -f "$outdir/walled_s$seed/run.json" ]; then continue; fi
  w=verification/dem/runs/walled_s$seed
  mkdir -p "$w"
  cp "$outdir/walled_s$seed/run.json" "$outdir/walled_s$seed/series.csv" "$w/"
  "$py" -m verification.reports.dem_band "$outdir/walled_s$seed" "$w" || exit 2
  [ "$fe_done" = 0 ] || continue
  fe_done=1
  mkdir -p "$w/fe"
  fe="${SHEARBAND_FE:-$(dirname "$bin")/runtime/fe/shearband-fe}"
  if [ ! -x "$fe" ]; then echo "dem: $fe is not built (the FE comparison needs it)" >&2; exit 1; fi
  "$py" -m verification.reports.dem_walled_report fe-scene "$w" > "$outdir/walled_fe.toml" || exit 2
  echo "dem: FE at walled_s$seed's geometry: mpirun -np 2 $fe $outdir/walled_fe.toml"
  if ! OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_mpi_yield_when_idle=1 mpirun -np 2 "$fe" \
       "$outdir/walled_fe.toml" --out "$outdir/walled_fe" --no-plots > "$outdir.walled_fe.log" 2>&1; then
    tail -n 20 "$outdir.walled_fe.log" >&2; echo "dem: the FE run failed" >&2; exit 2
  fi
  cp "$outdir/walled_fe/summary.json" "$outdir/walled_fe/load_displacement.csv" "$outdir/walled_fe.toml" "$w/fe/"
  "$py" -m verification.reports.dem_walled_report fe-band "$outdir/walled_fe" "$w/fe/fe_band.json" || exit 2
done
for w in verification/dem/runs/walled_s*; do
  if [ -f "$w/run.json" ]; then runs+=("$w"); fi
done
# the runs of issue 13, before the moment law was applied (the discs rolled freely): the periodic
# ones enter the report as a labelled contrast column only (the report knows them by their missing
# rolling_check); the walled one stays in verification/dem/runs/walled_free_rolling, not reported
for c in dense loose; do
  if [ -f "verification/dem/runs/${c}_free_rolling/run.json" ]; then runs+=("verification/dem/runs/${c}_free_rolling"); fi
done
"$py" -m verification.reports.dem_report "$bin" verification/DEM.md verification/dem "${runs[@]}" || exit 2
