"""Reading ANALYSIS.h5 (`footprint analyze`; the layout contract is the header comment of
tools/output/analysis_file.hpp). Every part is optional here: a group that is missing reads
as empty, so the plots and the report degrade to what the file holds.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from plots.common import array, attr, strings


def _table(g, numeric=(), text=()):
    out = {}
    if g is None:
        return out
    for k in numeric:
        if k in g:
            out[k] = np.asarray(g[k][()], dtype=float)
    for k in text:
        if k in g:
            out[k] = strings(g[k])
    return out


@dataclass
class Analysis:
    path: str
    header: dict = field(default_factory=dict)
    analysis_yaml: str = ""
    classes: dict = field(default_factory=dict)
    modes: dict = field(default_factory=dict)
    windows: dict = field(default_factory=dict)
    impacts: dict = field(default_factory=dict)
    groups: dict = field(default_factory=dict)
    ship_hazard: dict = field(default_factory=dict)
    casualty: dict = field(default_factory=dict)
    individual_risk: dict = field(default_factory=dict)
    iip: dict = field(default_factory=dict)
    destruct_lines: dict = field(default_factory=dict)
    fts: dict = field(default_factory=dict)
    command_link: dict = field(default_factory=dict)
    hazard_areas: dict = field(default_factory=dict)
    nominal: dict = field(default_factory=dict)
    grids: dict = field(default_factory=dict)
    strata: dict = field(default_factory=dict)

    @property
    def population(self) -> str:
        return self.header.get("population", "none") or "none"

    @property
    def synthetic_population(self) -> bool:
        if self.casualty:
            if self.casualty.get("attrs", {}).get("synthetic", 0) == 1:
                return True
            if self.casualty.get("attrs", {}).get("population", "") == "synthetic":
                return True
        return self.population == "synthetic"

    @property
    def has_probability_model(self) -> bool:
        """True when the file has the strata table (`footprint analyze` with the probability model);
        older files weigh every run probability_scale / N and have no /strata."""
        return bool(self.strata) and "probability" in self.strata

    @property
    def weighting(self) -> str:
        """"stratified", "sampling_share", or "" for a file that predates the probability model."""
        w = self.header.get("weighting") or self.strata.get("attrs", {}).get("weighting") or ""
        return str(w)

    @property
    def pf(self) -> float:
        """Per-flight failure probability of the probability model (NaN when there is none)."""
        v = self.strata.get("attrs", {}).get("pf", self.header.get("pf"))
        try:
            v = float(v)
        except (TypeError, ValueError):
            return float("nan")
        return v if self.weighting == "stratified" else float("nan")

    def group_rows(self, grouping: str):
        """Row indices of /groups with the given grouping ("class", "class+mode", ...)."""
        g = self.groups.get("grouping", [])
        return [i for i, v in enumerate(g) if v == grouping]

    def contour_rings(self, table: dict, row: int):
        """[(fraction, parent, lat array, lon array)] of a group's contour rings."""
        out = []
        if "contour_ring_group" not in table:
            return out
        offs = table.get("contour_ring_offset", np.zeros(1)).astype(int)
        verts = table.get("contour_vertices", np.zeros((0, 2)))
        fr = table.get("fractions", np.zeros(0))
        for r, grp in enumerate(table["contour_ring_group"]):
            if int(grp) != row:
                continue
            k = int(table["contour_ring_fraction"][r])
            v = verts[offs[r]:offs[r + 1]]
            if len(v) < 3:
                continue
            out.append((float(fr[k]) if k < len(fr) else float("nan"), int(table["contour_ring_parent"][r]),
                        np.append(v[:, 0], v[0, 0]), np.append(v[:, 1], v[0, 1])))
        return out


STRATA_NUMERIC = ("nominal", "start", "end", "probability", "runs", "errors", "planned", "weight", "conditional_ec",
                  "conditional_ec_standard_error", "conditional_ec_upper95", "ec")
STRATA_TEXT = ("label", "mode_name", "phase_name", "verdict")

GROUP_NUMERIC = (
    "class", "mode", "window", "count", "runs", "total_weight", "effective_count", "mean_latitude",
    "mean_longitude", "covariance", "min_downrange", "max_downrange", "min_crossrange", "max_crossrange",
    "max_abs_crossrange", "sigma_levels", "sigma_containment", "ellipse_semi_major", "ellipse_semi_minor",
    "ellipse_azimuth", "ellipse_observed", "ellipse_confidence", "ellipse_polygon", "fractions",
    "runs_needed", "contour_threshold", "contour_area", "contour_confidence", "contour_adequate",
    "contour_ring_group", "contour_ring_fraction", "contour_ring_parent", "contour_ring_offset",
    "contour_vertices")


