#!/usr/bin/python3
"""The mass-property plots of the thesis's Delta II case (Prodduturi 2007, Chapter 4) from a
launch file of configs/delta2-thesis.yaml:

  Fig. 4-1  masses of a strap-on booster (Ms), the first (M1), second (M2) and third (M3)
            stages; rc, the CM's X position relative to the initial CM (vehicle frame, + towards
            the nose); Tx, the axial thrust;
  Fig. 4-5  moments of inertia Ixx, Iyy, Izz of the vehicle about its instantaneous CM;
  Figs. 4-6..4-9  moments of inertia of a strap-on, the first, second and third stage about
            their own instantaneous CM and about the vehicle's instantaneous CM.

    thesis_mass.py THESIS.h5 --out-dir DIR

The per-element figures need /element_mass, which `footprint report` adds to the launch file
it flies (a plain `footprint simulate` file gives Figs. 4-1 (vehicle mass only) and 4-5).
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

sys.dont_write_bytecode = True  # no __pycache__ in the source tree
if __package__ in (None, ""):
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import numpy as np

from plots.common import Plot, array, figure, save

AXES = (("xx", 0), ("yy", 4), ("zz", 8))
COLOURS = ["#0072B2", "#D55E00", "#009E73", "#CC79A7"]
# Thesis figure -> (element name in the config, label); the thesis's strap-on is one booster
ELEMENT_FIGURES = [("4-6", "strap_on_1", "strap-on booster", "s"), ("4-7", "first_stage", "first stage", "1"),
                   ("4-8", "second_stage", "second stage", "2"), ("4-9", "third_stage", "third stage", "3")]


def read_thesis(path):
    import h5py

    d = {"elements": {}}
    with h5py.File(path, "r") as f:
        v = f["vehicle"]
        for k in ("time", "mass", "cm", "inertia", "vacuum_thrust", "thrust_b"):
            if k in v:
                d[k] = array(v, k)
        d["mission"] = f.attrs.get("mission_name", b"")
        if isinstance(d["mission"], bytes):
            d["mission"] = d["mission"].decode()
        g = f.get("element_mass")
        if g is not None:
            d["element_time"] = array(g, "time")
            for name, e in g.items():
                if hasattr(e, "keys"):
                    d["elements"][name] = {k: array(e, k) for k in e.keys()}
    return d


def rc_from_cm(cm_x):
    """rc (m): the CM's X in B relative to the initial CM; B's X points to the nose, so the CM
    moving forward as propellant burns gives rc > 0."""
    cm_x = np.asarray(cm_x, float)
    return cm_x - cm_x[0]


def fig_4_1(d, out) -> Plot:
    t = d["time"]
    fig, axes = figure(3, 2, figsize=(10, 7.6))
    els = d["elements"]
    panels = []
    for name, sym, label in (("strap_on_1", "Ms", "one strap-on booster"), ("first_stage", "M1", "the first stage"),
                             ("second_stage", "M2", "the second stage"), ("third_stage", "M3", "the third stage")):
        if name in els:
            panels.append((sym, label, d["element_time"], els[name]["mass"] / 1e3))
    if not panels:
        panels.append(("M", "vehicle (no element breakdown in this file)", t, d["mass"] / 1e3))
    flat = axes.reshape(-1)
    for ax, (sym, label, tt, m) in zip(flat, panels):
        ax.plot(tt, m, color=COLOURS[0], lw=1.5)
        ax.set_title(f"{sym}: mass of {label}" if "vehicle" not in label else f"{sym}: {label}")
        ax.set_ylabel(f"{sym} (t)")
    k = len(panels)
    ax = flat[k]
    ax.plot(t, rc_from_cm(d["cm"][:, 0]), color=COLOURS[1], lw=1.5)
    ax.set_title("rc: CM X position relative to the initial CM (+ towards the nose)")
    ax.set_ylabel("rc (m)")
    ax = flat[k + 1]
    tx = d["thrust_b"][:, 0] if "thrust_b" in d else d["vacuum_thrust"]
    ax.plot(t, tx / 1e3, color=COLOURS[2], lw=1.5)
    ax.set_title("Tx: axial thrust (body X)")
    ax.set_ylabel("Tx (kN)")
    for ax in flat[k + 2:]:
        ax.set_visible(False)
    for ax in axes[-1]:
        ax.set_xlabel("time after liftoff (s)")
        ax.xaxis.set_tick_params(labelbottom=True)
    for ax in flat[k:k + 2]:
        ax.set_xlabel("time after liftoff (s)")
        ax.xaxis.set_tick_params(labelbottom=True)
    fig.suptitle("Thesis Fig. 4-1: parameters of the launch vehicle vs time (Delta II, thesis case)", y=1.0)
    fig.tight_layout()
    save(fig, out)
    tx0 = tx[0] / 1e3
    return Plot(str(out), "Thesis Fig. 4-1: masses, CM shift and thrust",
                f"Masses of one strap-on booster (Ms) and of the three stages (M1..M3), zero once jettisoned; rc "
                f"the X position of the vehicle's CM relative to its initial CM in the vehicle frame (+ towards the "
                f"nose: it moves forward as propellant burns); Tx the axial thrust (liftoff {tx0:,.0f} kN). "
                f"Thesis: 2 673 736 N to 64 s, 889 644 N to 269 s, 43 657 N to 700 s, 66 367 N to 787 s, then 0.")


def _scale(values):
    """(factor, unit text) so the largest |value| reads between 1 and 1000."""
    top = float(np.nanmax(np.abs(values))) if np.isfinite(values).any() else 1.0
    for f, u in ((1e6, "10^6 kg m^2"), (1e3, "10^3 kg m^2")):
        if top >= f:
            return f, u
    return 1.0, "kg m^2"


def _inertia_panels(ax_x, ax_yz, t, inertia, where, prefix):
    """Ixx (roll) on its own axes, Iyy and Izz (pitch, yaw) together: Ixx is much smaller."""
    f, u = _scale(inertia[:, 0])
    ax_x.plot(t, inertia[:, 0] / f, color=COLOURS[0], lw=1.6, label=f"{prefix}xx")
    ax_x.set_ylabel(f"{prefix}xx ({u})")
    ax_x.set_title(f"roll axis X, {where}", fontsize=9.5)
    f, u = _scale(inertia[:, [4, 8]])
    ax_yz.plot(t, inertia[:, 4] / f, color=COLOURS[1], lw=2.2, label=f"{prefix}yy")
    ax_yz.plot(t, inertia[:, 8] / f, color=COLOURS[2], lw=1.2, ls="--", label=f"{prefix}zz")
    ax_yz.set_ylabel(f"{prefix}yy, {prefix}zz ({u})")
    ax_yz.set_title(f"pitch and yaw axes Y, Z, {where}", fontsize=9.5)
    for ax in (ax_x, ax_yz):
        ax.set_xlabel("time after liftoff (s)")
        ax.legend(fontsize=8, loc="upper right")


def fig_4_5(d, out) -> Plot:
    fig, axes = figure(1, 2, figsize=(10, 3.8))
    _inertia_panels(axes[0], axes[1], d["time"], d["inertia"], "about the vehicle's CM", "I")
    fig.suptitle("Thesis Fig. 4-5: moments of inertia of the launch vehicle about its instantaneous CM", y=1.02)
    fig.tight_layout()
    save(fig, out)
    i0 = d["inertia"][0]
    return Plot(str(out), "Thesis Fig. 4-5: moments of inertia of the vehicle",
                f"Ixx (left), Iyy and Izz (right; equal for the axisymmetric stack, dashed Izz on Iyy) of the "
                f"whole vehicle about its instantaneous centre of mass, axes parallel to the vehicle frame. At "
                f"liftoff Ixx = {i0[0]:.3g} and Iyy = {i0[4]:.3g} kg m^2; the steps are the jettisons at 64, "
                f"269 and 700 s.")


def fig_element(d, number, name, label, sub, out) -> Plot | None:
    e = d["elements"].get(name)
    if e is None:
        return None
    t = d["element_time"]
    on = e["attached"] > 0.5
    if not on.any():
        return None
    t_end = float(t[on].max())
    fig, axes = figure(2, 2, figsize=(10, 6.4))
    own = np.where(on[:, None], e["inertia"], np.nan)
    about = np.where(on[:, None], e["inertia_about_vehicle_cm"], np.nan)
    _inertia_panels(axes[0, 0], axes[0, 1], t, own, "about its own CM", f"({sub})I")
    _inertia_panels(axes[1, 0], axes[1, 1], t, about, "about the vehicle's CM", f"({sub})Ic")
    for ax in axes.reshape(-1):
        ax.set_xlim(0, max(t_end * 1.03, 10.0))
    fig.suptitle(f"Thesis Fig. {number}: moments of inertia of the {label}", y=1.0)
    fig.tight_layout()
    save(fig, out)
    return Plot(str(out), f"Thesis Fig. {number}: moments of inertia of the {label}",
                f"Moments of inertia of the {label} ({name}) about its own instantaneous CM (top) and about the "
                f"vehicle's instantaneous CM by the parallel-axis theorem (bottom), axes parallel to the vehicle "
                f"frame; left the roll axis X, right Y and Z. Drawn while attached (to {t_end:.0f} s).")


def thesis_plots(path, out_dir) -> list[Plot]:
    d = read_thesis(path)
    out_dir = Path(out_dir)
    plots = [fig_4_1(d, out_dir / "thesis_fig4-1.png"), fig_4_5(d, out_dir / "thesis_fig4-5.png")]
    for number, name, label, sub in ELEMENT_FIGURES:
        p = fig_element(d, number, name, label, sub, out_dir / f"thesis_fig{number}.png")
        if p is not None:
            plots.append(p)
    return plots


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("thesis")
    p.add_argument("--out-dir", required=True)
    a = p.parse_args(argv)
    for plot in thesis_plots(a.thesis, a.out_dir):
        print(plot.path)


if __name__ == "__main__":
    main()
