"""The deviations from the paper in doc/results.md (tools/make_results.py; issue 25,
item 7): alpha, G at gamma_S = 0 and g, each with the paper's claim, the
measurement over seeds, the figures, the literature, what the repository has
measured elsewhere and a verdict; and the force balance of the states every
number rests on. Numbers come from the data; the prose that is fixed here
(the paper, the literature, the other pages of doc/) quotes no number of doc/data."""
import os

import numpy as np

from .data import FAR_OFF, FBAL, PTH, by_gamma, set_gammas
from .exponents import NEAR, WINDOWS, ends
from .figures import figure_name
from .rows import GB_MAX, TARGET, cell, num, over_finite, per_gamma, span, table, trend



def fratios(runs, key, finite=False):
    """the fmax/<F_n> values r[key] of the runs, one array"""
    v = np.concatenate([r[key] for r in runs]) if runs else np.array([])
    return v[np.isfinite(v)] if finite else v


def off(v):
    """how many of the fmax/<F_n> values v fail the criterion"""
    return int((v > FBAL).sum())


def sci(x):
    """a threshold as 1e-6, not 1e-06"""
    return ("%g" % x).replace("e-0", "e-")


def share(k, n):
    return "%d of %d (%.0f%%)" % (k, n, 100.0 * k / n) if n else "none of 0"


def balance_row(label, runs):
    jam = fratios(runs, "jam_fratio")
    fit, mod = fratios(runs, "fit_fratio"), fratios(runs, "mod_fratio", finite=True)
    return [label, len(jam) + sum(r["jam_flagged"] for r in runs), sum(r["jam_flagged"] for r in runs), len(jam),
            off(jam), int((jam > FAR_OFF).sum()), num(np.median(jam), 2) if len(jam) else "n/a",
            share(off(fit), len(fit)), share(off(mod), len(mod))]


def balance_table(sets):
    return table(["set", "jammed states (P > %s, every cycle and phase)" % sci(PTH), "flagged converged = 0",
                  "accepted (converged = 1)", "accepted with fmax/<F_n> > %s" % sci(FBAL),
                  "accepted with fmax/<F_n> > %s" % sci(FAR_OFF), "median fmax/<F_n> of the accepted",
                  "states of the fits above %s (measured compression)" % sci(FBAL),
                  "moduli states measured from a cycle state above %s (runs accepted before the criterion; "
                  "under it in.moduli relaxes each state to it again)" % sci(FBAL)],
                 [balance_row(label, runs) for label, runs in sets if runs])


def balance_statement(sets):
    """whether the data meet the force-balance criterion, from the fratio column of the
    cycle files: the page says so itself, so that a rerun changes it. Under the
    criterion a jammed state out of balance is flagged converged = 0 and left out; one
    accepted out of balance was made before it"""
    bad, flagged = [], 0
    for label, runs in sets:
        jam = fratios(runs, "jam_fratio")
        flagged += sum(r["jam_flagged"] for r in runs)
        if off(jam):
            far = int((jam > FAR_OFF).sum())
            bad.append("%s, %s of the accepted jammed states (%s beyond %s)" % (
                label, share(off(jam), len(jam)), "most of them, %d," % far if 2 * far > len(jam) else "%d" % far,
                sci(FAR_OFF)))
    if not bad:
        return ("Every jammed state accepted as converged meets the force-balance criterion fmax/<F_n> <= %s "
                "([relaxation.md](relaxation.md)), as counted from the fratio column of the cycle files; the %d "
                "jammed state(s) flagged converged = 0 are counted and left out." % (sci(FBAL), flagged))
    return ("**These data predate the force-balance criterion** fmax/<F_n> <= %s of "
            "[relaxation.md](relaxation.md). Counted from the fratio column of the cycle files, the states "
            "accepted as converged but out of balance are: %s. They were accepted by the older criterion (P "
            "stopped moving); every number on this page comes from such states, and the data are to be rerun "
            "(issue 25, item 1). This statement is generated: it goes when the accepted states meet the "
            "criterion." % (sci(FBAL), "; ".join(bad)))


