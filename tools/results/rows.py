"""The verdict rows of tools/make_results.py: each quantity of the paper's table,
measured over the seeds of a set, against its target (issue 14), with the
evidence from the data where it misses."""
from collections import namedtuple

import numpy as np

from analyze_cycle import fmt, loglog_fit, ms
from .data import HALVES, by_gamma, jammed_halves, modulus_points, p_points, positive_prefactor, set_gammas



TARGET = {"rhoC": (0.25, 0.01), "NC": (8.0, 0.5), "alpha": (3.0, 0.3),
          "beta": (2.0, 0.3), "g": (2.5, 0.3)}   # issue 14: value, tolerance
GB_MAX = 0.05                       # issue 14: G < 5% of B at gamma_S 0


Row = namedtuple("Row", "quantity paper target measured verdict evidence")
# where N_C is read, and the count it is compared with (doc/jamming.md's table, fixed text)
NC_READ = ("N_C is z of the upper end of rho_C's bracket, the first state in balance past P = 0.001, at rho - "
           "rho_C = %s; in %d of %d runs flagged states nearer to jamming are left out (issue 24), where z "
           "rises steeply (the kept value above counts them); the rigid-rod count z_c = 8 + 2 f_0 of "
           "frictionless spherocylinders is 9.0-9.1 at the first jammed states of 40 and 250 fibers, 9.3 at "
           "rho 0.268 ([jamming.md](jamming.md))")


def num(x, p=3):
    return "%.*g" % (p, x) if np.isfinite(x) else "n/a"


def pm(x, dx, p=3):
    """x ± its fit error"""
    return "%s ± %s" % (num(x, p), num(dx, 2)) if np.isfinite(x) else "n/a"


def over_finite(fn, values):
    """fn (np.median, np.max, ...) of the finite values, nan without any (no
    warning, as numpy's nan-functions give on all-nan input)"""
    v = np.asarray(values, float)
    v = v[np.isfinite(v)]
    return float(fn(v)) if len(v) else float("nan")


def span(values, p=3):
    """the range of values over runs, 'a to b' (or 'a' when they print alike), n/a without finite ones"""
    v = [x for x in values if np.isfinite(x)]
    if not v:
        return "n/a"
    lo, hi = num(min(v), p), num(max(v), p)
    return lo if lo == hi else "%s to %s" % (lo, hi)


def value(r, key):
    """r[key], or key(r) for a quantity a run holds deeper (a function of the run)"""
    return key(r) if callable(key) else r[key]


def cell(runs, key, p=3):
    """mean ± standard deviation over the runs (n), 'not run' without runs"""
    if not runs:
        return "not run"
    m, s, n = ms([value(r, key) for r in runs])
    return "n/a" if n == 0 else "%s (n %d)" % (fmt(m, s, p), n)


def table(head, rows):
    """a markdown table"""
    out = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    return out + ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]


def mean_sd(runs, key):
    m, s, n = ms([r[key] for r in runs])
    return m, (s if np.isfinite(s) else 0.0), n


def per_gamma(bg, gammas, key, p=3):
    return "; ".join("%g: %s" % (g, cell(bg.get(g, []), key, p)) for g in gammas)


def within(runs, key, target):
    if not runs:
        return "not run"
    m, _, n = ms([r[key] for r in runs])
    if n == 0:
        return "n/a"
    return "meets" if abs(m - target[0]) <= target[1] else "misses"


def grouped(verdicts):
    """{gamma: verdict} as 'meets at 0, 0.1; misses at 0.5'"""
    groups = {}
    for g, v in verdicts.items():
        groups.setdefault(v, []).append("%g" % g)
    if list(groups) in (["not run"], []):
        return "not run"
    return "; ".join("%s at %s" % (v, ", ".join(gs)) for v, gs in groups.items())


def trend(bg, gammas, key, sign):
    """'meets' if the seed means fall (sign -1) or rise (+1) at every step of the gamma_S present"""
    if not bg:
        return "not run"
    means = [ms([r[key] for r in bg[g]])[0] for g in gammas if g in bg]
    means = [m for m in means if np.isfinite(m)]
    if len(means) < 2:
        return "n/a (fewer than 2 gamma_S)"
    return "meets" if all(sign * (b - a) > 0 for a, b in zip(means, means[1:])) else "misses"


