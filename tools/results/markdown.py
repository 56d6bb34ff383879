"""The markdown of doc/results.md (tools/make_results.py): tables, sections, the whole page."""
import os

import numpy as np

from analyze_cycle import fmt, ms
from .data import (FAST, HALVES, PTH, SEEDS, by_gamma, describe_tag, reference_tag, set_gammas, set_label,
                   set_of, tagged, variants_of)
from .deviations import balance_statement, deviations
from .exponents import NEAR, WINDOWS, ends
from .figures import figure_name, gamma_colours, set_figures
from .moved import moved_section
from .rows import cell, num, over_finite, pm, reference_rows, span, table
from .sliprule import TITLE as SLIP_TITLE, slip_rule_section



def run_time(runs):
    t = [float(r["tsv"]["cycle_s"]) + float(r["tsv"]["moduli_s"]) for r in runs if r["tsv"]]
    missing = len(runs) - len(t)
    if not t:
        return "not in runs.tsv"
    return "%.0f" % sum(t) + (" (%d run(s) not in runs.tsv)" % missing if missing else "")


def what_was_run(sets):
    rows = []
    for label, runs in sets:
        if not runs:
            rows.append([label, "not run"] + ["—"] * 11)
            continue
        lam = sorted({r["tsv"]["LAMMPS"] for r in runs if r["tsv"]}) or ["not in runs.tsv"]
        rows.append([label, len(runs), ", ".join("%g" % g for g in sorted({r["gamma"] for r in runs})),
                     ", ".join(str(s) for s in sorted({r["seed"] for r in runs})),
                     "/".join(sorted({r["meta"].get("Nf", "?") for r in runs})),
                     "/".join(sorted({r["meta"].get("N", "?") for r in runs})),
                     # the k_n the run used (runs.tsv: the cycle headers of older runs gave the material set's)
                     "/".join(sorted({num(float((r["tsv"] or r["meta"]).get("k_n", "nan")), 4) for r in runs})),
                     "/".join(sorted({r["tsv"]["k_t_factor"] for r in runs if r["tsv"]})) or "?",
                     ", ".join(lam), run_time(runs),
                     "%d (%d)" % (sum(r["states"] for r in runs), sum(r["unconv"] for r in runs)),
                     "%d (%d)" % (sum(r["mod_n"] for r in runs), sum(r["mod_bad"] for r in runs)),
                     "%d (%d)" % (sum(r["mod_states"] for r in runs), sum(r["mod_unconv"] for r in runs))])
    return table(["set", "runs", "gamma_S", "seeds", "Nf", "N", "k_n", "k_t factor", "LAMMPS", "run time (s, 1 rank)",
                  "cycle states (unconverged)", "moduli states (with an unconverged increment)",
                  "moduli relaxations (unconverged)"], rows)


def seeds_cell(runs, expected):
    have = [r["seed"] for r in runs]
    miss = [s for s in expected if s not in have]
    if not have:
        return "not run"
    return ", ".join(map(str, have)) + (" (%s not run)" % ", ".join(map(str, miss)) if miss else "")


def gamma_tables(runs):
    bg = by_gamma(runs)
    gammas = set_gammas(runs)
    expected = SEEDS
    cyc, mod = [], []
    for g in gammas:
        rr = bg.get(g, [])
        cyc.append(["%g" % g, seeds_cell(rr, expected), cell(rr, "rhoC", 4), cell(rr, "NC"), cell(rr, "alpha"),
                    cell(rr, "fdiss", 2), cell(rr, "EsEb", 2), cell(rr, "Tdev", 2)])
        mr = [r for r in rr if r["mod"] is not None]
        mod.append(["%g" % g, seeds_cell(mr, expected), cell(mr, "beta"), cell(mr, "g"), cell(mr, "AG"),
                    cell(mr, "GBmax", 2)])
    win = [["%g" % g, seeds_cell(bg.get(g, []), expected)] + [cell(bg.get(g, []), "alpha_" + h) for h in HALVES]
           for g in gammas]
    return (table(["gamma_S", "seeds", "rho_C", "N_C", "alpha", "loop area / compression work",
                   "E_s/E_b at the end of compression", "max \\|T_ii - 1\\|"], cyc) + [""] +
            table(["gamma_S", "seeds with moduli", "beta (B)", "g (G)", "A_G (G = A_G (rho - rho_C)^2.5)",
                   "max \\|G\\|/B"], mod) +
            ["", "alpha near and far from jamming: the log-log fit of each run over the lower and over the upper half "
             "(by P) of its compression states with P > %g, rho_C as above; mean ± sd over seeds. A single power "
             "law gives the same alpha in both halves." % PTH, ""] +
            table(["gamma_S", "seeds"] + ["alpha, %s half" % h for h in HALVES], win))