def unbalanced(runs, key):
    """'' if the states behind key (fit_fratio, mod_fratio) meet the criterion, else the
    share of those that fail it"""
    v = fratios(runs, key, finite=True)
    return share(off(v), len(v)) if off(v) else ""


def within_text(bg, gammas, name, q, target):
    """at which gamma_S the seed mean of each window's exponent lies within the target"""
    ok = {w: meets(bg, gammas, lambda r, w=w: r[q + "_fits"][w][0], target) for w, _ in WINDOWS}
    return ok, "%s within %g ± %g at gamma_S (of %s) %s" % (
        (name,) + target + (gamma_list(gammas),
                            "; ".join("over %s: %s" % (words, gamma_list(ok[w])) for w, words in WINDOWS)))


def bracket_step(r):
    """dV/V of the two states rho_C is interpolated between: in.cycle's refinement
    where the run has its rows (analyse_run's nfine), else the volume step"""
    refine = float(r["meta"].get("refine", 0) or 0)
    return refine if r["a"].get("nfine", 0) and refine > 0 else float(r["meta"].get("dV/V", "nan"))


def window_lines(bg, gammas, q, name):
    """one bullet per window: the exponent per gamma_S"""
    return ["- %s, %s: %s." % (name, words, per_gamma(bg, gammas, lambda r, w=w: r[q + "_fits"][w][0]))
            for w, words in WINDOWS]


def meets(bg, gammas, key, target):
    """the gamma_S whose seed mean of key lies within the target"""
    out = []
    for g in gammas:
        v = [key(r) for r in bg.get(g, [])]
        v = [x for x in v if np.isfinite(x)]
        if v and abs(np.mean(v) - target[0]) <= target[1]:
            out.append(g)
    return out


def gamma_list(gs):
    return ", ".join("%g" % g for g in gs) if gs else "none"


def slope_ends(runs, key):
    """the local slopes at the first and the last inner states of the runs, and where they sit"""
    e = [ends(r[key]) for r in runs]
    return [([x[i][0] for x in e], [x[i][1] for x in e]) for i in (0, 1)]


def figure_links(links, prefix, names):
    return ", ".join("[%s](%s)" % (figure_name(prefix, n), os.path.join(links, figure_name(prefix, n)))
                     for n in names)


ALPHA_PAPER = ("**The paper.** \"The inset in Fig. 3 shows that the pressure follows a power law "
               "P ∝ (ρ - ρ_C)^3, with an exponent α = 3 in agreement with Van Wyk's analysis\"; all gamma_S on "
               "one curve.")
ALPHA_LITERATURE = [
    "**Literature.**",
    "",
    "- van Wyk (J. Textile Inst. 37, T285, 1946), the law the paper cites, is P ∝ ρ^3 - ρ_0^3 (fibers bending "
    "between contacts), not (ρ - ρ_C)^3: its local slope d ln P / d ln(ρ - ρ_0) = 3 ρ^2 (ρ - ρ_0) / "
    "(ρ^3 - ρ_0^3) is 1 at ρ_0, 12/7 ≈ 1.7 at 2 ρ_0, and tends to 3 only for ρ ≫ ρ_0. Agreement of an "
    "exponent 3 in ρ - ρ_C with van Wyk holds only where ρ_C is negligible against ρ.",
    "- Soft frictionless spheres whose contacts carry E ∝ δ^a have P ∝ (φ - φ_C)^(a-1) near jamming (O'Hern, "
    "Silbert, Liu and Nagel, Phys. Rev. E 68, 011306, 2003): 3/2 for Hertz contacts (a = 5/2), 1 for linear "
    "ones. FIBERFRIC's contacts are Hertzian (F_n = k_n δ^3/2, MODEL.md): where the contacts rather than the "
    "fibers' bending take the compression, next to jamming, the same count gives 1.5, and the slope should "
    "follow the contact law. Measured with `pair_style fiber/hertz law hertz|linear` (40 fibers, 5 seeds, "
    "[jamming.md](jamming.md)): with Hertz contacts the slope next to jamming is 1.28 (median of 8 states "
    "within 0.02 of rho_C), rising to 2.4 beyond 0.05 and 3-4 at 0.1; the linear law's states next to jamming "
    "are mostly out of balance (fiber/newton with a stiffness that jumps where contacts open), so the test "
    "against 1 is inconclusive.",
    "",
    "**Measured elsewhere in the repository.** Under the older acceptance rule (P stopped moving), states near "
    "jamming relaxed further by 4-65% in P ([relaxation.md](relaxation.md), MODEL.md): the near-jamming "
    "slopes of such states are not measurements.",
]


