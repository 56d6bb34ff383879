#!/usr/bin/env python3
"""Cost of each relaxed state of an in.cycle run, in force-evaluation
equivalents: the state's minimizer loop time (every round of its
tools/relax.lmp) over the Pair + Bond time of one of its force evaluations
(LAMMPS's timing breakdown, averaged over the state's minimizations).

  /usr/bin/python3 bench/relax/state_cost.py log.lammps cycle.dat

Prints the median and range over the jammed states in balance (contacts
> 0, converged = 1), their median number of force evaluations, and the
loop time of the states not in balance. The first relaxation in the log is
the random placement's, which has no line in cycle.dat.
"""
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import fiberdat  # noqa: E402

HEADER = "# Relax the current state to mechanical equilibrium"


def states(log):
    """per relaxation: (loop seconds, force evaluations, Pair+Bond seconds)"""
    out, cur = [], None
    for line in open(log):
        if line.startswith(HEADER):
            cur = [0.0, 0, 0.0]
            out.append(cur)
        if cur is None:
            continue
        m = re.match(r"Loop time of ([\d.e+-]+) on", line)
        if m:
            cur[0] += float(m.group(1))
        m = re.match(r"\s*Iterations, force evaluations = (\d+) (\d+)", line)
        if m:
            cur[1] += int(m.group(2))
        m = re.match(r"^(Pair|Bond)\s+\|\s*[\d.e+-]+\s*\|\s*([\d.e+-]+)\s*\|", line)
        if m:
            cur[2] += float(m.group(2))
    return out


def main():
    log, dat = sys.argv[1], sys.argv[2]
    rel = states(log)[1:]    # the first: the random placement
    rows = fiberdat.select(fiberdat.read(dat), ("contacts", "converged"))
    if len(rel) != len(rows):
        sys.exit("%d relaxations after the placement's, %d lines in %s" % (len(rel), len(rows), dat))
    eq, evals, flagged = [], [], []
    for (loop, nev, force), (contacts, converged) in zip(rel, rows):
        if contacts > 0 and converged == 1 and nev > 0 and force > 0:
            eq.append(loop / (force / nev))
            evals.append(nev)
        elif converged == 0:
            flagged.append(loop)
    eq = np.array(eq)
    print("jammed states in balance: %d, force-evaluation equivalents median %.0f (%.0f to %.0f), "
          "force evaluations median %.0f" % (len(eq), np.median(eq), eq.min(), eq.max(),
                                              np.median(evals)))
    print("states not in balance: %d, loop time %s s" % (
        len(flagged), ", ".join("%.1f" % t for t in flagged)))


if __name__ == "__main__":
    main()
