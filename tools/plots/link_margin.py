#!/usr/bin/python3
"""The FTS command link's margin against time along flights, from LINK.h5 files of
`footprint link`: per flight the best margin over the command links, with the 12 dB nominal and
6 dB worst-case thresholds of 14 CFR 417.303(i).

    link_margin.py LINK.h5 [LINK.h5 ...] --out MARGIN.png
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
if __package__ in (None, ""):
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np

from plots.common import Plot, figure, save


def _text(v):
    return v.decode() if isinstance(v, bytes) else str(v)


def read_link(path: str) -> dict:
    """A link file's flights: {flight: {"time", "best", "links": {name: {...}}}} and its attributes."""
    import h5py

    out = {"path": path, "flights": {}, "attrs": {}}
    with h5py.File(path, "r") as f:
        if _text(f.attrs.get("format", "")) != "footprint-link":
            raise ValueError(f"{path} is not a footprint link file")
        top = f["link"]
        out["attrs"] = {k: (_text(v) if isinstance(v, (bytes, str)) else float(v)) for k, v in top.attrs.items()}
        groups = [("vehicle", top)] if "best_command_margin_db" in top else \
            [(k, top[k]) for k in top if k not in ("antennas", "coverage") and "best_command_margin_db" in top[k]]
        for name, g in groups:
            links = {}
            for k in g:
                if k in ("antennas", "coverage") or not hasattr(g[k], "keys") or "margin_db" not in g[k]:
                    continue
                l = g[k]
                links[k] = {"time": l["time"][()].ravel(), "margin": l["margin_db"][()].ravel(),
                            "visible": l["visible"][()].ravel(), "far_end": _text(l.attrs.get("far_end", "")),
                            "role": _text(l.attrs.get("role", ""))}
            t = next(iter(links.values()))["time"] if links else np.zeros(0)
            out["flights"][name] = {"time": t, "best": g["best_command_margin_db"][()].ravel(), "links": links,
                                    "below_nominal": float(g.attrs.get("command_below_nominal_s", np.nan)),
                                    "below_worst": float(g.attrs.get("command_below_worst_case_s", np.nan)),
                                    "first_fail": float(g.attrs.get("command_first_below_worst_case", np.nan))}
        if "coverage" in top:
            out["coverage"] = dict(zip([_text(x) for x in top["coverage/link"][()]], top["coverage/coverage_95_dbi"][()].ravel()))
            if "maps" in top["coverage"]:
                out["maps"] = {k: {"theta": g["theta_deg"][()].ravel(), "phi": g["phi_deg"][()].ravel(), "gain": g["gain_dbi"][()]}
                               for k, g in top["coverage/maps"].items()}
    return out


def link_margin_plot(links, out, title="The FTS command link's margin along the flights") -> Plot | None:
    data = [l if isinstance(l, dict) else read_link(l) for l in links]
    flights = [(Path(d["path"]).stem, name, fl) for d in data for name, fl in d["flights"].items()]
    if not flights:
        return None
    nominal = next((float(d["attrs"].get("nominal_margin_db", 12)) for d in data), 12.0)
    worst = next((float(d["attrs"].get("worst_case_margin_db", 6)) for d in data), 6.0)
    fig, ax = figure(figsize=(10, 4.2))
    for stem, name, fl in flights:
        m = np.where(np.isfinite(fl["best"]), fl["best"], np.nan)  # out of every view: a gap
        ax.plot(fl["time"], m, lw=1.0, label=f"{stem}: {name}" if len(flights) <= 12 else None)
    ax.axhline(nominal, color="tab:orange", ls="--", lw=1, label=f"{nominal:g} dB nominal (417.303(i))")
    ax.axhline(worst, color="tab:red", ls="--", lw=1, label=f"{worst:g} dB worst case")
    ax.set_xlabel("time from liftoff (s)")
    ax.set_ylabel("best FTS command margin (dB)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2, loc="upper right")
    return Plot(save(fig, out), title,
                f"Per flight the best margin over its command links (footprint link, from the recorded position and "
                f"attitude); a gap is a time when no command station or relay sees the vehicle. {len(flights)} flights "
                f"from {', '.join(Path(d['path']).name for d in data)}.")


def sphere_map_plot(links, out) -> Plot | None:
    """Each command link's combined antenna gain over the sphere (theta from the nose, phi about
    it), with the contour of its D417.25(b) figure: the gain exceeded over 95 % of the sphere."""
    data = [l if isinstance(l, dict) else read_link(l) for l in links]
    maps, cover = {}, {}
    for d in data:
        maps.update(d.get("maps", {}))
        cover.update(d.get("coverage", {}))
    if not maps:
        return None
    # Links with the same antennas combined the same way share one panel.
    panels: list[tuple[list[str], dict]] = []
    for name, m in maps.items():
        same = next((p for p in panels if p[1]["gain"].shape == m["gain"].shape and np.array_equal(p[1]["gain"], m["gain"])), None)
        if same:
            same[0].append(name)
        else:
            panels.append(([name], m))
    fig, axes = figure(1, len(panels), figsize=(4.6 * len(panels), 3.4), squeeze=False)
    for ax, (names, m) in zip(axes[0], panels):
        name = names[0]
        im = ax.pcolormesh(m["phi"], m["theta"], m["gain"], shading="auto", cmap="viridis")
        if name in cover:
            ax.contour(m["phi"], m["theta"], m["gain"], levels=[cover[name]], colors="white", linewidths=1)
        ax.set_title(f"{', '.join(names)}: 95 % at {cover.get(name, float('nan')):.1f} dBi", fontsize=8)
        ax.set_xlabel("phi (deg)")
        ax.set_ylabel("theta from the nose (deg)")
        ax.invert_yaxis()
        fig.colorbar(im, ax=ax, label="gain (dBi)")
    return Plot(save(fig, out), "The vehicle antennas over the sphere, per link",
                "Each link's antennas combined as it combines them (footprint link, /link/coverage/maps), on a 2 deg "
                "grid of theta from the nose and phi about it from body +Y towards +Z; the white contour bounds the 95 % "
                "of the sphere where the gain is at least the D417.25(b) figure in the title.")


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("links", nargs="+")
    p.add_argument("--out", required=True)
    a = p.parse_args(argv)
    plot = link_margin_plot(a.links, a.out)
    print(plot.path if plot else "no flights")


if __name__ == "__main__":
    main()