def alpha_section(runs, links):
    bg, gammas = by_gamma(runs), set_gammas(runs)
    (x0, s0), (x1, s1) = slope_ends(runs, "P_slope")
    steps = [bracket_step(r) for r in runs]
    # half the step in density at rho_C, and what it does to the first local slope
    half = [0.5 * r["rhoC"] * q / (1 - q) for r, q in zip(runs, steps)]
    ratio = [r["rms_vw"] / r["rms_power"] for r in runs]
    shift = [r["rho0"] - r["rhoC"] for r in runs]
    refined = sum(bool(r["a"].get("nfine", 0)) for r in runs)
    out = ["### alpha", "", ALPHA_PAPER, "",
           "**Measured here** (the paper set; mean ± sd over seeds, n seeds; the tables of *Exponents with their "
           "windows* above):", ""]
    out += window_lines(bg, gammas, "P", "alpha")
    out += ["- local slope d ln P / d ln(ρ - ρ_C) at the first inner jammed state (ρ - ρ_C %s): %s; at the last "
            "(ρ - ρ_C %s): %s. It rises with density in %d of %d runs (last above first)." % (
                span(x0, 2), per_gamma(bg, gammas, lambda r: ends(r["P_slope"])[0][1], 2), span(x1, 2),
                per_gamma(bg, gammas, lambda r: ends(r["P_slope"])[1][1], 2),
                sum(b > a for a, b in zip(s0, s1)), len(runs)),
            "- sampling of jamming: %s jammed states per run lie within %g of rho_C. rho_C is interpolated between "
            "two states one step apart (dV/V %s, %s): half a step is %s in density. The local slope is "
            "(d ln P / dρ)(ρ - ρ_C), so shifting rho_C by half a step changes the first local slope by %s%%." % (
                span([r["near"] for r in runs], 6), NEAR, span(steps, 2),
                "in.cycle's refinement in %d of %d runs" % (refined, len(runs)) if refined else
                "the volume step: no run has in.cycle's refinement of rho_C, issue 25 item 2",
                span(half, 2), span([100 * h / x for h, x in zip(half, x0)], 2)),
            "- van Wyk's P = A (ρ^3 - ρ_0^3) against the power law, rms of ln P: %s against %s; van Wyk's rms is "
            "%s times the power law's over the runs. Its fitted ρ_0 - ρ_C is %s%s." % (
                per_gamma(bg, gammas, "rms_vw", 2), per_gamma(bg, gammas, "rms_power", 2), span(ratio, 2),
                span(shift, 2), ": ρ_0 sits between rho_C and the first jammed state, where the form makes P "
                "small" if all(x > 0 for x in shift) else ""),
            "", "**Figures.** " + figure_links(links, "paper", ("P", "fits")) +
            " (P with its local slope; the residuals of both fits).", ""]
    out += ALPHA_LITERATURE
    out += ["", "**Verdict.** " + alpha_verdict(runs, bg, gammas, s0, s1)]
    return out


