#!/usr/bin/env bash
# The README "Calibrating the responder model" out-of-sample table: for SUMO's own driver
# populations (sumo:eidm, sumo:krauss), `fraccol benchmark --calibrate-on FIT_SEED` calibrates
# the responder model on the unselected stream of FIT_SEED (the fit sample) and scores the
# stream of TEST_SEED (the test sample, independent scenes and drivers) with both the
# literature model (the embedded default), the calibrated one and the calibrated timing with
# the literature's braking magnitude (`calibrate --keep jerk --keep decel`).
# Prints a markdown table from each benchmark.json's "out_of_sample": GT collisions, Σfc and
# Σfc − GT with verify's percentile-bootstrap 95 % intervals, how often the most probable
# level is GT, the no-reaction model's total, and the fit sample's usable reactions.
# Then why the calibrated model misses, measured: the calibrated model with its jerk, its
# steady deceleration or both replaced by the literature's passenger values (every `jerk:` /
# `decel:` line of the YAML; `fraccol verify` on the same test scenes), and the rank
# correlation (Spearman) of each measured HRT (rear ends: α) with the measured steady
# deceleration, per group, in the fit sample (the model draws them independently).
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
  "$bin" benchmark --out "$out/$pop" --scenes "$n" --seed "$test_seed" --calibrate-on "$fit_seed" \
    --population "sumo:$pop" >/dev/null
done

/usr/bin/python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
print("| population | model | test scenes (seed) | GT collisions | Σfc total | Σfc − GT "
      "| most probable = GT | NRM total | usable reactions in the fit sample |")
print("|---|---|---|---|---|---|---|---|---|")
for pop in ["eidm", "krauss"]:
    split = json.load(open(os.path.join(out, pop, "benchmark.json")))["out_of_sample"]
    fit, test = split["fit"], split["test"]
    onset = fit["counts"]["onset"]
    usable = (f"{onset.get('usable', 0)} of {fit['counts']['scenes']} "
              f"(braking at PoR {onset.get('braking_at_por', 0)}, poor fit "
              f"{onset.get('poor_fit', 0)}, not reacted {onset.get('not_reacted', 0)})")
    for row in split["rows"]:
        f, d, nrm, mp = row["fc"], row["fc_minus_gt"], row["nrm"], row["most_probable_is_gt"]
        calibrated = row["model"] != "literature"
        label = {"literature": "default (NIEON literature)",
                 "calibrated": f"calibrated on seed {fit['seed']}",
                 "calibrated_timing": f"timing calibrated on seed {fit['seed']}, literature braking"}[row["model"]]
        print(f"| sumo:{pop} | {label} | {row['scenes']} ({test['seed']}) | {row['gt_collisions']:.0f} "
              f"| {f['point']:.1f} [{f['lo']:.1f}, {f['hi']:.1f}] "
              f"| {d['point']:+.1f} [{d['lo']:+.1f}, {d['hi']:+.1f}] "
              f"| {mp['passed']} ({mp['share']:.1%}) | {nrm['point']:.0f} "
              f"| {usable if calibrated else ''} |")
PY

literature_jerk='{values: [6.0, 12.0, 23.0], probs: [0.25, 0.50, 0.25]}'
literature_decel='{normal: [6.7, 1.7], clip: [3.0, 9.5], bins: 20}'
echo
echo "| population | calibrated model with the literature's … | Σfc − GT | most probable = GT |"
echo "|---|---|---|---|"
for pop in eidm krauss; do
  for swap in decel jerk jerk,decel; do
    model=$out/$pop/swap-${swap/,/-}.yaml
    /usr/bin/python3 - "$out/$pop/fit/model.yaml" "$model" "$swap" "$literature_jerk" \
      "$literature_decel" <<'PY'
import re, sys
src, dst, swap, jerk, decel = sys.argv[1:]
literature = {"jerk": jerk, "decel": decel}
with open(src) as f, open(dst, "w") as out:
    for line in f:
        for key in swap.split(","):
            line = re.sub(r"^(\s*)" + key + r": \{.*\}$", lambda m: m.group(1) + key + ": " + literature[key], line)
        out.write(line)
PY
    "$bin" verify --scenes "$out/$pop/scenes.csv" --meta "$out/$pop/meta.csv" --model "$model" \
      --out "$out/$pop/verify-swap-${swap/,/-}" >/dev/null
    /usr/bin/python3 - "$out/$pop/verify-swap-${swap/,/-}/verify.json" "$pop" "$swap" <<'PY'
import json, sys
v = json.load(open(sys.argv[1]))
d, mp = v["bootstrap"]["intervals"]["fractional_minus_ground_truth"], v["checks"]["most_probable_is_gt"]
print(f"| sumo:{sys.argv[2]} | {sys.argv[3].replace(',', ' and ')} | {d['point']:+.1f} [{d['lo']:+.1f}, {d['hi']:+.1f}] "
      f"| {mp['passed']} ({mp['share_passed']:.1%}) |")
PY
  done
done

/usr/bin/python3 - "$out" <<'PY'
import json, os, sys
def ranks(x):  # average ranks of ties
    order = sorted(range(len(x)), key=lambda i: x[i])
    r = [0.0] * len(x)
    k = 0
    while k < len(order):
        end = k
        while end + 1 < len(order) and x[order[end + 1]] == x[order[k]]: end += 1
        for i in order[k:end + 1]: r[i] = (k + end) / 2
        k = end + 1
    return r
def spearman(a, b):
    ra, rb = ranks(a), ranks(b)
    ma, mb = sum(ra) / len(ra), sum(rb) / len(rb)
    cov = sum((x - ma) * (y - mb) for x, y in zip(ra, rb))
    return cov / (sum((x - ma) ** 2 for x in ra) * sum((y - mb) ** 2 for y in rb)) ** 0.5
out = sys.argv[1]
print()
print("| population | group | timing | usable (n) | Spearman ρ(timing, steady deceleration) | mean deceleration [m/s²] |")
print("|---|---|---|---|---|---|")
for pop in ["eidm", "krauss"]:
    conflicts = json.load(open(os.path.join(out, pop, "fit", "calibration.json")))["conflicts"]
    used = [c for c in conflicts if c["hrt"] is not None and c["decel"] is not None]
    for group in sorted({c["group"] for c in used}):
        sel = [c for c in used if c["group"] == group]
        timing = "alpha" if any(c["alpha"] is not None for c in sel) else "hrt"
        sel = [c for c in sel if timing == "hrt" or c["alpha"] is not None]
        if len(sel) < 10: continue
        t = [c[timing] for c in sel]
        d = [c["decel"] for c in sel]
        print(f"| sumo:{pop} | {group} | {'α' if timing == 'alpha' else 'HRT'} | {len(sel)} "
              f"| {spearman(t, d):+.2f} | {sum(d) / len(d):.2f} |")
PY
