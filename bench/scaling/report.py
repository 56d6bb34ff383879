#!/usr/bin/env python3
"""Scaling table from bench/scaling/run.sh: time per force evaluation and
memory against size, parallel efficiency on 2 ranks, cost per neighbor pair
against lj/cut.

  py=$(tools/find-python.sh)
  $py bench/scaling/report.py bench/scaling/results.tsv FIGDIR > section.md
"""
import csv
import os
import sys

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from fits import efficiencies, loglog_slope, size_exponent, sweeps, two_rank_efficiency  # noqa: E402


def locality(path):
    """the locality table: the same 1000-fiber assembly replicated in three layouts"""
    if not os.path.exists(path):
        return
    rows = list(csv.DictReader(open(path), delimiter="\t"))
    layouts = list(dict.fromkeys(r["copies"] for r in rows))

    def ns_per_atom(col):
        return {c: [1e6 * float(r[col]) / float(r["atoms"]) for r in rows if r["copies"] == c] for c in layouts}
    per_atom, pair, bond = ns_per_atom("loop_ms_per_eval"), ns_per_atom("pair_ms"), ns_per_atom("bond_ms")
    base = layouts[0]
    P = print
    P("### Locality: one assembly in three layouts\n")
    P("Does the time per atom grow with size because of the order of the atoms in memory? The 1000-fiber "
      "assembly (5000 atoms, box 38.1) is run alone and replicated 27 times (`replicate`): as a 3x3x3 "
      "cube, as a column along z (1x1x27) and as one along x (27x1x1). Every copy has the same contacts "
      "and neighbor pairs, so the work per atom is the same in all four. LAMMPS sorts atoms by spatial "
      "bins, x fastest and z slowest, so a force evaluation sweeps a slab of about 2 (cutoff) Lx Ly at a "
      "time: as small as the single copy's for the z column, three times the cube's for the x column. "
      "If that slab set the cost, the z column would run at the single copy's time per atom and the x "
      "column slowest. Times per atom and force evaluation, 1 rank, fiber/hertz, each layout run %d "
      "times (mean; range in brackets).\n" % max(len(v) for v in per_atom.values()))
    P("| layout | atoms | neighbor pairs per atom | loop (ns/atom) | Pair (ns/atom) | Bond (ns/atom) | "
      "loop over the single copy's | load avg |")
    P("|---|---|---|---|---|---|---|---|")

    def cell(v):
        return "%.0f" % np.mean(v) + (" (%.0f-%.0f)" % (min(v), max(v)) if len(v) > 1 else "")
    for c in layouts:
        r0 = next(r for r in rows if r["copies"] == c)
        P("| %s | %s | %.1f | %s | %s | %s | %.2f | %s |" % (
            c, r0["atoms"], float(r0["neighbor_pairs"]) / float(r0["atoms"]), cell(per_atom[c]), cell(pair[c]),
            cell(bond[c]), np.mean(per_atom[c]) / np.mean(per_atom[base]),
            ", ".join(r["load_avg"] for r in rows if r["copies"] == c)))
    big = [c for c in layouts if c != base]
    if big:
        means = [np.mean(per_atom[c]) for c in big]
        scatter = max((max(per_atom[c]) - min(per_atom[c])) / np.mean(per_atom[c]) for c in big)
        P("\nThe 27-copy layouts take %.2f to %.2f times the single copy's time per atom; their means differ "
          "from each other by %.0f%%, their repeats by up to %.0f%%." % (
              min(means) / np.mean(per_atom[base]), max(means) / np.mean(per_atom[base]),
              100 * (max(means) - min(means)) / np.mean(means), 100 * scatter))
    P("")