def alpha_verdict(runs, bg, gammas, s0, s1):
    fit, where = within_text(bg, gammas, "alpha", "P", TARGET["alpha"])
    pattern = ("%s; the local slope runs from %s (median over runs at the first inner state) to %s (at the "
               "last); van Wyk's form fits worse than the power law in %d of %d runs" % (
                   where, num(over_finite(np.median, s0), 2), num(over_finite(np.median, s1), 2),
                   sum(r["rms_vw"] > r["rms_power"] for r in runs), len(runs)))
    why = unbalanced(runs, "fit_fratio")
    if why:
        return ("**open.** %s of the states in these fits are out of force balance, so nothing here is a "
                "measurement yet. The pattern to test on the rerun: %s. A slope that rises from the contact "
                "law's value next to jamming to 3 would make the paper's alpha = 3 the slope of the dense end, not "
                "an exponent of jamming." % (why, pattern))
    if len(fit["all"]) == len(gammas):
        return "**reproduced:** %s." % pattern
    if len(fit["upper"]) == len(gammas):
        return ("**explained as a property of the model:** P is not one power law in ρ - ρ_C; %s. The paper's "
                "3 is the slope of the dense end of the compression." % pattern)
    return "**open:** %s." % pattern


G0_PAPER = ("**The paper.** \"Without friction ... the fibers can slide freely with respect to one another and can "
            "rearrange upon shear without energy cost. As a result, the shear modulus for frictionless fibers is "
            "negligible at all densities\": a fragile state, B > 0 and G = 0.")
G0_LITERATURE = [
    "**Literature.** Frictionless packings are not fluids above jamming. Soft frictionless spheres have a finite "
    "static G, with G/B ∝ (φ - φ_C)^(1/2) vanishing only at jamming (O'Hern et al., Phys. Rev. E 68, 011306, "
    "2003). Frictionless ellipses jam hypostatic, and their static shear modulus follows its own power law "
    "above jamming, set by quartic modes (Mailman, Schreck, O'Hern and Chakraborty, Phys. Rev. Lett. 102, "
    "255501, 2009); frictionless spherocylinders likewise, with G/B -> 0 only at jamming (Heussinger and "
    "coworkers, 2020-2021, as issue 25 cites them; their contact count z_c = 8 + 2 f_0 is measured on "
    "FIBERFRIC's states in [jamming.md](jamming.md)). The paper's G = 0 is the picture of a fragile state, not "
    "what these find.",
    "",
    "**Measured elsewhere in the repository** ([moduli.md](moduli.md), one seed, one cycle, 24 Dec 2026): the "
    "linear-response moduli of `compute fiber/moduli` (the static G of a force-balanced state, non-affine "
    "relaxation included) on 6 frictionless 250-fiber states in balance give G/B of 0.06 to 0.20 (G "
    "positive in all 6); at the paper's 1% strain B is 0.38-0.93 and G 0.32-1.36 of the linear value, so "
    "the finite increments measure rearrangements as well. At 40 fibers 2 of 6 states have a negative linear "
    "G (the cell shape is not relaxed). Issue 25 records two accepted 100-fiber states whose G changed from "
    "3.7 to 7.8 and from 1.1 to 7.8 on further relaxation: G at gamma_S 0 of the old states is not converged.",
]


