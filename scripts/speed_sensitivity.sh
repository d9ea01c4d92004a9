#!/usr/bin/env bash
# Sensitivity benchmark (README "Speed", issue 15): `fraccol sensitivity` on a corpus with
# 5 parameters × 5 values (hrt_scale and decel_scale re-run the kernel, restitution the
# severity stage, inattentive_share and l0_threshold reweight), and with a 200-model prior
# of weight-only parameters, each against scoring the corpus once (the same command with one
# reweighted threshold: reading the corpus and scoring every conflict under the model).
# Prints the median CPU time (user + system, one core) of REPETITIONS (default 3) runs,
# alternating in one invocation, and the ratios.
# Usage: scripts/speed_sensitivity.sh DIR [BUILD_DIR]   (DIR holds corpus.sqlite, e.g. a run
# of scenarios/sweeps/example.yaml; FRACCOL=path overrides the binary)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dir=${1:?usage: speed_sensitivity.sh DIR [BUILD_DIR]}
build=${2:-$root/build}
fraccol=${FRACCOL:-$build/sumo_bridge/fraccol}
reps=${REPETITIONS:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat >"$work/prior.yaml" <<'YAML'
draws: 200
seed: 1
parameters:
  l0_threshold: {uniform: [16, 24]}
  l1_threshold: {uniform: [4, 8]}
  inattentive_share: {uniform: [0.0, 0.3]}
YAML
seconds() {
  /usr/bin/time -f "%U %S" -o "$work/time" taskset -c 0 "$@" >/dev/null
  awk '{print $1 + $2}' "$work/time"
}
once=(--vary l0_threshold=19:21:2)
five=(--vary hrt_scale=0.8:1.2:5 --vary decel_scale=0.8:1.2:5 --vary restitution=0:0.2:5
      --vary inattentive_share=0:0.4:5 --vary l0_threshold=15:25:5)
declare -A times
for ((r = 0; r < reps; ++r)); do
  times[once]+="$(seconds "$fraccol" sensitivity "$dir" "${once[@]}" --out "$work/once") "
  times[five]+="$(seconds "$fraccol" sensitivity "$dir" "${five[@]}" --out "$work/five") "
  times[prior]+="$(seconds "$fraccol" sensitivity "$dir" "${once[@]}" --prior "$work/prior.yaml" --out "$work/prior") "
done
conflicts=$(python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['conflicts'])" "$work/once/sensitivity.json")
python3 - "$conflicts" "${times[once]}" "${times[five]}" "${times[prior]}" <<'PY'
import statistics, sys
n = int(sys.argv[1])
once, five, prior = (statistics.median(map(float, a.split())) for a in sys.argv[2:5])
print(f"{n} conflicts, median of {len(sys.argv[2].split())}, CPU time on one core:")
print(f"  scoring the corpus once (one reweighted threshold) {once:8.2f} s")
print(f"  5 parameters x 5 values                           {five:8.2f} s   {five / once:5.1f}x")
print(f"  200-model prior, thresholds and inattentive share {prior:8.2f} s   {prior / once:5.1f}x")
PY
