"""Impact error of each body kind of a campaign (the vehicle intact, the dropped elements, the
fragments) against a reference run of the same campaign (the same runs, flown tighter): bodies
matched by (run, body_id), the error the distance between the ECEF impact points. Prints, per
body kind, the matched count, the bodies that impact in one file only, and the median, 99th
percentile and largest error in metres.
Usage: impact_errors.py REFERENCE.h5 CANDIDATE.h5 [LABEL]"""
import sys

import h5py
import numpy as np


def impacts(path):
    with h5py.File(path, "r") as f:
        g = f["impacts"]
        body = [b.decode() if isinstance(b, bytes) else b for b in g["body"][()]]
        keys = list(zip(g["run"][()].astype(int), g["body_id"][()].astype(int)))
        pos = g["position_g"][()]
    return {k: (b, p) for k, b, p in zip(keys, body, pos)}


def main(ref_path, cand_path, label=""):
    ref, cand = impacts(ref_path), impacts(cand_path)
    kinds = sorted({v[0] for v in ref.values()} | {v[0] for v in cand.values()})
    for kind in kinds:
        r = {k: v[1] for k, v in ref.items() if v[0] == kind}
        c = {k: v[1] for k, v in cand.items() if v[0] == kind}
        common = sorted(set(r) & set(c))
        only = len(set(r) ^ set(c))
        if not common:
            print(f"{label}\t{kind}\t0 matched")
            continue
        err = np.array([np.linalg.norm(r[k] - c[k]) for k in common])
        print(f"{label}\t{kind}\t{len(common)} matched\t{only} in one file only\t"
              f"median {np.median(err):.3g} m\tp99 {np.percentile(err, 99):.3g} m\tmax {err.max():.3g} m")


if __name__ == "__main__":
    main(*sys.argv[1:4])
