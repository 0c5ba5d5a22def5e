#!/usr/bin/python3
"""The Footprint report: one self-contained HTML page (DIR/index.html) for the range-safety
analyst, from a campaign results file, its analysis file if there is one, and the thesis's
launch file for the mass-property plots.

    make_report.py RESULTS.h5 [--analysis ANALYSIS.h5] [--thesis THESIS.h5] --out DIR

Images are embedded as base64 data URIs, the style is inline, and nothing is loaded from
anywhere else; the PNGs are also left in DIR/figures. Without ANALYSIS.h5 the page holds what
the results file alone gives (maps without ellipses, counts, ranges, runs by outcome).
`footprint report` runs this with /usr/bin/python3 (Debian's h5py, numpy, matplotlib).
"""
from __future__ import annotations

import argparse
import base64
import datetime as dt
import html
import math
import os
import sys
import time
import traceback
from pathlib import Path

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # tools/, for the plots package

import numpy as np

from plots import coastlines
from plots.analysis_file import Analysis, read_analysis
from plots.attitude import attitude_plot
from plots.common import (Plot, Results, failure_windows, great_circle_distance, ordered_classes, read_results,
                          window_index)
from plots.footprint_map import footprint_map, near_site_radius_km
from plots.footprint_panels import footprint_panels
from plots.range_histogram import range_histograms
from plots.thesis_mass import thesis_plots
from plots.trajectory import trajectory_plot

E = html.escape

# ----------------------------------------------------------------------------------------------
# number formatting


def fnum(x, digits=3, unit=""):
    """A number for a table cell: NaN/None as an en dash, large numbers with separators."""
    try:
        x = float(x)
    except (TypeError, ValueError):
        return E(str(x))
    if not math.isfinite(x):
        return "&ndash;" if math.isnan(x) else ("&infin;" if x > 0 else "&minus;&infin;")
    if x != 0 and (abs(x) < 10 ** -(digits) or abs(x) >= 1e7):
        m, e = f"{x:.{digits - 1}e}".split("e")
        s = f"{m}&times;10<sup>{int(e)}</sup>"
    elif abs(x) >= 1000:
        s = f"{x:,.0f}"
    else:
        s = f"{x:.{digits}g}"
    return s + (f"&nbsp;{unit}" if unit else "")


def fint(x):
    try:
        return f"{int(round(float(x))):,}"
    except (TypeError, ValueError):
        return "&ndash;"


def pct(x, digits=1):
    try:
        x = float(x)
    except (TypeError, ValueError):
        return "&ndash;"
    return "&ndash;" if not math.isfinite(x) else f"{100 * x:.{digits}f}&nbsp;%"


def table(headers, rows, cls="", caption=None, numeric_from=1):
    """An HTML table; cells are already-escaped HTML strings."""
    out = [f'<table class="{cls}">']
    if caption:
        out.append(f"<caption>{caption}</caption>")
    out.append("<thead><tr>" + "".join(f"<th>{h}</th>" for h in headers) + "</tr></thead><tbody>")
    for r in rows:
        cells = []
        for i, c in enumerate(r):
            cells.append(f'<td class="num">{c}</td>' if i >= numeric_from else f"<td>{c}</td>")
        out.append("<tr>" + "".join(cells) + "</tr>")
    out.append("</tbody></table>")
    return "\n".join(out)


# ----------------------------------------------------------------------------------------------
# page pieces

