#!/usr/bin/env bash
# Whole-command speed (README "Speed", issue 14): `fraccol score` on 200 generated scenes
# (100 rear-ends into a stopped car, 100 straight crossings; 10 s at 0.02 s; types, roles and
# PoR inferred) with a 1,000-point model whose colliding rollouts all differ, on one core.
# Prints, median of REPETITIONS (default 5) runs alternating in one invocation, CPU time: process start
# (`fraccol --help`), the one-point model, the 1,000-point model with the fast and with the
# reference kernel, per conflict after start and the fast/reference ratio end to end; then
# score_speed's per-stage split (parse, analysis, setup, kernel, severity, output) for both
# kernels; then the fast command's wall time on every core (the default --threads) against
# one thread. BASELINE=path/to/an/older/fraccol times that binary too, alternating with this one
# in the same rounds, and checks that both write the same results.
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
# wall time mostly measures the other users. From getrusage of the finished child, to the
# microsecond (/usr/bin/time prints hundredths, too coarse for a 0.14 s command). On one core
# the default --threads is 1.
seconds() {
  python3 -c 'import resource, subprocess, sys
cpu = lambda r: r.ru_utime + r.ru_stime
before = cpu(resource.getrusage(resource.RUSAGE_CHILDREN))  # what Python itself started
subprocess.run(sys.argv[1:], check=True, stdout=subprocess.DEVNULL)
print(f"{cpu(resource.getrusage(resource.RUSAGE_CHILDREN)) - before:.6f}")' taskset -c 0 "$@"
}
declare -A times
# One round of the four commands of binary $1, its times appended under prefix $2.
round() {
  local bin=$1 p=$2
  times[${p}start]+="$(seconds "$bin" --help) "
  times[${p}one]+="$(seconds "$bin" score --scenes "$scenes" --model "$work/model1.yaml" --out "$work/${p}r1.csv") "
  times[${p}fast]+="$(seconds "$bin" score --scenes "$scenes" --model "$work/model.yaml" --out "$work/${p}rf.csv") "
  times[${p}reference]+="$(seconds "$bin" score --scenes "$scenes" --model "$work/model.yaml" --kernel reference --out "$work/${p}rr.csv") "
}
for ((r = 0; r < reps; ++r)); do
  if [ -n "${BASELINE:-}" ]; then round "$BASELINE" old; fi
  round "$fraccol" ""
done
cmp -s "$work/rf.csv" "$work/rr.csv" || { echo "fast and reference results differ" >&2; exit 1; }
if [ -n "${BASELINE:-}" ]; then
  for f in r1 rf rr; do
    cmp -s "$work/$f.csv" "$work/old$f.csv" || { echo "baseline's $f.csv differs" >&2; exit 1; }
  done
fi
python3 - "$work/cmd.json" "${times[start]}" "${times[one]}" "${times[fast]}" \
  "${times[reference]}" ${BASELINE:+"${times[oldstart]}" "${times[oldone]}" "${times[oldfast]}" "${times[oldreference]}"} <<'PY'
import json, statistics, sys
med = [statistics.median(map(float, a.split())) for a in sys.argv[2:]]
start, one, fast, ref = med[:4]
old = med[4:]
n = 200
print(f"200 scenes, median of {len(sys.argv[2].split())}, one core, CPU time"
      + (" (baseline | this build)" if old else "") + ":")
names = ("fraccol --help (process start)", "one-point model", "1,000-point model, fast",
         "1,000-point model, reference")
for i, (name, t) in enumerate(zip(names, (start, one, fast, ref))):
    line = f"  {name:32s} " + (f"{old[i]:7.3f} s | " if old else "") + f"{t:7.3f} s"
    if i:
        line += "   ms per conflict after start: " + (
            f"{1e3 * (old[i] - old[0]) / n:7.3f} | " if old else "") + f"{1e3 * (t - start) / n:7.3f}"
    print(line)
ratios = [("baseline", (old[0], old[2], old[3]))] if old else []
for label, (s, f, r) in ratios + [("this build", (start, fast, ref))]:
    print(f"  fast/reference end to end, {label}: {r / f:.1f}x whole command, "
          f"{(r - s) / (f - s):.1f}x after start")
json.dump({"start": start, "fast": fast, "reference": ref}, open(sys.argv[1], "w"))
PY
# What a user waits for: wall time of this build's fast command on every core (the default
# --threads: every CPU the process may use) against --threads 1, alternating, same results.
wall() {
  python3 -c 'import subprocess, sys, time
t = time.perf_counter()
subprocess.run(sys.argv[1:], check=True, stdout=subprocess.DEVNULL)
print(f"{time.perf_counter() - t:.6f}")' "$@"
}
cores=$(nproc)
for ((r = 0; r < reps; ++r)); do
  times[wstart]+="$(wall "$fraccol" --help) "
  times[wone]+="$(wall "$fraccol" score --scenes "$scenes" --model "$work/model.yaml" --threads 1 --out "$work/w1.csv") "
  times[wevery]+="$(wall "$fraccol" score --scenes "$scenes" --model "$work/model.yaml" --out "$work/wn.csv") "
done
cmp -s "$work/w1.csv" "$work/rf.csv" && cmp -s "$work/wn.csv" "$work/rf.csv" ||
  { echo "results differ with --threads" >&2; exit 1; }
python3 - "$cores" "${times[wstart]}" "${times[wone]}" "${times[wevery]}" <<'PY'
import statistics, sys
cores = int(sys.argv[1])
start, one, every = (statistics.median(map(float, a.split())) for a in sys.argv[2:])
print(f"wall time, 1,000-point model, fast, median of {len(sys.argv[2].split())}:")
print(f"  fraccol --help (process start)   {start:7.3f} s")
for name, t in ((f"--threads 1", one), (f"--threads {cores} (the default)", every)):
    print(f"  {name:32s} {t:7.3f} s   ms per conflict after start: {1e3 * (t - start) / 200:7.3f}")
print(f"  {cores} threads against 1: {(one - start) / (every - start):.2f}x after start")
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
      " (model, file I/O):")
for r in runs:
    stages = ("parse_us", "analysis_us", "setup_us", "kernel_us", "severity_us", "output_us")
    total = sum(r[s] for s in stages)
    rest = 1e6 * (cmd[r["label"]] - cmd["start"]) / 200 - total
    print(f"  {r['label']:9s} " + "  ".join(f"{s[:-3]} {r[s]:7.1f}" for s in stages) +
          f"  rest {rest:7.1f}  (µs)")
PY
fi
