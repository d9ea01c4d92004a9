#!/usr/bin/env bash
# The speed benchmarks under the name issue 14 gives them: scripts/speed_kernels.sh (Google
# Benchmark, score_conflict per kernel), which then runs scripts/speed_score.sh (whole
# `fraccol score` calls on 200 generated scenes: per conflict parse, analysis, setup, kernel,
# severity and output; fast against reference end to end; wall time on every core).
exec "$(cd "$(dirname "$0")" && pwd)/speed_kernels.sh" "$@"
