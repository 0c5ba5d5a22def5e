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
from plots.link_margin import link_margin_plot, read_link, sphere_map_plot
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


def table(headers, rows, cls="", caption=None, numeric_from=1, row_classes=None):
    """An HTML table; cells are already-escaped HTML strings. row_classes: a class per row ("" for none)."""
    out = [f'<table class="{cls}">']
    if caption:
        out.append(f"<caption>{caption}</caption>")
    out.append("<thead><tr>" + "".join(f"<th>{h}</th>" for h in headers) + "</tr></thead><tbody>")
    for k, r in enumerate(rows):
        cells = []
        for i, c in enumerate(r):
            cells.append(f'<td class="num">{c}</td>' if i >= numeric_from else f"<td>{c}</td>")
        rc = row_classes[k] if row_classes is not None and k < len(row_classes) else ""
        out.append((f'<tr class="{rc}">' if rc else "<tr>") + "".join(cells) + "</tr>")
    out.append("</tbody></table>")
    return "\n".join(out)


def scalar(d: dict, key, default=float("nan")) -> float:
    """A scalar dataset of an analysis group (0-D or 1-element array) as float."""
    v = d.get(key) if d else None
    if v is None:
        return default
    try:
        arr = np.asarray(v, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        return default
    return float(arr[0]) if arr.size else default


def interval(lo, hi, digits=3) -> str:
    """A 95 % interval as "[lo, hi]"."""
    return f"[{fnum(lo, digits)}, {fnum(hi, digits)}]"


PREDATES = "analysis file predates the probability model"

VERDICT_CLASS = {"within": "ok", "exceeds": "warn"}  # anything else ("undecided ...") is amber


def verdict_class(v: str) -> str:
    v = (v or "").strip()
    return VERDICT_CLASS.get(v, "undecided" if v else "")


def verdict_html(v: str, limit=None, empty="&ndash;") -> str:
    """A verdict of an estimate's 95 % interval against a limit, coloured (green within, red exceeds,
    amber undecided)."""
    v = (v or "").strip()
    if not v:
        return empty
    cls = verdict_class(v)
    words = {"within": "within", "exceeds": "exceeds"}.get(v, v)
    lim = f" {fnum(limit)}" if limit is not None and v in ("within", "exceeds") else ""
    return f'<span class="verdict {cls}">{E(words)}{lim}</span>'


# ----------------------------------------------------------------------------------------------
# page pieces

CSS = """
:root { --ink:#1d2733; --muted:#5b6776; --line:#d8dee6; --accent:#0b5394; --warn:#9c2a00; --ok:#1b6e3a; --amber:#a35f00; }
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
.card.undecided { border-left-color: var(--amber); }
.card.wide { grid-column: span 2; }
.card .ci { font-size: 14px; font-weight: 400; font-variant-numeric: tabular-nums; }
.card .v small { font-size: 13px; font-weight: 400; color: var(--muted); }
.card .src { font-size: 12px; font-weight: 400; color: var(--muted); line-height: 1.35; margin-top: 2px; }
.card .line2 { font-size: 13.5px; font-weight: 400; margin-top: 4px; padding-top: 4px; border-top: 1px dashed var(--line); }
.verdict { font-weight: 700; white-space: nowrap; }
.verdict.ok { color: var(--ok); }
.verdict.warn { color: var(--warn); }
.verdict.undecided { color: var(--amber); }
.badge { display: inline-block; padding: 1px 7px; border-radius: 3px; font-size: 12px; font-weight: 700;
         letter-spacing: .03em; vertical-align: middle; }
.badge.synthetic { background: #fde7c3; color: #7a4100; border: 1px solid #e0a64b; }
.badge.real { background: #d8f0de; color: #15532b; border: 1px solid #7cc08f; }
.badge.none { background: #eceff3; color: #4a5563; border: 1px solid #c3cad3; }
.note { background: #fff8e6; border: 1px solid #f0d9a0; padding: 8px 12px; font-size: 14px; margin: 10px 0; }
.note.info { background: #eef5fc; border-color: #bcd3ea; }
.note.alarm { background: #fdecea; border: 2px solid #c0392b; font-size: 15px; }
.note.alarm b.head { color: #9c2a00; display: block; font-size: 16px; margin-bottom: 2px; }
ul.assumptions { margin: 4px 0 0; padding-left: 20px; }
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
tr.exceeds td { background: #fde8e4; }
tr.undecided td { background: #fff4e0; }
tr.nominal td { background: #eef5fc; }
tr.total td { font-weight: 600; border-top: 2px solid #b9c3ce; }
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
        """A numbered section heading (1., 2., ... in order) and its table-of-contents entry."""
        title = f"{len(self.toc) + 1}. {title}"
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


def hazard_area_section(a: Analysis) -> str:
    """The vessel and aircraft hazard areas (/hazard_areas)."""
    if not a.hazard_areas:
        return ""
    rows = []
    for name, h in a.hazard_areas.items():
        n = len(h.get("rectangles", {}).get("south", []))
        rows.append([E(name), fnum(h["size"]), fnum(h["threshold"]), fnum(h["area"] / 1e6) if n else "none",
                     fnum(h["peak"]) if n else "&ndash;",
                     f"{fnum(h['time_start'])} &ndash; {fnum(h['time_end'])}" if n and np.isfinite(h["time_start"]) else "&ndash;",
                     fint(n)])
    return ("<h3>Vessel and aircraft hazard areas</h3>" +
            table(["kind", "size (m<sup>2</sup>)", "threshold (P of a hit per flight)", "area (km<sup>2</sup>)", "peak",
                   "active (s after liftoff)", "rectangles"], rows,
                  caption="Where the probability that casualty-capable debris hits a vessel (14 CFR 450.133(b)(2): 1e-5) or "
                  "an aircraft (450.133(d), 450.101(a)(4): 1e-6) of the given size exceeds the threshold, every flight "
                  "outcome weighted by its probability; the active window spans the impacts inside. The KML and GeoJSON "
                  "exports carry them as the layer hazard_areas."))


def fts_section(a: Analysis) -> str:
    """Which flight termination rule ended the runs of each failure mode (/fts), and their Ec."""
    t = a.fts
    if not t or "rule" not in t:
        return ""
    rows = []
    for i, rule in enumerate(t["rule"]):
        rows.append([E(t["mode"][i]), E(rule), fint(t["runs"][i]), fnum(t["probability"][i]), pct(t["share"][i]),
                     fnum(t["mean_delay"][i]) if np.isfinite(t["mean_delay"][i]) else "&ndash;",
                     fnum(t["ec_smoothed"][i]) if a.casualty else "&ndash;"])
    return ("<h3>Flight termination</h3>" +
            table(["failure mode", "rule that ended the run", "runs", "probability per flight", "share of the mode",
                   "mean time from the failure (s)", "E<sub>c</sub> of these runs (smoothed)"], rows,
                  caption="The rule each run violated first (the mission's <code>vehicle.fts</code>: body rate, the vacuum "
                  "IIP across a destruct line, a gate not passed in time; none: not terminated). The destruct follows "
                  "the rules' delay later, unless the flight ended first."))


def population_coverage(c: dict) -> str:
    """The population layers as used (the finest covering a point wins), the share of the
    casualty-capable impact probability each covers and the rest by land and water; the
    countries that contribute."""
    out = []
    ly = c.get("layers")
    if ly and "name" in ly:
        rows = []
        for i, name in enumerate(ly["name"]):
            extent = ("the globe" if ly["east"][i] - ly["west"][i] >= 359.9 or ly["east"][i] == ly["west"][i]
                      else f"{fnum(ly['south'][i], 4)} to {fnum(ly['north'][i], 4)} N, "
                           f"{fnum(ly['west'][i], 4)} to {fnum(ly['east'][i], 4)} E")
            rows.append([E(name) + (' <span class="badge synthetic">SYNTHETIC</span>' if ly["synthetic"][i] else ""),
                         E(ly["label"][i]), fnum(ly["cell_size"][i] * 3600) + '"', extent, pct(ly["share"][i]),
                         fint(ly["impacts"][i])])
        cov = c.get("coverage", {})
        land, water, unknown = (cov.get(k, 0.0) for k in ("uncovered_land", "uncovered_water", "uncovered_unknown"))
        rows.append(["outside every layer", "on land (" + E(Path(cov.get("land_mask", "") or "no land mask").name) + ") / "
                     "on water / not told", "", "", f"{pct(land)} / {pct(water)} / {pct(unknown)}",
                     fint(cov.get("uncovered_impacts", 0))])
        out.append(table(["population layer", "what it is", "cell", "extent read", "share of the impact probability",
                          "impacts"], rows, caption="Population layers, finest first: a point's people are those of the "
                          "finest layer covering it. Shares of the casualty-capable impact probability (the runs' "
                          "per-flight weights); while any share may fall on land no layer covers, the verdict cannot "
                          "be within."))
    ct = c.get("countries")
    if ct and "name" in ct and len(ct["name"]):
        total = float(np.nansum(ct["ec_smoothed"])) if "ec_smoothed" in ct else 0.0
        order = sorted(range(len(ct["name"])), key=lambda i: (-ct["ec_smoothed"][i], -ct["impact_probability"][i]))
        rows = []
        for i in order[:15]:
            if ct["ec_smoothed"][i] <= 0 and ct["impact_probability"][i] <= 0:
                continue
            rows.append([E(ct["name"][i]) + (f" ({E(ct['alpha_3'][i])})" if ct["alpha_3"][i] else ""),
                         fnum(ct["impact_probability"][i]), fint(ct["impacts"][i]), fnum(ct["ec"][i]),
                         fnum(ct["ec_smoothed"][i]), pct(ct["ec_smoothed"][i] / total) if total > 0 else "&ndash;"])
        out.append(table(["country", "impact probability per flight", "impacts", "E<sub>c</sub> (raw)",
                          "E<sub>c</sub> (smoothed)", "share (smoothed)"], rows,
                         caption="Where the casualty-capable debris lands and whose people it puts at risk, by country "
                         "(the country codes of the population layers; up to 15, largest smoothed E<sub>c</sub> first)."))
    return "".join(out)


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
    plabel = str(at.get("population_label", "") or "")
    out = [f"<p>{badge} Population: {E(str(at.get('population_file', a.header.get('population_file', '?'))))}"
           + (f" (<b>{E(plabel)}</b>)" if plabel else "") + ". "
           f"Casualty area per impact A<sub>c</sub> = (&radic;A<sub>fragment</sub> + &radic;A<sub>person</sub>)<sup>2</sup> "
           f"with A<sub>person</sub> = {fnum(at.get('person_area', 0.36))} m<sup>2</sup>; impacts below "
           f"{fnum(at.get('min_kinetic_energy', 15))} J not counted. Method: {E(str(at.get('method', '')))}.</p>"]
    if synthetic:
        out.append('<p class="note"><b>The population grid is synthetic</b> (a demonstration grid, not census '
                   "data): the E<sub>c</sub> figures below show the method, not the risk of a real launch.</p>")
    counted = (f"{fint(scalar(c, 'counted_impacts'))} / {fint(scalar(c, 'skipped_impacts'))}")
    if "estimate" in c:
        est, se = scalar(c, "estimate"), scalar(c, "estimate_standard_error")
        lo, hi = scalar(c, "estimate_lower95"), scalar(c, "estimate_upper95")
        verdict = str(at.get("verdict", "") or "")
        raw_verdict = str(at.get("raw_verdict", verdict) or "")
        primary_rows = []
        if "primary" in c:  # the density-based estimate, the verdict's
            bw = c.get("bandwidth_sensitivity", {})
            sens = "; ".join(f"{fnum(s_)}&times;: {fnum(e_)} {interval(l_, u_)}" for s_, e_, l_, u_ in
                             zip(bw.get("scale", []), bw.get("ec", []), bw.get("lower95", []), bw.get("upper95", [])))
            primary_rows = [
                ["<b>E<sub>c</sub>, primary</b>: the kernel-smoothed impact probability of each body class, failure mode and "
                 "window integrated over the population (14 CFR 450.121(c))", "<b>" + fnum(scalar(c, "primary")) + "</b>"],
                ["its 95 % interval: the stratified interval, widened to cover the same estimate at half and twice the "
                 "fitted bandwidths (" + sens + ")", interval(scalar(c, "primary_lower95"), scalar(c, "primary_upper95"))],
                ["<b>verdict</b> (the primary interval against the limit: within = upper bound &le; limit, exceeds = lower "
                 "bound &gt; limit)", verdict_html(verdict, limit)],
            ]
        rows = primary_rows + [
            [("cross-check: " if primary_rows else "") + "E<sub>c</sub>, all failure modes (casualties per flight; Monte Carlo estimate with "
             f"{E(a.weighting or '?')} weights, raw population cells, all people in the open)", fnum(est)],
            ["standard error" + (" (stratified)" if a.weighting == "stratified" else ""), fnum(se)],
            ["95 % interval (normal" + (", its upper bound with the zero-count bound of the strata in which every run "
                                        "gave 0: " + fnum(scalar(c, "estimate_zero_bound")) if "estimate_zero_bound" in c
                                        and scalar(c, "estimate_zero_bound") > 0 else "") + ")", interval(lo, hi)],
            ["E<sub>c</sub> with the kernel-smoothed impact probability" +
             (" (95 % interval " + interval(scalar(c, "smoothed_estimate_lower95"), scalar(c, "smoothed_estimate_upper95")) + ")"
              if "smoothed_estimate_lower95" in c else ""), fnum(total_s)],
            ["verdict of the raw estimate" if primary_rows else "verdict (the 95 % interval against the limit: within = "
             "upper bound &le; limit, exceeds = lower bound &gt; limit)", verdict_html(raw_verdict, limit)],
            ["14 CFR 450.101 collective limit", fnum(limit)],
        ]
        classes = [""] * len(rows)
        row_of_verdict = 2 if primary_rows else 4
        if "sheltered" in c:
            s_lo, s_hi = scalar(c, "sheltered_lower95"), scalar(c, "sheltered_upper95")
            rows += [["E<sub>c</sub> with the sheltering model (people under roofs, see below)",
                      fnum(scalar(c, "sheltered"))],
                     ["&nbsp;&nbsp;standard error / 95 % interval",
                      f"{fnum(scalar(c, 'sheltered_standard_error'))} / {interval(s_lo, s_hi)}"],
                     ["&nbsp;&nbsp;verdict (sheltered)", verdict_html(str(at.get("sheltered_verdict", "") or ""), limit)]]
            classes += ["", "", ""]
        rows.append(["impacts counted / skipped (below the energy threshold)", counted])
        classes.append("")
        classes[row_of_verdict] = {"exceeds": "exceeds"}.get(verdict, "undecided" if verdict and verdict != "within" else "")
        out.append(table(["quantity", "value"], rows, row_classes=classes,
                         caption="Collective casualty expectation" + (" (SYNTHETIC population)" if synthetic else "")))
    else:
        out.append(table(["quantity", "value"], [
            ["E<sub>c</sub>, all failure modes (casualties per flight, raw cell counts)", fnum(total)],
            ["E<sub>c</sub> with the kernel-smoothed impact probability", fnum(total_s)],
            ["14 CFR 450.101 collective limit", fnum(limit)],
            ["within the limit (raw)", '<b style="color:var(--ok)">yes</b>' if within else
             '<b style="color:var(--warn)">NO</b>'],
            ["impacts counted / skipped (below the energy threshold)", counted],
        ], caption="Collective casualty expectation" + (" (SYNTHETIC population)" if synthetic else "")))
        out.append(f'<p class="note info">No standard error, interval or verdict: the {PREDATES} (a raw sum '
                   "with every run weighing probability_scale / N).</p>")
    assumptions = str(at.get("assumptions", "") or "")
    if assumptions:
        items = [x.strip() for x in assumptions.split("; ") if x.strip()]
        out.append('<div class="note info"><b>Assumptions of the casualty model</b> (<code>/casualty</code> '
                   'attribute <code>assumptions</code>):<ul class="assumptions">' +
                   "".join(f"<li>{E(x)}</li>" for x in items) + "</ul></div>")
    sh = c.get("sheltering")
    if sh and "name" in sh:
        rows = [[E(sh["name"][i]), fnum(sh.get("min_density", [np.nan] * 99)[i]),
                 pct(sh.get("open", [np.nan] * 99)[i]), pct(sh.get("light", [np.nan] * 99)[i]),
                 pct(sh.get("heavy", [np.nan] * 99)[i])] for i in range(len(sh["name"]))]
        out.append(table(["population cell category", "from (people/km<sup>2</sup>)", "in the open",
                          "under a light roof", "under a heavy roof"], rows,
                         caption="Sheltering model of the sheltered E<sub>c</sub>: a light roof stops debris below "
                         f"{fnum(at.get('light_roof_energy', np.nan))} J, a heavy roof below "
                         f"{fnum(at.get('heavy_roof_energy', np.nan))} J."))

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

    out.append(population_coverage(c))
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
    n = len(ir["risk"])
    name = lambda i: E(ir["name"][i] if "name" in ir and i < len(ir["name"]) else str(i))  # noqa: E731
    where = lambda i: f"{fnum(ir['latitude'][i], 6)}, {fnum(ir['longitude'][i], 6)}"  # noqa: E731
    if "verdict" in ir and "upper95" in ir:
        rows, classes = [], []
        for i in range(n):
            v = ir["verdict"][i] if i < len(ir["verdict"]) else ""
            rows.append([name(i), where(i), fnum(ir["risk"][i]), fnum(ir.get("standard_error", [np.nan] * n)[i]),
                         interval(ir.get("lower95", [np.nan] * n)[i], ir["upper95"][i]), verdict_html(v)])
            classes.append({"exceeds": "exceeds"}.get(v, "undecided" if v and v != "within" else ""))
        return "<h3>Individual risk</h3>" + table(
            ["point", "lat, lon (deg)", "P(casualty) per flight", "standard error", "95 % interval",
             f"verdict vs {fnum(limit)}"], rows, row_classes=classes,
            caption=f"Individual probability of casualty of a person at each point "
            f"({E(str(ir.get('attrs', {}).get('regulation', '14 CFR 450.101(a)(1)(ii)')))}); within: the 95 % upper "
            "bound is within the limit.")
    rows = [[name(i), where(i), fnum(ir["risk"][i]),
             "yes" if ir["risk"][i] <= limit else "<b style='color:var(--warn)'>NO</b>"] for i in range(n)]
    return ("<h3>Individual risk</h3>" + table(["point", "lat, lon (deg)", "P(casualty) per flight",
                                                f"&le; {fnum(limit)}"], rows) +
            f'<p class="note info">No interval or verdict per point: the {PREDATES}.</p>')


def sources_section(a: Analysis, top=5) -> str:
    """The dominant contributors to Ec (14 CFR 450.115(b)(2)): per kind (phase, class, mode) the top few
    with their Ec, standard error and share of the total."""
    c = a.casualty
    if not c:
        return ""
    src = c.get("sources")
    out = ["<h3>Dominant risk sources</h3>"]
    if not src or "ec" not in src or "kind" not in src:
        out.append(f'<p class="note info">No risk-source breakdown: the {PREDATES} (see the E<sub>c</sub> '
                   "breakdowns by mode, window and class above).</p>")
        return "\n".join(out)
    reg = src.get("attrs", {}).get("regulation", "14 CFR 450.115(b)(2)")
    if not len(src["ec"]):
        out.append(f'<p class="note info">No risk source listed ({E(str(reg))}): no counted impact falls on a '
                   "populated cell (E<sub>c</sub> = 0 in this sample).</p>")
        return "\n".join(out)
    out.append(f"<p>The largest contributors to E<sub>c</sub> per flight ({E(str(reg))}): by flight phase (the "
               "nominal flight's drops are their own source), by body class (the hazard) and by failure mode; the "
               f"{top} largest of each, the others summed." +
               (" Standard errors are stratified." if a.weighting == "stratified" else "") + "</p>")
    kinds = []
    for k in src["kind"]:
        if k not in kinds:
            kinds.append(k)
    order = {"phase": 0, "class": 1, "mode": 2}
    kinds.sort(key=lambda k: order.get(k, 9))
    titles = {"phase": "flight phase", "class": "body class (hazard)", "mode": "failure mode"}
    ec, se, share = src["ec"], src.get("standard_error", np.full(len(src["ec"]), np.nan)), \
        src.get("share", np.full(len(src["ec"]), np.nan))
    names = src.get("name", [""] * len(ec))
    out.append('<div class="grid2">')
    for k in kinds:
        idx = [i for i, x in enumerate(src["kind"]) if x == k and i < len(ec)]
        idx.sort(key=lambda i: -ec[i] if math.isfinite(ec[i]) else 0.0)
        rows = [[E(names[i]), fnum(ec[i]), fnum(se[i]), pct(share[i])] for i in idx[:top]]
        rest = idx[top:]
        if rest:
            rows.append([f"<i>{len(rest)} others</i>", fnum(sum(ec[i] for i in rest)),
                         # phases and modes are disjoint sets of strata (independent); classes share runs
                         fnum(math.sqrt(sum(se[i] ** 2 for i in rest))) if k in ("phase", "mode") else "&nbsp;",
                         pct(sum(share[i] for i in rest))])
        out.append(table([E(titles.get(k, k)), "E<sub>c</sub> per flight", "standard error", "share of E<sub>c</sub>"],
                         rows, caption=f"By {E(titles.get(k, k))}"))
    out.append("</div>")
    return "\n".join(out)


def _phase_order(st: dict, failure: list[int]) -> list[str]:
    """The flight phases of the failure strata in time order (their start, then first appearance)."""
    first: dict[str, tuple[float, int]] = {}
    for i in failure:
        ph = st["phase_name"][i] if "phase_name" in st else ""
        t0 = float(st.get("start", np.full(i + 1, np.nan))[i])
        if ph not in first:
            first[ph] = (t0 if math.isfinite(t0) else math.inf, i)
        else:
            first[ph] = (min(first[ph][0], t0) if math.isfinite(t0) else first[ph][0], first[ph][1])
    return sorted(first, key=lambda p: first[p])


def strata_section(a: Analysis) -> str:
    """The probability model: the strata (failure mode x flight phase, and the nominal flight), their
    probabilities, runs and weights, the conditional Ec of each against 14 CFR 450.101(c)(2), and a
    per-phase summary."""
    if not a.has_probability_model:
        return (f'<p class="note info">No probability model: the {PREDATES} (it has no <code>/strata</code>). '
                "Every run weighed probability_scale / N, so the campaign's sampling mix was read as per-flight "
                "probabilities.</p>")
    st = a.strata
    at = st.get("attrs", {})
    n = len(st["probability"])
    col = lambda k, fill=np.nan: st[k] if k in st else ([""] * n if fill == "" else np.full(n, fill))  # noqa: E731
    label, phase, mode, verdict = col("label", ""), col("phase_name", ""), col("mode_name", ""), col("verdict", "")
    prob, runs, planned, errors, weight = col("probability"), col("runs"), col("planned"), col("errors", 0.0), col("weight")
    start, end = col("start"), col("end")
    nominal = col("nominal", 0.0)
    has_ec = "conditional_ec" in st
    cec, cse, cup, ec = col("conditional_ec"), col("conditional_ec_standard_error"), col("conditional_ec_upper95"), col("ec")
    clo, raw_cec, raw_cup = col("conditional_ec_lower95"), col("raw_conditional_ec"), col("raw_conditional_ec_upper95")
    raw_verdict = col("raw_verdict", "")
    has_raw = "raw_conditional_ec" in st
    climit = at.get("conditional_limit", 1e-3) or 1e-3
    weighting = a.weighting or "?"
    out = []
    if weighting == "stratified":
        out.append("<p>The campaign is a stratified Monte Carlo sample of the vehicle's probability model: each "
                   "stratum <i>s</i> is a failure mode in a flight phase (and the nominal flight), with its "
                   "probability per flight P(<i>s</i>); the nominal stratum has 1 &minus; P<sub>f</sub>. Each of a "
                   "stratum's <i>n<sub>s</sub></i> usable runs weighs P(<i>s</i>) / <i>n<sub>s</sub></i>, so every "
                   "impact probability, E<sub>c</sub> and risk in this report is a per-flight figure. The "
                   "conditional E<sub>c</sub> of a stratum is its expected casualties given that failure, on the "
                   "primary estimator (each run's impact densities over the population, the interval widened over "
                   "the bandwidths halved and doubled), with the raw Monte Carlo mean beside it as the cross-check; "
                   f"{E(str(at.get('regulation', '14 CFR 450.101(c)(2)')))}. P<sub>f</sub> = {fnum(a.pf)} per "
                   "flight (its source in the note below).</p>")
    else:
        out.append('<p class="note alarm"><b class="head">No probability model in these weights (weighting: '
                   f'{E(weighting)})</b>{E(str(a.header.get("weight_note", "") or ""))}.</p>')
    note = str(a.header.get("weight_note", "") or "")
    if note and weighting == "stratified":
        out.append(f'<p class="note info"><b>Weights</b> (the analysis file\'s <code>weight_note</code>): {E(note)}.</p>')
    elif weighting == "stratified":
        out.append(f'<p class="note info"><b>P<sub>f</sub> source:</b> {E(str(at.get("pf_source", "") or "not given"))}.</p>')
    missing = float(at.get("missing_probability", 0.0) or 0.0)
    if missing > 0:
        out.append(f'<p class="note alarm"><b class="head">Strata without runs</b>Strata of total probability '
                   f"{fnum(missing)} per flight have no usable run in this file: every estimate leaves them out "
                   "(a lower bound) and no verdict can be <i>within</i>.</p>")

    # the strata table: the nominal first, then the file's order (phase by phase, modes within)
    order = sorted(range(n), key=lambda i: (0 if nominal[i] == 1 else 1, i))
    headers = ["stratum", "phase", "failure time (s)", "P(s) per flight", "runs", "weight P(s)/n<sub>s</sub>"]
    if has_ec:
        headers += ["conditional E<sub>c</sub><br>E[C | s]", "standard error", "95 % interval",
                    "E<sub>c</sub> share per flight<br>P(s) E[C | s]", f"verdict vs {fnum(climit)}<br>(450.101(c)(2))"]
        if has_raw:
            headers += ["raw E[C | s]<br>(95 % upper)", "raw verdict"]
    rows, classes = [], []
    for i in order:
        is_nom = nominal[i] == 1
        span = "&ndash;" if is_nom or not (math.isfinite(start[i]) and math.isfinite(end[i]) and end[i] > start[i]) else \
            f"{start[i]:.0f}&ndash;{end[i]:.0f}"
        r_cell = fint(runs[i])
        if math.isfinite(planned[i]) and planned[i] != runs[i]:
            r_cell += f" <small>of {fint(planned[i])}</small>"
        if math.isfinite(errors[i]) and errors[i] > 0:
            r_cell += f" <small>({fint(errors[i])} errors)</small>"
        row = [E(label[i]) + (" <small>(no failure)</small>" if is_nom else ""),
               "&ndash;" if is_nom else E(phase[i]), span, fnum(prob[i]), r_cell, fnum(weight[i])]
        v = verdict[i] if i < len(verdict) else ""
        if has_ec:
            empty = "n/a (nominal)" if is_nom else "&ndash;"
            interval = f"[{fnum(clo[i])}, {fnum(cup[i])}]" if math.isfinite(clo[i]) else f"&le; {fnum(cup[i])}"
            row += [fnum(cec[i]), fnum(cse[i]), interval, fnum(ec[i]), verdict_html(v, None, empty)]
            if has_raw:
                rv = raw_verdict[i] if i < len(raw_verdict) else ""
                row += [f"{fnum(raw_cec[i])} <small>({fnum(raw_cup[i])})</small>", verdict_html(rv, None, empty)]
        rows.append(row)
        no_runs = prob[i] > 0 and runs[i] == 0
        classes.append("nominal" if is_nom else "exceeds" if v == "exceeds" else
                       "undecided" if (v and v != "within") or no_runs else "")
    caption = (f"{n} strata of the probability model ({E(weighting)} weights; /strata). Highlighted: "
               "<span class='verdict warn'>exceeds</span> the conditional limit (95 % lower bound above it), "
               "<span class='verdict undecided'>undecided</span> (the interval straddles it, or no runs).")
    tbl = table(headers, rows, cls="groups", caption=caption, numeric_from=2, row_classes=classes)
    if n > 40:
        out.append(f"<details open><summary>Strata ({n})</summary><div class=\"scroll\">{tbl}</div></details>")
    else:
        out.append(f'<div class="scroll">{tbl}</div>')
    if has_ec:
        nex = sum(1 for i in range(n) if verdict[i] == "exceeds")
        nund = sum(1 for i in range(n) if verdict[i] and verdict[i] not in ("within", "exceeds"))
        nfail = sum(1 for i in range(n) if nominal[i] != 1 and verdict[i])
        if nfail:
            out.append(f"<p>Of {nfail} failure strata, <span class='verdict warn'>{nex} exceed</span> the conditional "
                       f"limit {fnum(climit)} and <span class='verdict undecided'>{nund} are undecided</span> at "
                       "95 %" + (f" (the raw cross-check: {sum(1 for i in range(n) if raw_verdict[i] == 'exceeds')} "
                                 f"exceed, {sum(1 for i in range(n) if raw_verdict[i] and raw_verdict[i] not in ('within', 'exceeds'))}"
                                 " undecided; a raw stratum whose runs all missed people is bounded only by the rule of "
                                 "three)" if has_raw else "") + ".</p>")

    # the per-phase summary
    failure = [i for i in range(n) if nominal[i] != 1]
    if weighting == "stratified" and failure:
        total_ec = float(np.nansum(ec)) if has_ec else np.nan
        rows, classes, cum = [], [], 0.0
        for ph in _phase_order(st, failure):
            idx = [i for i in failure if phase[i] == ph]
            p_ph = float(sum(prob[i] for i in idx))
            cum += p_ph
            t0 = min((start[i] for i in idx if math.isfinite(start[i])), default=np.nan)
            t1 = max((end[i] for i in idx if math.isfinite(end[i])), default=np.nan)
            row = [E(ph), f"{t0:.0f}&ndash;{t1:.0f}" if math.isfinite(t0) and math.isfinite(t1) and t1 > t0 else "&ndash;",
                   fint(len(idx)), fint(sum(runs[i] for i in idx)), fnum(p_ph), fnum(cum),
                   pct(p_ph / a.pf) if math.isfinite(a.pf) and a.pf > 0 else "&ndash;"]
            if has_ec:
                e_ph = float(np.nansum([ec[i] for i in idx]))
                worst = max(idx, key=lambda i: cup[i] if math.isfinite(cup[i]) else -1.0)
                nex = sum(1 for i in idx if verdict[i] == "exceeds")
                row += [fnum(e_ph), pct(e_ph / total_ec) if total_ec > 0 else "&ndash;",
                        f"{fnum(cup[worst])} <small>({E(mode[worst])})</small>", f"{nex} of {len(idx)}"]
                classes.append("exceeds" if nex else "")
            else:
                classes.append("")
            rows.append(row)
        nom = [i for i in range(n) if nominal[i] == 1]
        tot = ["<b>all failure strata</b>", "&nbsp;", fint(len(failure)), fint(sum(runs[i] for i in failure)),
               fnum(cum), "&nbsp;", pct(cum / a.pf) if math.isfinite(a.pf) and a.pf > 0 else "&ndash;"]
        if has_ec:
            e_f = float(np.nansum([ec[i] for i in failure]))
            tot += [fnum(e_f), pct(e_f / total_ec) if total_ec > 0 else "&ndash;", "&nbsp;",
                    f"{sum(1 for i in failure if verdict[i] == 'exceeds')} of {len(failure)}"]
        rows.append(tot)
        classes.append("total")
        if nom:
            i = nom[0]
            r = ["nominal flight (no failure)", "&nbsp;", "1", fint(runs[i]), fnum(prob[i]), "&nbsp;", "&nbsp;"]
            if has_ec:
                r += [fnum(ec[i]), pct(ec[i] / total_ec) if total_ec > 0 else "&ndash;", fnum(cup[i]), "&nbsp;"]
            rows.append(r)
            classes.append("nominal")
        headers = ["flight phase", "failure time (s)", "strata", "runs", "P(phase) per flight",
                   "cumulative P(failure by its end)", "share of P<sub>f</sub>"]
        if has_ec:
            headers += ["E<sub>c</sub> per flight", "share of E<sub>c</sub>", "worst conditional E<sub>c</sub><br>"
                        "(95 % upper bound)", "strata exceeding"]
        out.append("<h3>Per flight phase</h3>")
        out.append(table(headers, rows, row_classes=classes,
                         caption="P(phase) = the sum of the probabilities of the failure strata in the phase; "
                         f"cumulative over the phases in time order (it ends at P<sub>f</sub> = {fnum(a.pf)})."))
    return "\n".join(out)


def read_sampling(path: str):
    """/sampling of a results file flown with --until-decided (None for a campaign of one allocation)."""
    import h5py
    with h5py.File(path, "r") as f:
        if "sampling" not in f:
            return None
        g = f["sampling"]
        read = lambda grp: {k: (np.array([x.decode() if isinstance(x, bytes) else x for x in grp[k][()].ravel()])  # noqa: E731
                                if grp[k].dtype.kind in "OS" else grp[k][()].ravel()) for k in grp}
        return {"attrs": {k: (v.decode() if isinstance(v, bytes) else v) for k, v in g.attrs.items()},
                "looks": read(g["looks"]), "tests": read(g["tests"]), "blocks": read(g["blocks"])}


def sampling_section(q) -> str:
    """Sequential sampling: the looks, each round's runs, and how each test was decided."""
    at, looks, tests, blocks = q["attrs"], q["looks"], q["tests"], q["blocks"]
    n_looks = len(looks["look"])
    stopped = str(at.get("stopped", ""))
    out = [f"<p>The campaign was flown until decided (<code>footprint run --until-decided</code>): a first round of "
           f"the campaign's own allocation, then rounds of at most {fint(at.get('round_runs', np.nan))} runs allocated "
           "to the strata by Neyman allocation from the looks so far, to the tests still open, within a budget of "
           f"{fint(at.get('budget', np.nan))} runs. Look <i>k</i> decides at the two-sided level "
           f"&alpha;<sub>k</sub> = {fnum(at.get('alpha', 0.05))} &middot; 6 / (&pi;<sup>2</sup> <i>k</i><sup>2</sup>), "
           "so that the chance of any wrong decision over all looks stays under &alpha; (stopping at the first 95 % "
           "interval that clears a limit would not: ten such looks err about 19 % of the time); a decided test keeps "
           "its decision. "
           + ("<b>Every test was decided</b>" if stopped == "decided" else
              f'<span class="verdict undecided">stopped: {E(stopped)}</span>, tests still open')
           + f" after {n_looks} looks and {fint(looks['runs'][-1])} runs.</p>"]
    rows = []
    for i in range(n_looks):
        rows.append([fint(looks["look"][i]), fint(looks["runs"][i]), fnum(looks["alpha"][i]), fnum(looks["ec"][i]),
                     f"[{fnum(looks['ec_lower'][i])}, {fnum(looks['ec_upper'][i])}]",
                     verdict_html(str(looks["ec_decision"][i]).replace("open", "undecided")),
                     fint(looks["strata_open"][i]), fint(looks["strata_within"][i]), fint(looks["strata_exceeds"][i])])
    out.append(table(["look", "runs", "&alpha;<sub>k</sub>", "primary E<sub>c</sub>", "interval at &alpha;<sub>k</sub>",
                      "collective test", "conditional: open", "within", "exceed"], rows, numeric_from=1,
                     caption="/sampling/looks of the results file; a decided test's interval is the one of the look "
                     "that decided it."))
    per_round = {}
    for r, n in zip(blocks["round"], blocks["runs"]):
        per_round[int(r)] = per_round.get(int(r), 0) + int(n)
    decided = [i for i in range(len(tests["name"])) if tests["decision"][i] != "open"]
    rows = [[E(str(tests["name"][i])), verdict_html(str(tests["decision"][i]).replace("open", "undecided")),
             fint(tests["decided_at"][i]) if tests["decided_at"][i] > 0 else "&ndash;",
             f"[{fnum(tests['lower'][i])}, {fnum(tests['upper'][i])}]", fnum(tests["limit"][i])]
            for i in range(len(tests["name"]))]
    out.append(f"<p>Runs per round: {', '.join(f'{k}: {fint(v)}' for k, v in sorted(per_round.items()))}; "
               f"{len(decided)} of {len(tests['name'])} tests decided.</p>")
    tbl = table(["test", "decision", "at look", "interval at that look's level", "limit"], rows, numeric_from=2,
                caption="/sampling/tests: the collective E<sub>c</sub> against its limit and each failure stratum's "
                "conditional E<sub>c</sub> against the conditional limit.")
    out.append(f"<details><summary>The tests ({len(tests['name'])})</summary><div class=\"scroll\">{tbl}</div></details>")
    return "\n".join(out)


def link_section(links) -> str:
    """The FTS command link along each flight of the LINK.h5 files: time below the thresholds,
    when it first fell below the worst case, and each link's view and margin."""
    nominal = float(links[0]["attrs"].get("nominal_margin_db", 12)) if links else 12.0
    worst = float(links[0]["attrs"].get("worst_case_margin_db", 6)) if links else 6.0
    out = [f"<p>The margins of the range's radio links along the recorded flights (<code>footprint link</code>, "
           "from each sample's position and attitude: Earth blockage and the stations' masks, the vehicle antennas' "
           "gain along the line of sight, free-space path loss and the plume). 14 CFR 417.303(i) and 417.309(f) ask "
           f"the flight termination system's command signal {fnum(nominal)} dB above the receiver's threshold under "
           f"nominal conditions and {fnum(worst)} dB in the worst case; App. D, D417.25(b) over 95 % of the radiation "
           "sphere. A time out of every command station's view counts as below both.</p>"]
    cov = {k: v for l in links for k, v in l.get("coverage", {}).items()}
    if cov:
        out.append("<p>D417.25(b): the gain each link's vehicle antennas, combined as the link combines them, exceed "
                   "over 95 % of the sphere: " + ", ".join(f"{E(k)} {fnum(v)} dBi" for k, v in cov.items()) + ".</p>")
    rows, classes = [], []
    for l in links:
        for name, fl in l["flights"].items():
            span = float(fl["time"][-1] - fl["time"][0]) if len(fl["time"]) else 0.0
            per_link = []
            for k, d in fl["links"].items():
                if d["role"] != "command":
                    continue
                seen = d["visible"] == 1
                low = float(np.min(d["margin"][seen])) if seen.any() else np.nan
                per_link.append(f"{E(k)} ({E(d['far_end'])}): {'in view, min ' + fnum(low) + ' dB' if seen.any() else 'never in view'}")
            ff = fl["first_fail"]
            rows.append([E(Path(l["path"]).name), E(name), fnum(span), fnum(fl["below_nominal"]), fnum(fl["below_worst"]),
                         fnum(ff) if math.isfinite(ff) else "never", "<br>".join(per_link)])
            classes.append("exceeds" if math.isfinite(ff) else "")
    out.append(table(["file", "flight", "flight (s)", f"command below {fnum(nominal)} dB (s)",
                      f"below {fnum(worst)} dB (s)", f"first below {fnum(worst)} dB (s)", "command links"],
                     rows, numeric_from=2, row_classes=classes,
                     caption="Highlighted: a flight whose best command margin fell below the worst-case threshold."))
    return "\n".join(out)


def command_link_section(a: Analysis) -> str:
    """The FTS command link in every run of the campaign (/command_link of the analysis): per failure
    mode and per stratum, the weighted share of runs whose best command margin held until the
    destruct or the end of the flight, how many destructs fell due and were received, and the
    runs whose command was lost with their Ec."""
    c = a.command_link if a is not None else None
    if not c or "label" not in c.get("modes", {}):
        return ""
    at = c["attrs"]
    nominal, worst, closes = (float(at.get(k, d)) for k, d in
                              (("nominal_margin_db", 12), ("worst_case_margin_db", 6), ("closes_at_db", 0)))
    loop = float(at.get("in_the_loop", 0)) == 1
    lost, lost_ec, share = float(at.get("lost", 0)), float(at.get("lost_ec_smoothed", 0)), float(at.get("lost_ec_share", np.nan))
    out = ["<p>The campaign's <code>link</code> section evaluates the command uplinks along every run as it flies "
           f"(the best command link's margin on a fixed grid, from liftoff until the destruct or the vehicle's end). "
           + ("<b>The link is in the loop</b>: a destruct takes effect only if the vehicle receives the command "
              f"(margin &ge; {fnum(closes)} dB) when it is due or within the retry window; otherwise the vehicle flies on "
              "unterminated and its debris falls where that flight takes it."
              if loop else "The link is observed only: every destruct takes effect as the rules command it.")
           + "</p>"]
    if loop:
        out.append(f"<p><b>{fint(lost)}</b> runs could not be terminated (command lost), probability "
                   f"{fnum(float(at.get('lost_probability', 0)))} per flight; their E<sub>c</sub> "
                   f"{fnum(lost_ec) if a.casualty else '&ndash;'} (smoothed)"
                   + (f", {pct(share)} of the raw total" if math.isfinite(share) else "") + ".</p>")
    def rows_of(t):
        rows, classes = [], []
        for i, label in enumerate(t["label"]):
            rs = t["received_share"][i]
            rows.append([E(label), fint(t["runs"][i]), fnum(t["probability"][i]), pct(t["closed_share"][i]),
                         pct(t["worst_case_share"][i]), pct(t["nominal_share"][i]), fint(t["commanded"][i]),
                         pct(rs) if math.isfinite(rs) else "&ndash;", fint(t["lost"][i]),
                         fnum(t["lost_ec_smoothed"][i]) if a.casualty else "&ndash;",
                         pct(t["out_of_view_share"][i]),
                         f"{fint(t['worst_run'][i])} ({fnum(t['worst_margin'][i])} dB)" if math.isfinite(t["worst_margin"][i])
                         else "&ndash;"])
            classes.append("exceeds" if t["lost"][i] > 0 else "")
        return rows, classes
    head = ["", "runs", "probability per flight", f"held &ge; {fnum(closes)} dB", f"&ge; {fnum(worst)} dB",
            f"&ge; {fnum(nominal)} dB", "destructs due", "received when due", "lost", "E<sub>c</sub> of the lost (smoothed)",
            "out of every view at some time", "deepest dropout in view: run (dB)"]
    rows, classes = rows_of(c["modes"])
    out.append(table(["failure mode"] + head[1:], rows, numeric_from=1, row_classes=classes,
                     caption="Per failure mode over its phases, shares weighted by the probability model. Held: the best "
                     "command margin never fell below the threshold until the destruct or the end of the vehicle's "
                     "flight (a time out of every command station's view counts as below). The deepest dropout: "
                     "the run with the least margin while a command station saw it (the antennas' nulls, the attitude, "
                     "the plume), the station coverage apart; the main job re-flies it. Highlighted: a mode with runs "
                     "whose command was lost."))
    rows, classes = rows_of(c["strata"])
    out.append("<details><summary>Per stratum (failure mode and phase)</summary><div class=\"scroll\">"
               + table(["stratum"] + head[1:], rows, numeric_from=1, row_classes=classes) + "</div></details>")
    return "\n".join(out)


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
# the summary cards


def population_label(a: Analysis) -> str:
    """The population grid's badge and file name, as on the casualty section."""
    at = a.casualty.get("attrs", {}) if a.casualty else {}
    f = at.get("population_file", a.header.get("population_file", "")) or ""
    label = str(at.get("population_label", "") or "")
    badge = '<span class="badge synthetic">SYNTHETIC</span>' if a.synthetic_population else \
        '<span class="badge real">real</span>'
    name = E(", ".join(Path(x).name for x in str(f).split("; "))) if f else "?"
    return f"{badge} population: " + (f"<b>{E(label)}</b> ({name})" if label else name)


def summary_cards(a: Analysis | None) -> list[tuple[str, str, str]]:
    """The first cards of the summary: Ec per flight with its interval and verdict, then P_f and the
    weighting. (label HTML, value HTML, class) each; the value may hold several lines."""
    if a is None:
        return [("analysis", "not given", "warn")]
    cards = []
    c = a.casualty
    if c:
        at = c.get("attrs", {})
        limit = at.get("collective_limit", 1e-4) or 1e-4
        label = ("E<sub>c</sub> per flight" + (" (SYNTHETIC population)" if a.synthetic_population else "") +
                 f" against the 14 CFR 450.101 limit {fnum(limit)}<br>{population_label(a)}")
        if "estimate" in c:
            v = str(at.get("verdict", "") or "")
            words = {"within": f"within {fnum(limit)}", "exceeds": f"exceeds {fnum(limit)}"}.get(v, E(v or "no verdict"))
            if " (" in words:  # "undecided (why)": the reason on its own, smaller line
                head, why = words.split(" (", 1)
                words = f'{head}<br><small>({why}</small>'
            key = "primary" if "primary" in c else "estimate"  # the verdict's estimate
            value = (f"{fnum(scalar(c, key))} "
                     f'<span class="verdict {verdict_class(v)}">{words}</span>'
                     f'<div class="ci">95 %: {interval(scalar(c, key + "_lower95"), scalar(c, key + "_upper95"))}'
                     + (" (impact densities over the population; the bandwidths halved and doubled inside)"
                        if key == "primary" else "") + "</div>")
            if key == "primary":
                rv = str(at.get("raw_verdict", "") or "")
                value += (f'<div class="line2">cross-check, raw Monte Carlo: {fnum(scalar(c, "estimate"))}, 95 %: '
                          f'{interval(scalar(c, "estimate_lower95"), scalar(c, "estimate_upper95"))} '
                          f'<span class="verdict {verdict_class(rv)}">{E(rv or "no verdict")}</span></div>')
            if "sheltered" in c:
                sv = str(at.get("sheltered_verdict", "") or "")
                swords = {"within": "within", "exceeds": "exceeds"}.get(sv, sv or "no verdict")
                value += (f'<div class="line2">sheltered: {fnum(scalar(c, "sheltered"))}, 95 %: '
                          f'{interval(scalar(c, "sheltered_lower95"), scalar(c, "sheltered_upper95"))} '
                          f'<span class="verdict {verdict_class(sv)}">{E(swords)}</span></div>')
            cov = c.get("coverage")
            if cov:
                covered = 1 - cov.get("uncovered_land", 0) - cov.get("uncovered_water", 0) - cov.get("uncovered_unknown", 0)
                value += (f'<div class="src">population layers cover {pct(covered)} of the casualty-capable impact '
                          f'probability; outside them {pct(cov.get("uncovered_land", 0))} on land, '
                          f'{pct(cov.get("uncovered_water", 0))} on water, {pct(cov.get("uncovered_unknown", 0))} not told</div>')
            cards.append((label, value, "wide " + (verdict_class(v) or "undecided")))
        else:  # before the probability model: the raw sum against the limit
            total = scalar(c, "total")
            verdict = "within" if total <= limit else "exceeds"
            cards.append((label, fnum(total) + f" <small>{verdict} {fnum(limit)}</small>"
                          f'<div class="src">no interval: {PREDATES}</div>', "wide " + ("ok" if total <= limit else "warn")))
    else:
        cards.append(("E<sub>c</sub>", "no population grid", ""))
    if a.has_probability_model:
        at = a.strata.get("attrs", {})
        n = len(a.strata.get("probability", []))
        if a.weighting == "stratified":
            src = str(at.get("pf_source", "") or "source not given")
            cards.append((f"probability of a failure per flight; weighting: <b>stratified</b> ({n} strata)"
                          f'<div class="src">P<sub>f</sub> source: {E(src)}</div>',
                          f"P<sub>f</sub> = {fnum(a.pf)}", "wide"))
        else:
            cards.append((f"weighting: <b>{E(a.weighting or '?')}</b>: no probability model, the campaign's sampling "
                          "mix is read as per-flight probabilities (see the warning below)",
                          "P<sub>f</sub>: none", "wide warn"))
    else:
        cards.append(("P<sub>f</sub> and weighting", f'none<div class="src">{PREDATES}</div>', ""))
    cl = a.command_link
    if cl and "label" in cl.get("modes", {}):
        at = cl["attrs"]
        m = cl["modes"]
        due, lost = float(np.sum(m["commanded"])), float(at.get("lost", 0))
        loop = float(at.get("in_the_loop", 0)) == 1
        value = (f"{fint(lost)} of {fint(due)} destruct commands lost" if loop else
                 f"{fint(due)} destruct commands due (link observed, not in the loop)")
        if loop and lost > 0 and a.casualty:
            value += f'<div class="src">E<sub>c</sub> of those runs {fnum(float(at.get("lost_ec_smoothed", 0)))}</div>'
        cards.append(('FTS command link <a href="#link">(link section)</a>', value, "warn" if lost > 0 else "ok"))
    return cards


def weighting_warning(a: Analysis | None) -> str:
    """A warning box under the cards when the weights are not a probability model (sampling_share) or
    strata have no runs."""
    if a is None:
        return ""
    out = []
    note = str(a.header.get("weight_note", "") or "")
    if a.weighting == "sampling_share":
        out.append('<div class="note alarm"><b class="head">These numbers read the campaign\'s sampling mix as '
                   "probabilities</b>The analysis weighed every run probability_scale / N (weighting "
                   "<code>sampling_share</code>), not by a probability model: every E<sub>c</sub>, impact probability "
                   "and individual risk below is per flight only if the campaign's mode mix is the vehicle's real "
                   f"failure mix.<br><i>Analysis note:</i> {E(note) if note else '(none)'}.</div>")
    missing = float(a.strata.get("attrs", {}).get("missing_probability", 0.0) or 0.0) if a.strata else 0.0
    if missing > 0:
        out.append('<div class="note alarm"><b class="head">Strata without runs</b>Strata of total probability '
                   f"{fnum(missing)} per flight have no usable run: the estimates are lower bounds and no verdict can "
                   "be <i>within</i>.</div>")
    return "\n".join(out)


# ----------------------------------------------------------------------------------------------


def build(args) -> Path:
    t_start = time.time()
    out = Path(args.out)
    figs = out / "figures"
    figs.mkdir(parents=True, exist_ok=True)
    # A file that cannot be read is an error, never a page that quietly leaves it out.
    try:
        r = read_results(args.results)
    except Exception as e:  # noqa: BLE001
        raise SystemExit(f"make_report: {args.results} is not a readable campaign results file ({type(e).__name__}: {e})")
    a = None
    page = Page()
    if args.analysis:
        try:
            a = read_analysis(args.analysis)
        except Exception as e:  # noqa: BLE001
            raise SystemExit(f"make_report: {args.analysis} is not a readable footprint analysis file ({type(e).__name__}: {e})")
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
    cards = summary_cards(a)
    sampling = read_sampling(args.results)
    if sampling is not None:
        st = str(sampling["attrs"].get("stopped", ""))
        cards.append(("sequential sampling", f"{'decided' if st == 'decided' else E(st)} after "
                      f"{len(sampling['looks']['look'])} looks", "ok" if st == "decided" else "warn"))
    cards += [("runs flown", f"{fint(runs_done)}" + (f" of {fint(runs_planned)}" if runs_planned != runs_done else ""), ""),
              ("ground impacts", fint(n_imp), ""),
              ("runs reaching orbit", f"{fint(sum(1 for e in ends if e == 'orbit'))}", ""),
              ("runs that broke up or were terminated",
               f"{fint(sum(1 for e in ends if e in ('breakup', 'terminated')))}", "")]
    page.add('<div class="summary">' + "".join(
        f'<div class="card {cls}"><div class="v">{v}</div><div class="k">{k}</div></div>' for k, v, cls in cards) + "</div>")
    page.add(weighting_warning(a))
    if a is None:
        page.add('<p class="note">This report was made from the campaign results file alone (no ANALYSIS.h5): it '
                 "has the impacts, ranges, counts and histories, but no sigma ellipses, containment contours, "
                 "impact probabilities or casualty expectation. Run <code>footprint analyze</code> and give "
                 "<code>--analysis</code> for those.</p>")

    # --- maps
    page.h2("maps", "Where things land: footprint maps")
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
    page.h2("ranges", "How far: impact ranges per body class")
    page.fig(page.attempt("the range histograms", range_histograms, r, figs / "ranges.png", a))
    page.add(impacts_by_class(r))

    # --- tables
    page.h2("tables", "Tables per failure mode and time window")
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

    page.h2("strata", "Probability model and strata")
    if a is None:
        page.add('<p class="note info">Needs ANALYSIS.h5.</p>')
    else:
        page.add(strata_section(a))
    if sampling is not None:
        page.add("<h3>Sequential sampling until decided</h3>")
        page.add(sampling_section(sampling))

    page.h2("casualty", "Casualty expectation and risk")
    if a is None:
        page.add('<p class="note info">Needs ANALYSIS.h5 (with a population grid).</p>')
    else:
        page.add(casualty_section(a))
        page.add(sources_section(a))
        page.add(individual_risk_section(a))
        page.add(destruct_section(a))
        page.add(hazard_area_section(a))
        page.add(fts_section(a))

    # --- trajectory and histories
    page.h2("trajectory", "The nominal trajectory")
    page.fig(page.attempt("the nominal trajectory", trajectory_plot, r, figs / "trajectory.png"))
    page.h2("attitude", "What failures do to the vehicle: attitude and rates")
    plot = page.attempt("the attitude histories", attitude_plot, r, figs / "attitude.png")
    if plot is None and not r.histories:
        page.add('<p class="note info">The results file keeps no run histories (campaign '
                 "<code>record.histories</code>).</p>")
    page.fig(plot)

    # --- link margin
    if args.link or (a is not None and a.command_link):
        page.h2("link", "Can the range command the FTS? Link margin along the flights")
        page.add(command_link_section(a))
    if args.link:
        try:
            links = [read_link(path) for path in args.link]
        except Exception as e:  # noqa: BLE001
            raise SystemExit(f"make_report: a --link file is not readable ({type(e).__name__}: {e})")
        page.add(link_section(links))
        # Files of one flight (a simulate or replay: the nominal, the worst run of each mode) together,
        # labelled; files of many (a campaign's recorded runs) in a figure of their own.
        single = [l for l in links if len(l["flights"]) == 1]
        many = [l for l in links if len(l["flights"]) > 1]
        if single:
            page.fig(page.attempt("the link margin", link_margin_plot, single, figs / "link_margin.png",
                                  "The FTS command link's margin: the flights of one file each (the nominal, re-flown runs)"))
        if many:
            page.fig(page.attempt("the link margin of the recorded runs", link_margin_plot, many,
                                  figs / "link_margin_recorded.png", "The FTS command link's margin along the recorded runs"))
        page.fig(page.attempt("the antennas over the sphere", sphere_map_plot, links, figs / "link_sphere.png"))

    # --- thesis
    page.h2("thesis", "Vehicle mass properties (thesis Delta II case)")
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
    page.h2("spec", "Campaign specification")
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
        meta.append(("run weights", E(a.weighting) if a.weighting else "probability_scale / N (no probability model)"))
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
    p.add_argument("--link", action="append", default=[], help="LINK.h5 of footprint link (repeatable)")
    p.add_argument("--out", required=True)
    p.add_argument("--title")
    p.add_argument("--software-version", default="")
    a = p.parse_args(argv)
    index = build(a)
    print(f"wrote {index} ({os.path.getsize(index) / 1e6:.1f} MB)")


if __name__ == "__main__":
    main()