# (exponent, its quantity, the states it is fitted on)
EXPONENTS = (("alpha", "P", "the jammed compression states (P > %g)" % PTH),
             ("beta", "B", "the moduli states with B > 0"), ("g", "G", "the moduli states with G > 0"))


def window_cells(rr, q, w):
    """the exponent of quantity q over window w (mean ± sd over seeds), and the range over
    seeds of its fit standard error and of the states in the window"""
    def fit(i):
        return [r[q + "_fits"][w][i] for r in rr]
    return [cell(rr, lambda r: r[q + "_fits"][w][0]),
            "%s; %s" % (span(fit(1), 2), span(fit(2), 6)) if rr else "—"]


def window_tables(runs):
    """one table per exponent: per gamma_S, its fit over each window"""
    bg = by_gamma(runs)
    out = ["Each run's exponent is the least-squares fit of ln y against ln(rho - rho_C) "
           "(tools/analyze_cycle.py's loglog_fit; rho_C as above) over one window of its states: %s. The "
           "upper half holds the middle state of an odd count. Cells: mean ± sd over seeds (n); beside each, the "
           "range over seeds of the fit's standard error and of the number of states it used. A single power law "
           "gives one exponent in every window; the local slopes are drawn in the figures below." %
           "; ".join(words for _, words in WINDOWS)]
    for name, q, states in EXPONENTS:
        head = ["gamma_S", "seeds"]
        for _, words in WINDOWS:
            head += ["%s, %s" % (name, words), "fit s.e.; states"]
        rows = [["%g" % g, seeds_cell(bg.get(g, []), SEEDS)] +
                [c for w, _ in WINDOWS for c in window_cells(bg.get(g, []), q, w)] for g in set_gammas(runs)]
        out += ["", "**%s** of %s ~ (rho - rho_C)^%s, on %s:" % (name, q, name, states), ""] + table(head, rows)
    return out


def slope_cell(rr, key, end):
    """the local slope at a run's first (end 0) or last (end 1) inner state, and where it sits"""
    def at(r):
        return ends(r[key])[end]
    return "%s at %s" % (cell(rr, lambda r: at(r)[1], 2), span([at(r)[0] for r in rr], 2)) if rr else "not run"


def slope_table(runs):
    bg = by_gamma(runs)
    rows = [["%g" % g, seeds_cell(bg.get(g, []), SEEDS)] +
            [slope_cell(bg.get(g, []), q + "_slope", end) for q in ("P", "B", "G") for end in (0, 1)]
            for g in set_gammas(runs)]
    return (["The local slope d ln y / d ln(rho - rho_C) nearest to jamming (at the first inner state: centred "
             "differences need a state on each side) and farthest from it (the last), mean ± sd over seeds, at "
             "the range of rho - rho_C where it sits. A single power law gives the same slope at both ends.", ""] +
            table(["gamma_S", "seeds", "P, first", "P, last", "B, first", "B, last", "G, first", "G, last"], rows))


def vanwyk_table(runs, fits_figure):
    bg = by_gamma(runs)
    rows = []
    for g in set_gammas(runs):
        rr = bg.get(g, [])
        rows.append(["%g" % g, seeds_cell(rr, SEEDS), span([r["npts"] for r in rr], 6),
                     span([r["near"] for r in rr], 6), cell(rr, "rhoC", 4), cell(rr, "rho0", 4),
                     cell(rr, "alpha"), cell(rr, "rms_power", 2), cell(rr, "rms_vw", 2)])
    return (["van Wyk's form beside the power law, on the same jammed compression states of each run: "
             "P = A (rho - rho_C)^alpha with rho_C from the threshold (A and alpha free), and "
             "P = A (rho^3 - rho_0^3) (A and rho_0 free). Both are least squares in ln P, as P spans decades "
             "and each state should count by its relative error, and both have two free parameters, so that "
             "their rms residuals of ln P compare directly (the residual of each state: %s)." % fits_figure, ""] +
            table(["gamma_S", "seeds", "jammed states per run", "of them within %g of rho_C" % NEAR, "rho_C",
                   "rho_0 (van Wyk)", "alpha", "rms of ln P, power law", "rms of ln P, van Wyk"], rows))


