"""The slip-rule section of doc/results.md (tools/make_results.py, issue 25 item 5):
each set run with `pair_style fiber/hertz/history slip truncate` (tag component
`truncate`, tools/paper_study.sh SLIP=truncate) against its reference, the same
tag without it (slip remove, the paper's rule), at the same gamma_S and seeds,
and which of the paper's friction results change with the rule."""
import numpy as np

from .data import by_gamma, set_label, tagged
from .rows import cell, gap, gap_words, row_each, row_hysteresis, row_prefactor, row_trend, table

TRUNCATE = "truncate"
TITLE = "The slip rule: remove (the paper's) against truncate"

# (column, key of the run, significant digits)
QUANTITIES = (("rho_C", "rhoC", 4), ("N_C", "NC", 3), ("loop area / compression work", "fdiss", 2),
              ("g (G)", "g", 3), ("A_G (G = A_G (rho - rho_C)^2.5)", "AG", 3),
              ("slips per state, measured cycle", "slips_state", 3), ("largest slips in a state", "slips_max", 3),
              ("unconverged states, all cycles", "unconv", 2), ("cycle_s", "cycle_s", 3),
              ("moduli_s", "moduli_s", 3), ("s per cycle state", "s_state", 2))

# the paper's friction results: (claim, key, its check in rows.py on {gamma_S: runs})
RESULTS = (("rho_C falls with gamma_S", "rhoC", lambda gs, bg: row_trend("", "rhoC", gs, bg)),
           ("N_C falls with gamma_S", "NC", lambda gs, bg: row_trend("", "NC", gs, bg)),
           ("hysteresis rises with gamma_S (above gamma_S 0's)", "fdiss", row_hysteresis),
           ("g = 2.5 (each gamma_S > 0)", "g", lambda gs, bg: row_each("", "", "g", [g for g in gs if g > 0], bg, [])),
           ("A_G rises from gamma_S 0 to 0.5 (and is the same at 0.5 and 0.8)", "AG", row_prefactor))


def is_truncate(tag):
    # by component: numbers such as kn0.25 hold dots too, never the word
    return TRUNCATE in tag.split(".")


def remove_tag(tag):
    """the reference of a truncate tag: the same tag without the component"""
    return ".".join(c for c in tag.split(".") if c != TRUNCATE)


def paired(runs, tag):
    """({gamma_S: remove runs}, {gamma_S: truncate runs}) at the truncate set's gamma_S,
    the reference with the same seeds there. Without truncate runs of its own at
    gamma_S 0 the reference's (same seeds) stand for both rules: without friction
    in.cycle uses pair fiber/hertz, no springs, and the rule does not act; the
    trends from gamma_S 0 need them."""
    ref = tagged(runs, remove_tag(tag))
    bt = by_gamma(tagged(runs, tag))

    def same(g, seeds):
        return [r for r in ref if r["gamma"] == g and r["seed"] in seeds]
    br = {g: same(g, {r["seed"] for r in rr}) for g, rr in bt.items()}
    zero = same(0.0, {r["seed"] for rr in bt.values() for r in rr})
    if 0.0 not in bt and zero:
        br[0.0] = bt[0.0] = zero
    return br, bt


def seeds_of(runs):
    return ", ".join(str(r["seed"]) for r in runs) or "—"


def rule_rows(tag, br, bt):
    """two table rows per gamma_S (remove, truncate), one where both rules share the runs"""
    ref = set_label(remove_tag(tag))
    rows = []
    for g in sorted(bt):
        both = [("remove = truncate (no friction)", br[g])] if br[g] is bt[g] else \
            [("remove (%s)" % ref, br[g]), ("truncate", bt[g])]
        rows += [[tag, "%g" % g, rule, seeds_of(rr)] + [cell(rr, k, p) for _, k, p in QUANTITIES]
                 for rule, rr in both]
    return rows


def gap_text(g, d, s, judged):
    if not np.isfinite(d):
        return "gamma_S %g n/a" % g
    return "gamma_S %g %s" % (g, gap_words(d, s, judged, "one seed: no scatter"))


# the verdicts of dependence, in the order of the summary
VERDICTS = ("depends on the rule", "does not depend on the rule", "undecided")


