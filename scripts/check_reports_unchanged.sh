#!/usr/bin/env bash
# Regenerates every report of verification/ with the generators of BASE and with those of the
# working tree, from the same inputs, and diffs them: a change to the report code that should not
# change a report is shown not to.
#
# Usage: scripts/check_reports_unchanged.sh [--skip LIST] [BASE]   (default BASE: main)
#   LIST: comma-separated reports not to check (reproduction, readings, dem, layer, performance).
#
# Both trees are exported into a temporary directory (BASE by git archive, the working tree's
# tracked and untracked-not-ignored files as they are on disk) and each runs its own generators
# (the package verification/reports when the tree has it, else the old scripts/*.py):
#   REPRODUCTION.md  fig2 ... fig9 run once with build/release/shearband (about 30 s), the same
#                    outputs copied into both trees, each tree's report on them;
#   readings         each tree's readings runner (about 50 s each on 2 cores); readings.json compared
#                    without its wall times, then REPRODUCTION.md --readings from one shared matrix;
#   DEM.md           scripts/dem.sh --report-only in each tree (the committed runs; the model runs);
#                    the PNGs of verification/dem compared byte for byte; the walled FE scene (fe-scene);
#   LAYER.md         BASE's layer report runs `shearband layer` once (minutes), the working tree's
#                    reuses those runs (LAYER_REPORT_REUSE=1); the copied PNGs compared;
#   PERFORMANCE.md   the generated part from the committed raw data (no benchmark is run); its PNGs.
# Lines that may differ and are left out of the diffs: DEM.md's "YYYY-MM-DD HH:MM UTC; load
# average ..." line and PERFORMANCE.md's "- date: ...; commit ..." line (both say when the report
# was made). The generator paths the reports name are mapped from the old layout to the new one
# (scripts/X.py -> verification/reports/X.py, scripts/reproduction_report.py ->
# verification/reports/reproduction, scripts/plot.py -> runtime/plot/plot.py) before the diff.
# Environment: SHEARBAND (default build/release/shearband), GT_REPORT_PYTHON (default /usr/bin/python3).
# Exit status: 0 every report identical; 1 some differ (the diffs are printed); 2 bad usage or
# a missing program.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
skip=","
if [ "${1:-}" = "--skip" ]; then
  [ $# -ge 2 ] || { echo "check_reports_unchanged: --skip needs a list" >&2; exit 2; }
  skip=",$2,"; shift 2
fi
base="${1:-main}"
bin="$(realpath "${SHEARBAND:-build/release/shearband}")"
py="${GT_REPORT_PYTHON:-/usr/bin/python3}"
[ -x "$bin" ] || { echo "check_reports_unchanged: $bin is not built" >&2; exit 2; }
git rev-parse --verify -q "$base^{commit}" > /dev/null || { echo "check_reports_unchanged: no commit '$base'" >&2; exit 2; }

tmp="$(mktemp -d /tmp/check_reports.XXXXXX)"
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/before" "$tmp/after"
git archive "$base" | tar -x -C "$tmp/before"
git ls-files -z --cached --others --exclude-standard |
  while IFS= read -r -d '' f; do [ -e "$f" ] && printf '%s\0' "$f"; done |
  tar --null -T - -c | tar -x -C "$tmp/after"

# gen TREE NAME ARGS...: run report generator NAME of TREE (package module or old script) in TREE
gen() {
  local tree="$1" name="$2"; shift 2
  if [ -f "$tree/verification/reports/common.py" ]; then
    local mod="$name"
    [ "$name" = reproduction_report ] && mod=reproduction
    (cd "$tree" && "$py" -m "verification.reports.$mod" "$@")
  else
    (cd "$tree" && "$py" "scripts/$name.py" "$@")
  fi
}
# the old layout's generator paths, named as in the new one
map_paths() {
  sed -e 's#scripts/reproduction_report\.py#verification/reports/reproduction#g' \
      -e 's#scripts/\(readings\|layer_report\|dem_band\|dem_report\|dem_walled_report\|performance_report\)\.py#verification/reports/\1.py#g' \
      -e 's#(it runs `verification/reports/readings\.py #(it runs `python3 -m verification.reports.readings #' \
      -e 's#scripts/plot\.py#runtime/plot/plot.py#g' -e 's#scripts/plot_fe\.py#runtime/plot/plot_fe.py#g' "$1"
}
status=0
# same NAME FILE_BEFORE FILE_AFTER [GREP_EXCLUDE]: report whether two reports agree
same() {
  local name="$1" a="$2" b="$3" ex="${4:-^\$^}"
  if diff <(map_paths "$a" | grep -v -- "$ex") <(grep -v -- "$ex" "$b") > "$tmp/diff" 2>&1; then
    echo "check_reports_unchanged: $name identical ($(wc -l < "$b") lines)"
  else
    echo "check_reports_unchanged: $name DIFFERS:"; cat "$tmp/diff"; status=1
  fi
}
same_files() {  # same_files NAME DIR_BEFORE DIR_AFTER GLOB: byte-identical files (PNGs)
  local name="$1" n=0 f
  for f in "$2"/$4; do
    [ -e "$f" ] || continue
    n=$((n + 1))
    if ! cmp -s "$f" "$3/$(basename "$f")"; then echo "check_reports_unchanged: $name: $(basename "$f") DIFFERS"; status=1; fi
  done
  echo "check_reports_unchanged: $name: $n files compared"
}
wanted() { [[ "$skip" != *",$1,"* ]]; }

if wanted reproduction || wanted readings; then
  echo "check_reports_unchanged: running fig2 ... fig9" >&2
  t0=$(date +%s)
  for n in 2 3 4 5 6 7 8 9; do
    "$bin" run "$root/scenes/fig$n.toml" --out "$tmp/figs/fig$n" > "$tmp/fig$n.log" 2>&1 ||
      echo "check_reports_unchanged: fig$n exited $? (the report says so; both sides see the same)" >&2
  done
  echo "check_reports_unchanged: the figure scenes took $(( $(date +%s) - t0 )) s" >&2
  for t in before after; do mkdir -p "$tmp/$t/out"; cp -r "$tmp/figs" "$tmp/$t/out/reproduction"; done
fi
if wanted reproduction; then
  for t in before after; do gen "$tmp/$t" reproduction_report out/reproduction verification/REPRODUCTION.md > /dev/null; done
  same REPRODUCTION.md "$tmp/before/verification/REPRODUCTION.md" "$tmp/after/verification/REPRODUCTION.md"
fi
if wanted readings; then
  for t in before after; do
    echo "check_reports_unchanged: readings ($t)" >&2
    gen "$tmp/$t" readings out/reproduction/readings "$bin" 2> "$tmp/readings_$t.log"
  done
  # the matrix without its wall times (seconds), which no two runs share
  strip_seconds() { "$py" -c 'import json, sys
d = json.load(open(sys.argv[1]))
def strip(o):
    if isinstance(o, dict):
        return {k: strip(v) for k, v in o.items() if "second" not in k}
    if isinstance(o, list):
        return [strip(v) for v in o]
    return o
json.dump(strip(d), sys.stdout, indent=1, sort_keys=True)' "$1"; }
  strip_seconds "$tmp/before/out/reproduction/readings/readings.json" > "$tmp/readings_before.json"
  strip_seconds "$tmp/after/out/reproduction/readings/readings.json" > "$tmp/readings_after.json"
  same "readings.json (without seconds)" "$tmp/readings_before.json" "$tmp/readings_after.json"
  rm -rf "$tmp/before/out/reproduction/readings"
  cp -r "$tmp/after/out/reproduction/readings" "$tmp/before/out/reproduction/readings"
  for t in before after; do
    gen "$tmp/$t" reproduction_report out/reproduction verification/REPRODUCTION.md --readings out/reproduction/readings > /dev/null
  done
  same "REPRODUCTION.md --readings" "$tmp/before/verification/REPRODUCTION.md" "$tmp/after/verification/REPRODUCTION.md"
fi
if wanted dem; then
  for t in before after; do
    echo "check_reports_unchanged: DEM report ($t)" >&2
    (cd "$tmp/$t" && SHEARBAND="$bin" GT_REPORT_PYTHON="$py" scripts/dem.sh --report-only "$tmp/dem_$t" > "$tmp/dem_$t.log" 2>&1) ||
      { echo "check_reports_unchanged: dem.sh failed ($t):"; tail -n 20 "$tmp/dem_$t.log"; status=1; }
  done
  same DEM.md "$tmp/before/verification/DEM.md" "$tmp/after/verification/DEM.md" "UTC; load average at report time"
  same_files "DEM PNGs" "$tmp/before/verification/dem" "$tmp/after/verification/dem" "*.png"
  if [ -f verification/dem/runs/walled_free_rolling/run.json ]; then
    for t in before after; do
      gen "$tmp/$t" dem_walled_report fe-scene "$root/verification/dem/runs/walled_free_rolling" > "$tmp/walled_fe_$t.toml"
    done
    same "the walled FE scene (fe-scene)" "$tmp/walled_fe_before.toml" "$tmp/walled_fe_after.toml"
  fi
fi
if wanted layer; then
  echo "check_reports_unchanged: layer runs (BASE's report; minutes)" >&2
  gen "$tmp/before" layer_report "$bin" "$tmp/layer_before" verification/LAYER.md 2> "$tmp/layer_before.log" > /dev/null
  cp -r "$tmp/layer_before" "$tmp/layer_after"
  LAYER_REPORT_REUSE=1 gen "$tmp/after" layer_report "$bin" "$tmp/layer_after" verification/LAYER.md 2> "$tmp/layer_after.log" > /dev/null
  same LAYER.md "$tmp/before/verification/LAYER.md" "$tmp/after/verification/LAYER.md"
  same_files "LAYER PNGs" "$tmp/before/verification/layer" "$tmp/after/verification/layer" "*.png"
fi
if wanted performance; then
  for t in before after; do
    gen "$tmp/$t" performance_report --dir verification/performance --build "$root/build/release" --quick 0 \
      > "$tmp/performance_$t.md"
  done
  same "PERFORMANCE.md (generated part)" "$tmp/performance_before.md" "$tmp/performance_after.md" "^- date: "
  same_files "PERFORMANCE PNGs" "$tmp/before/verification/performance" "$tmp/after/verification/performance" "*.png"
fi
[ "$status" = 0 ] && echo "check_reports_unchanged: every report checked is unchanged against $base"
exit "$status"
