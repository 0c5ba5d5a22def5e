#!/usr/bin/python3
"""Attitude and body-rate histories of the runs a campaign kept in full (/histories/run_ID):
the 3-2-1 Euler angles of the body relative to the launch frame and the body rates, with the
failure onset marked, to show what a failure does to the vehicle (the tumble).

    attitude.py RESULTS.h5 --out ATTITUDE.png [--runs 6 2 ...] [--max 4]
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
if __package__ in (None, ""):
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np

from plots.common import Plot, Results, break_wraps_xy, figure, read_results, save

PRIORITY = ["tumble", "tvc_hardover", "stuck_nozzle", "breakup", "partial_thrust_loss", "thrust_termination",
            "no_separation", "premature_separation", "nominal", "none"]


def pick_histories(histories, wanted=None, limit=4):
    """The histories to draw: those of the `wanted` run ids, else up to `limit` of distinct
    failure kinds in PRIORITY order (failures inside the recorded flight first), else any."""
    if wanted:
        ids = [int(w) for w in wanted]
        return [h for h in histories if int(h["run"]) in ids][:max(limit, len(ids))]

    def rank(h):
        kind = h.get("failure_kind", "")
        inside = np.isfinite(h["failure_time"]) and h["failure_time"] <= h["time"][-1]
        return (0 if inside else 1, PRIORITY.index(kind) if kind in PRIORITY else len(PRIORITY), h["run"])

    out, kinds = [], set()
    for h in sorted(histories, key=rank):
        if h.get("failure_kind") in kinds:
            continue
        out.append(h)
        kinds.add(h.get("failure_kind"))
        if len(out) == limit:
            break
    return out


def attitude_plot(results, out, runs=None, limit=4) -> Plot | None:
    r = results if isinstance(results, Results) else read_results(results)
    chosen = [h for h in pick_histories(r.histories, runs, limit) if "euler" in h and "body_rate" in h]
    if not chosen:
        return None
    n = len(chosen)
    fig, axes = figure(n, 2, figsize=(10, 0.4 + 2.3 * n), squeeze=False)
    colours = ["#0072B2", "#D55E00", "#009E73"]
    for i, h in enumerate(chosen):
        t = h["time"]
        tf = h["failure_time"]
        t0 = 0.0
        if np.isfinite(tf) and tf <= t[-1]:
            t0 = max(0.0, tf - max(0.3 * (t[-1] - tf), 20.0))
        ax = axes[i, 0]
        for k, name in enumerate(("yaw", "pitch", "bank")):
            tt, v = break_wraps_xy(t, h["euler"][:, k])
            ax.plot(tt, v, color=colours[k], lw=1.1, label=name)
        ax.set_ylim(-185, 185)
        ax.set_yticks([-180, -90, 0, 90, 180])
        ax.set_ylabel("Euler angle (deg)")
        ax2 = axes[i, 1]
        rate = np.degrees(h["body_rate"])
        for k, name in enumerate(("p (roll)", "q (pitch)", "r (yaw)")):
            ax2.plot(t, rate[:, k], color=colours[k], lw=1.1, label=name)
        ax2.set_ylabel("body rate (deg/s)")
        ft = f"failure at {tf:.1f} s" if np.isfinite(tf) else "no failure"
        title = f"run {int(h['run'])}: {h['mode_name']} ({h['failure_kind']}), {ft}, ends: {h['end']} at {t[-1]:.0f} s"
        ax.set_title(title, fontsize=9.5, loc="left", fontweight="bold")
        peak = np.where(t >= t0, np.abs(rate).max(axis=1), -1.0)  # within the window shown
        j = int(np.argmax(peak))
        ax2.text(0.99, 0.97, f"peak |rate| {peak[j]:.1f} deg/s at {t[j]:.0f} s", transform=ax2.transAxes,
                 ha="right", va="top", fontsize=8, bbox=dict(facecolor="white", edgecolor="none", alpha=0.8))
        for a_ in (ax, ax2):
            a_.set_xlim(t0, t[-1])
            if np.isfinite(tf) and tf <= t[-1]:
                a_.axvline(tf, color="#b2182b", lw=1.2, ls="--")
                a_.axvspan(tf, t[-1], color="#b2182b", alpha=0.06)
        if i == 0:
            ax.legend(loc="lower left", ncol=3, fontsize=7.5)
            ax2.legend(loc="lower left", ncol=3, fontsize=7.5)
    for a_ in axes[-1]:
        a_.set_xlabel("time after liftoff (s)")
    fig.suptitle(f"Attitude and body rates of selected runs: campaign {r.campaign_name}", y=1.0)
    fig.tight_layout()
    save(fig, out)
    caption = (f"Left: 3-2-1 Euler angles (yaw, pitch, bank) of the body frame relative to the launch frame "
               f"(pitch 90 deg is vertical; angles wrap at +-180 deg). Right: body rates p, q, r about the body "
               f"X (roll, along the nose), Y and Z axes. Dashed red line and shading: the failure onset and what "
               f"follows; each row starts shortly before it. Runs shown: "
               + ", ".join(f"{int(h['run'])} ({h['mode_name']})" for h in chosen)
               + f"; {len(r.histories)} runs were recorded in full.")
    return Plot(str(out), "Attitude and body rates of selected runs", caption)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("results")
    p.add_argument("--out", required=True)
    p.add_argument("--runs", type=int, nargs="*")
    p.add_argument("--max", type=int, default=4)
    a = p.parse_args(argv)
    plot = attitude_plot(a.results, a.out, a.runs, a.max)
    if plot is None:
        sys.exit("no run histories with attitude in " + a.results)
    print(plot.path)


if __name__ == "__main__":
    main()
