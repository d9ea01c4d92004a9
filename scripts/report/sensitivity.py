#!/usr/bin/env python3
"""The figures of a `fraccol sensitivity` result (issue 15): the tornado and Σ fc against each
varied parameter, read from DIR/sensitivity.json (README "Formats").

  DIR/sensitivity_tornado.png  one bar per --vary in rank order, from Σ fc at LO to Σ fc at
                               HI, about the model's own Σ fc (the vertical line); with
                               --prior, its median and 90 % interval as a second line and band
  DIR/sensitivity_sweeps.png   one panel per --vary: Σ P(L0), Σ P(L1), Σ P(L2) stacked over
                               the values, the model's value marked

Usage: sensitivity.py DIR   (`fraccol report DIR` draws them too when DIR has a
sensitivity.json, scripts/report/report.py)
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import (COLLISION_LEVELS, COLOURS, DPI, NAMES, SENSITIVITY_COLOURS,  # noqa: E402
                    meanings)

BAR, MODEL, PRIOR = (SENSITIVITY_COLOURS[k] for k in ("range", "model", "prior"))
# What each figure's colours mean (common.meanings), for the report page.
TORNADO_MEANINGS = meanings(sensitivity=("range", "model", "prior"))
SWEEPS_MEANINGS = meanings(levels=COLLISION_LEVELS, sensitivity=("model",))


def tornado(doc, out):
    variations = sorted(doc["variations"], key=lambda v: v["rank"])
    base = doc["fc"]["total"]
    fig, ax = plt.subplots(figsize=(7, 0.5 * len(variations) + 1.5), dpi=DPI)
    for i, v in enumerate(variations):
        lo, hi = v["values"][0]["fc"]["total"], v["values"][-1]["fc"]["total"]
        ax.barh(i, hi - lo, left=lo, color=BAR, height=0.6, zorder=2)
        ax.text(max(lo, hi), i, f"  swing {v['swing']['total']:.3g}", va="center", fontsize=8)
    ax.axvline(base, color=MODEL, linewidth=1, zorder=3, label=f"model: {base:.4g}")
    prior = doc.get("prior")
    if prior:
        q = prior["fc"]["total"]
        ax.axvspan(q["q05"], q["q95"], color=PRIOR, alpha=0.3, zorder=0,
                   label=f"prior 90 %: [{q['q05']:.4g}, {q['q95']:.4g}]")
        ax.axvline(q["median"], color=PRIOR, linestyle="--", linewidth=1.5, zorder=3,
                   label=f"prior median: {q['median']:.4g}")
    ax.set_yticks(range(len(variations)), [v["vary"] for v in variations], fontsize=8)
    ax.invert_yaxis()
    ax.set_xlabel("Σ fc (bar: at LO → at HI)")
    ax.set_title(f"Sensitivity of Σ fc, {doc['conflicts']} conflicts")
    ax.legend(fontsize=8, loc="lower right")
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)


def sweeps(doc, out):
    variations = doc["variations"]
    cols = min(3, len(variations))
    rows = math.ceil(len(variations) / cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4 * cols, 3 * rows), dpi=DPI, squeeze=False)
    for ax, v in zip(axes.flat, variations):
        x = [p["value"] for p in v["values"]]
        ys = [[p["fc"][lv] for p in v["values"]] for lv in COLLISION_LEVELS]
        ax.stackplot(x, ys, colors=[COLOURS[lv] for lv in COLLISION_LEVELS],
                     labels=[NAMES[lv] for lv in COLLISION_LEVELS])
        ax.axvline(v["model_value"], color=MODEL, linewidth=1, linestyle=":")
        ax.set_title(v["vary"], fontsize=9)
        ax.set_xlabel(f"{v['parameter']} ({v['method']})", fontsize=8)
        ax.set_ylabel("Σ P(level)", fontsize=8)
    for ax in list(axes.flat)[len(variations):]:
        ax.axis("off")
    axes.flat[0].legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    fig.savefig(out)
    plt.close(fig)


def plot(doc, out_dir):
    """Draws both figures of a sensitivity.json document into out_dir; [(png, caption,
    meanings)], empty when it has no --vary (a prior alone has no sweep to draw)."""
    if not doc["variations"]:
        return []
    png_tornado = os.path.join(out_dir, "sensitivity_tornado.png")
    png_sweeps = os.path.join(out_dir, "sensitivity_sweeps.png")
    tornado(doc, png_tornado)
    sweeps(doc, png_sweeps)
    return [(png_tornado, "Tornado: Σ fc at each --vary's LO and HI, ranked by swing, about the "
             "model's own Σ fc" + (" and the prior's median and 90 % interval"
                                    if doc.get("prior") else ""), TORNADO_MEANINGS),
            (png_sweeps, "Σ P(L0), Σ P(L1), Σ P(L2) against each varied parameter, the model's "
             "value dotted", SWEEPS_MEANINGS)]


def main(argv):
    if len(argv) != 2:
        sys.exit(__doc__)
    directory = argv[1]
    with open(os.path.join(directory, "sensitivity.json"), encoding="utf-8") as f:
        doc = json.load(f)
    if not plot(doc, directory):
        sys.exit("sensitivity.json has no --vary to draw")


if __name__ == "__main__":
    main(sys.argv)
