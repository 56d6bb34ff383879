#!/usr/bin/env python3
"""Markdown section and plot for bench/bending/run.sh.

    report.py RESULTS_TSV FIGDIR

Prints the section to stdout and writes FIGDIR/bending_vs_N.png (referenced
from the markdown as figures/bending_vs_N.png). Needs numpy and matplotlib:
run it with the python printed by tools/find-python.sh.
"""
import csv
import os
import sys

import numpy as np
import matplotlib

matplotlib.use("Agg")  # no display on the build machines
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402

FIG = "bending_vs_N.png"


def load(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f, delimiter="\t"))
    out = {}
    for test in ("cantilever", "buckling"):
        r = sorted((x for x in rows if x["test"] == test), key=lambda x: int(x["N"]))
        out[test] = {k: np.array([float(x[k]) for x in r])
                     for k in ("N", "l0", "simulated", "discrete_formula", "continuum_formula",
                               "rel_err_vs_discrete", "rel_err_vs_continuum", "wall_s")}
    return out


def table(d):
    lines = ["| test | N | l0 (D) | simulated | discrete formula | continuum formula "
             "| rel. err. vs discrete | rel. err. vs continuum | wall (s) |",
             "|---|---|---|---|---|---|---|---|---|"]
    for test, t in d.items():
        for i in range(len(t["N"])):
            lines.append("| %s | %d | %.6g | %.10g | %.10g | %.10g | %.2e | %.4e | %.2f |" % (
                test, t["N"][i], t["l0"][i], t["simulated"][i], t["discrete_formula"][i],
                t["continuum_formula"][i], t["rel_err_vs_discrete"][i],
                t["rel_err_vs_continuum"][i], t["wall_s"][i]))
    return "\n".join(lines)


def findings(d):
    c, b = d["cantilever"], d["buckling"]
    s = []
    ic = int(np.argmax(np.abs(c["rel_err_vs_discrete"])))
    ib = int(np.argmax(np.abs(b["rel_err_vs_discrete"])))
    # deflection / length at the worst cantilever case: the residual is the
    # geometric nonlinearity of the finite tip force, which grows with it
    L = c["N"] * c["l0"]
    s.append("Both tests follow the exact discrete formulas: the largest |relative error| is "
             "%.1e for the cantilever (N = %d, where the tip deflection is %.1e L, the largest) "
             "and %.1e for the buckling force (N = %d), the latter within the bisection's "
             "relative bracket width 1e-5." % (
                 abs(c["rel_err_vs_discrete"][ic]), c["N"][ic], (c["simulated"] / L)[ic],
                 abs(b["rel_err_vs_discrete"][ib]), b["N"][ib]))
    nerr = c["N"] * c["rel_err_vs_continuum"]
    s.append("Against the continuum rod of the same length and EI = K_B l0 the chain is too "
             "stiff: the tip deflection is off by %.1f%% at N = %d, %.1f%% at N = 4 and "
             "%.1f%% at N = %d; N times the error goes from %.3f to %.3f, approaching the "
             "-3/2 of the discrete formula's (1-1/N)(1-1/(2N)) - 1 ~ -3/(2N)." % (
                 100 * c["rel_err_vs_continuum"][0], c["N"][0],
                 100 * c["rel_err_vs_continuum"][c["N"] == 4][0] if (c["N"] == 4).any()
                 else float("nan"),
                 100 * c["rel_err_vs_continuum"][-1], c["N"][-1], nerr[0], nerr[-1]))
    eb = b["rel_err_vs_continuum"]
    sign = np.nonzero(np.diff(np.sign(eb)))[0]
    cross = (" and changes sign between N = %d and %d" % (b["N"][sign[0]], b["N"][sign[0] + 1])
             if len(sign) else "")
    Lb = b["N"][-1] * b["l0"][-1]
    s.append("The buckling force is below Euler's pi^2 K_B l0/L^2 by %.1f%% at N = %d "
             "(%.1f%% at N = 4)%s; at N = %d the simulated threshold is off Euler by "
             "%+.2e: the N-independent term pi^2 (D/L)^2/16 = %.2e that the finite "
             "K_S/K_B = 16 (l0/D)^2 adds to F_c, plus the discretization term "
             "-pi^2/(12 N^2) = %.1e." % (
                 -100 * eb[0], b["N"][0],
                 -100 * eb[b["N"] == 4][0] if (b["N"] == 4).any() else float("nan"), cross,
                 b["N"][-1], eb[-1], np.pi ** 2 / (16 * Lb ** 2),
                 -np.pi ** 2 / (12 * b["N"][-1] ** 2)))
    wall = sum(t["wall_s"].sum() for t in d.values())
    s.append("The %d LAMMPS runs took %.0f s of wall time in total." % (
        sum(len(t["N"]) for t in d.values()), wall))
    return " ".join(s)


