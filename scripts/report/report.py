#!/usr/bin/python3
"""DIR/report.html: every figure of a run, sweep or verify directory in one self-contained
page (PNGs embedded as base64 data URIs), a section per figure and a caption each.

    report.py DIR [--top N]

Uses what DIR holds:
  corpus.sqlite                         overview, fractional collisions by type and ADS role,
                                        bird's-eye views (birdseye.py, by_type_role.py)
  summary.json                          by type and role when there is no corpus
  table.png, table.txt, table.csv       the aggregate table of `fraccol verify`
  calibration.json                      a `fraccol calibrate` report: measured reactions
                                        and fitted distributions (calibration.py)
  sensitivity.json                      a `fraccol sensitivity` result: the tornado and
                                        Σ P(level) against each varied parameter
                                        (sensitivity.py)
  report/results.csv, report/rollouts.csv
                                        HRT build-up per conflict (hrt_buildup.py); written
                                        by `fraccol report`, which then calls this script
Per-conflict figures are drawn for the N conflicts of largest fc (default 12). The page sets
data-images-ok="loaded/total" on <body> once loaded (for the headless-browser test).
"""
import argparse
import base64
import glob
import html
import json
import os
import sqlite3
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import pandas as pd  # noqa: E402

sys.path.insert(1, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

import birdseye  # noqa: E402
import by_type_role  # noqa: E402
import calibration  # noqa: E402
import common  # noqa: E402
import hrt_buildup  # noqa: E402
import plot_table  # noqa: E402
import sensitivity  # noqa: E402  (scripts/plot_table.py: the colours of the verify table)

STYLE = """
body { font-family: sans-serif; max-width: 1400px; margin: 1.5em auto; padding: 0 1em;
       color: #222; }
h1 { font-size: 1.5em; } h2 { font-size: 1.2em; border-bottom: 1px solid #ccc; }
h3 { font-size: 1.05em; margin-bottom: 0.3em; }
.row { display: flex; flex-wrap: wrap; gap: 1em; align-items: flex-start; }
figure { margin: 0.5em 0; flex: 0 0 auto; max-width: 100%; }
figure img { display: block; max-width: 100%; height: auto; border: 1px solid #ddd; }
figcaption { font-size: 0.85em; color: #444; margin-top: 0.3em; }
table { border-collapse: collapse; font-size: 0.9em; }
td, th { border: 1px solid #ccc; padding: 0.2em 0.6em; text-align: right; }
.legend span { display: inline-block; padding: 0.1em 0.6em; margin-right: 0.4em; }
"""

IMAGES_OK = """
<script>
window.addEventListener("load", function () {
  var images = document.images, ok = 0, widths = [];
  for (var i = 0; i < images.length; i++) {
    if (images[i].complete && images[i].naturalWidth > 0) ok++;
    // Shown and natural width of every figure (without its border), for the browser test.
    widths.push(images[i].clientWidth + "/" + images[i].naturalWidth);
  }
  var style = getComputedStyle(document.body);
  var page = document.body.clientWidth - parseFloat(style.paddingLeft) -
             parseFloat(style.paddingRight);
  document.body.setAttribute("data-images-ok", ok + "/" + images.length);
  document.body.setAttribute("data-image-widths", widths.join(" "));
  document.body.setAttribute("data-page-width", String(page));
});
</script>
"""


def colours_attribute(meanings):
    """data-colours: the [meaning, colour] pairs of a figure or legend (common.meanings)."""
    return f" data-colours='{html.escape(json.dumps(meanings), quote=True)}'"


def figure(png, caption, meanings):
    """A figure shown at its natural width (or the page's, if narrower)."""
    with open(png, "rb") as f:
        data = base64.b64encode(f.read()).decode("ascii")
    return (f'<figure><img src="data:image/png;base64,{data}" alt="{html.escape(caption)}"'
            f"{colours_attribute(meanings)}>"
            f"<figcaption>{html.escape(caption)}</figcaption></figure>")


def overview(db):
    """One paragraph on the corpus: runs, conflicts, expected collisions by level."""
    conflicts = common.read_conflicts(db)
    with sqlite3.connect(f"file:{db}?mode=ro", uri=True) as con:
        runs = pd.read_sql_query("SELECT run_id, sim_seconds, ads_distance_km FROM runs", con)
    levels = ", ".join(f"{lv} {conflicts[f'p_{lv}'].sum():.3f}" for lv in common.COLLISION_LEVELS)
    return (f"<p>{common.count(len(runs), 'run')} ({html.escape(', '.join(runs['run_id'].head(8)))}"
            f"{', …' if len(runs) > 8 else ''}), {runs['sim_seconds'].sum():.0f} s simulated, "
            f"ADS distance {runs['ads_distance_km'].sum():.2f} km, "
            f"{common.count(len(conflicts), 'conflict')}. "
            f"Expected collisions (sum of fractional collisions): {levels}; total "
            f"{conflicts[[f'p_{lv}' for lv in common.COLLISION_LEVELS]].to_numpy().sum():.3f}."
            f"</p>")


def number(value):
    """A table cell: whole numbers (counts) without decimals, others with three."""
    return f"{value:.0f}" if float(value).is_integer() else f"{value:.3f}"


def by_release(db):
    """A sweep of several releases: its runs, conflicts and expected collisions per release,
    and the command that compares two of them."""
    conflicts = common.read_conflicts(db)
    with sqlite3.connect(f"file:{db}?mode=ro", uri=True) as con:
        runs = pd.read_sql_query("SELECT run_id, release, ads_distance_km FROM runs", con)
    if runs["release"].nunique() < 2:
        return ""
    levels = [f"p_{lv}" for lv in common.COLLISION_LEVELS]
    per_run = conflicts.groupby("run_id")[levels].sum()
    per_run["conflicts"] = conflicts.groupby("run_id").size()
    table = runs.merge(per_run, left_on="run_id", right_index=True, how="left").fillna(0)
    rows = []
    for release, group in table.groupby("release", sort=True):
        sums = [group[c].sum() for c in levels]
        rows.append(f"<tr><td style=\"text-align:left\">{html.escape(release or '(none)')}</td>"
                    f"<td>{len(group)}</td><td>{int(group['conflicts'].sum())}</td>"
                    + "".join(f"<td>{s:.3f}</td>" for s in sums)
                    + f"<td>{sum(sums):.3f}</td><td>{group['ads_distance_km'].sum():.2f}</td></tr>")
    names = sorted(r for r in runs["release"].unique())
    command = (f"fraccol compare {os.path.dirname(os.path.abspath(db))} --release-a {names[0]} "
               f"--release-b {names[1]}")
    return ("<h2>By release</h2><table><tr><th>release</th><th>runs</th><th>conflicts</th>"
            + "".join(f"<th>{lv}</th>" for lv in common.COLLISION_LEVELS)
            + "<th>total</th><th>ADS km</th></tr>" + "".join(rows) + "</table>"
            f"<p>Expected collisions (sums of fractional collisions) of each release's runs. "
            f"Release against release, paired by scenario and seed with a bootstrap "
            f"interval: <code>{html.escape(command)}</code>.</p>")


def legend():
    return (f'<p class="legend"{colours_attribute(common.meanings(levels=common.LEVELS))}>') + "".join(
        f'<span style="background:{common.COLOURS[lv]}">{html.escape(common.NAMES[lv])}</span>'
        for lv in common.LEVELS) + "</p>"


def table_section(directory):
    """The aggregate table of `fraccol verify`: table.png, then table.txt (with the bootstrap
    intervals of the totals), or else table.csv."""
    png, csv = os.path.join(directory, "table.png"), os.path.join(directory, "table.csv")
    text = os.path.join(directory, "table.txt")
    parts = []
    if os.path.isfile(png):
        parts.append(figure(png, "The aggregate table laid out as the paper's Table 1: "
                                 "fractional collisions, ground truth and the no-reaction model, "
                                 "each split by whether the ground truth collided, by level.",
                            plot_table.MEANINGS))
    if os.path.isfile(text):
        with open(text, encoding="utf-8") as f:
            parts.append(f"<pre>{html.escape(f.read())}</pre>")
    elif os.path.isfile(csv):
        parts.append(pd.read_csv(csv, keep_default_na=False).to_html(index=False,
                                                                      float_format=number))
    return "<h2>Aggregate table</h2>" + "".join(parts) if parts else ""


def json_in(directory, name):
    """The JSON document DIRECTORY/NAME, or None when the directory has no such file."""
    path = os.path.join(directory, name)
    if not os.path.isfile(path):
        return None
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def calibration_section(directory, out_dir):
    """A `fraccol calibrate` report: its counts by reason and one figure per fitted key."""
    report = json_in(directory, "calibration.json")
    if report is None:
        return ""
    counts = report["counts"]
    reasons = ", ".join(f"{html.escape(k)} {v}" for k, v in counts["onset"].items())
    profile = ", ".join(f"{html.escape(k)} {v}" for k, v in counts["profile"].items())
    return (f"<h2>Calibration</h2><p>{counts['scenes']} conflicts; onset: {reasons}; "
            f"jerk and deceleration: {profile}.</p>"
            + "".join(figure(png, caption, calibration.MEANINGS)
                      for png, caption in calibration.plot(report, out_dir)))


def sensitivity_section(directory, out_dir):
    """A `fraccol sensitivity` result (sensitivity.json): the model's sums, a prior's
    interval, the tornado and Σ P(level) against each varied parameter."""
    doc = json_in(directory, "sensitivity.json")
    if doc is None:
        return ""
    fc = doc["fc"]
    text = (f"<p>{common.count(doc['conflicts'], 'conflict')}; under the model Σ fc "
            f"{fc['total']:.4g} (L0 {fc['L0']:.4g}, L1 {fc['L1']:.4g}, L2 {fc['L2']:.4g}); "
            f"{common.count(len(doc['variations']), 'parameter')} varied one at a time")
    prior = doc.get("prior")
    if prior:
        q = prior["fc"]["total"]
        text += (f"; over {prior['draws']} models drawn from {html.escape(prior['file'])}: "
                 f"median {q['median']:.4g}, 90 % interval [{q['q05']:.4g}, {q['q95']:.4g}]")
    return ("<h2>Sensitivity to the model</h2>" + text + ".</p>"
            + "".join(figure(*f) for f in sensitivity.plot(doc, out_dir)))


def conflict_sections(directory, out_dir, db, top):
    """HRT build-up and bird's-eye figures of the `top` conflicts of largest fc."""
    results_csv = os.path.join(out_dir, "results.csv")
    rollouts_csv = os.path.join(out_dir, "rollouts.csv")
    if not os.path.isfile(results_csv):
        return ""
    results = common.read_results(results_csv)
    rollouts = common.read_rollouts(rollouts_csv) if os.path.isfile(rollouts_csv) else None
    figures = {}
    if rollouts is not None:
        for scene, png, caption in hrt_buildup.plot_top(results, rollouts, out_dir, top):
            figures.setdefault(scene, []).append((png, caption, hrt_buildup.MEANINGS))
    if db:
        for scene, png, caption in birdseye.plot_top(db, results, rollouts, out_dir, top):
            figures.setdefault(scene, []).append((png, caption, birdseye.MEANINGS))
    total = len(common.read_conflicts(db)) if db else len(results)
    parts = [f"<h2>Conflicts: the {min(top, len(results))} of largest fractional collision "
             f"(of {total})</h2>"]
    for _, r in common.top_by_fc(results, top).iterrows():
        if r["scene_id"] not in figures:
            continue
        parts.append(f"<h3>{html.escape(r['scene_id'])}: {html.escape(r['conflict_type'])}, "
                     f"fc {r['fc']:.3f}</h3><div class=\"row\">"
                     + "".join(figure(*f) for f in figures[r["scene_id"]])
                     + "</div>")
    return "".join(parts)


def build(directory, top):
    out_dir = os.path.join(directory, "report")
    os.makedirs(out_dir, exist_ok=True)
    for stale in glob.glob(os.path.join(out_dir, "*.png")):
        os.remove(stale)
    db = os.path.join(directory, "corpus.sqlite")
    db = db if os.path.isfile(db) else None
    summary = os.path.join(directory, "summary.json")
    body = [f"<h1>fraccol report: {html.escape(os.path.basename(os.path.abspath(directory)))}"
            f"</h1>", legend()]
    if db:
        body.append(overview(db))
        body.append(by_release(db))
    body.append(table_section(directory))
    body.append(calibration_section(directory, out_dir))
    body.append(sensitivity_section(directory, out_dir))
    source = db or (summary if os.path.isfile(summary) else None)
    if source:
        by_type, by_role = by_type_role.totals(source)
        png = os.path.join(out_dir, "by_type_role.png")
        body.append("<h2>Fractional collisions by conflict type and ADS role</h2>"
                    + (figure(png, by_type_role.plot(by_type, by_role, png), by_type_role.MEANINGS)
                       if len(by_type)
                       else "<p>No conflicts.</p>"))
    body.append(conflict_sections(directory, out_dir, db, top))
    page = ("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
            f"<title>fraccol report</title><style>{STYLE}</style></head>\n<body>\n"
            + "\n".join(part for part in body if part) + IMAGES_OK + "</body></html>\n")
    target = os.path.join(directory, "report.html")
    temp = target + ".tmp"
    with open(temp, "w", encoding="utf-8") as f:
        f.write(page)
    os.replace(temp, target)
    return target


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("dir")
    parser.add_argument("--top", type=int, default=12)
    a = parser.parse_args()
    print(build(a.dir, a.top))


if __name__ == "__main__":
    main()