def g0_section(runs, links):
    r0 = [r for r in by_gamma(runs).get(0.0, []) if r["mod"] is not None]
    out = ["### G at gamma_S = 0", "", G0_PAPER, ""]
    if not r0:
        return out + ["No moduli at gamma_S 0 in the paper set: not run."]
    GB = np.concatenate([r["GB"] for r in r0])
    lin = np.concatenate([r["GB_linear"] for r in r0])
    out += ["**Measured here** (the paper set at gamma_S 0, in.moduli's finite strain increments):", ""]
    out += ["- seed %d: \\|G\\|/B median %s, max %s over %d states, %d at or above %g, %d with G <= 0." % (
        r["seed"], num(np.median(r["GB"]), 2), num(r["GB"].max(), 2), len(r["GB"]), int((r["GB"] >= GB_MAX).sum()),
        GB_MAX, r["G_neg"]) for r in r0]
    out += ["- all seeds: \\|G\\|/B median %s, %d of %d states at or above %g; g of G ~ (ρ - ρ_C)^g over all "
            "states %s." % (num(np.median(GB), 2), int((GB >= GB_MAX).sum()), len(GB), GB_MAX, cell(r0, "g")),
            "- linear response (B_linear, G_linear of the moduli files): " +
            ("\\|G\\|/B median %s, range %s over %d states." % (num(np.median(lin), 2), span(lin, 2), len(lin))
             if len(lin) else "not in these moduli files (runs before compute fiber/moduli)."),
            "", "**Figures.** " + figure_links(links, "paper", ("G",)) + " (γS = 0 in its legend).", ""]
    out += G0_LITERATURE
    out += ["", "**Verdict.** " + g0_verdict(r0, GB, lin)]
    return out


def g0_verdict(r0, GB, lin):
    why = unbalanced(r0, "mod_fratio")
    seen = "\\|G\\|/B median %s, %d of %d states at or above %g" % (
        num(np.median(GB), 2), int((GB >= GB_MAX).sum()), len(GB), GB_MAX)
    if why:
        return ("**open.** %s of the cycle states these moduli were measured from are out of force balance "
                "(in.moduli relaxes them again under the same older rule), and the moduli are finite-strain ones: "
                "%s. The linear response of "
                "balanced states elsewhere ([moduli.md](moduli.md), one seed) points to a finite static G, a "
                "property of the model as of frictionless spheres, ellipses and spherocylinders; the rerun, whose "
                "moduli files carry B_linear and G_linear, decides it over the seeds." % (why, seen))
    if (GB < GB_MAX).all():
        return "**reproduced:** %s." % seen
    if len(lin) and np.median(lin) >= GB_MAX:
        return ("**explained as a property of the model:** the static shear modulus of the force-balanced "
                "frictionless states is finite (linear response: \\|G\\|/B median %s over %d states), as the "
                "jamming literature finds for frictionless spheres, ellipses and spherocylinders; at in.moduli's "
                "finite strain, %s." % (num(np.median(lin), 2), len(lin), seen))
    return "**open:** %s, without a linear-response measurement to tell a static G from rearrangements." % seen


G_PAPER = ("**The paper.** \"At all nonzero friction coefficients, the shear modulus has an exponent γ = 2.5, but "
           "in contrast with the pressure and bulk modulus, friction affects the prefactor ... The exponent "
           "expected from micromechanical models is 3, as for the pressure [13,15]. The difference obtained here "
           "is due to nonaffine fiber rearrangements.\"")
G_LITERATURE = [
    "**Literature.** The micromechanical models the paper cites give 3; the paper's 2.5 is its own "
    "measurement at 1% strain, attributed to non-affine rearrangements. The paper's slip rule (a spring at the "
    "Coulomb bound is removed and re-forms unloaded, MODEL.md) differs from the standard Cundall-Strack rule "
    "(Géotechnique 29, 47, 1979), where a sliding contact keeps \\|F_t\\| = γ_S F_n: under the paper's rule a "
    "contact under tangential demand ratchets instead of resting at the bound.",
    "",
    "**Measured elsewhere in the repository** ([moduli.md](moduli.md), 24 Dec 2026): with friction G falls by "
    "12 to 220 times between strain amplitudes 1e-6 and 1e-2 (40 fibers, gamma_S 0.5; 15 to 33 times at 100 "
    "fibers) as the springs reach the bound and slip: the paper's 1% measures the slipped response, far "
    "outside the linear window (below 1e-5 to 1e-4). Under `slip truncate` the fall is 6 to 69 times. The "
    "frictional moduli at 1%, and with them g, depend on the amplitude and the slip rule. "
    "[relaxation.md](relaxation.md): finite-increment moduli with friction are path-dependent at the level of "
    "the tolerance (one 40-fiber state: B 186 against 224, G 42 against 48 at fbal 1e-6 against 1e-8). The "
    "two slip rules are compared over seeds at 40 fibers in the slip-rule section below. With friction most "
    "jammed states fail the force-balance criterion and are left out ([relaxation.md](relaxation.md), "
    "*Friction*): the friction numbers here rest on the few that pass.",
]