def repeats(path, rows, styles):
    """the time exponents and 2-rank efficiencies of the repeated sweeps
    beside the table's"""
    if not os.path.exists(path):
        return
    runs = sweeps(rows, path)
    fits = [{s: size_exponent(w, s) for s in styles} for w in runs]
    exps = [{s: e for s, (e, rr) in f.items() if len(rr) > 1} for f in fits]
    effs = [efficiencies(w) for w in runs]
    print("Repeats: the table's sweep and %d more right after it (same build, `bench/scaling/repeats.tsv`). "
          "Time exponents: %s. 2-rank efficiencies: %s.\n" % (
              len(runs) - 1,
              "; ".join("%s %s" % (s, ", ".join("%.3f" % e[s] for e in exps if s in e)) for s in styles
                        if s in exps[0]),
              "; ".join("%s at %d atoms %s" % (s, n, ", ".join("%.2f" % e[(s, n)] for e in effs if (s, n) in e))
                        for (s, n) in sorted(effs[0]))))


def per_atom_table(rows, styles):
    """time per atom against size for every style of the run, loop and bonded
    terms, with the exponent over all sizes and over those from 5000 atoms"""
    P = print
    sizes = {s: sorted((r for r in rows if r["style"] == s and r["ranks"] == 1), key=lambda r: r["atoms"])
             for s in styles}
    ncol = max(len(v) for v in sizes.values())
    P("Time per atom and force evaluation (1 rank, ns; atoms in brackets). The fiber styles' loop "
      "includes the bonded terms (Bond), which are also run with LAMMPS's bond and angle harmonic "
      "(hertz+harmonic) in place of this package's styles, the fibers being straight. Exponents over "
      "every size, and over the sizes from 5000 atoms up.\n")
    P("| style | term | " + " | ".join("size %d" % (k + 1) for k in range(ncol)) +
      " | ratio largest/smallest | exponent, all sizes | exponent, from 5000 atoms |")
    P("|---|---|" + "---|" * (ncol + 3))
    for s in styles:
        rr = sizes[s]
        if len(rr) < 2:
            continue
        terms = [("loop", "loop_ms_per_eval")] + ([("Bond", "bond_ms")] if s != "lj/cut" else [])
        for name, key in terms:
            x = [r["atoms"] for r in rr]
            y = [float(r[key]) for r in rr]
            pa = [1e6 * t / n for t, n in zip(y, x)]
            big = [(n, t) for n, t in zip(x, y) if n >= 5000]
            P("| %s | %s | %s | %.2f | %.2f | %s |" % (
                s, name, " | ".join("%.0f (%d)" % (v, n) for v, n in zip(pa, x)) + " |" * (ncol - len(x)),
                pa[-1] / pa[0], loglog_slope(x, y),
                "%.2f" % loglog_slope(*zip(*big)) if len(big) > 1 else "-"))
    P("")


