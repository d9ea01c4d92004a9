#!/usr/bin/env bash
# Whole-command speed (README "Speed", issue 14): `fraccol score` on 200 generated scenes
# (100 rear-ends into a stopped car, 100 straight crossings; 10 s at 0.02 s; types, roles and
# PoR inferred) with a 1,000-point model whose colliding rollouts all differ, on one core.
# Prints, median of REPETITIONS (default 5) runs alternating in one invocation, CPU time: process start
# (`fraccol --help`), the one-point model, the 1,000-point model with the fast and with the
# reference kernel, per conflict after start and the fast/reference ratio end to end; then
# score_speed's per-stage split (parse, analysis, setup, kernel, severity) for both kernels.
# Usage: scripts/speed_score.sh [BUILD_DIR]   (FRACCOL=path overrides the binary)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
fraccol=${FRACCOL:-$build/sumo_bridge/fraccol}
reps=${REPETITIONS:-5}
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
python3 "$root/scripts/make_speed_scenes.py" "$work"
scenes=$work/scenes.csv
# CPU seconds (user + system) of one command on core 0: on a shared, loaded machine the
# wall time mostly measures the other users.
seconds() {
  /usr/bin/time -f "%U %S" -o "$work/time" taskset -c 0 "$@" >/dev/null
  awk '{print $1 + $2}' "$work/time"
}
declare -A times
for ((r = 0; r < reps; ++r)); do
  times[start]+="$(seconds "$fraccol" --help) "
  times[one]+="$(seconds "$fraccol" score --scenes "$scenes" --model "$work/model1.yaml" --out "$work/r1.csv") "
  times[fast]+="$(seconds "$fraccol" score --scenes "$scenes" --model "$work/model.yaml" --out "$work/rf.csv") "
  times[reference]+="$(seconds "$fraccol" score --scenes "$scenes" --model "$work/model.yaml" --kernel reference --out "$work/rr.csv") "
done
cmp -s "$work/rf.csv" "$work/rr.csv" || { echo "fast and reference results differ" >&2; exit 1; }
python3 - "${times[start]}" "${times[one]}" "${times[fast]}" "${times[reference]}" "$work/cmd.json" <<'PY'
import json, statistics, sys
start, one, fast, ref = (statistics.median(map(float, a.split())) for a in sys.argv[1:5])
n = 200
print(f"200 scenes, median of {len(sys.argv[1].split())}, one core:")
print(f"  fraccol --help (process start)   {start:7.3f} s")
for name, t in (("one-point model", one), ("1,000-point model, fast", fast),
                ("1,000-point model, reference", ref)):
    print(f"  {name:32s} {t:7.3f} s   {1e3 * (t - start) / n:7.3f} ms per conflict after start")
print(f"  fast/reference end to end: {ref / fast:.1f}x whole command, "
      f"{(ref - start) / (fast - start):.1f}x after start")
json.dump({"start": start, "fast": fast, "reference": ref}, open(sys.argv[5], "w"))
PY
if [ -x "$build/test/score_speed" ]; then
  FRACCOL_SPEED_SCENES=$scenes FRACCOL_SPEED_MODEL=$work/model.yaml taskset -c 0 \
    "$build/test/score_speed" --benchmark_repetitions="$reps" \
    --benchmark_report_aggregates_only=true --benchmark_format=json >"$work/stages.json"
  python3 - "$work/stages.json" "$work/cmd.json" <<'PY'
import json, sys
runs = [r for r in json.load(open(sys.argv[1]))["benchmarks"] if r.get("aggregate_name") == "median"]
cmd = json.load(open(sys.argv[2]))
print("per conflict, in-process (score_speed, median); rest = command after start − these"
      " (results rows, model, file I/O):")
for r in runs:
    stages = ("parse_us", "analysis_us", "setup_us", "kernel_us", "severity_us")
    total = sum(r[s] for s in stages)
    rest = 1e6 * (cmd[r["label"]] - cmd["start"]) / 200 - total
    print(f"  {r['label']:9s} " + "  ".join(f"{s[:-3]} {r[s]:7.1f}" for s in stages) +
          f"  rest {rest:7.1f}  (µs)")
PY
fi