def g_section(runs, links):
    bg = by_gamma(runs)
    fr = [g for g in set_gammas(runs) if g > 0]
    rf = [r for g in fr for r in bg.get(g, []) if r["mod"] is not None]
    out = ["### g", "", G_PAPER, ""]
    if not rf:
        return out + ["No moduli with friction in the paper set: not run."]
    out += ["**Measured here** (the paper set, gamma_S > 0, in.moduli's finite strain increments):", ""]
    out += window_lines(bg, fr, "G", "g")
    out += ["- local slope d ln G / d ln(ρ - ρ_C) at the first inner moduli state: %s; at the last: %s." % (
                per_gamma(bg, fr, lambda r: ends(r["G_slope"])[0][1], 2),
                per_gamma(bg, fr, lambda r: ends(r["G_slope"])[1][1], 2)),
            "- with gamma_S, g (all states) %s." % {"meets": "rises at every step", "misses": "does not rise at "
                                                   "every step"}.get(trend(bg, fr, "g", +1), "is not compared"),
            "", "**Figures.** " + figure_links(links, "paper", ("G",)) + ".", ""]
    out += G_LITERATURE
    out += ["", "**Verdict.** " + g_verdict(rf, bg, fr)]
    return out


def g_verdict(rf, bg, fr):
    fit, seen = within_text(bg, fr, "g", "G", TARGET["g"])
    ok = fit["all"]
    why = unbalanced(rf, "mod_fratio")
    if why:
        return ("**open.** %s of the cycle states these moduli were measured from are out of force balance; %s. "
                "Candidates, none "
                "measured on this set: the strain amplitude (1%% is beyond the linear window with friction) and "
                "the slip rule; the rerun and the slip-rule comparison (items 1 and 5) decide." % (why, seen))
    if len(ok) == len(fr):
        return "**reproduced:** %s." % seen
    if not any(np.isfinite(r["g"]) for r in rf):
        jam = sum(len(r["jam_fratio"]) + r["jam_flagged"] for r in rf)
        return ("**open:** no run with friction has a g: under the force-balance criterion %d of its %d jammed "
                "cycle states and %d of its %d moduli states are out of balance and left out "
                "([relaxation.md](relaxation.md), *Friction*: the solvers do not balance frictional states at "
                "this size)." % (sum(r["jam_flagged"] for r in rf), jam, sum(r["mod_bad"] for r in rf),
                                 sum(r["mod_n"] for r in rf)))
    return ("**open:** %s; the amplitude and the slip rule are the candidates (doc/moduli.md, and the slip-rule "
            "section at 40 fibers), not measured on this set." % seen)


def deviations(paper, sets, links):
    """the section of the three deviations, for the paper set"""
    out = ["Where FIBERFRIC and the paper disagree, each deviation with the paper's claim, the measurement, the "
           "figures, the literature and a verdict: reproduced, explained as a property of the model, or open. "
           "The verdicts are generated from the data and weigh the force balance of the states behind them (the "
           "statement at the top of the page); the literature and the other pages of doc/ are quoted as fixed "
           "text.", "", "States behind the numbers, by their fmax/<F_n> (the fratio column of the cycle files; "
           "the moduli states by the cycle state each was measured from, nearest in ρ):", ""]
    out += balance_table(sets)
    if not paper:
        return out + ["", "No runs of the paper set: not run."]
    for section in (alpha_section, g0_section, g_section):
        out += [""] + section(paper, links)
    return out