def dependence(gaps):
    """the verdict over the gamma_S with friction at which a gap can be judged"""
    judged = [abs(d) > s for d, s, ok in gaps if ok]
    if not judged:
        return "undecided (no gamma_S > 0 with a value from 2 seeds under both rules)"
    return "**depends on the rule**" if any(judged) else "does not depend on the rule (within the seed scatter)"


def reading(tag, br, bt):
    """per friction result of the paper: the change between the rules and its check under each"""
    gs = sorted(bt)
    fr = [g for g in gs if g > 0]
    out, summary = [], {v: [] for v in VERDICTS}
    for claim, key, check in RESULTS:
        gaps = {g: gap(br[g], bt[g], key) for g in fr}
        v = dependence(gaps.values())
        summary[v.split(" (")[0].strip("*")].append(claim.split(" (")[0])
        out.append("- %s: %s. truncate - remove: %s. The paper's claim under remove: %s; under truncate: %s." % (
            claim, v, "; ".join(gap_text(g, *gaps[g]) for g in fr) or "no gamma_S > 0",
            check(gs, br).verdict, check(gs, bt).verdict))
    lead = "**%s against %s** (gamma_S %s):" % (tag, set_label(remove_tag(tag)), ", ".join("%g" % g for g in gs))
    return [lead, ""] + out + ["", "In short, for %s: %s." % (tag, "; ".join(
        "%s: %s" % (v, ", ".join(c)) for v, c in summary.items() if c))]


INTRO = (
    "`pair_style fiber/hertz/history slip remove` (the default and the paper's rule: a spring at the Coulomb bound "
    "is removed and re-forms unloaded) against `slip truncate` (Cundall-Strack: the spring is shortened to the bound "
    "and the contact keeps \\|F_t\\| = gamma_S F_n while it slides), from tools/paper_study.sh SLIP=truncate. Each "
    "truncate set is compared with its reference, the same tag without `truncate`, at the same gamma_S and seeds; at "
    "gamma_S 0 there is no friction and no spring (pair fiber/hertz), the rule does not act, and the reference's runs "
    "stand for both rules. Cells: mean ± sd over seeds (n). rho_C (refined where the file has the refinement's "
    "phase 2 rows), N_C, the loop area over the compression work, g and A_G as in the tables above. Slips per "
    "state: the slips column of the cycle file (springs broken, or slid under truncate, in one state's "
    "relaxation) averaged over every row of the measured cycle, compression, release and phase 2, converged or "
    "not, as each is a relaxation; the largest: the most in one such state, per run. The two rules count "
    "different events: remove counts a spring once, when it breaks (the new one must load up again before it "
    "can break), truncate counts a sliding spring again in every force evaluation that finds it past the bound, "
    "so its counts grow with the evaluations of a relaxation. n/a: no slips column (runs before in.cycle wrote "
    "it) or no runs.tsv line. Unconverged: rows with converged = 0, all cycles and phases. Cost: runs.tsv's "
    "cycle_s and moduli_s (s, one rank), and cycle_s over the rows of the cycle file (all cycles and phases, "
    "phase 2 included: each row is a relaxed state; cycle_s also holds the placement's relaxation, which has "
    "no row).")

READING = (
    "Which of the paper's friction results depend on the rule: a result depends on it where, at some gamma_S > 0, "
    "its quantity under truncate differs from that under remove by more than twice their combined seed standard "
    "deviation (at least 2 seeds of each). The claim's own check (the rows of the tables above, gamma_S 0 from "
    "the reference) is given under each rule.")


def slip_rule_section(runs):
    tags = sorted({r["tag"] for r in runs if is_truncate(r["tag"])})
    if not tags:
        return ["Not run: no runs with a `truncate` tag component in the data yet (tools/paper_study.sh "
                "SLIP=truncate)."]
    pairs = [(t,) + paired(runs, t) for t in tags]
    out = [INTRO, ""] + table(["set", "gamma_S", "slip rule", "seeds"] + [q for q, _, _ in QUANTITIES],
                              [row for p in pairs for row in rule_rows(*p)])
    out += ["", READING]
    for p in pairs:
        out += [""] + reading(*p)
    return out
