#!/usr/bin/env bash
# Regenerates verification/PERFORMANCE.md, its CSV files, logs and plots (verification/performance/):
#   scripts/performance.sh [--quick]
# Builds the release preset, then runs, one after the other on an otherwise idle machine:
#   bench_methods      every evaluation method on one seeded state set (speed against error)
#   bench_kernels      the closed form's own breakdown
#   study_hard_cases   every method along the hard-case families
#   study_solver       onset and inclination against the solver's settings
#   bench_material     the material-point API: cold against warm start, batch (path-like states)
#   bench_python.py    the Python module's batch against the C++ batch (when the module is built)
# and verification/reports/performance_report.py (tables, plots, machine, compiler flags). Everything of the
# old PERFORMANCE.md from the line '<!-- hand-written below (scripts/performance.sh keeps it) -->'
# on is kept after the generated part.
# --quick: a small state set (a smoke run; the report says so).
set -euo pipefail
cd "$(dirname "$0")/.."
quick=0
[ "${1:-}" = "--quick" ] && quick=1
out=verification/performance
mkdir -p "$out"
cmake --preset release >/dev/null
cmake --build --preset release --target bench_methods bench_kernels study_hard_cases study_solver bench_material shearband >/dev/null
# the Python module, when pybind11 is there (its absence only drops that table)
cmake --build --preset release --target gt_python >/dev/null 2>&1 || true
bin=build/release
python=/usr/bin/python3
[ -x "$python" ] || python=python3

if [ $quick = 1 ]; then methods_args=(--quick); kernels_states=200; else methods_args=(); kernels_states=2000; fi
echo "performance: bench_methods ${methods_args[*]:-}" >&2
taskset -c 0 "$bin/bench_methods" "${methods_args[@]}" --csv "$out/methods.csv" > "$out/bench_methods.txt"
echo "performance: bench_kernels $kernels_states" >&2
taskset -c 0 "$bin/bench_kernels" "$kernels_states" > "$out/bench_kernels.txt"
echo "performance: study_hard_cases" >&2
taskset -c 0 "$bin/study_hard_cases" --csv "$out/hard_cases.csv" > "$out/study_hard_cases.txt"
echo "performance: study_solver" >&2
taskset -c 0 "$bin/study_solver" --csv "$out/solver.csv" > "$out/study_solver.txt"
if [ $quick = 1 ]; then material_args=(32 20 3); else material_args=(256 100 15); fi
echo "performance: bench_material ${material_args[*]}" >&2
taskset -c 0 "$bin/bench_material" "${material_args[@]}" > "$out/bench_material.txt"
rm -f "$out/bench_python.txt"
if ls "$bin"/python/gtshearband*.so >/dev/null 2>&1; then
  echo "performance: bench_python.py" >&2
  if [ $quick = 1 ]; then py_args=(--n 10000 --rounds 3); else py_args=(); fi
  PYTHONPATH="$bin/python" taskset -c 0 "$python" bench/bench_python.py "${py_args[@]}" > "$out/bench_python.txt"
fi
echo "performance: report" >&2
# The hand-written part of PERFORMANCE.md (bench_fe's study and the dated session notes, measured
# by other programs) starts at the marker line and is kept: appended to the generated report.
marker='<!-- hand-written below (scripts/performance.sh keeps it) -->'
report=verification/PERFORMANCE.md
tmp="$(mktemp "$report.XXXXXX")"
trap 'rm -f "$tmp"' EXIT
"$python" -m verification.reports.performance_report --dir "$out" --build "$bin" --quick "$quick" > "$tmp"
if [ -f "$report" ] && grep -qxF "$marker" "$report"; then
  { echo; awk -v m="$marker" 'kept || $0 == m { kept = 1; print }' "$report"; } >> "$tmp"
fi
mv "$tmp" "$report"
trap - EXIT
echo "performance: wrote $report and $out/" >&2