def apart(ra, rb, key):
    """difference of the means of key (b - a) and twice their combined seed standard deviation"""
    ma, sa, _ = mean_sd(ra, key)
    mb, sb, _ = mean_sd(rb, key)
    return mb - ma, 2 * np.hypot(sa, sb)


def gap(ra, rb, key):
    """b - a of the seed means of key, twice their combined seed sd, and whether it
    can be judged: both sides need 2 seeds with a value, as mean_sd
    takes the sd of one seed as 0 and any difference would count"""
    d, s = apart(ra, rb, key)
    n = min(mean_sd(ra, key)[2], mean_sd(rb, key)[2])
    return d, s, bool(n >= 2 and np.isfinite(d))


def gap_words(d, s, judged, alone):
    """a gap of rows.gap as '+d (twice the combined seed sd s: beyond|within)', or
    with the words alone where one side has a single seed"""
    return "%s%s (%s)" % ("+" if d > 0 else "", num(d, 2), "twice the combined seed sd %s: %s" % (
        num(s, 2), "beyond" if abs(d) > s else "within") if judged else alone)


def pooled_fit(runs, points):
    """log-log fit over the (dx, y) points of all runs: exponent, its standard error, points"""
    xy = [points(r) for r in runs]
    if not xy:
        return np.nan, np.nan, 0
    dx, y = np.concatenate([p[0] for p in xy]), np.concatenate([p[1] for p in xy])
    e, de, _ = loglog_fit(dx, y)
    return e, de, int(((dx > 0) & (y > 0)).sum())


def halves_cells(runs):
    return "; ".join("%s %s" % (h, cell(runs, "alpha_" + h)) for h in HALVES)


def texture_bound(nf):
    """3 standard deviations of 3<n_x^2> over nf independent isotropic straight fibers
    (var n_x^2 = 1/5 - 1/9 = 4/45)"""
    return 3 * np.sqrt(0.8 / nf)


def evidence_at(key, g, runs, others, p=3):
    """facts from the data on a missed value of key at gamma_S g: seed scatter against
    the difference, fit errors, unconverged states, the same quantity in other sets"""
    facts = []
    m, s, n = ms([r[key] for r in runs])
    t = TARGET.get(key)
    if t and np.isfinite(m):
        d = abs(m - t[0])
        facts.append("difference to the target %s; %s" % (num(d), "one seed, no scatter" if n < 2 else
                     "seed standard deviation %s (n %d): the difference is %.1f of them" % (num(s, 2), n, d / s)
                     if s > 0 else "seed standard deviation 0 (n %d)" % n))
    err = {"alpha": "dalpha", "beta": "dbeta", "g": "dg"}.get(key)
    if err:
        if any(np.isfinite(r[err]) for r in runs):
            facts.append("fit standard error of one run %s" % span([r[err] for r in runs], 2))
    if key in ("rhoC", "NC"):
        facts.append("with the unconverged states kept: %s" % cell(runs, key + "_all", p))
    if key == "NC":
        read = [r for r in runs if np.isfinite(r["NC"])]
        skipped = sum(1 for r in read if r["NC_all"] != r["NC"])
        facts.append(NC_READ % (span([r["bracket"][1] - r["rhoC"] for r in read], 2), skipped, len(read)))
    if key == "alpha":
        facts.append("alpha of the lower and upper half of the jammed states (by P): %s" % halves_cells(runs))
    facts.append("left out as unconverged: %d states of the measured cycle (%d of all cycles), %d moduli state(s)"
                 % tuple(sum(r[k] for r in runs) for k in ("unconv_cycle", "unconv", "mod_bad")))
    for label, rr in others:
        same = [r for r in rr if r["gamma"] == g]
        if same:
            facts.append("%s at gamma_S %g: %s" % (label, g, cell(same, key, p)))
    return facts


def row_at(quantity, paper, key, g, bg, others, p=3):
    runs = bg.get(g, [])
    v = within(runs, key, TARGET[key])
    return Row(quantity, paper, "%g ± %g" % TARGET[key], cell(runs, key, p), v,
               evidence_at(key, g, runs, others, p) if v == "misses" else [])


