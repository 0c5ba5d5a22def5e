#!/usr/bin/python3
"""The nominal trajectory of a campaign (or of a single launch file): altitude vs downrange,
Earth-relative speed, Mach number and dynamic pressure vs time, with the flight events.

    trajectory.py RESULTS.h5|LAUNCH.h5 --out TRAJ.png
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
if __package__ in (None, ""):
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np

from plots.common import Plot, Results, along_cross_track, array, figure, read_results, save, strings


def event_marks(timeline, t_max):
    """[(time, label)] of the distinct events worth a vertical line: burnouts, jettisons,
    ignitions, failures, orbit; copies of a numbered element at the same time merged."""
    out: dict[float, list[str]] = {}
    for name, t, *_ in timeline:
        if not np.isfinite(t) or t <= 0 or t > t_max or name in ("liftoff", "end", "apogee"):
            continue
        words = name.split(" ", 1)
        label = words[0] if len(words) == 1 else f"{words[0]} {words[1].rstrip('0123456789').rstrip('_') or words[1]}"
        key = round(t, 1)
        if label not in out.setdefault(key, []):
            out[key].append(label)
    return sorted((t, ", ".join(v)) for t, v in out.items())


def read_single_launch(path):
    """A launch file (footprint simulate) as a Results-like object with only the nominal."""
    import h5py

    r = Results(path=str(path))
    with h5py.File(path, "r") as f:
        v = f["vehicle"]
        for k in ("time", "latitude", "longitude", "altitude", "speed_g", "mach", "dynamic_pressure"):
            if k in v:
                r.nominal[k] = array(v, k)
        r.campaign_name = str(f.attrs.get("mission_name", b"").decode() if isinstance(f.attrs.get("mission_name"), bytes)
                              else f.attrs.get("mission_name", ""))
        if "timeline" in f:
            tl = f["timeline"]
            names = strings(tl["name"])
            t = array(tl, "time")
            r.timeline = [(n, float(t[i]), np.nan, np.nan, np.nan) for i, n in enumerate(names)]
        if "config" in f:
            r.mission_yaml = str(f["config"].attrs.get("yaml", b"").decode() if isinstance(f["config"].attrs.get("yaml"), bytes)
                                 else f["config"].attrs.get("yaml", ""))
    return r


def trajectory_plot(source, out, title=None) -> Plot:
    if isinstance(source, Results):
        r = source
    else:
        import h5py

        with h5py.File(source, "r") as f:
            single = "vehicle" in f and "runs" not in f
        r = read_single_launch(source) if single else read_results(source, with_histories=False)
    n = r.nominal
    t = n.get("time", np.zeros(0))
    if not len(t):
        raise ValueError(f"{r.path}: no nominal vehicle history")
    lat0, lon0 = float(n["latitude"][0]), float(n["longitude"][0])
    az = r.launch_azimuth()
    down, _ = along_cross_track(lat0, lon0, az, n["latitude"], n["longitude"])
    fig, axes = figure(2, 2, figsize=(10, 6.6))
    marks = event_marks(r.timeline, float(t.max()))

    ax = axes[0, 0]
    ax.plot(down / 1e3, n["altitude"] / 1e3, color="#0072B2", lw=1.6)
    # numbered event markers, nearby numbers stacked, the list in the empty lower right
    placed = []
    for k, (te, label) in enumerate(marks, 1):
        j = int(np.argmin(np.abs(t - te)))
        x, y = down[j] / 1e3, n["altitude"][j] / 1e3
        ax.plot(x, y, "o", ms=4, color="#D55E00", zorder=4)
        near = sum(1 for px, py in placed if abs(px - x) < 0.04 * max(down.max() / 1e3, 1) and abs(py - y) < 15)
        ax.annotate(str(k), (x, y), xytext=(-12 - 9 * near, 3), textcoords="offset points", fontsize=7.5,
                    color="#7f2704", fontweight="bold")
        placed.append((x, y))
    if marks:
        ax.text(0.98, 0.03, "\n".join(f"{k}  {label} ({te:g} s)" for k, (te, label) in enumerate(marks, 1)),
                transform=ax.transAxes, ha="right", va="bottom", fontsize=7.2, color="#7f2704", multialignment="left",
                bbox=dict(facecolor="white", edgecolor="#ddd", alpha=0.9))
    ax.set_xlabel(f"downrange (km, along azimuth {az:.1f} deg)")
    ax.set_ylabel("altitude above WGS84 (km)")
    ax.set_title("Altitude vs downrange")

    series = [
        (axes[0, 1], n.get("speed_g"), 1.0, "Earth-relative speed (m/s)", "Speed"),
        (axes[1, 0], n.get("mach"), 1.0, "Mach number", "Mach number"),
        (axes[1, 1], n.get("dynamic_pressure"), 1e-3, "dynamic pressure q (kPa)", "Dynamic pressure"),
    ]
    for ax, y, scale, ylabel, name in series:
        if y is None:
            ax.set_visible(False)
            continue
        ax.plot(t, y * scale, color="#0072B2", lw=1.5)
        ax.set_xlabel("time after liftoff (s)")
        ax.set_ylabel(ylabel)
        ax.set_title(name)
        for te, _ in marks:
            ax.axvline(te, color="#D55E00", lw=0.6, alpha=0.6)
    q = n.get("dynamic_pressure")
    if q is not None and len(q):
        j = int(np.argmax(q))
        axes[1, 1].annotate(f"max q {q[j] / 1e3:.1f} kPa at {t[j]:.0f} s", (t[j], q[j] / 1e3), xytext=(10, -4),
                            textcoords="offset points", fontsize=8)
        axes[1, 1].set_xlim(0, min(float(t.max()), max(4 * t[j], 200.0)))
    m = n.get("mach")
    if m is not None and len(m):
        axes[1, 0].set_xlim(0, min(float(t.max()), max(4 * t[int(np.argmax(q))] if q is not None else 300, 300.0)))
    fig.suptitle(title or f"Nominal trajectory: {r.campaign_name}", y=1.0)
    fig.tight_layout()
    save(fig, out)
    ev = "; ".join(f"{label} at {te:g} s" for te, label in marks)
    caption = (f"The nominal (failure-free, undispersed) flight, sampled every {np.median(np.diff(t)):.3g} s to "
               f"{t.max():.0f} s. Orange: flight events ({ev}). Mach number and dynamic pressure are shown over the "
               f"atmospheric part of the ascent.")
    return Plot(str(out), "Nominal trajectory", caption)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("source", help="campaign results file or launch file")
    p.add_argument("--out", required=True)
    a = p.parse_args(argv)
    print(trajectory_plot(a.source, a.out).path)


if __name__ == "__main__":
    main()
