#!/usr/bin/env python3
"""The moduli against strain amplitude (bench/moduli/sweep.sh), as a figure
and a markdown table, each modulus over the linear response of its state
(compute fiber/moduli), or with friction, which has none, over the modulus
at the smallest amplitude.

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
frictional = bool(np.isnan(d["G_linear"]).any())
ref_name = "smallest amplitude" if frictional else "linear response"


def reference(s, m):
    """the modulus m of state rows s the ratios are taken to"""
    return s[m][np.argmin(s["amplitude"])] if frictional else s[m + "_linear"][0]


fig, axes = plt.subplots(1, 2, figsize=(10, 4))
for k in states:
    s = d[d["state"] == k]
    s = s[np.argsort(s["amplitude"])]
    label = "rho %.3f, P %.3g" % (s["rho"][0], s["P"][0])
    for ax, m in zip(axes, ("B", "G")):
        r = s[m] / reference(s, m)
        ax.plot(s["amplitude"], r, "o-", label=label)
        bad = s["unconverged"] > 0
        ax.plot(s["amplitude"][bad], r[bad], "x", color="k", ms=9)
for ax, m in zip(axes, ("B", "G")):
    ax.set_xscale("log")
    ax.axvline(0.01, color="gray", ls=":")
    ax.axhline(1.0, color="gray", lw=0.5)
    ax.set_xlabel("strain amplitude")
    ax.set_ylabel("%s(amplitude) / %s at %s" % (m, m, ref_name))
if frictional:
    for ax in axes:
        ax.set_yscale("log")
axes[1].legend(fontsize=7)
fig.suptitle(title + " (x: an increment not in balance; dotted: the paper's 1%)")
fig.tight_layout()
fig.savefig(figure, dpi=110)

amps = sorted(set(d["amplitude"]))
ref = "at %g" % amps[0] if frictional else "linear"
print("| state (rho, P) | B %s | G %s | " % (ref, ref) +
      " | ".join("G at %g / G %s" % (a, ref) for a in amps) + " |")
print("|---|---|---|" + "---|" * len(amps))
for k in states:
    s = d[d["state"] == k]
    cells = []
    for a in amps:
        r = s[s["amplitude"] == a]
        cells.append("%.4f%s" % (r["G"][0] / reference(s, "G"), " (x)" if r["unconverged"][0] else "")
                     if len(r) else "")
    print("| %.3f, %.3g | %.4g | %.4g | %s |" % (s["rho"][0], s["P"][0], reference(s, "B"),
                                                  reference(s, "G"), " | ".join(cells)))
