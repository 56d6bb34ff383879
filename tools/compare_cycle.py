#!/usr/bin/env python3
"""Compare two cycle.dat files of examples/cycle/in.cycle state by state.

    compare_cycle.py A.dat B.dat [--rtol 1e-9]

For every column of both (by name) prints the largest difference relative to the column's
scale (its largest magnitude in A), then the first state whose difference
exceeds rtol. Exits 0 if both files have the same states and every column
agrees within rtol, 1 otherwise. Plain Python, no numpy needed.
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fiberdat  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("--rtol", type=float, default=1e-9)
    args = ap.parse_args()
    da, db = fiberdat.read(args.a), fiberdat.read(args.b)
    names = [x for x in da.names if x in db.names]
    # each state as the columns of both, in A's order
    ra, rb = fiberdat.select(da, names), fiberdat.select(db, names)
    print(f"states: {len(ra)} in {args.a}, {len(rb)} in {args.b}")
    n = min(len(ra), len(rb))
    ncol = len(names) if n else 0
    worst, first = [], None
    for c in range(ncol):
        scale = max(abs(r[c]) for r in ra[:n]) or 1.0
        diffs = [abs(ra[k][c] - rb[k][c]) / scale for k in range(n)]
        worst.append(max(diffs))
        for k, d in enumerate(diffs):
            if d > args.rtol and (first is None or k < first[0]):
                first = (k, c, d)
    for c in range(ncol):
        print(f"  {names[c]:>28s}: max |A-B|/max|A| = {worst[c]:.3e}")
    ok = len(ra) == len(rb) and first is None
    if first is not None:
        k, c, d = first
        cycle, rho = (da.rows[k][fiberdat.column(da, x)] for x in ("cycle", "rho"))
        print(f"first difference above rtol {args.rtol:g}: state {k + 1} (cycle {cycle:g}, "
              f"rho {rho:.6g}), column {names[c]}: {d:.3e}")
    print("equal within rtol" if ok else "DIFFERENT")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
