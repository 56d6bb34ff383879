#!/usr/bin/env python3
"""The local slope d ln P / d ln(rho - rho_C) of frictionless compressions
under the two normal contact laws (bench/contact_law/run.sh OUT): per run
(OUT/<law>.s<seed>/cycle.dat, the last cycle, states flagged converged = 0
left out, rho_C refined) the slope at successive jammed states, and per law
the median slope over the states with rho - rho_C below NEAR and above FAR,
and alpha fitted over rho - rho_C < NEAR.

  /usr/bin/python3 bench/contact_law/report.py OUT [--figure PNG]
"""
import argparse
import glob
import os
import sys

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from analyze_cycle import analyse_run, loglog_fit  # noqa: E402
from results.exponents import local_slope  # noqa: E402

PTH = 1e-3    # in.cycle's pth
NEAR = 0.02   # next to jamming: rho - rho_C below this
FAR = 0.05    # away from it
# soft spheres: P ~ (phi - phi_C)^(a - 1) for contact energies ~ delta^a (O'Hern et al. 2003)
EXPECTED = {"hertz": 1.5, "linear": 1.0}


def runs(out):
    for path in sorted(glob.glob(os.path.join(out, "*.s*", "cycle.dat"))):
        law, seed = os.path.basename(os.path.dirname(path)).split(".s")
        r = analyse_run(path, None, PTH, converged_only=True)
        m = r["comp"]["P"] > PTH
        dx, P = r["comp"]["rho"][m] - r["rhoC"], r["comp"]["P"][m]
        yield law, int(seed), r, dx, P


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out")
    ap.add_argument("--figure")
    a = ap.parse_args()
    per = {}
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    colour = {"hertz": "C0", "linear": "C3"}
    for law, seed, r, dx, P in runs(a.out):
        x, s = local_slope(dx, P)
        d = per.setdefault(law, dict(near=[], far=[], alpha=[], rhoC=[], NC=[], n=0))
        d["near"] += list(s[x < NEAR])
        d["far"] += list(s[x > FAR])
        near = dx < NEAR
        d["alpha"].append(loglog_fit(dx[near], P[near])[0])
        d["rhoC"].append(r["rhoC"])
        d["NC"].append(r["NC"])
        d["n"] += 1
        lab = None if seed != 1 else "law %s" % law
        ax[0].loglog(dx[dx > 0], P[dx > 0], "o-", ms=3, color=colour[law], alpha=0.6, label=lab)
        ax[1].semilogx(x, s, "o-", ms=3, color=colour[law], alpha=0.6, label=lab)
    print("| law | runs | rho_C | N_C | median local slope, rho - rho_C < %g (states) | alpha fitted over rho - rho_C < %g (mean ± sd) | median local slope, rho - rho_C > %g (states) | soft spheres next to jamming |" % (NEAR, NEAR, FAR))
    print("|---|---|---|---|---|---|---|---|")
    for law, d in sorted(per.items()):
        al = np.array([v for v in d["alpha"] if np.isfinite(v)])
        print("| %s | %d | %.4f ± %.4f | %.2f ± %.2f | %.2f (%d) | %s | %.2f (%d) | %g |" % (
            law, d["n"], np.mean(d["rhoC"]), np.std(d["rhoC"], ddof=1), np.mean(d["NC"]), np.std(d["NC"], ddof=1),
            np.median(d["near"]) if d["near"] else np.nan, len(d["near"]),
            "%.2f ± %.2f (%d runs)" % (al.mean(), al.std(ddof=1), len(al)) if len(al) > 1 else "n/a",
            np.median(d["far"]) if d["far"] else np.nan, len(d["far"]), EXPECTED[law]))
    if a.figure:
        for law, e in EXPECTED.items():
            ax[1].axhline(e, color=colour[law], ls=":", lw=1)
        ax[1].axhline(3, color="k", ls=":", lw=1, label="3 (the paper)")
        ax[0].set_xlabel("ρ - ρ_C"); ax[0].set_ylabel("P  (K_B l0 / L^4)")
        ax[1].set_xlabel("ρ - ρ_C"); ax[1].set_ylabel("d ln P / d ln(ρ - ρ_C)")
        for x in ax:
            x.legend(fontsize=8)
        ax[1].set_title("dotted: 1.5 (Hertz), 1 (linear), 3", fontsize=9)
        fig.tight_layout()
        fig.savefig(a.figure, dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
