"""Writes the N shard files of a campaign of R runs made from a real results file (TEMPLATE, an
unsharded campaign of T runs): run id i gets the /runs row and the /impacts rows of template run
i % T, with its id set to i; the attributes and /spec, /strata of the template; shard 0 also
gets its /nominal. For merge tests and benchmarks of sizes no machine here can fly (1 000
shards, 10^6 runs). With --expect OUT.npz it also saves the merged /runs/run, /impacts/run and
/impacts/time a correct merge must give. Usage: fake_shards.py TEMPLATE DIR R N [--expect F]"""
import os
import sys

import h5py
import numpy as np


def rows_of_template(t):
    """Row index in /impacts of each template run's impacts (a list per run, in order)."""
    runs = t["runs/run"][()].astype(np.int64)
    irun = t["impacts/run"][()].astype(np.int64)
    where = {int(r): [] for r in runs}
    for j, r in enumerate(irun):
        where[int(r)].append(j)
    return runs, where


def copy_attrs(src, dst):
    for k, v in src.attrs.items():
        dst.attrs[k] = v


def table(dst, src_group, name, rows, run_ids=None):
    """dst/name = src_group/name[rows] (the run column replaced by run_ids), attributes kept."""
    d = src_group[name]
    if d.dtype.kind == "O" or h5py.check_string_dtype(d.dtype):
        data = np.array(d[()], dtype=object)[rows] if len(rows) else np.array([], dtype=object)
        out = dst.create_dataset(name, data=data.tolist() if len(rows) else [], dtype=h5py.string_dtype("ascii"),
                                 chunks=True, maxshape=(None,), compression="gzip", shuffle=True)
    else:
        data = d[()][rows] if len(rows) else np.zeros((0,) + d.shape[1:])
        if name == "run" and run_ids is not None:
            data = np.asarray(run_ids, dtype=float)
        out = dst.create_dataset(name, data=data, chunks=True, maxshape=(None,) + d.shape[1:],
                                 compression="gzip", shuffle=True, fletcher32=True)
    copy_attrs(d, out)


def main(template, out_dir, total, shards, expect=None):
    os.makedirs(out_dir, exist_ok=True)
    with h5py.File(template, "r") as t:
        runs, where = rows_of_template(t)
        count = len(runs)
        width = len(str(shards - 1))
        exp_irun, exp_itime = [], []
        itime = t["impacts/time"][()]
        for k in range(shards):
            ids = np.arange(k, total, shards)
            src = ids % count
            run_rows = src  # template /runs rows are in run order 0..T-1
            imp_rows, imp_ids = [], []
            for i, s in zip(ids, src):
                r = where[int(runs[s])]
                imp_rows += r
                imp_ids += [i] * len(r)
            path = os.path.join(out_dir, f"shard-{k:0{width}d}-of-{shards}.h5")
            with h5py.File(path, "w") as f:
                copy_attrs(t, f)
                f.attrs["runs"] = float(total)
                f.attrs["shard"] = float(k)
                f.attrs["shard_count"] = float(shards)
                f.attrs["runs_done"] = float(len(ids))
                t.copy("spec", f)
                if "strata" in t:
                    t.copy("strata", f)
                if k == 0 and "nominal" in t:
                    t.copy("nominal", f)
                g = f.create_group("runs")
                for name in t["runs"]:
                    if name == "dispersed_columns":
                        t["runs"].copy(name, g)
                    else:
                        table(g, t["runs"], name, run_rows, ids)
                g = f.create_group("impacts")
                for name in t["impacts"]:
                    table(g, t["impacts"], name, np.array(imp_rows, dtype=np.int64), imp_ids)
        if expect:
            for i in range(total):
                r = where[int(runs[i % count])]
                exp_irun += [i] * len(r)
                exp_itime += [itime[j] for j in r]
            np.savez(expect, run=np.arange(total, dtype=float), impact_run=np.array(exp_irun, dtype=float),
                     impact_time=np.array(exp_itime))


if __name__ == "__main__":
    args = sys.argv[1:]
    expect = None
    if "--expect" in args:
        i = args.index("--expect")
        expect = args[i + 1]
        del args[i:i + 2]
    main(args[0], args[1], int(args[2]), int(args[3]), expect)