CSS = """
:root { --ink:#1d2733; --muted:#5b6776; --line:#d8dee6; --accent:#0b5394; --warn:#9c2a00; --ok:#1b6e3a; }
* { box-sizing: border-box; }
body { font: 15px/1.5 "DejaVu Sans", "Liberation Sans", Arial, sans-serif; color: var(--ink); margin: 0;
       background: #f4f6f9; }
main { max-width: 1180px; margin: 0 auto; padding: 0 28px 60px; background: #fff; }
header.top { background: #14283d; color: #fff; padding: 22px 28px 16px; max-width: 1180px; margin: 0 auto; }
header.top h1 { margin: 0 0 6px; font-size: 25px; }
header.top .meta { display: grid; grid-template-columns: repeat(auto-fill, minmax(250px, 1fr)); gap: 2px 18px;
                   font-size: 13.5px; color: #d6e2ef; }
header.top .meta b { color: #fff; font-weight: 600; }
h2 { font-size: 20px; margin: 34px 0 8px; padding-top: 8px; border-top: 2px solid var(--line); color: var(--accent); }
h3 { font-size: 16.5px; margin: 22px 0 6px; }
p.lead { color: var(--muted); margin-top: 0; }
nav.toc ul { list-style: none; margin: 0; padding: 0; }
nav.toc { font-size: 14px; columns: 2; margin: 14px 0 0; padding: 12px 18px; background: #f7f9fb;
          border: 1px solid var(--line); }
nav.toc a { color: var(--accent); text-decoration: none; }
.summary { display: grid; grid-template-columns: repeat(auto-fill, minmax(210px, 1fr)); gap: 10px; margin: 16px 0; }
.card { border: 1px solid var(--line); border-left: 4px solid var(--accent); padding: 8px 12px; background: #fbfcfd; }
.card .v { font-size: 20px; font-weight: 600; }
.card .k { font-size: 12.5px; color: var(--muted); }
.card.warn { border-left-color: var(--warn); }
.card.ok { border-left-color: var(--ok); }
.badge { display: inline-block; padding: 1px 7px; border-radius: 3px; font-size: 12px; font-weight: 700;
         letter-spacing: .03em; vertical-align: middle; }
.badge.synthetic { background: #fde7c3; color: #7a4100; border: 1px solid #e0a64b; }
.badge.real { background: #d8f0de; color: #15532b; border: 1px solid #7cc08f; }
.badge.none { background: #eceff3; color: #4a5563; border: 1px solid #c3cad3; }
.note { background: #fff8e6; border: 1px solid #f0d9a0; padding: 8px 12px; font-size: 14px; margin: 10px 0; }
.note.info { background: #eef5fc; border-color: #bcd3ea; }
figure { margin: 14px 0 22px; }
figure img { max-width: 100%; height: auto; border: 1px solid var(--line); display: block; margin: 0 auto; }
figcaption { font-size: 13.5px; color: var(--muted); margin-top: 6px; }
figcaption b { color: var(--ink); }
table { border-collapse: collapse; margin: 8px 0 18px; font-size: 13.5px; width: auto; max-width: 100%; }
caption { text-align: left; font-size: 13px; color: var(--muted); padding-bottom: 4px; caption-side: top; }
th, td { border: 1px solid var(--line); padding: 3px 8px; vertical-align: top; }
th { background: #eef2f6; text-align: left; font-weight: 600; }
table.groups { font-size: 12.5px; }
table.groups th, table.groups td { padding: 2px 6px; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
tr:nth-child(even) td { background: #fafbfc; }
.scroll { overflow-x: auto; }
pre.yaml { background: #f6f8fa; border: 1px solid var(--line); padding: 10px 12px; font-size: 12.5px;
           line-height: 1.4; overflow-x: auto; white-space: pre; }
details summary { cursor: pointer; color: var(--accent); font-weight: 600; margin: 8px 0; }
footer { font-size: 12.5px; color: var(--muted); border-top: 1px solid var(--line); margin-top: 40px; padding-top: 10px; }
.grid2 { display: grid; grid-template-columns: repeat(auto-fit, minmax(300px, max-content)); gap: 0 26px;
         align-items: start; }
@media print { body { background: #fff; } nav.toc { display: none; } }
"""

# Sets data-images on <html> to "ok" once every image has decoded with a non-zero natural width,
# "broken" otherwise; the footer says the same in words (tests/report reads the attribute).
CHECK_SCRIPT = """
(function () {
  function check() {
    var imgs = document.images, bad = 0;
    for (var i = 0; i < imgs.length; i++) {
      if (!imgs[i].complete || !(imgs[i].naturalWidth > 0)) bad++;
    }
    var ok = imgs.length > 0 && bad === 0;
    document.documentElement.setAttribute('data-images', ok ? 'ok' : 'broken');
    document.documentElement.setAttribute('data-image-count', String(imgs.length));
    var s = document.getElementById('image-status');
    if (s) s.textContent = ok ? ('all ' + imgs.length + ' figures rendered')
                              : (bad + ' of ' + imgs.length + ' figures failed to render');
  }
  if (document.readyState === 'complete') check(); else window.addEventListener('load', check);
})();
"""


def img_tag(path, alt):
    data = base64.b64encode(Path(path).read_bytes()).decode("ascii")
    return f'<img src="data:image/png;base64,{data}" alt="{E(alt)}">'


def figure_html(plot: Plot, number: int) -> str:
    return (f'<figure id="fig{number}">{img_tag(plot.path, plot.title)}'
            f"<figcaption><b>Figure {number}. {E(plot.title)}.</b> {E(plot.caption)}</figcaption></figure>")