def rhoC_text(r):
    """rho_C, or where it lies when the accepted states around the crossing are too far apart"""
    lo, hi = r["bracket"]
    if np.isfinite(r["rhoC"]) or not (np.isfinite(lo) and np.isfinite(hi)):
        return num(r["rhoC"], 4)
    return "n/a: in (%s, %s)" % (num(lo, 4), num(hi, 4))


def run_table(runs):
    rows = [[r["name"], r["cycle"], "%d (%d)" % (r["states"], r["unconv"]), rhoC_text(r), num(r["NC"]),
             "%s, %s" % (num(r["rhoC_all"], 4), num(r["NC_all"])),
             "%s (%d)" % (pm(r["alpha"], r["dalpha"]), r["npts"]),
             "%s, %s" % (num(r["rhoCf"], 4), num(r["alphaf"])), num(r["fdiss"], 2), num(r["Pend"]),
             "%d (%d)" % (r["mod_n"], r["mod_bad"]), pm(r["beta"], r["dbeta"]), pm(r["g"], r["dg"])] for r in runs]
    return table(["run", "cycle measured", "states (unconverged)", "rho_C", "N_C",
                  "rho_C, N_C with the unconverged states kept", "alpha ± fit error (states)",
                  "rho_C, alpha of the 3-parameter fit P = A (rho - rho_C)^alpha", "loop / work", "P at the turn", "moduli states (left out)", "beta ± fit error",
                  "g ± fit error"], rows)


def reference_table(rows):
    return table(["quantity", "paper", "target (issue 14)", "measured (mean ± sd over seeds, n)", "verdict"],
                 [[r.quantity, r.paper, r.target, r.measured, r.verdict] for r in rows])


def differences(rows):
    missed = [r for r in rows if "misses" in r.verdict]
    if not missed:
        return ["No target is missed by the data present (rows without data are \"not run\")."]
    out = []
    for r in missed:
        out.append("- **%s** (%s): measured %s; paper %s, target %s." % (
            r.quantity, r.verdict, r.measured, r.paper, r.target))
        out += ["  - %s." % e for e in r.evidence]
    return out


def normal_stress_text(runs):
    with_strain = [r for r in runs if r["strain"] is not None]
    if not with_strain:
        return ["No strain files for this set: the normal stress under shear is not measured here."]
    bg = by_gamma(with_strain)
    rows = []
    for g, rr in bg.items():
        st = [s for r in rr for s in r["shear"]]
        rows.append(["%g" % g, ", ".join(str(r["seed"]) for r in rr), len(st), sum(r["shear_bad"] for r in rr)] +
                    [fmt(*ms([s[side][i] for s in st])[:2], p=2) for side in ("plus", "minus") for i in range(3)])
    eps = [s["eps"] for r in with_strain for s in r["shear"]]
    return (["Change of the normal pressures p_ii = -s_ii from zero shear to the largest shear strain (%s), "
             "over the state's P; mean ± sd over the moduli states of all seeds. y is the gradient direction "
             "(p_yy acts on the shear plane). States with an unconverged end point are left out." %
             ("±%s%%" % num(100 * max(eps), 2) if eps else "none")] + [""] +
            table(["gamma_S", "seeds", "states", "left out", "+shear Δp_xx/P", "+shear Δp_yy/P", "+shear Δp_zz/P",
                   "-shear Δp_xx/P", "-shear Δp_yy/P", "-shear Δp_zz/P"], rows))


def subhead(h, title):
    """'### Title', or '### <h>title' inside a marked section"""
    return "### " + (h + title if h else title[0].upper() + title[1:])


def set_section(runs, prefix, figdir, links, colour, others, h):
    """the markdown of one set (the paper set or the fast tier); h heads its subsections"""
    rows = reference_rows(runs, others)
    out = [subhead(h, "against the paper"), ""] + reference_table(rows)
    out += ["", "Verdicts compare the mean over seeds with the target; \"not run\": no data; the checks of the "
            "rows without a target in issue 14 are stated in their target cell.", "",
            subhead(h, "per gamma_S"), ""] + gamma_tables(runs)
    if not runs:
        return out + ["", "No runs: no figures."]
    figs = set_figures(runs, prefix, figdir, colour)
    fits = "[%s](%s)" % (figure_name(prefix, "fits"), os.path.join(links, figure_name(prefix, "fits")))
    out += ["", subhead(h, "exponents with their windows"), ""] + window_tables(runs)
    out += [""] + slope_table(runs) + [""] + vanwyk_table(runs, fits)
    out += ["", subhead(h, "figures"), ""]
    for f, caption in figs:
        out += ["![%s](%s)" % (caption, os.path.join(links, f)), "", "*%s.*" % caption, ""]
    out += [subhead(h, "normal stress under shear"), ""] + normal_stress_text(runs)
    out += ["", subhead(h, "where it differs from the paper"), ""] + differences(rows)
    out += ["", subhead(h, "runs"), ""] + run_table(runs)
    return out


