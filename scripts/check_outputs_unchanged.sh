#!/usr/bin/env bash
# Do two build trees write the same outputs? Runs the same commands with the binaries of each
# (shearband run: the default scene, figure scenes, a sweep; shearband layer, eval, path; the
# messages of bad inputs through the scene, --set, the C ABI and Python; shearband-fe on the
# default scene on 1 and 2 ranks, shortened: see GT_FE_STRAIN_MAX) and diffs the two output trees. For a change that must not change
# behaviour: build the base commit in a second tree, then
#
#     scripts/check_outputs_unchanged.sh BASE_BUILD NEW_BUILD [WORK_DIR]
#
# e.g. git worktree add --detach build/base-src main && (cd build/base-src && cmake --preset
# release && cmake --build --preset release), then
#     scripts/check_outputs_unchanged.sh build/base-src/build/release build/release
#
# What is not compared, and why: timing.json and every wall-clock number (the "in N s" of the
# progress lines, the time fields of the FE summary, its per-step seconds), which differ from one
# run to the next of the same binary. Everything else is compared byte for byte: CSVs, summary
# JSONs, scene.toml, PNGs, stdout, stderr and exit statuses. shearband-fe: on one rank every file
# (the VTUs' time stamp taken out); on two ranks what does not depend on the last digits of the
# solve, which vary from run to run (see below). Exit 0: no difference.
# GT_SKIP_FE=1 leaves the FE out (a tree built with -DGT_WITH_FE=OFF).
set -uo pipefail