class Page:
    def __init__(self):
        self.parts: list[str] = []
        self.toc: list[tuple[str, str]] = []
        self.figures = 0
        self.problems: list[str] = []

    def h2(self, anchor, title):
        self.toc.append((anchor, title))
        self.parts.append(f'<h2 id="{anchor}">{E(title)}</h2>')

    def add(self, s):
        self.parts.append(s)

    def fig(self, plot: Plot | None):
        if plot is None:
            return
        self.figures += 1
        self.parts.append(figure_html(plot, self.figures))

    def attempt(self, what, fn, *args, **kw):
        """Runs a plot function; a failure becomes a note in the page, not a missing report."""
        try:
            return fn(*args, **kw)
        except Exception as e:  # noqa: BLE001 - the report must still come out
            self.problems.append(f"{what}: {e}")
            traceback.print_exc()
            self.parts.append(f'<p class="note">Could not draw {E(what)}: {E(str(e))}</p>')
            return None


# ----------------------------------------------------------------------------------------------
# tables from the results file alone


def runs_by_outcome(r: Results) -> str:
    modes = r.runs.get("mode_name", [])
    ends = r.runs.get("end", [])
    if not modes:
        return '<p class="note">The results file has no runs table.</p>'
    end_order = [e for e in ("orbit", "impact", "breakup", "terminated", "end", "error") if e in set(ends)]
    end_order += sorted(set(ends) - set(end_order))
    mode_order = []
    for m in modes:
        if m not in mode_order:
            mode_order.append(m)
    kinds = dict(zip(modes, r.runs.get("failure_kind", [""] * len(modes))))
    ft = np.asarray(r.runs.get("failure_time", np.full(len(modes), np.inf)))
    rows = []
    for m in mode_order:
        sel = np.array([x == m for x in modes])
        fts = ft[sel & np.isfinite(ft)]
        span = f"{fts.min():.0f}&ndash;{fts.max():.0f}" if fts.size else "&ndash;"
        rows.append([f"{E(m)} <small>({E(kinds.get(m, ''))})</small>", fint(sel.sum()), pct(sel.mean())] +
                    [fint(sum(1 for x, e in zip(modes, ends) if x == m and e == end)) for end in end_order] + [span])
    tot = [f"<b>all runs</b>", f"<b>{fint(len(modes))}</b>", pct(1.0)] + \
          [f"<b>{fint(sum(1 for e in ends if e == end))}</b>" for end in end_order] + ["&nbsp;"]
    rows.append(tot)
    headers = ["failure mode (kind)", "runs", "share"] + [E(e) for e in end_order] + ["failure times (s)"]
    return table(headers, rows, caption="Runs by failure mode and how they ended (orbit: reached orbit; breakup: "
                 "broke up into fragments; terminated: destroyed by the flight termination system; end: the "
                 "simulation's end time; impact: the intact vehicle hit the ground).")


def impacts_by_mode_window(r: Results, windows) -> str:
    im = r.impacts
    n = len(im["latitude"])
    if n == 0:
        return '<p class="note">No impacts in the results file.</p>'
    modes = im["mode_name"]
    w = window_index(im["failure_time"], windows)
    labels = [lab for *_, lab in windows] + ["untimed (no failure)"]
    mode_order = []
    for m in r.runs.get("mode_name", []):
        if m not in mode_order:
            mode_order.append(m)
    run_modes = r.runs.get("mode_name", [])
    run_w = window_index(r.runs.get("failure_time", np.zeros(0)), windows)
    rows = []
    for m in mode_order:
        sel = np.array([x == m for x in modes])
        cells = []
        for k in range(len(labels)):
            ni = int((sel & (w == k)).sum())
            nr = int(sum(1 for x, ww in zip(run_modes, run_w) if x == m and ww == k))
            cells.append(f"{fint(nr)} / {fint(ni)}" if nr or ni else "&middot;")
        rows.append([E(m)] + cells + [fint(sel.sum())])
    rows.append(["<b>all</b>"] + [f"<b>{fint(sum(1 for ww in run_w if ww == k))} / {fint((w == k).sum())}</b>"
                                   for k in range(len(labels))] + [f"<b>{fint(n)}</b>"])
    return table(["failure mode"] + [E(l) for l in labels] + ["impacts"], rows,
                 caption="Runs / impacts per failure mode and failure-time window (windows from the nominal "
                 "timeline: liftoff to strap-on jettison, to first-stage burnout, to the last burnout).")


def impacts_by_class(r: Results) -> str:
    im = r.impacts
    if not len(im["latitude"]):
        return ""
    site = r.site
    d = great_circle_distance(*site, im["latitude"], im["longitude"]) / 1e3
    rows = []
    for c, body in ordered_classes(im["class"], im["body"]):
        sel = np.array([x == c for x in im["class"]])
        ke = im.get("kinetic_energy", np.full(sel.size, np.nan))[sel]
        mass = im.get("mass", np.full(sel.size, np.nan))[sel]
        runs = len(set(im["run"][sel].astype(int)))
        rows.append([f"{E(c)} <small>({E(body)})</small>", fint(sel.sum()), fint(runs),
                     fnum(np.median(d[sel])), fnum(d[sel].max()), fnum(np.median(mass)),
                     fnum(np.median(ke) / 1e6), pct(np.mean(ke < 15.0))])
    return table(["body class", "impacts", "runs", "median distance from site (km)", "max distance (km)",
                  "median mass (kg)", "median impact energy (MJ)", "below 15 J"], rows,
                 caption="Impacts per body class (great-circle distance from the launch site; 15 J is the usual "
                 "casualty-capable energy threshold).")


