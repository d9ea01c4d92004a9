#!/usr/bin/env bash
# Detection cost on the dense grid as a share of the bare step, each ratio from one run
# (README "Speed", issue 11): CPU time of the stepping thread in detection (trajectory store,
# road context, detector) over its CPU time in SUMO's step and reading every agent, both from
# the same run's timing.json, so that other processes on the machine inflate neither. A
# --no-detect run alternates with each full run for the bare step of its own (its CPU per
# step against the full run's, to show that detection leaves SUMO's step unchanged).
# Usage: scripts/speed_detect.sh [ROUNDS] [END]   (defaults 5 rounds, 200 s simulated)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
rounds=${1:-5}
end=${2:-200}
bin=${FRACCOL:-$root/build/sumo_bridge/fraccol}
scenario="$root/scenarios/dense.yaml"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for ((r = 0; r < rounds; ++r)); do
  "$bin" run "$scenario" --end "$end" --out "$work/detect$r" >/dev/null
  "$bin" run "$scenario" --end "$end" --no-detect --out "$work/bare$r" >/dev/null
done
python3 - "$work" "$rounds" <<'PY'
import json, os, statistics, sys
w, rounds = sys.argv[1], int(sys.argv[2])
load = lambda d: json.load(open(os.path.join(w, d, "timing.json")))
share, bare_share, rows = [], [], []
for r in range(rounds):
    d, b = load(f"detect{r}"), load(f"bare{r}")
    share.append(100 * d["detect_cpu_ms_per_step"] / d["step_cpu_ms_per_step"])
    bare_share.append(100 * d["detect_cpu_ms_per_step"] / b["step_cpu_ms_per_step"])
    print(f"round {r}: step CPU {d['step_cpu_ms_per_step']:.3f} ms (bare run {b['step_cpu_ms_per_step']:.3f}), "
          f"detection CPU {d['detect_cpu_ms_per_step']:.4f} ms (wall {d['detect_ms_per_step']:.4f}) "
          f"= {share[-1]:.2f} % of the same run's step, {bare_share[-1]:.2f} % of the bare run's")
print(f"median of {rounds}: detection = {statistics.median(share):.2f} % of the same run's step "
      f"(CPU time), {statistics.median(bare_share):.2f} % of the bare run's")
PY