def row_each(quantity, paper, key, gammas, bg, others, p=3):
    verdicts = {g: within(bg.get(g, []), key, TARGET[key]) for g in gammas}
    ev = ["gamma_S %g: %s" % (g, "; ".join(evidence_at(key, g, bg[g], others, p)))
          for g, v in verdicts.items() if v == "misses"]
    return Row(quantity, paper, "%g ± %g" % TARGET[key], per_gamma(bg, gammas, key, p), grouped(verdicts), ev)


def row_trend(quantity, key, gammas, bg, p=3):
    v = trend(bg, gammas, key, -1)
    return Row(quantity, "both decrease", "— (check: the means fall at every step of gamma_S)",
               per_gamma(bg, gammas, key, p), v,
               ["means and seed scatter: %s" % per_gamma(bg, gammas, key, p)] if v == "misses" else [])


def row_hysteresis(gammas, bg):
    g0 = bg.get(0.0, [])
    fr = [g for g in gammas if g > 0 and g in bg]
    if not g0 or not fr:
        v, ev = "not run", []
    else:
        gaps = {g: apart(g0, bg[g], "fdiss") for g in fr}
        v = grouped({g: "meets" if d > s else "misses" for g, (d, s) in gaps.items()})
        ev = ["gamma_S %g: loop fraction above gamma_S 0's by %s, twice the combined seed standard deviation %s"
              % (g, num(d, 2), num(s, 2)) for g, (d, s) in gaps.items() if d <= s]
    return Row("hysteresis: P-rho loop area / compression work", "clear for gamma_S > 0, nearly none at 0",
               "— (check: above gamma_S 0's by more than twice the combined seed standard deviation)",
               per_gamma(bg, gammas, "fdiss", 2), v, ev)


def row_master(runs, bg, gammas):
    a, da, n = pooled_fit(runs, p_points)
    v = "not run" if not runs else "n/a" if not np.isfinite(a) else \
        "meets" if abs(a - TARGET["alpha"][0]) <= TARGET["alpha"][1] else "misses"
    spread = prefactor_spread(bg, gammas, a)
    meas = "not run" if not runs else "n/a" if not np.isfinite(a) else \
        "%s (fit error; %d states, %d run(s)); prefactor max/min over gamma_S %s" % (
            pm(a, da), n, len(runs), num(spread, 2))
    at, dat, nt = pooled_fit(runs, lambda r: jammed_halves(r["a"]["comp"], r["rhoC"])[1])
    return Row("alpha, master curve (all gamma_S, one fit)", "alpha = 3, one curve for all gamma_S",
               "%g ± %g" % TARGET["alpha"], meas, v,
               ["master fit %s over %d states; per gamma_S: %s" % (pm(a, da), n,
                per_gamma(bg, gammas, "alpha")),
                "the same fit over the upper half (by P) of each run's jammed states: %s (%d states)" % (pm(at, dat), nt)]
               if v == "misses" else [])


def prefactor_spread(bg, gammas, a):
    """max/min over gamma_S of A in P = A (rho - rho_C)^a (a: the master exponent)"""
    A = []
    for g in gammas:
        if g in bg and np.isfinite(a):
            dx, P = (np.concatenate(v) for v in zip(*map(p_points, bg[g])))
            A.append(positive_prefactor(dx, P, a))
    A = [x for x in A if np.isfinite(x)]
    return max(A) / min(A) if len(A) > 1 else np.nan


def row_beta_pooled(runs):
    b, db, n = pooled_fit(runs, lambda r: modulus_points(r, "B"))
    v = "not run" if not any(r["mod"] is not None for r in runs) else "n/a" if not np.isfinite(b) else \
        "meets" if abs(b - TARGET["beta"][0]) <= TARGET["beta"][1] else "misses"
    return Row("beta, all gamma_S in one fit", "beta = 2", "%g ± %g" % TARGET["beta"],
               v if not np.isfinite(b) else "%s (fit error; %d states)" % (pm(b, db), n), v,
               ["one log-log fit of B over %d moduli states of all gamma_S: %s" % (n, pm(b, db))]
               if v == "misses" else [])