def variant_section(runs):
    variants = sorted({r["tag"] for r in runs if set_of(r["tag"]) == "variant"})
    if not variants:
        return ["No variant runs (tags other than none and %s) in the data yet." % FAST]
    def keys(g):
        return (("rhoC", 4), ("rhoC1", 4), ("NC", 3), ("alpha", 3), ("alpha_upper", 3), ("beta", 3),
                ("GBmax" if g == 0 else "g", 2 if g == 0 else 3))
    rows, scatter = [], {}
    for tag in variants:
        ref = reference_tag(tag)
        for g, vr in by_gamma(tagged(runs, tag)).items():
            seeds = {r["seed"] for r in vr}
            rr = [r for r in runs if r["tag"] == ref and r["gamma"] == g and r["seed"] in seeds]
            rows.append(["%s (%s)" % (tag, describe_tag(tag)), set_label(ref), "%g" % g,
                         ", ".join(str(s) for s in sorted(seeds))] +
                        ["%s / %s" % (cell(vr, k, p), cell(rr, k, p)) for k, p in keys(g)] +
                        ["%d / %d" % (sum(r["unconv"] for r in vr), sum(r["unconv"] for r in rr))])
            scatter[(ref, g)] = [r for r in runs if r["tag"] == ref and r["gamma"] == g]
    # for scale: the reference sets over all their seeds
    for (ref, g), rr in sorted(scatter.items()):
        if len(rr) > 1:
            rows.append(["(seed scatter)", set_label(ref), "%g" % g, ", ".join(str(r["seed"]) for r in rr)] +
                        [cell(rr, k, p) for k, p in keys(g)] + ["%d" % sum(r["unconv"] for r in rr)])
    return (["Each cell: variant / its reference set at the same gamma_S and seeds (mean ± sd over seeds, n)."
             " \"not run\": the reference has none of those seeds at that gamma_S. Column \"max \\|G\\|/B or g\": the "
             "shear modulus, as max \\|G\\|/B at gamma_S 0 and as its exponent g above. Rows \"(seed scatter)\": "
             "the reference set over all its seeds, the scale against which a variant's change counts. rho_C of cycle 1: the same measure on the first "
             "compression, from the random assembly (the measured one starts where the release before it ended).", ""] +
            table(["variant", "reference", "gamma_S", "seeds", "rho_C", "rho_C of cycle 1", "N_C", "alpha",
                   "alpha, upper half",
                   "beta", "max \\|G\\|/B or g", "unconverged cycle states"], rows))


def protocol_text(runs):
    if not runs:
        return ["No data files in the data folder yet."]
    dvv = sorted({r["meta"].get("dV/V", "?") for r in runs})
    cycles = sorted({r["cycle"] for r in runs})
    pend = [r["Pend"] for r in runs]
    nmod = sorted({r["mod_n"] for r in runs if r["mod_n"]}) or [0]
    return ["Each run (tools/paper_study.sh): examples/cycle/in.cycle, compression-release cycles in volume steps "
            "dV/V = %s, the last cycle measured (cycle %s here; the paper measures the second); then "
            "examples/moduli/in.moduli at %s compression states of that cycle with P > %g, evenly spaced "
            "(B from ±volumetric, G from ±simple-shear strain). The measured compressions turn at P = %s "
            "K_B l0/L^4." % ("/".join(dvv), ", ".join(map(str, cycles)), "/".join(map(str, nmod)), PTH,
                             " to ".join(sorted({num(min(pend)), num(max(pend))}, key=float))),
            "",
            "rho_C: where P first exceeds %g K_B l0/L^4 on the measured compression (linear interpolation, "
            "tools/analyze_cycle.py); N_C: z at the first state above it; alpha, beta, g: least squares of "
            "log P, log B, log G against log(rho - rho_C) (states with P > %g, positive moduli). "
            "States with converged = 0 are counted in the table below and left out of every quantity after it "
            "(rho_C, N_C, fits, loop areas); a moduli state with an unconverged increment is left out of the "
            "moduli fits. " % (PTH, PTH) + kept_text(runs) + " " + resolution_text(runs, dvv)]


