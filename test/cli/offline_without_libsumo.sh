#!/usr/bin/env bash
# The offline commands do not load libsumo: each of `fraccol score`, `impact`, `verify`,
# `compare`, `merge`, `export`, `report` and `sensitivity` runs on real inputs under LD_DEBUG=libs (the
# dynamic loader names every library it loads, on stderr), and no line may name libsumo.
# The control: `fraccol run` (handed to fraccol-sumo) must name it, so the check can fail.
# Usage: offline_without_libsumo.sh FRACCOL SOURCE_DIR LIBSUMO_FILE_NAME
set -euo pipefail
fraccol=$1 src=$2 libsumo=$3
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
examples=$src/scenarios/examples
failed=0

loads_libsumo() {  # $1: name; the rest: the fraccol command line
  local name=$1
  shift
  local rc=0
  LD_DEBUG=libs "$fraccol" "$@" >"$work/$name.out" 2>"$work/$name.err" || rc=$?
  if ((rc != 0)); then
    echo "FAIL: fraccol $name exited with $rc:"
    grep -v '^ *[0-9]*:' "$work/$name.err" | tail -5
    failed=1
    return 2
  fi
  grep -q "$libsumo" "$work/$name.err"
}

# The control and the inputs of compare, merge, export and report: one short SUMO run.
if loads_libsumo run run "$src/scenarios/lead_brake.yaml" --out "$work/run"; then
  echo "ok: fraccol run loads $libsumo (the control)"
else
  echo "FAIL: fraccol run did not load $libsumo: the check cannot see it"
  failed=1
fi

# verify needs a label for every scene: the examples' empty ones read as "none".
awk -F, -v OFS=, 'NR > 1 && $6 == "" { $6 = "none" } 1' "$examples/meta.csv" >"$work/labelled.csv"

cat >"$work/impact.json" <<'JSON'
{"bodies": [
  {"mass": 1500, "yaw_inertia": 2500, "velocity": [10, 0], "yaw_rate": 0, "r": [2.25, 0]},
  {"mass": 1500, "yaw_inertia": 2500, "velocity": [0, 0], "yaw_rate": 0, "r": [-0.9, 1.0]}],
 "normal": [1, 0], "restitution": 0.0, "mu": 0.0}
JSON

offline=(
  "score score --scenes $examples/scenes.csv --meta $examples/meta.csv --out $work/results.csv"
  "impact impact --json $work/impact.json"
  "verify verify --scenes $examples/scenes.csv --meta $work/labelled.csv --out $work/verify"
  "compare compare $work/run $work/run"
  "merge merge $work/run --out $work/merged"
  "export export $work/run --scenes $work/scenes.csv --meta $work/meta.csv"
  "report report $work/run"
  "sensitivity sensitivity $work/run --vary hrt_scale=0.9:1.1:3 --out $work/sensitivity"
)
for line in "${offline[@]}"; do
  read -r -a args <<<"$line"
  if loads_libsumo "${args[@]}"; then
    echo "FAIL: fraccol ${args[0]} loads $libsumo:"
    grep "$libsumo" "$work/${args[0]}.err" | head -3
    failed=1
  elif [[ $? == 1 ]]; then
    echo "ok: fraccol ${args[0]} runs without $libsumo"
  fi
done
exit $failed