def row_gb(bg, others):
    head = ("shear modulus at gamma_S 0: \\|G\\|/B at the same states", "negligible at all densities",
            "< %g at every state" % GB_MAX)
    runs = [r for r in bg.get(0.0, []) if r["mod"] is not None]
    GB = np.concatenate([r["GB"] for r in runs]) if runs else np.array([])
    if not len(GB):
        return Row(*head, "not run", "not run", [])
    over = int((GB >= GB_MAX).sum())
    v = "meets" if over == 0 else "misses"
    ev = ["%d of %d states at or above %g" % (over, len(GB), GB_MAX)]
    ev += ["seed %d, \\|G\\|/B at rho - rho_C = %s" % (r["seed"], ", ".join(
        "%s: %s" % (num(x, 2), num(y, 2)) for x, y in zip(r["GBdx"], r["GB"]))) for r in runs]
    ev += shear_evidence(bg)
    for label, rr in others:
        o = [x for r in rr if r["gamma"] == 0 and r["mod"] is not None for x in r["GB"]]
        if o:
            ev.append("%s at gamma_S 0: max \\|G\\|/B %s, median %s over %d states" % (
                label, num(max(o), 2), num(np.median(o), 2), len(o)))
    return Row(*head, "max %s, median %s over %d states (%d run(s))" % (
        num(GB.max(), 2), num(np.median(GB), 2), len(GB), len(runs)), v, ev if over else [])


def shear_evidence(bg):
    """how linear the shear response is, gamma_S 0 against the others: G from the first
    strain increments over G from the last, and the relaxed states' residual shear stress"""
    out = []
    for g, rr in bg.items():
        ratio = np.concatenate([r["Gratio"] for r in rr])
        resid = np.concatenate([r["xy_resid"] for r in rr])
        ratio = ratio[np.isfinite(ratio)]
        if len(ratio):
            out.append("gamma_S %g: G from the first shear increments (±deps) over G from the last (±eps): median %s, "
                       "10-90%% range %s to %s (%d states); residual \\|s_xy\\|/P of the relaxed states: median %s, "
                       "max %s" % (g, num(np.median(ratio), 2), num(np.percentile(ratio, 10), 2),
                                   num(np.percentile(ratio, 90), 2), len(ratio), num(np.median(resid), 2),
                                   num(resid.max(), 2)))
    return out


def row_prefactor(gammas, bg):
    """the paper: friction changes the prefactor of G (at a given rho - rho_C), not its exponent"""
    head = ("prefactor A_G of G = A_G (rho - rho_C)^2.5", "rises from gamma_S 0 to 0.5, same at 0.5 and 0.8",
            "— (check: A_G(0.5) - A_G(0) above, \\|A_G(0.8) - A_G(0.5)\\| within twice the combined seed "
            "standard deviation; no G > 0 at gamma_S 0 counts as a rise)")
    meas = per_gamma(bg, gammas, "AG")
    if not all(g in bg for g in (0.0, 0.5, 0.8)):
        return Row(*head, meas, "n/a (needs gamma_S 0, 0.5 and 0.8)" if bg else "not run", [])
    rise, s1 = apart(bg[0.0], bg[0.5], "AG")
    same, s2 = apart(bg[0.5], bg[0.8], "AG")
    up = rise > s1 or not np.isfinite(mean_sd(bg[0.0], "AG")[0]) and np.isfinite(mean_sd(bg[0.5], "AG")[0])
    v = "meets" if up and abs(same) <= s2 else "misses"
    ev = ["A_G(0.5) - A_G(0) = %s (twice the combined seed standard deviation %s); A_G(0.8) - A_G(0.5) = %s (%s)"
          % (num(rise), num(s1), num(same), num(s2))]
    return Row(*head, meas, v, ev if v == "misses" else [])


def row_energy(gammas, bg):
    v = trend(bg, gammas, "EsEb", +1)
    small = all(r["EsEb"] < 1 for rr in bg.values() for r in rr)
    if bg and not small:
        v = "misses"
    return Row("E_stretch / E_bend at the end of compression", "stretching small, growing with gamma_S",
               "— (check: below 1 in every run, means rise with gamma_S)", per_gamma(bg, gammas, "EsEb", 2), v,
               ["E_s/E_b per gamma_S: %s" % per_gamma(bg, gammas, "EsEb", 2)] if v == "misses" else [])


