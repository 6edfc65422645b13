#!/usr/bin/env bash
# Reproduce the figures of Gardiner & Tordesillas (2004), Section 4, and write the comparison
# with the paper's statements (MODEL.md section 8) to verification/REPRODUCTION.md.
#
# Usage: scripts/reproduce.sh [--readings] [OUTDIR]   (default OUTDIR: out/reproduction)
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
#      generated "## Readings" section from those runs.
#
# OUTDIR is not committed (out/ is ignored by git); this command regenerates it, the report and its
# figures (the figures need matplotlib: scripts/setup.sh installs it).
# Environment: SHEARBAND (the binary, default build/release/shearband), GT_REPORT_PYTHON (the
# interpreter of the report package verification/reports, default /usr/bin/python3; standard
# library only). The package runs from the repository root (this script changes there).
# Exit status: 0 all scenes ran and the report was written; 1 missing binary or interpreter;
# 3 some scene failed (the report is still written and says which).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

readings=0
if [ "${1:-}" = "--readings" ]; then
  readings=1
  shift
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
echo "reproduce: $py -m verification.reports.reproduction ${report_args[*]}"
"$py" -m verification.reports.reproduction "${report_args[@]}"

if [ "${#failed[@]}" -ne 0 ]; then
  echo "reproduce: scenes that failed: ${failed[*]} (see $report)" >&2
  exit 3
fi
echo "reproduce: done; outputs in $outdir, report in $report"
