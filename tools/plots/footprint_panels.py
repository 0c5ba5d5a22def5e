#!/usr/bin/python3
"""Footprint of each group of impacts (ANALYSIS.h5): one panel per body class (or per class and
failure-time window) in kilometres east and north of the group's mean impact point, with its
impacts, its k-sigma ellipses and its empirical containment contours.

    footprint_panels.py ANALYSIS.h5 --out PANELS.png [--grouping class|class+window|class+mode]
"""
from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
if __package__ in (None, ""):
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np

from plots.analysis_file import Analysis, read_analysis
from plots.common import EARTH_RADIUS, Plot, figure, save, unwrap_longitudes

SIGMA_STYLE = {1.0: ":", 2.0: "--", 3.0: "-."}
CONTOUR_COLOURS = {0.5: "#1b7837", 0.9: "#2166ac", 0.99: "#b2182b", 0.97: "#762a83"}


def local_km(lat0, lon0, lat, lon):
    """East and north (km) of points from (lat0, lon0) (deg), equirectangular about lat0: fine to
    a few hundred km, stretched beyond (as is any single tangent plane)."""
    lon = unwrap_longitudes(np.asarray(lon, float), lon0)
    east = np.radians(lon - lon0) * EARTH_RADIUS * math.cos(math.radians(lat0)) / 1e3
    north = np.radians(np.asarray(lat, float) - lat0) * EARTH_RADIUS / 1e3
    return east, north


def km(v: float) -> str:
    return f"{v:,.0f}" if abs(v) >= 100 else f"{v:.3g}"


def group_members(a: Analysis, row: int) -> np.ndarray:
    """Boolean mask over /impacts of the impacts in group `row` (-1 indices mean all)."""
    im = a.impacts
    n = len(im.get("latitude", []))
    sel = np.ones(n, bool)
    for key in ("class", "mode", "window"):
        v = a.groups.get(key)
        if v is None or key not in im:
            continue
        k = int(v[row])
        if k >= 0:
            sel &= im[key].astype(int) == k
    return sel


def pick_rows(a: Analysis, grouping: str, limit: int):
    rows = [i for i in a.group_rows(grouping) if np.isfinite(a.groups["ellipse_semi_major"][i]).all()]
    # the `limit` largest groups, shown by class, then mode / window
    rows = sorted(rows, key=lambda i: -a.groups["count"][i])[:limit]
    rows.sort(key=lambda i: (int(a.groups["class"][i]), int(a.groups["mode"][i]), int(a.groups["window"][i])))
    return rows


def panel_data(a: Analysis, row: int):
    """What one panel draws, in km about the group's mean point, and its view limits."""
    levels = a.groups.get("sigma_levels", np.zeros(0))
    poly = a.groups.get("ellipse_polygon")
    lat0, lon0 = a.groups["mean_latitude"][row], a.groups["mean_longitude"][row]
    sel = group_members(a, row)
    e, n = local_km(lat0, lon0, a.impacts["latitude"][sel], a.impacts["longitude"][sel])
    ellipses, rings = [], []
    if poly is not None and poly.ndim == 4:
        for s_, k in enumerate(levels):
            v = poly[row, s_]
            if np.isfinite(v).all():
                ellipses.append((float(k), *local_km(lat0, lon0, np.append(v[:, 0], v[0, 0]),
                                                     np.append(v[:, 1], v[0, 1]))))
    for frac, parent, rlat, rlon in a.contour_rings(a.groups, row):
        rings.append((frac, *local_km(lat0, lon0, rlat, rlon)))
    # view: the ellipses and the central 99 % of the impacts, equal scales, at most 2.2:1 flat
    xs = [np.percentile(e, [0.5, 99.5])] if e.size else [np.zeros(2)]
    ys = [np.percentile(n, [0.5, 99.5])] if n.size else [np.zeros(2)]
    xs += [pe for _, pe, _ in ellipses]
    ys += [pn for _, _, pn in ellipses]
    x0, x1 = float(np.nanmin(np.concatenate(xs))), float(np.nanmax(np.concatenate(xs)))
    y0, y1 = float(np.nanmin(np.concatenate(ys))), float(np.nanmax(np.concatenate(ys)))
    w, h = max(x1 - x0, 0.2), max(y1 - y0, 0.2)
    h = max(h, w / 2.2)
    w = max(w, h)
    cx, cy = 0.5 * (x0 + x1), 0.5 * (y0 + y1)
    return dict(lat0=lat0, lon0=lon0, e=e, n=n, ellipses=ellipses, rings=rings,
                xlim=(cx - 0.55 * w, cx + 0.55 * w), ylim=(cy - 0.55 * h, cy + 0.55 * h), ratio=h / w)


