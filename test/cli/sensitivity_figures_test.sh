#!/usr/bin/env bash
# scripts/report/sensitivity.py draws the tornado and the sweeps of a real `fraccol
# sensitivity` result (the example scenes, five --vary and a prior): both PNGs are written
# and read back as images of a sensible size; a result without --vary is refused.
# Usage: sensitivity_figures_test.sh FRACCOL SOURCE_DIR
set -euo pipefail
fraccol=$1 src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
examples=$src/scenarios/examples
cat >"$work/prior.yaml" <<'YAML'
draws: 20
parameters:
  hrt_scale: {lognormal: [0.0, 0.1]}
YAML
"$fraccol" sensitivity --scenes "$examples/scenes.csv" --meta "$examples/meta.csv" \
  --vary hrt_scale=0.8:1.2:5 --vary decel_scale=0.8:1.2:3 --vary inattentive_share=0:0.4:3 \
  --vary l0_threshold=15:25:3 --vary restitution=0:0.3:4 --prior "$work/prior.yaml" \
  --out "$work/s" >/dev/null
/usr/bin/python3 "$src/scripts/report/sensitivity.py" "$work/s"
/usr/bin/python3 - "$work/s" <<'PY'
import sys
import matplotlib.image as image
for name, min_w, min_h in (("sensitivity_tornado.png", 500, 300), ("sensitivity_sweeps.png", 800, 500)):
    h, w = image.imread(f"{sys.argv[1]}/{name}").shape[:2]
    assert w >= min_w and h >= min_h, f"{name}: {w}x{h}"
    print(f"ok: {name} {w}x{h}")
PY
"$fraccol" sensitivity --scenes "$examples/scenes.csv" --prior "$work/prior.yaml" --out "$work/p" >/dev/null
if /usr/bin/python3 "$src/scripts/report/sensitivity.py" "$work/p" 2>"$work/err"; then
  echo "FAIL: a result without --vary was drawn"; exit 1
fi
grep -q "no --vary" "$work/err" || { echo "FAIL: no reason given"; cat "$work/err"; exit 1; }
echo "ok: a result without --vary is refused"
echo "1 passed, 0 failed"