def main():
    tsv, figdir = sys.argv[1], sys.argv[2]
    rows = list(csv.DictReader(open(tsv), delimiter="\t"))
    for r in rows:
        for k in ("atoms", "ranks", "nstep", "pair_ms", "bond_ms", "comm_ms", "modify_ms", "loop_ms_per_eval",
                  "mem_MB_per_rank(max)", "neighbor_pairs"):
            r[k] = float(r[k])
    styles = sorted(set(r["style"] for r in rows), key=lambda s: (s == "lj/cut", s))
    one = {(r["style"], r["atoms"]): r for r in rows if r["ranks"] == 1}

    P = print
    P("## 2. Scaling (`bench/scaling/run.sh`)\n")
    P("Frozen random assemblies (`bench/friction/in.bench`): straight fibers of the paper's geometry "
      "(N = 4, l0 = 4.75 D) from `tools/make_assembly.py` at volume fraction 0.27, not relaxed, "
      "k_n = 1000, gamma_S = 0.5 for the history style; NSTEP = 25000/fibers (at least 20) force "
      "evaluations of the same configuration without neighbor rebuilds (setup excluded). "
      "lj/cut: LAMMPS's melt (fcc 0.8442, cutoff 2.5, skin 0.3) at similar atom counts. "
      "Times are the timing breakdown's average over ranks per force evaluation; memory is "
      "LAMMPS's per-rank maximum; parallel efficiency = t(1 rank) / (2 t(2 ranks)).\n")
    P("| style | fibers | atoms | ranks | Pair (ms) | Comm (ms) | Modify (ms) | total (ms) | "
      "memory/rank (MB) | neighbor pairs | ns per neighbor pair (Pair) | parallel efficiency | load avg |")
    P("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for s in styles:
        for r in sorted((r for r in rows if r["style"] == s), key=lambda r: (r["atoms"], r["ranks"])):
            eff = ""
            if r["ranks"] == 2 and (s, r["atoms"]) in one:
                eff = "%.2f" % two_rank_efficiency(one[(s, r["atoms"])]["loop_ms_per_eval"], r["loop_ms_per_eval"])
            per_pair = 1e6 * r["pair_ms"] * r["ranks"] / r["neighbor_pairs"]
            P("| %s | %s | %d | %d | %.4g | %.3g | %.3g | %.4g | %.4g | %d | %.3g | %s | %s |" % (
                s, r["fibers"], r["atoms"], r["ranks"], r["pair_ms"], r["comm_ms"], r["modify_ms"],
                r["loop_ms_per_eval"], r["mem_MB_per_rank(max)"], r["neighbor_pairs"], per_pair, eff,
                r["load_avg"]))
    P("")
    fits = []
    for s in styles:
        rr = sorted((r for r in rows if r["style"] == s and r["ranks"] == 1), key=lambda r: r["atoms"])
        if len(rr) >= 2:
            x = [r["atoms"] for r in rr]
            fits.append("%s: time ~ atoms^%.2f, memory ~ atoms^%.2f (%d sizes, %d to %d atoms)" % (
                s, loglog_slope(x, [r["loop_ms_per_eval"] for r in rr]),
                loglog_slope(x, [r["mem_MB_per_rank(max)"] for r in rr]), len(rr), x[0], x[-1]))
    P("Exponents (1 rank, least squares in log-log): " + "; ".join(fits) + ".\n")
    repeats(os.path.join(os.path.dirname(os.path.abspath(tsv)), "repeats.tsv"), rows, styles)
    per_atom_table(rows, styles)
    lj = [r for r in rows if r["style"] == "lj/cut" and r["ranks"] == 1]
    if lj:
        ljc = np.mean([1e6 * r["pair_ms"] / r["neighbor_pairs"] for r in lj])
        for s in styles:
            if s == "lj/cut":
                continue
            c = [1e6 * r["pair_ms"] / r["neighbor_pairs"] for r in rows if r["style"] == s and r["ranks"] == 1]
            P("Pair time per neighbor pair, %s against lj/cut (1 rank, mean over sizes): %.3g ns "
              "against %.3g ns, ratio %.2f." % (s, np.mean(c), ljc, np.mean(c) / ljc))
        P("")

    locality(os.path.join(os.path.dirname(os.path.abspath(tsv)), "locality.tsv"))

    os.makedirs(figdir, exist_ok=True)
    fig, axs = plt.subplots(1, 2, figsize=(10, 4))
    for s in styles:
        for nr, m in ((1, "o-"), (2, "s--")):
            rr = sorted((r for r in rows if r["style"] == s and r["ranks"] == nr), key=lambda r: r["atoms"])
            if rr:
                x = [r["atoms"] for r in rr]
                axs[0].plot(x, [r["loop_ms_per_eval"] for r in rr], m, label="%s, %d rank%s" % (s, nr, "s" * (nr > 1)))
                axs[1].plot(x, [r["mem_MB_per_rank(max)"] * nr for r in rr], m, label="%s, %d rank%s" % (s, nr, "s" * (nr > 1)))
    for ax, yl in zip(axs, ("time per force evaluation (ms)", "memory, all ranks (MB)")):
        ax.set_xscale("log"); ax.set_yscale("log"); ax.set_xlabel("atoms"); ax.set_ylabel(yl)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(figdir, "scaling.png"), dpi=110)
    P("![time and memory against size](figures/scaling.png)\n")


if __name__ == "__main__":
    main()