def footprint_panels(analysis, out, grouping="class", limit=9) -> Plot | None:
    a = analysis if isinstance(analysis, Analysis) else read_analysis(analysis)
    if not a.groups or "ellipse_semi_major" not in a.groups:
        return None
    rows = pick_rows(a, grouping, limit)
    if not rows:
        return None
    data = [panel_data(a, row) for row in rows]
    ncol = 3 if len(rows) > 4 else len(rows) if len(rows) <= 2 else 2
    nrow = math.ceil(len(rows) / ncol)
    ratios = [max(d["ratio"] for d in data[i * ncol:(i + 1) * ncol]) for i in range(nrow)]
    panel_w = 10.0 / ncol * 0.78
    fig, axes = figure(nrow, ncol, figsize=(10, 0.9 + sum(panel_w * r + 1.25 for r in ratios)), squeeze=False,
                       gridspec_kw={"height_ratios": [panel_w * r + 1.25 for r in ratios]})
    levels = a.groups.get("sigma_levels", np.zeros(0))
    fractions = set()
    for ax, row, d in zip(axes.reshape(-1), rows, data):
        e, n, lat0, lon0 = d["e"], d["n"], d["lat0"], d["lon0"]
        ax.scatter(e, n, s=4 if e.size > 500 else 8, color="#7f7f7f", alpha=0.6, edgecolor="none",
                   rasterized=True, zorder=2)
        for k, pe, pn in d["ellipses"]:
            ax.plot(pe, pn, color="k", lw=1.1, ls=SIGMA_STYLE.get(k, "-"), zorder=4)
        for frac, pe, pn in d["rings"]:
            ax.plot(pe, pn, color=CONTOUR_COLOURS.get(round(frac, 2), "#444"), lw=1.5, zorder=5)
            fractions.add(frac)
        ax.plot(0, 0, "+", color="#d7191c", ms=10, mew=2, zorder=6)
        ax.set_xlim(*d["xlim"])
        ax.set_ylim(*d["ylim"])
        ax.set_aspect("equal", adjustable="box")
        A = a.groups["ellipse_semi_major"][row, -1] / 1e3
        B = a.groups["ellipse_semi_minor"][row, -1] / 1e3
        ax.set_title(f"{a.groups['label'][row]}\n{int(a.groups['count'][row])} impacts, "
                     f"{int(a.groups['runs'][row])} runs; mean {abs(lat0):.3f} {'N' if lat0 >= 0 else 'S'} "
                     f"{abs(lon0):.3f} {'E' if lon0 >= 0 else 'W'}\n{levels[-1]:g}-sigma ellipse "
                     f"{km(A)} x {km(B)} km", fontsize=8.3)
        ax.set_xlabel("east of the mean (km)", fontsize=8)
        ax.set_ylabel("north of the mean (km)", fontsize=8)
        ax.tick_params(labelsize=7.5)
    for ax in axes.reshape(-1)[len(rows):]:
        ax.set_visible(False)
    handles = [axes[0, 0].plot([], [], color="k", lw=1.1, ls=SIGMA_STYLE.get(float(k), "-"),
                               label=f"{k:g}-sigma ellipse")[0] for k in levels]
    handles += [axes[0, 0].plot([], [], color=CONTOUR_COLOURS.get(round(f, 2), "#444"), lw=1.5,
                                label=f"{100 * f:g} % containment contour")[0] for f in sorted(fractions)]
    handles.append(axes[0, 0].plot([], [], "+", color="#d7191c", ms=9, mew=2, label="mean impact point")[0])
    fig.legend(handles=handles, loc="lower center", ncol=min(len(handles), 4), fontsize=8,
               bbox_to_anchor=(0.5, -0.01))
    what = {"class": "body class", "class+window": "body class and failure-time window",
            "class+mode": "body class and failure mode"}.get(grouping, grouping)
    fig.suptitle(f"Footprints by {what}: campaign {a.header.get('campaign_name', '')}", y=1.0)
    fig.tight_layout(rect=(0, 0.6 / fig.get_figheight(), 1, 1))
    save(fig, out)
    caption = (f"One panel per {what} (the {limit} largest groups with enough impacts for an ellipse), in km east "
               f"and north of the group's mean impact point (equirectangular about it: true to a few hundred km, "
               f"stretched for groups that spread along the whole ground track, whose ellipses then say little). "
               f"Grey: the impacts; black: the k-sigma ellipses of their covariance in the tangent plane; "
               f"coloured: the empirical (kernel-density) containment contours, which do not assume normality.")
    return Plot(str(out), f"Footprints by {what}", caption)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("analysis")
    p.add_argument("--out", required=True)
    p.add_argument("--grouping", default="class")
    p.add_argument("--max", type=int, default=9)
    a = p.parse_args(argv)
    plot = footprint_panels(a.analysis, a.out, a.grouping, a.max)
    if plot is None:
        sys.exit(f"no {a.grouping} footprints with ellipses in {a.analysis}")
    print(plot.path)


if __name__ == "__main__":
    main()
