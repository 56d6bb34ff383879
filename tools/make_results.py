#!/usr/bin/env python3
"""Regenerate doc/results.md, its figures and doc/data/README.md from the data
that tools/paper_study.sh writes (issue 14: FIBERFRIC against the paper,
Phys. Rev. E 80, 016115). Nothing in the output is edited by hand.

  /usr/bin/python3 tools/make_results.py doc/data > doc/results.md
  /usr/bin/python3 tools/make_results.py doc/data -o doc/results.md [--figures doc/figures]
      [--before doc/data/pre-criterion]

Reads DATA/runs.tsv and DATA/{cycle,moduli,strain}.g<gamma>.s<seed>[.<tag>].dat.
Writes the markdown (stdout, or -o), the figures results_<set>_*.png (default:
the folder figures/ beside the markdown, which is DATA/../figures for stdout)
and DATA/README.md (how each file was made, what its columns are).

Sets, by tag: none = the paper's set (250 fibers, N 4); nf40 = the fast tier
(40 fibers); any other tag (nf100, N8, kn4, kt0.25, truncate, ... joined with
'.') = a variant beyond the paper, compared at the same gamma_S and seeds with
the paper set (or with the fast tier for nf40.<...> tags). Any subset of gamma_S and
seeds may be present: what is missing is reported as "not run".

Per run (tools/analyze_cycle.py's analyse_run on the last cycle, with the
states flagged converged = 0 left out): rho_C where P first exceeds PTH on
compression (refined by in.cycle's bisection, the rows of phase 2, where the file
has them), N_C = z at the first jammed state (of the refinement, if any), alpha,
the P-rho loop area over the compression work, E_s/E_b at the end of
compression, the texture, the slips per state (mean and largest of the slips
column over every row of the measured cycle, phase 2 and unconverged rows
included: each is a relaxation). From runs.tsv: cycle_s, moduli_s and cycle_s
per row of the cycle file (every row is a relaxed state). From the moduli file:
beta (B ~ (rho - rho_C)^beta), g (G ~ (rho - rho_C)^g), the prefactor A_G of
G = A_G (rho - rho_C)^2.5 (the paper's exponent), |G|/B.
Per gamma_S: mean ± standard deviation over seeds (n seeds).

Exponents with their windows (issue 25, item 3), for the paper set and the fast
tier: alpha, beta and g fitted over all states, over rho - rho_C > 0.03 and over
the upper half in rho - rho_C, each with its standard error and its number of
states; the local slope d ln y / d ln(rho - rho_C) of P, B and G by centred
differences over successive states (a panel of the P, B and G figures); van
Wyk's P = A (rho^3 - rho_0^3) fitted beside the power law, with the rms of ln P of
both (table, and the residuals in the figure results_<set>_fits.png).

The deviations from the paper (issue 25, item 7): a section each for alpha, G at
gamma_S = 0 and g, with the paper's claim, the measurement over seeds, the
figures, the literature, the evidence of doc/moduli.md, doc/jamming.md and
doc/relaxation.md (fixed text) and a verdict generated from the data. The force
balance of the states, counted from the fratio column of the cycle files (jammed
states accepted with fmax/<F_n> > 1e-6), is stated at the top of the page.

The slip rule (issue 25, item 5): each set with a tag component truncate
(pair fiber/hertz/history slip truncate, tools/paper_study.sh SLIP=truncate)
against its reference, the same tag without it (slip remove, the paper's rule),
at the same gamma_S and seeds (gamma_S 0, where the rule does not act, from the
reference for both): rho_C, N_C, the loop area, g, A_G, slips per state,
unconverged states and cost per gamma_S, and which of the paper's friction
results (rho_C and N_C falling and the hysteresis rising with gamma_S, g = 2.5,
A_G rising from gamma_S 0 to 0.5) differ between the rules by more than twice
the combined seed standard deviation. "Not run" without truncate runs.

How the numbers moved (issue 25, item 1), with --before DIR: DIR holds earlier
runs in the same layout (doc/data/pre-criterion: the runs accepted by the older
criterion); each set and gamma_S in both gets the seed means before and now and
their change against twice the combined seed sd, and DIR/README.md is written
for DIR's files as for DATA's.

The work is split by role in tools/results/: data (reading, per-run
quantities), exponents (local slopes, window fits, van Wyk's fit), rows
(verdicts), deviations (the deviation sections), moved (before and now), sliprule (the slip-rule
section), figures, markdown (this page) and readme (DATA/README.md).
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from results.data import load_runs  # noqa: E402
from results.markdown import results  # noqa: E402
from results.readme import readme  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("data", help="the folder of runs.tsv and the .dat files (doc/data)")
    ap.add_argument("-o", "--output", help="write the markdown here (default: stdout)")
    ap.add_argument("--figures", help="folder for the figures (default: figures/ beside the markdown)")
    ap.add_argument("--before", help="a folder of earlier runs to compare with (doc/data/pre-criterion)")
    a = ap.parse_args()
    doc = os.path.dirname(os.path.abspath(a.output)) if a.output else os.path.dirname(os.path.abspath(a.data))
    figdir = a.figures or os.path.join(doc, "figures")
    os.makedirs(figdir, exist_ok=True)
    command = "/usr/bin/python3 tools/make_results.py %s %s %s%s" % (
        a.data, "-o" if a.output else ">", a.output or os.path.relpath(os.path.join(doc, "results.md")),
        " --before " + a.before if a.before else "")
    runs, skipped, tsv = load_runs(a.data)
    before = None
    if a.before:
        before, bskipped, btsv = load_runs(a.before)
        with open(os.path.join(a.before, "README.md"), "w") as f:
            f.write(readme(before, bskipped, btsv, command,
                           "%s: the runs before the force-balance criterion (accepted when P stopped moving), "
                           "kept for doc/results.md's comparison, before and after" % a.before))
    text = results(runs, skipped, figdir, os.path.relpath(figdir, doc), command, a.data,
                   os.path.relpath(os.path.join(a.data, "README.md"), doc),
                   before and (before, a.before))
    with open(os.path.join(a.data, "README.md"), "w") as f:
        f.write(readme(runs, skipped, tsv, command))
    if a.output:
        with open(a.output, "w") as f:
            f.write(text)
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main()