def plot(d, path):
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    styles = {("cantilever", "discrete"): ("C0", "o", "-"),
              ("cantilever", "continuum"): ("C0", "s", "--"),
              ("buckling", "discrete"): ("C3", "o", "-"),
              ("buckling", "continuum"): ("C3", "s", "--")}
    for (test, ref), (col, mk, ls) in styles.items():
        t = d[test]
        e = t["rel_err_vs_" + ref]
        ax.plot(t["N"], np.abs(e), ls=ls, color=col, lw=1)
        neg = e < 0
        # filled markers: simulated above the formula, open: below
        ax.plot(t["N"][~neg], np.abs(e[~neg]), mk, color=col, ls="none")
        ax.plot(t["N"][neg], np.abs(e[neg]), mk, color=col, ls="none", mfc="none")
        ax.plot([], [], marker=mk, color=col, ls=ls, label="%s vs %s" % (test, ref))
    n = np.geomspace(d["cantilever"]["N"].min(), d["cantilever"]["N"].max(), 50)
    ax.plot(n, 1.5 / n, ":", color="gray", label="3/(2N)")
    ax.set_xscale("log", base=2)
    ax.set_xticks(d["cantilever"]["N"])
    ax.xaxis.set_major_formatter(matplotlib.ticker.ScalarFormatter())
    ax.xaxis.set_minor_locator(matplotlib.ticker.NullLocator())
    ax.set_yscale("log")
    ax.set_xlabel("segments per fiber N (L = 19 D fixed)")
    ax.set_ylabel("|relative error|")
    ax.set_title("Bending accuracy (open markers: simulated below the formula)", fontsize=10)
    ax.grid(True, which="major", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: report.py RESULTS_TSV FIGDIR")
    d = load(sys.argv[1])
    os.makedirs(sys.argv[2], exist_ok=True)
    plot(d, os.path.join(sys.argv[2], FIG))
    c = d["cantilever"]
    # tip force from the continuum column, F = 3 K_B l0 w / L^3 (K_B = 1 here)
    force = 3 * c["continuum_formula"] * c["l0"] / (c["N"] * c["l0"]) ** 3
    print("### Bending accuracy against N (bench/bending/run.sh)\n")
    print("One fiber of the paper's reduced set (L = 19 D, K_B = 1, K_S = 16 (l0/D)^2 K_B, "
          "l0 = L/N). Cantilever: `examples/cantilever/in.cantilever` (first segment "
          "clamped, tip force F = %.2g K_B/D, FIRE to a force norm of 1e-12); tip deflection against "
          "F L^3/(3 kappa_N), kappa_N = K_B l0/((1-1/N)(1-1/(2N))), and the continuum "
          "F L^3/(3 K_B l0). Buckling: `bench/bending/in.buckle`, a periodic chain of 2N "
          "segments in a cell of length ~2L, first-mode perturbation, FIRE; bisection on the "
          "cell length until the bond forces of the stable and buckled ends differ by < 1e-5 "
          "(relative); against F_c = K_S/(2 l0) (1 - sqrt(1 - 16 (K_B/K_S) sin^2(pi/(2N)))) "
          "and Euler's pi^2 K_B l0/L^2. Units: lengths D, deflections D, forces K_B/D.\n"
          % np.median(force))
    print(table(d) + "\n")
    print(findings(d) + "\n")
    print("![bending accuracy against N](figures/%s)" % FIG)


if __name__ == "__main__":
    main()