def adequacy_rows(runs: int, confidence=0.9, fractions=(0.5, 0.9, 0.97, 0.99, 0.997)):
    rows = []
    for p in fractions:
        need = math.ceil(math.log(1 - confidence) / math.log(p))
        shown = 1 - p ** runs if runs > 0 else 0.0
        rows.append([pct(p, 1), fint(need), pct(shown, 1),
                     '<span style="color:var(--ok)">yes</span>' if runs >= need else
                     '<span style="color:var(--warn)">no</span>'])
    return rows


# ----------------------------------------------------------------------------------------------
# tables from the analysis file


def group_table(a: Analysis, t: dict, rows_idx, title_cell="group") -> str:
    if not rows_idx:
        return ""
    levels = t.get("sigma_levels", np.zeros(0))
    fr = t.get("fractions", np.zeros(0))
    nan2 = np.full((max(rows_idx) + 1, max(len(levels), len(fr), 1)), np.nan)
    headers = [title_cell, "impacts", "runs", "mean impact point<br>(lat, lon deg)", "major axis<br>azimuth"]
    headers += [f"{k:g}&sigma; ellipse<br>a &times; b (km)" for k in levels]
    if len(levels):
        headers.append(f"inside {levels[-1]:g}&sigma;<br>observed / normal")
    if len(fr):
        headers.append("containment contour<br>areas (km<sup>2</sup>)")
    headers += ["downrange<br>min&ndash;max (km)", "max |cross-<br>range| (km)"]
    rows = []
    for i in rows_idx:
        lab = t["label"][i] if "label" in t else str(i)
        az = t.get("ellipse_azimuth", nan2)[i, 0] if len(levels) else np.nan
        row = [E(lab), fint(t["count"][i]), fint(t["runs"][i]),
               f"{t['mean_latitude'][i]:.4f}, {t['mean_longitude'][i]:.4f}",
               "&ndash;" if not np.isfinite(az) else f"{az:.0f}&deg;"]
        for s_ in range(len(levels)):
            A = t.get("ellipse_semi_major", nan2)[i, s_]
            B = t.get("ellipse_semi_minor", nan2)[i, s_]
            row.append("&ndash;" if not np.isfinite(A) else f"{fnum(A / 1e3)} &times; {fnum(B / 1e3)}")
        if len(levels):
            obs = t.get("ellipse_observed", nan2)[i, len(levels) - 1]
            row.append(f"{pct(obs)} / {pct(t.get('sigma_containment', np.full(len(levels), np.nan))[-1])}")
        if len(fr):
            cells = []
            for k in range(len(fr)):
                area = t.get("contour_area", nan2)[i, k]
                adequate = t.get("contour_adequate", nan2)[i, k]
                mark = "" if not np.isfinite(area) or adequate == 1 else "<sup title='too few runs'>*</sup>"
                cells.append(fnum(area / 1e6) + mark)
            row.append("<br>".join(f"{100 * p:g}&nbsp;%: {c}" for p, c in zip(fr, cells)))
        row.append(f"{fnum(t.get('min_downrange', nan2[:, 0])[i] / 1e3)} &ndash; "
                   f"{fnum(t.get('max_downrange', nan2[:, 0])[i] / 1e3)}")
        row.append(fnum(t.get("max_abs_crossrange", nan2[:, 0])[i] / 1e3))
        rows.append(row)
    return '<div class="scroll">' + table(headers, rows, cls="groups") + "</div>"