def resolution_text(runs, dvv):
    """how finely the volume steps resolve rho_C"""
    rc = [r["rhoC"] for r in runs if np.isfinite(r["rhoC"])]
    if not rc or len(dvv) != 1:
        return ""
    q = float(dvv[0]) / (1 - float(dvv[0]))
    return ("rho_C is interpolated between two successive compression states, one volume step apart "
            "(Δrho = rho dV/V / (1 - dV/V), %s%% of rho: %s at rho_C = %s, %s at %s): it is resolved to about "
            "that step, and runs that jam between the same two states get nearly the same rho_C (the states "
            "of every run lie on one grid of densities, rho_0 (1 - dV/V)^-k)." % (
                num(100 * q, 2), num(max(rc) * q, 2), num(max(rc), 3), num(min(rc) * q, 2), num(min(rc), 3)))


def kept_text(runs):
    """how much keeping the unconverged states would change rho_C and N_C"""
    changed = [r for r in runs if not (np.isclose(r["rhoC"], r["rhoC_all"], rtol=0, atol=1e-9, equal_nan=True)
                                       and np.isclose(r["NC"], r["NC_all"], rtol=0, atol=1e-9, equal_nan=True))]
    if not changed:
        return "Keeping them would change no run's rho_C or N_C."
    # without the flagged states the crossing may be left unresolved (analyze_cycle.py: rho_C n/a)
    lost = [r for r in changed if not np.isfinite(r["rhoC"])]
    moved = [r for r in changed if np.isfinite(r["rhoC"])]
    text = "Keeping them (tools/analyze_cycle.py's default) changes rho_C and N_C in %d of %d runs" % (
        len(changed), len(runs))
    if moved:
        text += ", by up to %s and %s (per-run tables)" % (
            num(over_finite(np.max, [abs(r["rhoC"] - r["rhoC_all"]) for r in moved]), 2),
            num(over_finite(np.max, [abs(r["NC"] - r["NC_all"]) for r in moved]), 2))
    if lost:
        text += "; in %d of them (%s) no two accepted states at most one volume step apart bracket the crossing " \
                "of P = %g on the measured compression (the states around it are flagged), so that rho_C is not " \
                "resolved and is n/a, and with it N_C and the fits that need rho_C" % (
                    len(lost), ", ".join(r["name"] for r in lost), PTH)
    return text + "."


def results(runs, skipped, figdir, links, command, data, readme_link, before=None):
    """the page; before: (earlier runs, their folder) for the section of how the numbers moved"""
    paper, fast = tagged(runs, ""), tagged(runs, FAST)
    sets = [(set_label(""), paper)] + variants_of(runs, "") + variants_of(runs, FAST) + [(set_label(FAST), fast)]
    colour = gamma_colours(runs)
    # the balance statement counts the variants together; its table (deviations) splits them
    grouped = [(set_label(""), paper), ("the variants", [r for r in runs if set_of(r["tag"]) == "variant"]),
               (set_label(FAST), fast)]
    out = ["*Generated by `%s` from the files in `%s` (how each was made: [%s](%s)). Do not edit by hand.*"
           % (command, data, readme_link, readme_link), "",
           "# FIBERFRIC against the paper", "",
           "Phys. Rev. E 80, 016115 (2009), \"Role of friction in the mechanics of nonbonded fibrous materials\", "
           "reproduced with the protocol of README.md (\"Examples\": examples/cycle/in.cycle, "
           "examples/moduli/in.moduli, tools/paper_study.sh).", "", balance_statement(grouped), "",
           "## What was run", ""] + protocol_text(runs) + [""] + what_was_run(sets)
    if skipped:
        out += ["", "Not used: " + "; ".join("%s: %s" % s for s in skipped) + "."]
    if before:
        out += ["", "## Before and after the force-balance criterion", ""] + moved_section(runs, *before)
    out += ["", "## The paper's set (250 fibers, N 4)", ""]
    out += set_section(paper, "paper", figdir, links, colour, [(set_label(FAST), fast)] + variants_of(runs, ""), "")
    out += ["", "## The deviations from the paper, with their evidence", ""] + deviations(paper, sets, links)
    out += ["", "## Beyond the paper: variants", ""] + variant_section(runs)
    out += ["", "## " + SLIP_TITLE, ""] + slip_rule_section(runs)
    out += ["", "## Fast tier (%s fibers, for tests and exploration)" % FAST[2:], "",
            "**Small system, fast runs**: %s fibers instead of the paper's 250. These numbers are for tests and "
            "exploration, not the reproduction, and are never mixed into the tables above." % FAST[2:], ""]
    out += set_section(fast, "fast", figdir, links, colour, [(set_label(""), paper)] + variants_of(runs, FAST),
                       "Fast tier: ")
    return "\n".join(out) + "\n"