die() { echo "check_outputs_unchanged: $*" >&2; exit 2; }
[[ $# -ge 2 && $# -le 3 ]] || die "usage: $0 BASE_BUILD NEW_BUILD [WORK_DIR]"
BASE=$(cd "$1" 2>/dev/null && pwd) || die "BASE_BUILD = '$1' is not a directory"
NEW=$(cd "$2" 2>/dev/null && pwd) || die "NEW_BUILD = '$2' is not a directory"
WORK=${3:-$(mktemp -d /tmp/outputs_unchanged.XXXXXX)}
SRC=$(cd "$(dirname "$0")/.." && pwd)
# The module's interpreter, as the plot runner picks it: $GT_PYTHON, else /usr/bin/python3 (the
# system's NumPy), else python3.
PY=${GT_PYTHON:-python3}
[[ -z ${GT_PYTHON:-} && -x /usr/bin/python3 ]] && PY=/usr/bin/python3
for b in "$BASE" "$NEW"; do
  [[ -x $b/shearband ]] || die "no shearband in $b (build it: cmake --build --preset release)"
done
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_mpi_yield_when_idle=1 \
       OMPI_MCA_rmaps_base_oversubscribe=1
rm -rf "$WORK/base" "$WORK/new"
mkdir -p "$WORK" || die "cannot create WORK_DIR = '$WORK'"

# The bad inputs: scenes (an unknown key, a value out of range, a wrong type), --set values.
BAD="$WORK/bad_scenes"
mkdir -p "$BAD"
printf '[model]\nmuu = 0.4\n' >"$BAD/unknown_key.toml"
printf '[model]\nnu0 = 0.9\n' >"$BAD/nu0_range.toml"
printf '[model]\nmu = "high"\n' >"$BAD/mu_type.toml"
printf '[analysis]\nscan_step_deg = 0\n' >"$BAD/scan_step.toml"
printf '[layer]\nH_diameters = -3\n' >"$BAD/layer_h.toml"
printf '[model]\nmu = -1\n' >"$BAD/fe_mu.toml"

# The FE's default scene (as the base prints it), to strain_max = $GT_FE_STRAIN_MAX (default
# 0.02: 4 load steps, minutes on a loaded machine; 0.30 is the scene's own end, the band forms
# at step 29).
if [[ ${GT_SKIP_FE:-0} != 1 ]]; then
  "$BASE/runtime/fe/shearband-fe" --print-default |
    sed -E "s/^strain_max = [0-9.e+-]+/strain_max = ${GT_FE_STRAIN_MAX:-0.02}/" >"$WORK/fe_scene.toml" ||
    die "cannot print the FE default scene with $BASE/runtime/fe/shearband-fe (GT_SKIP_FE=1 to leave the FE out)"
fi

# A C program on the C ABI: the messages of bad parameters, and one good evaluation.
CAPI_SRC="$WORK/capi_messages.c"
cat >"$CAPI_SRC" <<'EOF'
#include <stdio.h>
#include "gt/material.h"
static void create(const char* name, double v) {
  char err[512] = "";
  const char* names[1] = {name};
  double values[1] = {v};
  gt_model* m = gt_model_create(names, values, 1, err, sizeof err);
  printf("create %s = %.17g: %s\n", name, v, m ? "ok" : err);
  gt_model_destroy(m);
}
static void create_text(const char* name, const char* v) {
  char err[512] = "";
  const char* names[1] = {name};
  const char* values[1] = {v};
  gt_model* m = gt_model_create_text(names, values, 1, err, sizeof err);
  printf("create_text %s = '%s': %s\n", name, v, m ? "ok" : err);
  gt_model_destroy(m);
}
int main(void) {
  create("mu", -1.0);
  create("nu0", 0.9);
  create("muu", 0.4);
  create("chi", 1.0);
  create_text("mu", "abc");
  create_text("law", "nolaw");
  create_text("f_initial", "g_kn_R");
  create_text("k_n", "1e999");
  char err[512] = "";
  gt_model* m = gt_model_create(NULL, NULL, 0, err, sizeof err);
  const double q[6] = {-1e-3, 2e-4, 1e-4, 5e-4, 0.1, -0.05};
  double s[6], J[36];
  const int st = gt_model_evaluate(m, q, s, J);
  printf("evaluate: %d %s\n", st, gt_status_name(st));
  for (int i = 0; i < 6; ++i) printf("s%d = %.17g\n", i, s[i]);
  for (int i = 0; i < 36; ++i) printf("J%d = %.17g\n", i, J[i]);
  gt_model_destroy(m);
  return 0;
}
EOF
PY_SRC="$WORK/python_messages.py"
cat >"$PY_SRC" <<'EOF'
import numpy as np
import gtshearband
for kw in [{"mu": -1}, {"nu0": 0.9}, {"muu": 0.4}, {"mu": "abc"}, {"law": "nolaw"}, {"k_n": "1e999"},
           {"mu": True}, {"f_initial": "g_kn_R"}]:
    try:
        m = gtshearband.Model(**kw)
        print(kw, "ok", m)
    except Exception as e:
        print(kw, type(e).__name__, e)
m = gtshearband.Model()
q = np.array([-1e-3, 2e-4, 1e-4, 5e-4, 0.1, -0.05])
s, J = m.evaluate(q)
print("s", [repr(x) for x in s])
print("J", [repr(x) for x in J.ravel()])
print("regions", m.regions(q))
for bad in [np.array([np.nan, 0, 0, 0, 0, 0]), np.array([0.5, 0, 0, 0.5, 0, 0])]:
    try:
        print(m.regions(bad))
    except Exception as e:
        print(type(e).__name__, e)
EOF

# run NAME CMD...: stdout, stderr and the exit status of one command, to $OUT/NAME.*
run() {
  local name=$1
  shift
  "$@" >"$OUT/$name.stdout" 2>"$OUT/$name.stderr"
  echo $? >"$OUT/$name.status"
}

for side in base new; do
  B=$BASE
  [[ $side == new ]] && B=$NEW
  OUT="$WORK/$side"
  mkdir -p "$OUT"
  echo "check_outputs_unchanged: $side ($B)" >&2
  SB=$B/shearband
  run run_default "$SB" run --out "$OUT/run_default"
  for fig in fig2 fig3 fig5 fig7; do  # fig3: a [sweep] of three cases
    run "run_$fig" "$SB" run "$SRC/scenes/$fig.toml" --out "$OUT/run_$fig"
  done
  run run_check "$SB" run --check "$SRC/scenes/fig3.toml"
  run layer_default "$SB" layer --out "$OUT/layer_default"
  run eval_default "$SB" eval
  run eval_state "$SB" eval --strain -1e-3,2e-4,1e-4,5e-4 --curvature 0.1,-0.05 --set mu=0.4 --set chi=0.2
  run eval_quadrature "$SB" eval --method gauss-kronrod --strain -1e-3,0,0,5e-4
  run eval_multiprecision "$SB" eval --method multiprecision --strain -1e-3,0,0,5e-4 --no-tangent
  run path_default "$SB" path
  run path_cohesive "$SB" path --set law=cohesive --set f_c=50 --gamma-max 0.01 --steps 7
  for s in "$BAD"/*.toml; do
    n=$(basename "$s" .toml)
    cmd=run
    [[ $n == layer_* ]] && cmd=layer
    run "bad_scene_$n" "$SB" $cmd "$s" --out "$OUT/bad_scene_$n"
    [[ -e $OUT/bad_scene_$n ]] && echo "bad scene $n left a directory" >>"$OUT/bad_scene_$n.stderr"
  done
  run bad_set_range "$SB" eval --set nu0=0.9
  run bad_set_text "$SB" eval --set mu=abc
  run bad_set_name "$SB" path --set muu=0.4
  run bad_set_huge "$SB" eval --set k_n=1e999
  run bad_set_law "$SB" eval --set law=nolaw
  # The C ABI: the program built against each tree's library.
  LIB=$(find "$B" -name 'libgtshearband.so' -print -quit)
  if [[ -n $LIB ]]; then
    cc -std=c99 -I"$SRC/runtime/include" "$CAPI_SRC" -L"$(dirname "$LIB")" -lgtshearband \
       -Wl,-rpath,"$(dirname "$LIB")" -o "$WORK/capi_$side" || die "cannot build the C ABI program against $LIB"
    run capi_messages "$WORK/capi_$side"
    [[ $(cat "$OUT/capi_messages.status") == 0 ]] || die "the C ABI program failed against $LIB"
  else
    echo "no libgtshearband.so in $B" >"$OUT/capi_messages.missing"
  fi
  if [[ -d $B/python ]]; then
    run python_messages env PYTHONPATH="$B/python" "$PY" "$PY_SRC"
    [[ $(cat "$OUT/python_messages.status") == 0 ]] ||
      die "the Python messages script failed with $PY on $B/python: $(tail -1 "$OUT/python_messages.stderr")"
  else
    echo "no python module in $B" >"$OUT/python_messages.missing"
  fi
  FE=$B/runtime/fe/shearband-fe
  if [[ ${GT_SKIP_FE:-0} != 1 ]]; then
    [[ -x $FE ]] || die "no shearband-fe in $B (GT_SKIP_FE=1 to leave the FE out)"
    # One rank: compared byte for byte. Two ranks: the load curve and the fields differ in the
    # last digits from one run to the next of the same binary (measured: step 1's residual
    # 2.5108e-8 against 2.5106e-8, fields ~1e-15 relative), so only what does not depend on
    # them is compared (fe_2ranks.txt: the files, scene.toml, the summary's status, mesh, steps,
    # field steps, band formed).
    run fe_default "$FE" "$WORK/fe_scene.toml" --out "$OUT/fe_default" -q
    run fe_2ranks mpirun -np 2 "$FE" "$WORK/fe_scene.toml" --out "$OUT/fe_2ranks" -q
    run fe_bad_scene "$FE" "$BAD/fe_mu.toml" --out "$OUT/fe_bad_scene" -q
    python3 - "$OUT/fe_2ranks" >"$OUT/fe_2ranks.txt" <<'EOF' || die "cannot read the 2-rank FE outputs"
import json, os, sys
d = sys.argv[1]
print("files", sorted(os.listdir(d)))
with open(os.path.join(d, "scene.toml")) as f:
    print(f.read())
with open(os.path.join(d, "summary.json")) as f:
    s = json.load(f)
print("status", s["status"], "mesh", s["mesh"], "steps", s["steps"], "field_steps", s["field_steps"],
      "band formed", s["band"]["formed"])
EOF
    rm -rf "${OUT:?}/fe_2ranks"
    # deal.II stamps each VTU and PVTU with the wall-clock time it was written.
    find "$OUT/fe_default" \( -name '*.vtu' -o -name '*.pvtu' \) -exec sed -i -E 's/^(#This file was generated by the deal.II library) on .*/\1/' {} +
  fi
  # Wall clock out: timing.json, "in N s", "; N s;", "steps (N s)" in messages, the time fields of
# the FE summary.
  find "$OUT" -name timing.json -delete
  sed -i -E 's/ in [0-9.]+(e[-+]?[0-9]+)? s / in <t> s /g; s/; [0-9.]+(e[-+]?[0-9]+)? s;/; <t> s;/g;
             s/ steps \([0-9.]+ s\);/ steps (<t> s);/g' "$OUT"/*.stdout "$OUT"/*.stderr
  if [[ -f $OUT/fe_default/summary.json ]]; then
    python3 - "$OUT/fe_default/summary.json" <<'EOF' || die "cannot read the FE summary"
import json, sys
def strip(v):
    if isinstance(v, dict):
        return {k: ("<t>" if (k.startswith("t_") or k.endswith("_s") or "time" in k) else strip(x)) for k, x in v.items()}
    if isinstance(v, list):
        return [strip(x) for x in v]
    return v
p = sys.argv[1]
with open(p) as f:
    d = json.load(f)
with open(p, "w") as f:
    json.dump(strip(d), f, indent=1, sort_keys=False)
EOF
  fi
done

# Paths of the work directory differ between the two sides: compare with them replaced.
for side in base new; do
  grep -rl "$WORK/$side" "$WORK/$side" 2>/dev/null | while read -r f; do
    case $f in *.png|*.vtu|*.pvtu) continue ;; esac
    sed -i "s|$WORK/$side|<out>|g" "$f"
  done
done
if diff -r "$WORK/base" "$WORK/new" >"$WORK/diff.txt"; then
  n=$(find "$WORK/base" -type f | wc -l)
  echo "check_outputs_unchanged: identical: $n files ($WORK/base vs $WORK/new)"
  exit 0
fi
echo "check_outputs_unchanged: DIFFERENT ($(grep -c '^diff\|^Only\|^Binary' "$WORK/diff.txt") files); see $WORK/diff.txt" >&2
head -40 "$WORK/diff.txt" >&2
exit 1
