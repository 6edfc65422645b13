#!/usr/bin/env bash
# Reproduce the figures of Gardiner & Tordesillas (2004), Section 4, and write the comparison
# with the paper's statements (MODEL.md section 8) to verification/REPRODUCTION.md.
#
# Usage: scripts/reproduce.sh [--readings] [--laws] [OUTDIR]   (default OUTDIR: out/reproduction)
#        scripts/reproduce.sh --laws-only [OUTDIR]
#
#   1. runs every figure scene scenes/fig2.toml ... scenes/fig9.toml with the built binary
#      build/release/shearband into OUTDIR/figN (summary.json, CSV, PNG);
#   2. runs /usr/bin/python3 -m verification.reports.reproduction OUTDIR verification/REPRODUCTION.md,
#      which computes the project's numbers from those files and a verdict per claim, and draws
#      the figures REPRODUCTION.md shows into verification/reproduction/ (committed PNGs: Figs. 2-9,
#      the literal reading beside the reading that agrees with the most claims when --readings ran,
#      the paper's stated values marked; with --readings also the verdict matrix);
#   3. with --readings, first runs /usr/bin/python3 -m verification.reports.readings OUTDIR/readings: the same
#      scenes under every reading of the paper (spin, mu, f_initial, void_ratio_limit, thickness
#      and the combinations its rule picks; no plots, 2 runs at a time), and the report gains a
#      generated "## Readings" section from those runs;
#   4. with --laws, first runs /usr/bin/python3 -m verification.reports.laws OUTDIR/laws: scenes/default.toml
#      and the figure scenes as shipped under every contact law of LAWS.md (paper; rolling_limit
#      eta_r = 0.05, 0.1, 0.3; hertz_mindlin with the E_p that gives k_n at the initial overlap, and
#      glass) into OUTDIR/laws/<variant>/<scene> (no plots, 2 runs at a time), and the layer
#      scenes/layer.toml in its continuum, cosserat and none readings under each law into
#      OUTDIR/laws/<variant>/layer_<reading> (with the rolling-limit fractions of its last profile,
#      from `shearband eval`), and the report's generated "## Other contact laws" section is written
#      from those runs (with the figures verification/reproduction/laws_band.png and
#      laws_layer.png). Without --laws the report keeps that section as
#      the committed REPRODUCTION.md has it. --laws-only runs step 4 alone and rewrites only that
#      section of verification/REPRODUCTION.md (the rest, its run times included, byte for byte).
#
# OUTDIR is not committed (out/ is ignored by git); this command regenerates it, the report and its
# figures (the figures need matplotlib: scripts/setup.sh installs it).
# Environment: SHEARBAND (the binary, default build/release/shearband), GT_REPORT_PYTHON (the
# interpreter of the report package verification/reports, default /usr/bin/python3; standard
# library only). The package runs from the repository root (this script changes there).
# Exit status: 0 all scenes ran and the report was written; 1 missing binary or interpreter, or
# --laws-only with another flag; 3 some scene failed (the report is still written and says which).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

readings=0
laws=0
laws_only=0
while [ "${1:-}" = "--readings" ] || [ "${1:-}" = "--laws" ] || [ "${1:-}" = "--laws-only" ]; do
  [ "$1" = "--readings" ] && readings=1
  [ "$1" = "--laws" ] && laws=1
  [ "$1" = "--laws-only" ] && laws_only=1
  shift
done
if [ "$laws_only" -eq 1 ] && { [ "$readings" -eq 1 ] || [ "$laws" -eq 1 ]; }; then
  echo "reproduce: --laws-only runs the laws alone; it takes neither --readings nor --laws" >&2
  exit 1
fi
outdir="${1:-out/reproduction}"
bin="${SHEARBAND:-build/release/shearband}"
py="${GT_REPORT_PYTHON:-/usr/bin/python3}"
report="verification/REPRODUCTION.md"

if [ ! -x "$bin" ]; then
  echo "reproduce: the binary $bin is not built." >&2
  echo "reproduce: build it first (README, Quick start):" >&2
  echo "    ./scripts/setup.sh && cmake --preset release && cmake --build --preset release" >&2
  exit 1
fi
if [ ! -x "$py" ]; then
  echo "reproduce: $py not found (the report script needs a Python 3 interpreter; set GT_REPORT_PYTHON)" >&2
  exit 1
fi

mkdir -p "$outdir"
if [ "$laws_only" -eq 1 ]; then
  echo "reproduce: $py -m verification.reports.laws $outdir/laws $bin"
  "$py" -m verification.reports.laws "$outdir/laws" "$bin"
  echo "reproduce: $py -m verification.reports.reproduction --laws-only $outdir/laws $report"
  "$py" -m verification.reports.reproduction --laws-only "$outdir/laws" "$report"
  echo "reproduce: done; outputs in $outdir/laws, the section 'Other contact laws' of $report"
  exit 0
fi
failed=()
for n in 2 3 4 5 6 7 8 9; do
  scene="scenes/fig$n.toml"
  echo "reproduce: $bin run $scene --out $outdir/fig$n"
  rc=0
  "$bin" run "$scene" --out "$outdir/fig$n" || rc=$?
  if [ "$rc" -ne 0 ]; then
    echo "reproduce: $scene failed with exit status $rc" >&2
    failed+=("fig$n")
  fi
done

report_args=("$outdir" "$report")
if [ "$readings" -eq 1 ]; then
  echo "reproduce: $py -m verification.reports.readings $outdir/readings $bin"
  "$py" -m verification.reports.readings "$outdir/readings" "$bin"
  report_args+=(--readings "$outdir/readings")
fi
if [ "$laws" -eq 1 ]; then
  echo "reproduce: $py -m verification.reports.laws $outdir/laws $bin"
  "$py" -m verification.reports.laws "$outdir/laws" "$bin"
  report_args+=(--laws "$outdir/laws")
fi
echo "reproduce: $py -m verification.reports.reproduction ${report_args[*]}"
"$py" -m verification.reports.reproduction "${report_args[@]}"

if [ "${#failed[@]}" -ne 0 ]; then
  echo "reproduce: scenes that failed: ${failed[*]} (see $report)" >&2
  exit 3
fi
echo "reproduce: done; outputs in $outdir, report in $report"
