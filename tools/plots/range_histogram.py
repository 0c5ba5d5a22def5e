#!/usr/bin/python3
"""Impact-range histograms: for each body class, how far from the launch site its impacts are
downrange (along the nominal launch azimuth, log scale) and crossrange (perpendicular to it).

    range_histogram.py RESULTS.h5 --out RANGES.png [--analysis ANALYSIS.h5]

Downrange and crossrange come from ANALYSIS.h5 when given (ellipsoidal, relative to the
nominal ground track); otherwise they are computed here on the sphere relative to the great
circle leaving the site towards the farthest point of the nominal ground track.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
if __package__ in (None, ""):
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np

from plots.analysis_file import Analysis, read_analysis
from plots.common import Plot, Results, class_colours, figure, ordered_classes, read_results, save


def log_bins(values_km, lo=0.1, per_decade=8):
    """Log-spaced bin edges (km) from lo to above the largest value."""
    top = max(float(np.nanmax(values_km)) if np.size(values_km) else 1.0, lo * 10)
    n = int(np.ceil(np.log10(top / lo) * per_decade)) + 1
    return lo * 10 ** (np.arange(n + 1) / per_decade)


def km(v: float) -> str:
    """A distance in km for a title: 3 significant digits, no exponent."""
    return f"{v:,.0f}" if abs(v) >= 100 else f"{v:.3g}"


def range_table(r: Results, a: Analysis | None = None):
    """(class per impact, body kind per impact, downrange m, crossrange m, source text)."""
    if a is not None and "downrange" in a.impacts and len(a.impacts["downrange"]) == len(r.impacts["latitude"]) \
            and np.isfinite(a.impacts["downrange"]).any():
        names = a.impacts.get("class_name") or r.impacts["class"]
        return (names, r.impacts["body"], a.impacts["downrange"], a.impacts["crossrange"],
                f"downrange and crossrange from {Path(a.path).name} (WGS84, relative to the nominal ground track)")
    dr, cr = r.downrange_crossrange()
    return (r.impacts["class"], r.impacts["body"], dr, cr,
            f"downrange along the great circle leaving the site at azimuth {r.launch_azimuth():.1f} deg "
            f"(towards the farthest point of the nominal ground track), crossrange perpendicular to it "
            f"(positive to the right), spherical Earth of mean radius")


def range_histograms(results, out, analysis=None) -> Plot:
    r = results if isinstance(results, Results) else read_results(results, with_histories=False)
    a = analysis if (analysis is None or isinstance(analysis, Analysis)) else read_analysis(analysis)
    classes, bodies, dr, cr, source = range_table(r, a)
    order = ordered_classes(list(classes), list(bodies))
    colours = class_colours([c for c, _ in order])
    n = max(len(order), 1)
    fig, axes = figure(n, 2, figsize=(10, 0.3 + 1.35 * n), squeeze=False,
                       gridspec_kw={"width_ratios": [1.6, 1.0]})
    dr_km, cr_km = np.asarray(dr) / 1e3, np.asarray(cr) / 1e3
    classes = np.asarray(classes, dtype=object)
    bins = log_bins(np.abs(dr_km[np.isfinite(dr_km)])) if len(dr_km) else log_bins(np.ones(1))
    for i, (c, body) in enumerate(order):
        sel = classes == c
        d = dr_km[sel]
        d = d[np.isfinite(d)]
        ax = axes[i, 0]
        up = int((d < 0).sum())
        near = np.clip(d[d >= 0], bins[0], None)
        ax.hist(near, bins=bins, color=colours[c], alpha=0.85, edgecolor="white", lw=0.3)
        ax.set_xscale("log")
        ax.set_xlim(bins[0], bins[-1])
        if d.size:
            ax.axvline(np.median(d), color="k", lw=0.8, ls="--")
        label = f"{c} ({body}): {int(sel.sum())} impacts"
        if d.size:
            label += f", median {km(np.median(d))} km, max {km(d.max())} km"
        if up:
            label += f", {up} uprange"
        ax.set_title(label, fontsize=8.8, loc="left")
        ax.set_ylabel("impacts")
        x = cr_km[sel]
        x = x[np.isfinite(x)]
        ax2 = axes[i, 1]
        if x.size:
            lim = max(float(np.percentile(np.abs(x), 99.5)), 0.5)
            ax2.hist(np.clip(x, -lim, lim), bins=40, range=(-lim, lim), color=colours[c], alpha=0.85,
                     edgecolor="white", lw=0.3)
            ax2.set_title(f"crossrange sd {km(np.std(x))} km, |max| {km(np.abs(x).max())} km", fontsize=8.8, loc="left")
        ax2.axvline(0, color="k", lw=0.6)
    axes[-1, 0].set_xlabel("downrange distance from the launch site (km, log scale; below 0.1 km in the first bin)")
    axes[-1, 1].set_xlabel("crossrange (km, + right of the flight direction)")
    fig.suptitle(f"Impact ranges by body class: campaign {r.campaign_name}", y=1.0)
    fig.tight_layout()
    save(fig, out)
    caption = (f"Histograms of impact distance per body class ({len(dr_km)} impacts). Left: downrange on a log "
               f"scale (dashed: median; impacts behind the site counted as uprange in the title). Right: "
               f"crossrange, clipped to the 99.5th percentile of |crossrange|. {source[0].upper() + source[1:]}.")
    return Plot(str(out), "Impact ranges by class", caption)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("results")
    p.add_argument("--analysis")
    p.add_argument("--out", required=True)
    a = p.parse_args(argv)
    print(range_histograms(a.results, a.out, a.analysis).path)


if __name__ == "__main__":
    main()
