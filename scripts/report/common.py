"""What the report figures share: the loss levels and their colours, and reading a corpus.

Level colours follow the paper's HRT build-up figure (fig:FCS_buildup): L0 red, L1 orange,
L2 yellow, no collision green. Every other colour a figure gives a meaning (the agents, the
models of the verify table) is defined here too, far in hue from the levels' and from each
other, so that no two figures of one page use a colour for two meanings; each figure says
which meanings it gives which colours (`meanings`), and the page records them for the
browser test. The corpus schema is documented at the top of
sumo_bridge/corpus/src/corpus.cc; RESULTS.csv and the rollouts CSV in the README ("Formats") and in
sumo_bridge/offline/include/fraccol/offline/score_command.h.
"""
import argparse
import os
import sqlite3

import matplotlib

matplotlib.use("Agg")

import pandas as pd  # noqa: E402

LEVELS = ["L0", "L1", "L2", "none"]
COLLISION_LEVELS = LEVELS[:3]
COLOURS = {"L0": "#d62728", "L1": "#ff7f0e", "L2": "#f2c200", "none": "#2ca02c"}
NAMES = {"L0": "L0 severe", "L1": "L1 injury", "L2": "L2 property damage",
         "none": "no collision"}
AGENT_COLOURS = {"initiator": "#1f4e9c", "responder": "#444444"}
INITIATOR_FILL = "#9db7e0"  # the initiator's box at contact: the initiator's blue, paler
# The three models of `fraccol verify`'s table (scripts/plot_table.py): purple, cyan, pink.
MODEL_COLOURS = {"fractional": "#7b3fa0", "ground_truth": "#17becf", "no_reaction": "#e377c2"}
MODEL_NAMES = {"fractional": "fractional collisions", "ground_truth": "ground truth",
               "no_reaction": "no-reaction model"}
# A calibration's figures (calibration.py): the measured reactions olive, the fitted
# distribution indigo.
CALIBRATION_COLOURS = {"measured": "#6b8e23", "fitted": "#3d2fb5"}
CALIBRATION_NAMES = {"measured": "measured reactions", "fitted": "fitted distribution"}
# A sensitivity result's figures (sensitivity.py): the range of Σ fc a parameter's values
# span teal (a hue of its own: 42° from the no-collision green, 22° from the verify cyan, far
# from the calibration's indigo, so both sections can share a page), the model's own value
# black, a prior's median and 90 % interval a mid grey (apart from the responder's dark one).
SENSITIVITY_COLOURS = {"range": "#1b9e77", "model": "#000000", "prior": "#8c8c8c"}
SENSITIVITY_NAMES = {"range": "Σ fc over a parameter's values", "model": "the model's own value",
                     "prior": "a prior's median and 90 % interval"}
DPI = 110


def count(n, noun):
    """"1 conflict", "2 conflicts"."""
    return f"{n} {noun}{'' if n == 1 else 's'}"


def meanings(levels=(), agents=(), models=(), calibration=(), sensitivity=()):
    """[(meaning, colour)] of the levels, agents, verify models, calibration and sensitivity
    parts a figure colours."""
    return ([(NAMES[lv], COLOURS[lv]) for lv in levels]
            + [(role, AGENT_COLOURS[role]) for role in agents]
            + [(MODEL_NAMES[m], MODEL_COLOURS[m]) for m in models]
            + [(CALIBRATION_NAMES[c], CALIBRATION_COLOURS[c]) for c in calibration]
            + [(SENSITIVITY_NAMES[s], SENSITIVITY_COLOURS[s]) for s in sensitivity])


def read_conflicts(db):
    """Every conflict of a corpus with its PMF as columns p_L0, p_L1, p_L2, p_none."""
    with sqlite3.connect(f"file:{db}?mode=ro", uri=True) as con:
        conflicts = pd.read_sql_query(
            "SELECT run_id, scene_id, conflict_type, initiator, responder, initiator_type,"
            " responder_type, por, ads_role, ads_severity, fc FROM conflicts"
            " ORDER BY run_id, scene_id", con)
        outcomes = pd.read_sql_query("SELECT run_id, scene_id, level, probability FROM outcomes",
                                     con)
    if outcomes.empty:
        return conflicts.assign(**{f"p_{lv}": 0.0 for lv in LEVELS})
    pmf = outcomes.pivot(index=["run_id", "scene_id"], columns="level", values="probability")
    pmf = pmf.reindex(columns=LEVELS, fill_value=0.0).add_prefix("p_").reset_index()
    return conflicts.merge(pmf, on=["run_id", "scene_id"], how="left")


def read_trajectories(db, run_id, scene_id):
    """The two agents' windows of one conflict, ordered by role and sample."""
    with sqlite3.connect(f"file:{db}?mode=ro", uri=True) as con:
        return pd.read_sql_query(
            "SELECT agent_id, role, agent_type, length, width, t, x, y, heading, speed"
            " FROM trajectories WHERE run_id = ? AND scene_id = ? ORDER BY role, seq",
            con, params=(run_id, scene_id))


def corpus_key(scene_id, run_ids):
    """(run_id, scene_id) in the corpus of an exported scene id: `fraccol export` keeps the
    run's scene id when the corpus holds one run and writes "<run_id>/<scene_id>" otherwise."""
    if len(run_ids) == 1:
        return run_ids[0], scene_id
    run_id, _, scene = scene_id.rpartition("/")
    return run_id, scene


def read_rollouts(path):
    """The rollouts CSV of `fraccol score --rollouts` (hrt `inf` reads as infinity)."""
    return pd.read_csv(path, dtype={"scene_id": str, "level": str}, keep_default_na=False,
                       na_values=[""])


def read_results(path):
    """A RESULTS.csv of `fraccol score`."""
    return pd.read_csv(path, dtype={"scene_id": str, "initiator": str, "responder": str},
                       keep_default_na=False, na_values=[""])


def top_by_fc(results, n):
    """The n conflicts of largest fc (file order among equal fc)."""
    return results.sort_values("fc", ascending=False, kind="stable").head(n)


def plot_top_main(doc, plot_top, with_corpus):
    """The command line of a per-conflict figure script: [CORPUS] RESULTS ROLLOUTS OUT_DIR
    [--top N]; draws the top conflicts by fc with `plot_top` and prints each PNG's path."""
    parser = argparse.ArgumentParser(description=doc.split("\n\n")[0])
    if with_corpus:
        parser.add_argument("corpus")
    parser.add_argument("results")
    parser.add_argument("rollouts")
    parser.add_argument("out_dir")
    parser.add_argument("--top", type=int, default=12)
    a = parser.parse_args()
    os.makedirs(a.out_dir, exist_ok=True)
    inputs = ([a.corpus] if with_corpus else []) + [read_results(a.results),
                                                     read_rollouts(a.rollouts)]
    for _, png, _ in plot_top(*inputs, a.out_dir, a.top):
        print(png)