def read_analysis(path: str) -> Analysis:
    import h5py

    a = Analysis(path=str(path))
    with h5py.File(path, "r") as f:
        a.header = {k: attr(f, k) for k in f.attrs.keys()}
        if a.header.get("format") not in (None, "footprint-analysis"):
            raise ValueError(f"{path}: not a footprint analysis file (format {a.header.get('format')!r})")
        if "spec" in f:
            a.analysis_yaml = attr(f["spec"], "analysis_yaml", "") or ""
        a.classes = _table(f.get("classes"), ("impacts", "runs", "casualty_area_override"), ("name", "body"))
        a.modes = _table(f.get("modes"), ("index", "runs", "impacts"), ("name", "kind"))
        a.windows = _table(f.get("windows"), ("start", "end"), ("label",))
        a.impacts = _table(f.get("impacts"), ("run", "class", "mode", "window", "failure_time", "time", "latitude",
                                              "longitude", "weight", "kinetic_energy", "mass", "casualty_area",
                                              "counted", "downrange", "crossrange"), ("class_name", "mode_name"))
        for name in ("groups", "ship_hazard"):
            g = f.get(name)
            t = _table(g, GROUP_NUMERIC, ("grouping", "label"))
            if g is not None:
                t["attrs"] = {k: attr(g, k) for k in g.attrs.keys()}
            setattr(a, name, t)
        g = f.get("casualty")
        if g is not None:
            c = {"attrs": {k: attr(g, k) for k in g.attrs.keys()}}
            for k, ds in g.items():
                if hasattr(ds, "shape"):
                    if ds.dtype.kind in "SOU":
                        c[k] = strings(ds)
                    else:
                        c[k] = np.asarray(ds[()], dtype=float)
                        if k == "population_density":
                            c["population_density_attrs"] = {n: attr(ds, n) for n in ds.attrs.keys()}
            # subgroups of the probability model: the dominant risk sources and the sheltering model
            src = g.get("sources")
            if src is not None:
                c["sources"] = _table(src, ("ec", "standard_error", "share"), ("kind", "name"))
                c["sources"]["attrs"] = {k: attr(src, k) for k in src.attrs.keys()}
            sh = g.get("sheltering")
            if sh is not None:
                c["sheltering"] = _table(sh, ("min_density", "open", "light", "heavy"), ("name",))
            # the population layers as used, their coverage of the impacts, the countries' shares
            ly = g.get("layers")
            if ly is not None:
                c["layers"] = _table(ly, ("synthetic", "cell_size", "south", "north", "west", "east", "share", "impacts"),
                                     ("name", "file", "label"))
            cov = g.get("coverage")
            if cov is not None:
                c["coverage"] = {k: float(np.asarray(cov[k][()]).reshape(-1)[0]) for k in cov.keys()}
                c["coverage"]["land_mask"] = attr(cov, "land_mask")
            ct = g.get("countries")
            if ct is not None:
                c["countries"] = _table(ct, ("iso_numeric", "population", "impact_probability", "impacts", "ec",
                                             "ec_smoothed"), ("alpha_3", "name"))
            a.casualty = c
        g = f.get("individual_risk")
        if g is not None:
            a.individual_risk = _table(g, ("latitude", "longitude", "risk", "within_limit", "standard_error", "lower95",
                                           "upper95"), ("name", "verdict"))
            a.individual_risk["attrs"] = {k: attr(g, k) for k in g.attrs.keys()}
        a.iip = _table(f.get("iip"), ("time", "latitude", "longitude", "impact_time"))
        ha = f.get("hazard_areas")
        if ha is not None:
            for name, g in ha.items():
                a.hazard_areas[name] = {k: float(np.asarray(g[k][()]).reshape(-1)[0]) for k in
                                        ("area", "peak", "time_start", "time_end", "impacts")}
                a.hazard_areas[name].update({k: float(attr(g, k)) for k in ("size", "threshold")})
                a.hazard_areas[name]["rectangles"] = _table(g, ("south", "north", "west", "east"))
        a.fts = _table(f.get("fts"), ("runs", "probability", "share", "mean_delay", "ec", "ec_smoothed"), ("mode", "rule"))
        g = f.get("command_link")
        if g is not None:
            cols = ("runs", "probability", "closed_share", "worst_case_share", "nominal_share", "commanded",
                    "received_share", "lost", "lost_probability", "lost_ec", "lost_ec_smoothed", "out_of_view_share",
                    "worst_run", "worst_margin")
            a.command_link = {"attrs": {k: attr(g, k) for k in g.attrs.keys()},
                              "strata": _table(g.get("strata"), cols, ("label", "mode", "phase")),
                              "modes": _table(g.get("modes"), cols, ("label", "mode", "phase"))}
        a.destruct_lines = _table(f.get("destruct_lines"), ("vertex_offset", "vertices", "crossed", "crossing_time",
                                                             "crossing_latitude", "crossing_longitude"),
                                  ("name", "label"))
        g = f.get("nominal")
        a.nominal = _table(g, ("time", "latitude", "longitude", "altitude"))
        if g is not None:
            a.nominal["attrs"] = {k: attr(g, k) for k in g.attrs.keys()}
        g = f.get("strata")
        if g is not None:
            a.strata = _table(g, STRATA_NUMERIC, STRATA_TEXT)
            a.strata["attrs"] = {k: attr(g, k) for k in g.attrs.keys()}
        g = f.get("grids")
        if g is not None:
            a.grids = _table(g, ("latitude_edges", "longitude_edges", "probability", "count"), ("class",))
            a.grids["attrs"] = {k: attr(g, k) for k in g.attrs.keys()}
    return a


def population_layers(a) -> list:
    """[(name, south, north, west, east), ...] (deg) of the population layers the analysis used,
    finest first; empty without them."""
    ly = (a.casualty or {}).get("layers") if a is not None else None
    if not ly or "name" not in ly:
        return []
    return [(ly["name"][i], ly["south"][i], ly["north"][i], ly["west"][i], ly["east"][i]) for i in range(len(ly["name"]))]


def destruct_polylines(a: Analysis):
    """[(name, lat array, lon array)] of the destruct lines."""
    d = a.destruct_lines
    if "vertices" not in d or "vertex_offset" not in d:
        return []
    offs = d["vertex_offset"].astype(int)
    names = d.get("name") or [f"line {k}" for k in range(len(offs) - 1)]
    labels = d.get("label") or [""] * len(names)
    names = [f"{n} ({l})" if l and l != n else n for n, l in zip(names, labels)]
    v = d["vertices"].reshape(-1, 2)
    return [(names[k], v[offs[k]:offs[k + 1], 0], v[offs[k]:offs[k + 1], 1]) for k in range(len(offs) - 1)]


__all__ = ["Analysis", "read_analysis", "destruct_polylines", "array"]
