#!/usr/bin/python3
"""The figures of a `fraccol calibrate` report: per agent type and model key (default or a
group), the measured HRT or Markkula alpha, jerk and deceleration as histograms (density)
with the fitted distribution over them — the truncated normal or lognormal density, or
the explicit PMF as stems of height probability / bin width (so areas compare).

    calibration.py CALIBRATION.json OUT_DIR

Reads calibration.json (README "Calibrating the responder model"); prints each PNG's path.
"""
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import common  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

MEANINGS = common.meanings(calibration=("measured", "fitted"))
UNITS = {"hrt": "HRT after PoR [s]", "alpha": "Markkula alpha", "jerk": "jerk [m/s³]",
         "decel": "steady deceleration [m/s²]"}


def measurements(conflicts, agent_type, key, parameter):
    """The uncensored values the fit of (type, key, parameter) used: `default` pools the
    type's conflicts (its HRT: those without Markkula timing), a group key its own."""
    values = []
    for c in conflicts:
        if c["agent_type"] != agent_type or (key != "default" and c["group"] != key):
            continue
        if parameter == "hrt" and c["alpha"] is None and c["alpha_censored_at"] is None:
            value = c["hrt"]
        elif parameter == "hrt":
            value = None
        else:
            value = c[parameter]
        if value is not None:
            values.append(value)
    return np.array(values)


def density(fit, x):
    """The fitted truncated normal or lognormal density at x."""
    log = fit["family"] == "lognormal"
    y = np.log(np.clip(x, 1e-300, None)) if log else x
    z = (y - fit["mu"]) / fit["sigma"]
    pdf = np.exp(-0.5 * z * z) / (fit["sigma"] * math.sqrt(2 * math.pi))
    if log:
        pdf = pdf / x
    lo, hi = fit["clip"]
    cdf = lambda v: 0.5 * math.erfc(-((math.log(v) if log else v) - fit["mu"])  # noqa: E731
                                    / (fit["sigma"] * math.sqrt(2)))
    return np.where((x >= lo) & (x <= hi), pdf / (cdf(hi) - cdf(lo)), 0.0)


def chosen_fits(report):
    """{(type, key): [(parameter, fit, kept)]} of every fitted parameter, in report order;
    kept: not written, the literature model's value is (`calibrate --keep`)."""
    out = {}
    for f in report["fits"]:
        if f["status"] != "fitted":
            continue
        fit = next(c for c in f["candidates"] if c["family"] == f["chosen"])
        out.setdefault((f["agent_type"], f["group"]), []).append((f["parameter"], fit, "written" in f))
    return out


def plot(report, out_dir):
    """[(png, caption)] for every (type, key) with a fitted parameter."""
    figures = []
    measured, fitted = common.CALIBRATION_COLOURS["measured"], common.CALIBRATION_COLOURS["fitted"]
    for (agent_type, key), params in chosen_fits(report).items():
        fig, axes = plt.subplots(1, len(params), figsize=(3.6 * len(params), 2.8), dpi=common.DPI,
                                 squeeze=False)
        for ax, (parameter, fit, kept) in zip(axes[0], params):
            x = measurements(report["conflicts"], agent_type, key, parameter)
            counts, edges, _ = ax.hist(x, bins=20, density=True, color=measured, alpha=0.75,
                                       label=common.CALIBRATION_NAMES["measured"])
            if fit["family"] == "pmf":
                width = edges[1] - edges[0] if len(edges) > 1 else 1.0
                ax.vlines(fit["values"], 0, np.array(fit["probs"]) / width, color=fitted, lw=2,
                          label=common.CALIBRATION_NAMES["fitted"] + " (PMF)")
            else:
                lo, hi = fit["clip"]
                grid = np.linspace(lo, hi, 400)
                ax.plot(grid, density(fit, grid), color=fitted, lw=2,
                        label=f"{common.CALIBRATION_NAMES['fitted']} ({fit['family']})")
            ax.set_xlabel(UNITS[parameter])
            ax.set_title(f"n {fit['n']}" + (f", {fit['censored']} censored" if fit["censored"] else "")
                         + (", not written (--keep)" if kept else ""), fontsize=9)
            ax.legend(fontsize=7)
        axes[0][0].set_ylabel("density")
        fig.tight_layout()
        png = os.path.join(out_dir, f"calibration_{agent_type}_{key}.png")
        fig.savefig(png)
        plt.close(fig)
        figures.append((png, f"{agent_type}, {key}: measured reactions (histogram, uncensored) "
                             f"and the fitted distribution ({', '.join(p for p, _, _ in params)})."))
    return figures


def main():
    with open(sys.argv[1], encoding="utf-8") as f:
        report = json.load(f)
    for png, _ in plot(report, sys.argv[2]):
        print(png)


if __name__ == "__main__":
    main()
