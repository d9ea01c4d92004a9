#!/usr/bin/env bash
# The README "Calibrating the responder model" out-of-sample table: for SUMO's own driver
# populations (sumo:eidm, sumo:krauss), the responder model is calibrated (`fraccol
# calibrate`) on the unselected benchmark stream of one seed (the fit sample) and both the
# literature model (the embedded default) and the calibrated one score the stream of another
# seed (the test sample, independent scenes and drivers) with `fraccol verify`.
# Prints a markdown table: GT collisions, Σfc and Σfc − GT with verify's percentile-bootstrap
# 95 % intervals, how often the most probable level is GT, the no-reaction model's total.
# Usage: scripts/calibration_benchmark.sh [OUT_DIR]   (default out/calibration_benchmark)
# Environment: N (scenes per sample, 1000), FIT_SEED (1), TEST_SEED (2), FRACCOL_BIN.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
out=${1:-$root/out/calibration_benchmark}
n=${N:-1000}
fit_seed=${FIT_SEED:-1}
test_seed=${TEST_SEED:-2}
bin=${FRACCOL_BIN:-}
if [[ -z $bin ]]; then
  "$root/scripts/build.sh" fraccol >/dev/null
  bin="$root/build/sumo_bridge/fraccol"
fi
mkdir -p "$out"

for pop in eidm krauss; do
  for seed in "$fit_seed" "$test_seed"; do
    "$bin" benchmark --out "$out/$pop-$seed" --scenes "$n" --seed "$seed" \
      --population "sumo:$pop" >/dev/null
  done
  "$bin" calibrate --scenes "$out/$pop-$fit_seed/scenes.csv" --meta "$out/$pop-$fit_seed/meta.csv" \
    --out "$out/$pop-$fit_seed/model.yaml" >/dev/null
  test=$out/$pop-$test_seed
  "$bin" verify --scenes "$test/scenes.csv" --meta "$test/meta.csv" --out "$test/verify-literature" >/dev/null
  "$bin" verify --scenes "$test/scenes.csv" --meta "$test/meta.csv" \
    --model "$out/$pop-$fit_seed/model.yaml" --out "$test/verify-calibrated" >/dev/null
done

/usr/bin/python3 - "$out" "$fit_seed" "$test_seed" <<'PY'
import json, os, sys
out, fit_seed, test_seed = sys.argv[1:]
print("| population | model | test scenes (seed) | GT collisions | Σfc total | Σfc − GT "
      "| most probable = GT | NRM total | usable reactions in the fit sample |")
print("|---|---|---|---|---|---|---|---|---|")
for pop in ["eidm", "krauss"]:
    cal = json.load(open(os.path.join(out, f"{pop}-{fit_seed}", "calibration.json")))
    onset = cal["counts"]["onset"]
    usable = (f"{onset.get('usable', 0)} of {cal['counts']['scenes']} "
              f"(braking at PoR {onset.get('braking_at_por', 0)}, poor fit "
              f"{onset.get('poor_fit', 0)}, not reacted {onset.get('not_reacted', 0)})")
    for model in ["literature", "calibrated"]:
        v = json.load(open(os.path.join(out, f"{pop}-{test_seed}", f"verify-{model}", "verify.json")))
        iv = v["bootstrap"]["intervals"]
        f, d, nrm = iv["fractional"], iv["fractional_minus_ground_truth"], iv["no_reaction"]
        mp = v["checks"]["most_probable_is_gt"]
        label = "default (NIEON literature)" if model == "literature" else f"calibrated on seed {fit_seed}"
        print(f"| sumo:{pop} | {label} | {v['scenes']} ({test_seed}) | {iv['ground_truth']['point']:.0f} "
              f"| {f['point']:.1f} [{f['lo']:.1f}, {f['hi']:.1f}] "
              f"| {d['point']:+.1f} [{d['lo']:+.1f}, {d['hi']:+.1f}] "
              f"| {mp['passed']} ({mp['share_passed']:.1%}) | {nrm['point']:.0f} "
              f"| {usable if model == 'calibrated' else ''} |")
PY
