#!/usr/bin/env python3
"""The moduli against strain amplitude (bench/moduli/sweep.sh), as a figure
and a markdown table, each modulus over the linear response of its state.

  /usr/bin/python3 bench/moduli/report.py SWEEP.TSV TITLE FIGURE.png > TABLE.md
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
import fiberdat  # noqa: E402

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

path, title, figure = sys.argv[1:4]
d = fiberdat.table(fiberdat.read(path), ["state", "rho", "P", "amplitude", "B", "G", "B_linear",
                                          "G_linear", "unconverged"])
states = sorted(set(d["state"]))
fig, axes = plt.subplots(1, 2, figsize=(10, 4))
for k in states:
    s = d[d["state"] == k]
    s = s[np.argsort(s["amplitude"])]
    label = "rho %.3f, P %.3g" % (s["rho"][0], s["P"][0])
    for ax, m in zip(axes, ("B", "G")):
        line, = ax.plot(s["amplitude"], s[m] / s[m + "_linear"], "o-", label=label)
        bad = s["unconverged"] > 0
        ax.plot(s["amplitude"][bad], (s[m] / s[m + "_linear"])[bad], "x", color="k", ms=9)
for ax, m in zip(axes, ("B", "G")):
    ax.set_xscale("log")
    ax.axvline(0.01, color="gray", ls=":")
    ax.axhline(1.0, color="gray", lw=0.5)
    ax.set_xlabel("strain amplitude")
    ax.set_ylabel("%s(amplitude) / %s linear response" % (m, m))
axes[1].legend(fontsize=7)
fig.suptitle(title + " (x: a state not in balance; dotted: the paper's 1%)")
fig.tight_layout()
fig.savefig(figure, dpi=110)

amps = sorted(set(d["amplitude"]))
print("| state (rho, P) | B linear | G linear | " +
      " | ".join("G at %g / linear" % a for a in amps) + " |")
print("|---|---|---|" + "---|" * len(amps))
for k in states:
    s = d[d["state"] == k]
    cells = []
    for a in amps:
        r = s[s["amplitude"] == a]
        cells.append("%.4f%s" % (r["G"][0] / r["G_linear"][0], " (x)" if r["unconverged"][0] else "")
                     if len(r) else "")
    print("| %.3f, %.3g | %.4g | %.4g | %s |" % (s["rho"][0], s["P"][0], s["B_linear"][0],
                                                  s["G_linear"][0], " | ".join(cells)))
