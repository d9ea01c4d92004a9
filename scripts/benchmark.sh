#!/usr/bin/env bash
# The README "Does it work?" table: the synthetic naturalistic benchmark (`fraccol benchmark`,
# four conflict families in SUMO) for three responder populations, each scored with the
# default model by `fraccol verify`:
#   nieon      the scoring model's own NIEON responders (population = model)
#   slow_hrt   NIEON with every human reaction time 30 % slower (a mismatched model)
#   sumo:eidm  SUMO's Extended IDM drivers with drawn reaction times and errors (independent)
# each on the unselected stream (the first N candidates) and on a selection on outcome with a
# collision share of SHARE (default 0.2, the paper's SHRP2 selection: 17 collisions in 82
# scenes), plus, for nieon and slow_hrt, the stream with the no-reaction logs of the same
# scenes (--responder-log unreacted: logs that do not hold the reaction the scorer models).
# Prints a markdown table:
# GT collisions by level, Σfc by level and in total with percentile-bootstrap 95 % intervals
# over the scenes, Σfc − GT (paired), and the no-reaction model's collisions.
# Usage: scripts/benchmark.sh [OUT_DIR]   (default out/benchmark)
# Environment: N (scenes per benchmark, 300), SHARE (0.2), SEED (1), FRACCOL_BIN (a built
# fraccol; default: build it with scripts/build.sh).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
out=${1:-$root/out/benchmark}
n=${N:-300}
share=${SHARE:-0.2}
seed=${SEED:-1}
bin=${FRACCOL_BIN:-}
if [[ -z $bin ]]; then
  "$root/scripts/build.sh" fraccol >/dev/null
  bin="$root/build/sumo_bridge/fraccol"
fi
mkdir -p "$out"

# name, population, extra benchmark arguments...
bench() {
  local name=$1 population=$2; shift 2
  "$bin" benchmark --out "$out/$name" --scenes "$n" --seed "$seed" --population "$population" \
    "$@" >/dev/null
  "$bin" verify --scenes "$out/$name/scenes.csv" --meta "$out/$name/meta.csv" \
    --out "$out/$name/verify" >/dev/null
}
nieon="$root/scenarios/populations/nieon.yaml"
slow="$root/scenarios/populations/slow_hrt.yaml"
bench nieon-stream "$nieon"
bench nieon-selected "$nieon" --collision-share "$share"
bench nieon-unreacted "$nieon" --responder-log unreacted
bench slow_hrt-stream "$slow"
bench slow_hrt-selected "$slow" --collision-share "$share"
bench slow_hrt-unreacted "$slow" --responder-log unreacted
bench eidm-stream sumo:eidm
bench eidm-selected sumo:eidm --collision-share "$share"

/usr/bin/python3 - "$out" "$share" <<'PY'
import json, os, sys
import numpy as np
import pandas as pd

out, share = sys.argv[1], sys.argv[2]
rows = [("nieon", "nieon-stream", "stream"),
        ("nieon", "nieon-selected", f"selected {share}"),
        ("nieon, no-reaction logs", "nieon-unreacted", "stream"),
        ("slow_hrt", "slow_hrt-stream", "stream"),
        ("slow_hrt", "slow_hrt-selected", f"selected {share}"),
        ("slow_hrt, no-reaction logs", "slow_hrt-unreacted", "stream"),
        ("sumo:eidm", "eidm-stream", "stream"),
        ("sumo:eidm", "eidm-selected", f"selected {share}")]
levels = ["L0", "L1", "L2"]
rng = np.random.default_rng(1)
resamples = 2000

def interval(values, draws):
    sums = values[draws].sum(axis=1)
    return values.sum(), np.quantile(sums, 0.025), np.quantile(sums, 0.975)

def cell(v):
    return f"{v[0]:.1f} [{v[1]:.1f}, {v[2]:.1f}]"

print("| population | scenes | candidates | GT L0/L1/L2 (total) | Σfc L0 | Σfc L1 | Σfc L2 "
      "| Σfc total | Σfc − GT | NRM L0/L1/L2 (total) |")
print("|---|---|---|---|---|---|---|---|---|---|")
for label, name, mix in rows:
    c = pd.read_csv(os.path.join(out, name, "verify", "checks.csv"))
    b = json.load(open(os.path.join(out, name, "benchmark.json")))
    n = len(c)
    draws = rng.integers(0, n, size=(resamples, n))
    gt = {l: int((c.gt_severity == l).sum()) for l in levels}
    nrm = {l: int((c.nrm_severity == l).sum()) for l in levels}
    fc = {l: interval(c["p_" + l].to_numpy(), draws) for l in levels}
    total = interval(c[["p_L0", "p_L1", "p_L2"]].sum(axis=1).to_numpy(), draws)
    gt_c = (c.gt_severity != "none").astype(float).to_numpy()
    diff = interval(c[["p_L0", "p_L1", "p_L2"]].sum(axis=1).to_numpy() - gt_c, draws)
    cand = b["candidates"]
    print(f"| {label} | {n} ({mix}) | {cand['scenes']} ({cand['collisions']} colliding) "
          f"| {gt['L0']}/{gt['L1']}/{gt['L2']} ({sum(gt.values())}) "
          f"| {cell(fc['L0'])} | {cell(fc['L1'])} | {cell(fc['L2'])} | {cell(total)} "
          f"| {diff[0]:+.1f} [{diff[1]:+.1f}, {diff[2]:+.1f}] "
          f"| {nrm['L0']}/{nrm['L1']}/{nrm['L2']} ({sum(nrm.values())}) |")
PY