def row_texture(runs):
    """the texture against the scatter of the set's number of fibers (T = identity if isotropic)"""
    nf = min((r["Nf"] for r in runs), default=0)
    head = ("texture tensor `3<n n>` over the measured cycle", "identity within noise",
            "— (check: every \\|T_ii - 1\\| within 3 sqrt(0.8/Nf), 3 standard deviations for Nf isotropic "
            "straight fibers%s)" % (": %s for Nf %d" % (num(texture_bound(nf), 2), nf) if runs else ""))
    if not runs:
        return Row(*head, "not run", "not run", [])
    bound = texture_bound(nf)
    worst = max(runs, key=lambda r: r["Tdev"])
    v = "meets" if worst["Tdev"] <= bound else "misses"
    Tend = np.mean([r["Tend"] for r in runs], axis=0)
    meas = ("max \\|T_ii - 1\\| %s (run %s); T_xx, T_yy, T_zz at the end of compression, mean over runs: %s; "
            "largest change of a T_ii over the cycle %s" % (num(worst["Tdev"], 2), worst["name"],
                                                            ", ".join(num(x) for x in Tend),
                                                            num(max(r["Tspan"] for r in runs), 2)))
    return Row(*head, meas, v, ["%d of %d runs beyond %s" % (sum(r["Tdev"] > bound for r in runs), len(runs),
                                                            num(bound, 2))] if v == "misses" else [])


def shear_changes(runs):
    """the changes of p_yy (normal to the shear plane) at +shear and -shear, over all states of the runs"""
    states = [s for r in runs for s in r["shear"]]
    return np.array([s["plus"][1] for s in states]), np.array([s["minus"][1] for s in states])


def shear_cell(runs):
    dp, dm = shear_changes(runs)
    if not len(dp):
        return "not run"
    return "+shear %s, -shear %s (%d states)" % (fmt(*ms(dp)[:2], p=2), fmt(*ms(dm)[:2], p=2), len(dp))


def row_normal(gammas, bg):
    head = ("normal pressure under shear: change of p_yy = -s_yy at the largest strain, over P",
            "decreases for gamma_S > 0, symmetric in shear direction",
            "— (check, gamma_S > 0: mean change negative for both directions, the two differing by less than "
            "half their mean size)")
    if not any(r["shear"] for rr in bg.values() for r in rr):
        return Row(*head, "not run (no strain files)", "not run", [])
    verdicts = {}
    for g in gammas:
        if g > 0 and any(r["shear"] for r in bg.get(g, [])):
            dp, dm = (x.mean() for x in shear_changes(bg[g]))
            ok = dp < 0 and dm < 0 and abs(dp - dm) < 0.25 * (abs(dp) + abs(dm))
            verdicts[g] = "meets" if ok else "misses"
    return Row(*head, "; ".join("%g: %s" % (g, shear_cell(bg.get(g, []))) for g in gammas), grouped(verdicts),
               ["gamma_S %g: %s" % (g, shear_cell(bg[g])) for g, v in verdicts.items() if v == "misses"])


def reference_rows(runs, others):
    bg = by_gamma(runs)
    gammas = set_gammas(runs)
    fr = [g for g in gammas if g > 0]
    return [
        row_at("jamming density rho_C, gamma_S = 0", "0.25", "rhoC", 0.0, bg, others),
        row_at("caging number N_C (z at the first jammed state), gamma_S = 0", "8", "NC", 0.0, bg, others),
        row_trend("rho_C as gamma_S rises", "rhoC", gammas, bg),
        row_trend("N_C as gamma_S rises", "NC", gammas, bg),
        row_hysteresis(gammas, bg),
        row_each("alpha of P ~ (rho - rho_C)^alpha, each gamma_S", "3", "alpha", gammas, bg, others),
        row_master(runs, bg, gammas),
        row_each("beta of B ~ (rho - rho_C)^beta, each gamma_S", "2", "beta", gammas, bg, others),
        row_beta_pooled(runs),
        row_gb(bg, others),
        row_each("g of G ~ (rho - rho_C)^g, gamma_S > 0", "2.5", "g", fr, bg, others),
        row_prefactor(gammas, bg),
        row_energy(gammas, bg),
        row_texture(runs),
        row_normal(gammas, bg),
    ]
