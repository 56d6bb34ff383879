"""How the headline numbers moved (tools/make_results.py --before, issue 25 item 1):
each set and gamma_S present both in the data and in an earlier folder of data
(doc/data/pre-criterion: the runs accepted by the older criterion, P stopped
moving), the seed means before and now and their change, judged against twice
the combined seed standard deviation."""
import numpy as np

from .data import by_gamma, set_label, tagged
from .deviations import balance_table
from .rows import cell, gap, gap_words, table

# (quantity, key of the run, significant digits)
QUANTITIES = (("rho_C", "rhoC", 4), ("N_C", "NC", 3), ("alpha", "alpha", 3), ("alpha, upper half", "alpha_upper", 3),
              ("beta (B)", "beta", 3), ("g (G)", "g", 3), ("A_G (G = A_G (rho - rho_C)^2.5)", "AG", 3),
              ("max \\|G\\|/B", "GBmax", 2), ("loop area / compression work", "fdiss", 2),
              ("unconverged cycle states", "unconv", 3), ("cycle_s", "cycle_s", 3), ("moduli_s", "moduli_s", 3))


def change_text(old, new, key):
    d, s, judged = gap(old, new, key)
    return gap_words(d, s, judged, "one seed on a side: no scatter") if np.isfinite(d) else "n/a"


def moved_rows(runs, before):
    rows = []
    for tag in sorted({r["tag"] for r in runs} & {r["tag"] for r in before}):
        now, then = by_gamma(tagged(runs, tag)), by_gamma(tagged(before, tag))
        for g in sorted(set(now) & set(then)):
            seeds = "%s / %s" % (", ".join(str(r["seed"]) for r in then[g]), ", ".join(str(r["seed"]) for r in now[g]))
            rows += [[set_label(tag), "%g" % g, seeds, q, cell(then[g], k, p), cell(now[g], k, p),
                      change_text(then[g], now[g], k)] for q, k, p in QUANTITIES]
    return rows


def moved_section(runs, before, where):
    """the table of changes, the force balance of the earlier runs, and what is not rerun yet"""
    rows = moved_rows(runs, before)
    redone = {(r["tag"], r["gamma"]) for r in runs}
    waiting = sorted({(r["tag"], r["gamma"]) for r in before} - redone)
    out = ["The runs before the force-balance criterion are kept in `%s` (their runs.tsv and README.md there): "
           "they were accepted when 1000 fire iterations moved P by less than 1%%, and their states' force balance "
           "is counted below from their fratio column. Each row: a quantity of one set at one gamma_S, the seed "
           "mean ± sd (n) before and now (seeds before / now), and the change now - before against twice the "
           "combined seed standard deviation (both sides with 2 seeds or more)." % where, ""]
    out += table(["set", "gamma_S", "seeds", "quantity", "before", "now", "change"], rows) if rows else \
        ["No set and gamma_S is in both folders yet."]
    out += ["", "The force balance of the runs before (jammed states accepted above the criterion):", ""]
    out += balance_table([(set_label(t), tagged(before, t)) for t in sorted({r["tag"] for r in before})])
    if waiting:
        out += ["", "Not rerun yet under the criterion: " + "; ".join(
            "%s gamma_S %g" % (set_label(t), g) for t, g in waiting) + "."]
    return out