def casualty_section(a: Analysis) -> str:
    c = a.casualty
    if not c:
        return ('<p class="note info">No casualty expectation: the analysis was run without a population grid '
                "(give one in the analysis config to get E<sub>c</sub>).</p>")
    at = c.get("attrs", {})
    synthetic = a.synthetic_population
    badge = '<span class="badge synthetic">SYNTHETIC POPULATION</span>' if synthetic else \
        '<span class="badge real">population data</span>'
    limit = at.get("collective_limit", 1e-4) or 1e-4
    total = float(np.asarray(c.get("total", np.nan)).reshape(-1)[0])
    total_s = float(np.asarray(c.get("total_smoothed", np.nan)).reshape(-1)[0])
    within = total <= limit
    out = [f"<p>{badge} Population: {E(str(at.get('population_file', a.header.get('population_file', '?'))))}. "
           f"Casualty area per impact A<sub>c</sub> = (&radic;A<sub>fragment</sub> + &radic;A<sub>person</sub>)<sup>2</sup> "
           f"with A<sub>person</sub> = {fnum(at.get('person_area', 0.36))} m<sup>2</sup>; impacts below "
           f"{fnum(at.get('min_kinetic_energy', 15))} J not counted. Method: {E(str(at.get('method', '')))}.</p>"]
    if synthetic:
        out.append('<p class="note"><b>The population grid is synthetic</b> (a demonstration grid, not census '
                   "data): the E<sub>c</sub> figures below show the method, not the risk of a real launch.</p>")
    out.append(table(["quantity", "value"], [
        ["E<sub>c</sub>, all failure modes (casualties per flight, raw cell counts)", fnum(total)],
        ["E<sub>c</sub> with the kernel-smoothed impact probability", fnum(total_s)],
        [f"14 CFR 450.101 collective limit", fnum(limit)],
        ["within the limit (raw)", '<b style="color:var(--ok)">yes</b>' if within else
         '<b style="color:var(--warn)">NO</b>'],
        ["impacts counted / skipped (below the energy threshold)",
         f"{fint(np.asarray(c.get('counted_impacts', np.nan)).reshape(-1)[0])} / "
         f"{fint(np.asarray(c.get('skipped_impacts', np.nan)).reshape(-1)[0])}"],
    ], caption="Collective casualty expectation" + (" (SYNTHETIC population)" if synthetic else "")))

    def breakdown(key, names, title):
        v = c.get(key)
        vs = c.get(key + "_smoothed")
        if v is None or not len(names):
            return ""
        rows = []
        for i, n in enumerate(names):
            if i >= len(v):
                break
            rows.append([E(n), fnum(v[i]), fnum(vs[i]) if vs is not None and i < len(vs) else "&ndash;",
                         pct(v[i] / total) if total > 0 else "&ndash;"])
        return table([title, "E<sub>c</sub> (raw)", "E<sub>c</sub> (smoothed)", "share of total"], rows)

    out.append('<div class="grid2">')
    out.append(breakdown("by_mode", a.modes.get("name", []), "failure mode"))
    out.append(breakdown("by_window", a.windows.get("label", []), "failure-time window"))
    out.append(breakdown("by_class", a.classes.get("name", []), "body class"))
    out.append("</div>")
    if "top_casualties" in c and len(c["top_casualties"]):
        rows = []
        for k in range(min(10, len(c["top_casualties"]))):
            rows.append([fint(k + 1), f"{fnum(c['top_latitude'][k], 6)}, {fnum(c['top_longitude'][k], 6)}",
                         fnum(c["top_probability"][k]), fnum(c["top_density"][k]), fnum(c["top_casualties"][k]),
                         pct(c["top_share"][k])])
        out.append(table(["rank", "cell centre (lat, lon deg)", "expected impacts per flight", "population (people/km<sup>2</sup>)"
                          + (" <span class='badge synthetic'>SYNTHETIC</span>" if synthetic else ""),
                          "E<sub>c</sub>", "share"], rows,
                         caption="Grid cells contributing most to E<sub>c</sub>"))
    return "\n".join(out)


def individual_risk_section(a: Analysis) -> str:
    ir = a.individual_risk
    if not ir or "risk" not in ir:
        return ""
    limit = ir.get("attrs", {}).get("limit", 1e-6) or 1e-6
    rows = [[E(ir["name"][i] if "name" in ir else str(i)), f"{fnum(ir['latitude'][i], 6)}, {fnum(ir['longitude'][i], 6)}",
             fnum(ir["risk"][i]), "yes" if ir["risk"][i] <= limit else "<b style='color:var(--warn)'>NO</b>"]
            for i in range(len(ir["risk"]))]
    return "<h3>Individual risk</h3>" + table(["point", "lat, lon (deg)", "P(casualty) per flight",
                                               f"&le; {fnum(limit)}"], rows)


def destruct_section(a: Analysis) -> str:
    d = a.destruct_lines
    if not d or "crossed" not in d:
        return ""
    names = [f"{n} ({l})" if l and l != n else n for n, l in zip(d.get("name") or [], d.get("label") or [""] * 99)]
    rows = [[E(names[i] if i < len(names) else str(i)), "yes" if d["crossed"][i] else "no",
             fnum(d["crossing_time"][i]), f"{fnum(d['crossing_latitude'][i], 6)}, {fnum(d['crossing_longitude'][i], 6)}"]
            for i in range(len(d["crossed"]))]
    return "<h3>Destruct lines and the nominal IIP</h3>" + table(
        ["line", "IIP crosses it", "first crossing (s)", "where (lat, lon deg)"], rows)


