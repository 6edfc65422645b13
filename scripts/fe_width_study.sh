#!/usr/bin/env bash
# The FE width study (issue 23 items 1 and 3; verification/FE.md, "Band or specimen mode: the
# width study"): runs the configurations not yet recorded, in priority order, then regenerates the
# FE.md section from the committed records.
#
# Usage: scripts/fe_width_study.sh [--stop-at HH:MM] [--ranks N] [--only NAME,...] [--work DIR]
#        scripts/fe_width_study.sh --list          the configurations and which are recorded
#        scripts/fe_width_study.sh --report-only   the section and pictures from the records
#        scripts/fe_width_study.sh --check         exit 1 if FE.md's section is not what the records give
#
# Resumable: a run whose summary.json exists (in WORK, default out/fe_width, or committed under
# verification/fe/width/<name>/) is not run again; kill it any time and start it again. The runs
# are sequential, 1 MPI rank by default (a W = 40 run at h = 0.5 is ~1.6e5 unknowns: tens of
# minutes on one core). Needs build/release's shearband-fe and mpirun.
# Environment: GT_REPORT_PYTHON (default /usr/bin/python3, which has numpy and matplotlib).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
py="${GT_REPORT_PYTHON:-/usr/bin/python3}"
mod=verification.reports.fe_width_study
case "${1:-}" in
  -h|--help) sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
  --list) shift; exec "$py" -m "$mod" run --list "$@" ;;
  --report-only) shift; exec "$py" -m "$mod" report "$@" ;;
  --check) shift; exec "$py" -m "$mod" report --check "$@" ;;
esac
"$py" -m "$mod" run "$@"
"$py" -m "$mod" report
