"""Compares the /runs and /impacts tables of two campaign results files value by value (NaN
equal to NaN), leaving out the columns that are not reproducible (wall_time, and journal_check,
which covers it). Exit 0 if equal; else prints the first difference. Usage: h5same.py A.h5 B.h5"""
import sys

import h5py
import numpy as np

SKIP = {"wall_time", "journal_check"}


def main(a_path, b_path):
    with h5py.File(a_path, "r") as a, h5py.File(b_path, "r") as b:
        for group in ("runs", "impacts"):
            names = sorted(set(a[group]) | set(b[group]))
            for name in names:
                if name in SKIP:
                    continue
                if name not in a[group] or name not in b[group]:
                    print(f"/{group}/{name} is in one file only")
                    return 1
                x, y = a[group][name][()], b[group][name][()]
                if x.dtype.kind in "fc":
                    same = x.shape == y.shape and np.array_equal(x, y, equal_nan=True)
                else:
                    same = x.shape == y.shape and (x == y).all()
                if not same:
                    print(f"/{group}/{name} differs ({x.shape} vs {y.shape})")
                    return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:3]))