# ----------------------------------------------------------------------------------------------


def build(args) -> Path:
    t_start = time.time()
    out = Path(args.out)
    figs = out / "figures"
    figs.mkdir(parents=True, exist_ok=True)
    r = read_results(args.results)
    a = None
    page = Page()
    if args.analysis:
        try:
            a = read_analysis(args.analysis)
        except Exception as e:  # noqa: BLE001
            page.problems.append(f"analysis file {args.analysis}: {e}")
            a = None
    runs_done = int(r.runs_done) if math.isfinite(r.runs_done) else len(r.runs.get("run", []))
    runs_planned = int(r.runs_planned) if math.isfinite(r.runs_planned) else runs_done
    n_imp = len(r.impacts["latitude"])
    title = args.title or f"Footprint report: campaign {r.campaign_name}"
    now = dt.datetime.now(dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    ends = r.runs.get("end", [])
    site_lat, site_lon = r.site

    # --- summary
    page.add('<p class="lead">What the campaign says about where the vehicle, its dropped stages and its '
             "breakup fragments come down, for the failure modes it sampled. Read the maps first, then the "
             "tables; every figure says what it shows and its units.</p>")
    cards = [("runs flown", f"{fint(runs_done)}" + (f" of {fint(runs_planned)}" if runs_planned != runs_done else ""), ""),
             ("ground impacts", fint(n_imp), ""),
             ("runs reaching orbit", f"{fint(sum(1 for e in ends if e == 'orbit'))}", ""),
             ("runs that broke up or were terminated",
              f"{fint(sum(1 for e in ends if e in ('breakup', 'terminated')))}", "")]
    if a is not None and a.casualty:
        total = float(np.asarray(a.casualty.get("total", np.nan)).reshape(-1)[0])
        limit = a.casualty.get("attrs", {}).get("collective_limit", 1e-4) or 1e-4
        label = "E<sub>c</sub> per flight" + (" (SYNTHETIC population)" if a.synthetic_population else "")
        verdict = "within" if total <= limit else "exceeds"
        cards.append((label, fnum(total) + f" <small>{verdict} {fnum(limit)}</small>", "ok" if total <= limit else "warn"))
    elif a is not None:
        cards.append(("E<sub>c</sub>", "no population grid", ""))
    else:
        cards.append(("analysis", "not given", "warn"))
    page.add('<div class="summary">' + "".join(
        f'<div class="card {cls}"><div class="v">{v}</div><div class="k">{k}</div></div>' for k, v, cls in cards) + "</div>")
    if a is None:
        page.add('<p class="note">This report was made from the campaign results file alone (no ANALYSIS.h5): it '
                 "has the impacts, ranges, counts and histories, but no sigma ellipses, containment contours, "
                 "impact probabilities or casualty expectation. Run <code>footprint analyze</code> and give "
                 "<code>--analysis</code> for those.</p>")
    if page.problems:
        pass

    # --- maps
    page.h2("maps", "1. Where things land: footprint maps")
    page.add("<p>Every impact of the campaign on the ground, coloured by when the run's failure happened. "
             "The first map shows the whole campaign, the second the launch area.</p>")
    page.fig(page.attempt("the footprint map", footprint_map, r, figs / "map_overview.png", a,
                          title=f"Impact footprint, whole campaign ({r.campaign_name})"))
    radius = near_site_radius_km(r) if n_imp else 50.0
    page.fig(page.attempt("the launch-area map", footprint_map, r, figs / "map_launch_area.png", a,
                          radius_km=radius, title=f"Impact footprint, launch area (within {radius:.0f} km of the site)"))

    if a is not None:
        page.add("<h3>Footprint of each body class</h3>")
        page.fig(page.attempt("the footprint panels", footprint_panels, a, figs / "footprints_class.png", "class"))
        real_windows = [l for l in a.windows.get("label", []) if l != "untimed"]
        if len(real_windows) > 1:
            page.add("<h3>Footprints by body class and failure-time window</h3>")
            page.fig(page.attempt("the footprint panels by window", footprint_panels, a,
                                  figs / "footprints_class_window.png", "class+window", 12))

    # --- ranges
    page.h2("ranges", "2. How far: impact ranges per body class")
    page.fig(page.attempt("the range histograms", range_histograms, r, figs / "ranges.png", a))
    page.add(impacts_by_class(r))

    # --- tables
    page.h2("tables", "3. Tables per failure mode and time window")
    page.add("<h3>Runs by outcome</h3>")
    page.add(runs_by_outcome(r))
    if a is not None and a.windows.get("label"):
        labels = a.windows["label"]
        w = a.impacts.get("window", np.zeros(0)).astype(int)
        md = a.impacts.get("mode", np.zeros(0)).astype(int)
        rows = []
        for mi, mname in enumerate(a.modes.get("name", [])):
            rows.append([E(mname)] + [fint(((md == mi) & (w == k)).sum()) if ((md == mi) & (w == k)).any()
                                      else "&middot;" for k in range(len(labels))] + [fint((md == mi).sum())])
        page.add("<h3>Impacts per failure mode and window</h3>")
        page.add(table(["failure mode"] + [E(l) for l in labels] + ["all"], rows,
                       caption=f"Impact counts; failure-time windows of the analysis ({E(Path(a.path).name)})."))
    else:
        page.add("<h3>Runs and impacts per failure mode and window</h3>")
        page.add(impacts_by_mode_window(r, failure_windows(r)))

    if a is not None and a.groups:
        conf = a.groups.get("attrs", {}).get("adequacy_confidence", 0.9)
        page.add("<h3>Footprints: ellipses and containment contours</h3>")
        page.add("<p>For each group of impacts: the mean impact point, the k-sigma ellipses of the impact "
                 "covariance in the local tangent plane (semi-axes a &times; b in km, major axis azimuth "
                 "clockwise from north; a bivariate normal puts 39.3 / 86.5 / 98.9 % inside 1 / 2 / 3 sigma) and "
                 "the empirical containment contours (kernel-density highest-density regions, no normality "
                 f"assumed). <sup>*</sup>: fewer runs than needed to show that fraction at {pct(conf, 0)} "
                 "confidence. &ndash;: too few impacts for an ellipse or contour.</p>")
        groupings = []
        for g in a.groups.get("grouping", []):
            if g not in groupings:
                groupings.append(g)
        names = {"class": "By body class", "class+mode": "By body class and failure mode",
                 "class+window": "By body class and failure-time window", "mode": "By failure mode",
                 "window": "By failure-time window", "all": "All impacts",
                 "class+mode+window": "By body class, failure mode and window"}
        for g in groupings:
            rows_idx = a.group_rows(g)
            if g == "class" or len(rows_idx) <= 12:
                page.add(f"<h3>{E(names.get(g, g))}</h3>")
                page.add(group_table(a, a.groups, rows_idx))
            else:  # long tables folded, open on a click (and in print)
                page.add(f"<details><summary>{E(names.get(g, g))} ({len(rows_idx)} groups)</summary>"
                         f"{group_table(a, a.groups, rows_idx)}</details>")
        if a.ship_hazard and a.ship_hazard.get("label"):
            att = a.ship_hazard.get("attrs", {})
            page.add(f"<h3>Ship hazard areas ({E(str(att.get('regulation', '14 CFR 450.133')))}: "
                     f"{pct(att.get('fraction', 0.97), 0)} containment of normal-flight debris)</h3>")
            page.add(group_table(a, a.ship_hazard, list(range(len(a.ship_hazard["label"])))))

    page.add("<h3>Is the campaign large enough?</h3>")
    if a is not None and "runs_needed" in a.groups:
        conf = a.groups.get("attrs", {}).get("adequacy_confidence", 0.9)
        rows = [[pct(p, 1), fint(n), pct(1 - p ** runs_done), "yes" if runs_done >= n else
                 '<span style="color:var(--warn)">no</span>'] for p, n in zip(a.groups["fractions"], a.groups["runs_needed"])]
    else:
        conf = 0.9
        rows = adequacy_rows(runs_done, conf)
    page.add(table(["containment fraction p", f"runs needed (none outside, {pct(conf, 0)} confidence)",
                    f"confidence with {fint(runs_done)} runs", "enough?"], rows,
                   caption="With no sample outside, N = ln(1 &minus; C) / ln(p) runs show containment p at confidence C "
                   "(852 runs for 99.73 % at 90 %)."))

    page.h2("casualty", "4. Casualty expectation and risk")
    if a is None:
        page.add('<p class="note info">Needs ANALYSIS.h5 (with a population grid).</p>')
    else:
        page.add(casualty_section(a))
        page.add(individual_risk_section(a))
        page.add(destruct_section(a))

    # --- trajectory and histories
    page.h2("trajectory", "5. The nominal trajectory")
    page.fig(page.attempt("the nominal trajectory", trajectory_plot, r, figs / "trajectory.png"))
    page.h2("attitude", "6. What failures do to the vehicle: attitude and rates")
    plot = page.attempt("the attitude histories", attitude_plot, r, figs / "attitude.png")
    if plot is None and not r.histories:
        page.add('<p class="note info">The results file keeps no run histories (campaign '
                 "<code>record.histories</code>).</p>")
    page.fig(plot)

    # --- thesis
    page.h2("thesis", "7. Vehicle mass properties (thesis Delta II case)")
    if args.thesis:
        page.add("<p>The Delta II of the thesis's Chapter 4 (configs/delta2-thesis.yaml: constant axial thrusts, no "
                 "guidance, KSC, 2004-06-15 16:40:30 UTC), flown by the engine for this report, plotted as the "
                 "thesis's Figs. 4-1 and 4-5 to 4-9. Geometry and dry masses are public approximate Delta II "
                 "figures (the thesis's were lost), so the shapes, not the exact values, are comparable.</p>")
        plots = page.attempt("the thesis mass-property plots", thesis_plots, args.thesis, figs) or []
        for p in plots:
            page.fig(p)
    else:
        page.add('<p class="note info">No thesis launch file given (<code>--thesis</code>).</p>')

    # --- specification
    page.h2("spec", "8. Campaign specification")
    page.add(f"<p>As stored in the results file ({E(Path(r.path).name)}, <code>/spec</code>). Mission file: "
             f"{E(r.mission_path or '?')}.</p>")
    page.add(f"<details open><summary>Campaign YAML</summary><pre class=\"yaml\">{E(r.campaign_yaml)}</pre></details>")
    page.add(f"<details><summary>Mission YAML (the base launch)</summary><pre class=\"yaml\">{E(r.mission_yaml)}</pre></details>")
    if a is not None:
        page.add("<details><summary>Analysis settings</summary>"
                 f"<pre class=\"yaml\">{E(a.analysis_yaml or '(defaults: no analysis config given)')}</pre></details>")

    # --- assemble
    version = args.software_version or r.software_version or "?"
    meta = [("campaign", E(r.campaign_name)),
            ("seed", f"{int(r.seed)}" if math.isfinite(r.seed) else "?"),
            ("runs", f"{fint(runs_done)} done of {fint(runs_planned)} planned"),
            ("impacts", fint(n_imp)),
            ("launch site", f"{E(r.site_name)} ({site_lat:.4f}&deg; N, {site_lon:.4f}&deg; E)"),
            ("report generated", E(now)),
            ("software", f"footprint {E(version)}" + (f" (results written by {E(r.software_version)})"
                                                       if r.software_version and r.software_version != version else "")),
            ("results file", E(str(Path(r.path).resolve()))),
            ("analysis file", E(str(Path(a.path).resolve())) if a is not None else "none (results only)")]
    if a is not None:
        pop = a.population
        badge = {"synthetic": '<span class="badge synthetic">SYNTHETIC</span>',
                 "real": '<span class="badge real">real</span>'}.get(pop, '<span class="badge none">none</span>')
        meta.append(("population data", badge))
    toc = "".join(f'<li><a href="#{k}">{E(t)}</a></li>' for k, t in page.toc)
    problems = ""
    if page.problems:
        problems = '<p class="note"><b>Parts of this report could not be produced:</b> ' + \
                   "; ".join(E(p) for p in page.problems) + "</p>"
    head = (f'<!DOCTYPE html>\n<html lang="en" data-images="pending"><head><meta charset="utf-8">'
            f'<meta name="viewport" content="width=device-width, initial-scale=1">'
            f"<title>{E(title)}</title><style>{CSS}</style></head><body>")
    header = ('<header class="top"><h1>' + E(title) + '</h1><div class="meta">' +
              "".join(f"<div>{k}: <b>{v}</b></div>" for k, v in meta) + "</div></header>")
    foot = (f"<footer>Made by <code>footprint report</code> (tools/report/make_report.py) in "
            f"{time.time() - t_start:.1f} s. {E(coastlines.describe('l'))}. Distances in km, times in s after "
            f"liftoff, angles in degrees, latitude geodetic (WGS84). "
            f'<span id="image-status">figures not checked (scripts off)</span>.</footer>')
    body = "\n".join(page.parts)
    doc = (head + header + f'<main><nav class="toc"><ul>{toc}</ul></nav>{problems}{body}{foot}</main>'
           f"<script>{CHECK_SCRIPT}</script></body></html>\n")
    index = out / "index.html"
    index.write_text(doc, encoding="utf-8")
    return index


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("results")
    p.add_argument("--analysis")
    p.add_argument("--thesis")
    p.add_argument("--out", required=True)
    p.add_argument("--title")
    p.add_argument("--software-version", default="")
    a = p.parse_args(argv)
    index = build(a)
    print(f"wrote {index} ({os.path.getsize(index) / 1e6:.1f} MB)")


if __name__ == "__main__":
    main()
