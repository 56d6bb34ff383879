#!/usr/bin/env python3
"""Regenerate doc/results.md, its figures and doc/data/README.md from the data
that tools/paper_study.sh writes (issue 14: FIBERFRIC against the paper,
Phys. Rev. E 80, 016115). Nothing in the output is edited by hand.

  /usr/bin/python3 tools/make_results.py doc/data > doc/results.md
  /usr/bin/python3 tools/make_results.py doc/data -o doc/results.md [--figures doc/figures]

Reads DATA/runs.tsv and DATA/{cycle,moduli,strain}.g<gamma>.s<seed>[.<tag>].dat.
Writes the markdown (stdout, or -o), the figures results_<set>_*.png (default:
the folder figures/ beside the markdown, which is DATA/../figures for stdout)
and DATA/README.md (how each file was made, what its columns are).

Sets, by tag: none = the paper's set (250 fibers, N 4); nf40 = the fast tier
(40 fibers); any other tag (nf100, N8, kn4, kt0.25, ... joined with '.') = a
variant beyond the paper, compared at the same gamma_S and seeds with the paper
set (or with the fast tier for nf40.<...> tags). Any subset of gamma_S and
seeds may be present: what is missing is reported as "not run".

Per run (tools/analyze_cycle.py's analyse_run on the last cycle, with the
states flagged converged = 0 left out): rho_C where P first exceeds PTH on
compression, N_C = z at the first jammed state, alpha, the P-rho loop area over
the compression work, E_s/E_b at the end of compression, the texture. From the
moduli file: beta (B ~ (rho - rho_C)^beta), g (G ~ (rho - rho_C)^g), the
prefactor A_G of G = A_G (rho - rho_C)^2.5 (the paper's exponent), |G|/B.
Per gamma_S: mean ± standard deviation over seeds (n seeds).
"""
import argparse
import os
import re
import sys
import warnings
from collections import namedtuple

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from analyze_cycle import analyse_run, fmt, loglog_fit, ms, read_cycle  # noqa: E402

PTH = 1e-3                          # rho_C: P first above this (in.cycle's pth), K_B l0/L^4
GAMMAS = (0.0, 0.1, 0.2, 0.5, 0.8)  # tools/paper_study.sh's gamma_S
SEEDS = (1, 2, 3)                   # and its seeds
FAST = "nf40"
G_EXP = 2.5                         # the paper's exponent of G, fixed for the prefactor A_G
TARGET = {"rhoC": (0.25, 0.01), "NC": (8.0, 0.5), "alpha": (3.0, 0.3),
          "beta": (2.0, 0.3), "g": (2.5, 0.3)}   # issue 14: value, tolerance
GB_MAX = 0.05                       # issue 14: G < 5% of B at gamma_S 0
HALVES = ("lower", "upper")          # alpha of each half of a run's jammed compression states, by P
NAME = re.compile(r"^(cycle|moduli|strain)\.g([0-9.]+?)\.s(\d+)(?:\.(.+))?\.dat$")
# strain file columns: k, then in.moduli's per-increment line
SK, SBR, SEPS, SP, SXY, SXX, SCONV = 0, 1, 2, 5, 6, 7, 14

Panel = namedtuple("Panel", "xlabel ylabel series xscale yscale slope",
                   defaults=("linear", "linear", None))
Row = namedtuple("Row", "quantity paper target measured verdict evidence")


# ---------------------------------------------------------------- reading

def parse_name(f):
    """(kind, tag, gamma_S, seed) of a data file name, None for other files"""
    m = NAME.match(f)
    return (m.group(1), m.group(4) or "", float(m.group(2)), int(m.group(3))) if m else None


def scan(data):
    """{(tag, gamma_S, seed): {'cycle'|'moduli'|'strain': path}} of the data files"""
    found = {}
    for f in sorted(os.listdir(data)):
        p = parse_name(f)
        if p:
            found.setdefault(p[1:], {})[p[0]] = os.path.join(data, f)
    return found


def read_tsv(path):
    """runs.tsv as {file: {column: value}}"""
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        rows = [line.rstrip("\n").split("\t") for line in f if line.strip()]
    return {r[0]: dict(zip(rows[0], r)) for r in rows[1:]}


def read_table(path):
    """the numbers of a '#'-commented file (2-d), None if absent or empty"""
    if not path:
        return None
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # "input contained no data"
        d = np.loadtxt(path, comments="#", ndmin=2)
    return d if d.size else None


def positive_prefactor(dx, y, expo):
    """A of y = A dx^expo, least squares in log over the points with dx, y > 0"""
    m = (dx > 0) & (y > 0)
    return float(np.exp(np.mean(np.log(y[m]) - expo * np.log(dx[m])))) if m.any() else float("nan")


def cycle_quantities(path):
    """analyse_run on the converged states of the last cycle, plus the counts of
    all states and of the unconverged ones (every cycle), and rho_C, N_C with the
    unconverged states kept (rhoC_all, NC_all)"""
    meta, raw = read_cycle(path)
    a = analyse_run(path, None, PTH, converged_only=True)
    kept = analyse_run(path, None, PTH)
    first = analyse_run(path, 1, PTH, converged_only=True)
    T = np.vstack([a["comp"], a["rel"]])[:, 7:10]
    halves = {"alpha_" + h: loglog_fit(*half)[0] for h, half in zip(HALVES, jammed_halves(a["comp"], a["rhoC"]))}
    return dict(halves, a=a, meta=meta, states=len(raw), unconv=int((raw[:, 13] == 0).sum()),
                unconv_cycle=int(((raw[:, 0] == a["cycle"]) & (raw[:, 13] == 0)).sum()),
                rhoC=a["rhoC"], NC=a["NC"], rhoC_all=kept["rhoC"], NC_all=kept["NC"],
                alpha=a["alpha"], dalpha=a["dalpha"], npts=int((a["comp"][:, 4] > PTH).sum()),
                fdiss=a["fdiss"], EsEb=a["Es"] / a["Eb"], Tdev=float(np.abs(T - 1).max()),
                Tspan=float((T.max(0) - T.min(0)).max()), Tend=a["comp"][-1, 7:10],
                Pend=a["comp"][-1, 4], cycle=a["cycle"], Nf=a["Nf"], rhoCf=a["rhoCf"],
                alphaf=a["alphaf"], rhoC1=first["rhoC"])


def jammed_halves(comp, rhoC):
    """(rho - rho_C, P) of the lower and the upper half (by P) of the compression
    states with P > PTH; the middle state of an odd count is in both"""
    m = comp[:, 4] > PTH
    dx, P = comp[m, 2] - rhoC, comp[m, 4]
    o = np.argsort(P)
    n = len(o)
    lo, hi = o[:(n + 1) // 2], o[n // 2:]
    return (dx[lo], P[lo]), (dx[hi], P[hi])


def moduli_quantities(path, rhoC):
    """fits of the moduli lines (rho B G P z states unconverged) whose strain
    paths all converged"""
    d = read_table(path)
    if d is None:
        return dict(mod=None, mod_n=0, mod_bad=0, mod_states=0, mod_unconv=0, beta=np.nan, dbeta=np.nan,
                    g=np.nan, dg=np.nan, AG=np.nan, GB=np.array([]), GBdx=np.array([]), GBmax=np.nan)
    ok = d[d[:, 6] == 0]
    dx = ok[:, 0] - rhoC
    beta, dbeta, _ = loglog_fit(dx, ok[:, 1])
    g, dg, _ = loglog_fit(dx, ok[:, 2])
    GB = np.abs(ok[:, 2]) / ok[:, 1]
    return dict(mod=ok, GBdx=dx, mod_n=len(d), mod_bad=len(d) - len(ok), mod_states=int(d[:, 5].sum()),
                mod_unconv=int(d[:, 6].sum()), beta=beta, dbeta=dbeta, g=g, dg=dg,
                AG=positive_prefactor(dx, ok[:, 2], G_EXP), GB=GB, GBmax=GB.max() if len(GB) else np.nan)


def normal_stress(path):
    """per compression state k of a strain file: the change of the normal
    pressures p_ii = -s_ii (xx, yy, zz) from zero shear to the largest +shear and
    -shear strain, over the state's P; states with an unconverged end point are
    left out (counted)"""
    s = read_table(path)
    if s is None:
        return dict(strain=None, shear=[], shear_bad=0)
    out, bad = [], 0
    for k in np.unique(s[:, SK]):
        t = s[s[:, SK] == k]
        base, plus, minus = t[t[:, SBR] == 0], t[t[:, SBR] == 3], t[t[:, SBR] == 4]
        if not (len(base) and len(plus) and len(minus)) or base[0, SP] <= 0:
            continue
        ends = [plus[np.argmax(plus[:, SEPS])], minus[np.argmin(minus[:, SEPS])]]
        if base[0, SCONV] == 0 or any(e[SCONV] == 0 for e in ends):
            bad += 1
            continue
        p0, P0 = -base[0, SXX:SXX + 3], base[0, SP]
        out.append(dict(eps=ends[0][SEPS], plus=(-ends[0][SXX:SXX + 3] - p0) / P0,
                        minus=(-ends[1][SXX:SXX + 3] - p0) / P0))
    return dict(strain=s, shear=out, shear_bad=bad)


def shear_linearity(path):
    """per compression state k of a strain file whose shear branches converged:
    G from the first increments (+-deps) over G from the last (+-eps), and the
    relaxed state's residual shear stress |s_xy|/P"""
    s = read_table(path)
    ratio, resid = [], []
    for k in (np.unique(s[:, SK]) if s is not None else []):
        t = s[(s[:, SK] == k) & (s[:, SCONV] == 1)]
        base, plus, minus = t[t[:, SBR] == 0], t[t[:, SBR] == 3], t[t[:, SBR] == 4]
        if len(plus) < 2 or len(minus) < 2 or not len(base) or base[0, SP] <= 0:
            continue
        plus, minus = plus[np.argsort(plus[:, SEPS])], minus[np.argsort(-minus[:, SEPS])]
        g_first = (plus[0, SXY] - minus[0, SXY]) / (plus[0, SEPS] - minus[0, SEPS])
        g_last = (plus[-1, SXY] - minus[-1, SXY]) / (plus[-1, SEPS] - minus[-1, SEPS])
        ratio.append(g_first / g_last if g_last != 0 else np.nan)
        resid.append(abs(base[0, SXY]) / base[0, SP])
    return dict(Gratio=np.array(ratio), xy_resid=np.array(resid))


def guarded(skipped, read, path, *args):
    """read(path, *args), or None with the file noted in skipped if it cannot be parsed"""
    try:
        return read(path, *args)
    except (ValueError, IndexError) as e:
        skipped.append((os.path.basename(path), "unreadable (%s)" % e))
        return None


def load_runs(data):
    """the runs with a readable cycle file, and the data files that could not be used"""
    tsv = read_tsv(os.path.join(data, "runs.tsv"))
    runs, skipped = [], []
    for (tag, gamma, seed), files in sorted(scan(data).items()):
        if "cycle" not in files:
            skipped.append((", ".join(sorted(os.path.basename(f) for f in files.values())), "no cycle file"))
            continue
        r = guarded(skipped, cycle_quantities, files["cycle"])
        if r is None:
            continue
        base = os.path.basename(files["cycle"])
        r.update(tag=tag, gamma=gamma, seed=seed, name=base[len("cycle."):-len(".dat")], files=files,
                 tsv=tsv.get(base))
        moduli, strain = files.get("moduli"), files.get("strain")
        r.update((moduli and guarded(skipped, moduli_quantities, moduli, r["rhoC"])) or
                 moduli_quantities(None, r["rhoC"]))
        r.update((strain and guarded(skipped, normal_stress, strain)) or normal_stress(None))
        r.update((strain and guarded(skipped, shear_linearity, strain)) or shear_linearity(None))
        runs.append(r)
    return runs, skipped, tsv


# ---------------------------------------------------------------- sets

def set_of(tag):
    return "paper" if tag == "" else "fast" if tag == FAST else "variant"


def set_label(tag):
    return {"paper": "paper set", "fast": "fast tier"}.get(set_of(tag), "variant " + tag)


def reference_tag(tag):
    """the set a variant is compared with: the fast tier for nf40.<...>, else the paper set"""
    return FAST if tag.startswith(FAST + ".") else ""


def describe_tag(tag):
    """a variant tag in words, e.g. nf100.kn4 -> '100 fibers, k_n x 4'"""
    words = []
    for key, v in re.findall(r"(nf|N|kn|kt)([0-9.]+?)(?=\.(?:nf|N|kn|kt)|$)", tag):
        words.append({"nf": "%s fibers", "N": "N = %s segments", "kn": "k_n x %s",
                      "kt": "k_t x %s"}[key] % v)
    return ", ".join(words) or tag


def by_gamma(runs):
    out = {}
    for r in sorted(runs, key=lambda r: (r["gamma"], r["seed"])):
        out.setdefault(r["gamma"], []).append(r)
    return out


def set_gammas(runs):
    """gamma_S of a set's rows: the study's list and any other present"""
    return sorted({r["gamma"] for r in runs} | set(GAMMAS))


# ---------------------------------------------------------------- numbers

def num(x, p=3):
    return "%.*g" % (p, x) if np.isfinite(x) else "n/a"


def pm(x, dx, p=3):
    """x ± its fit error"""
    return "%s ± %s" % (num(x, p), num(dx, 2)) if np.isfinite(x) else "n/a"


def cell(runs, key, p=3):
    """mean ± standard deviation over the runs (n), 'not run' without runs"""
    if not runs:
        return "not run"
    m, s, n = ms([r[key] for r in runs])
    return "n/a" if n == 0 else "%s (n %d)" % (fmt(m, s, p), n)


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


def pooled_fit(runs, points):
    """log-log fit over the (dx, y) points of all runs: exponent, its standard error, points"""
    xy = [points(r) for r in runs]
    if not xy:
        return np.nan, np.nan, 0
    dx, y = np.concatenate([p[0] for p in xy]), np.concatenate([p[1] for p in xy])
    e, de, _ = loglog_fit(dx, y)
    return e, de, int(((dx > 0) & (y > 0)).sum())


def p_points(r):
    c = r["a"]["comp"]
    m = c[:, 4] > PTH
    return c[m, 2] - r["rhoC"], c[m, 4]


def halves_cells(runs):
    return "; ".join("%s %s" % (h, cell(runs, "alpha_" + h)) for h in HALVES)


def b_points(r):
    m = r["mod"]
    return (m[:, 0] - r["rhoC"], m[:, 1]) if m is not None else (np.array([]), np.array([]))


def texture_bound(nf):
    """3 standard deviations of 3<n_x^2> over nf independent isotropic straight fibers
    (var n_x^2 = 1/5 - 1/9 = 4/45)"""
    return 3 * np.sqrt(0.8 / nf)


# ---------------------------------------------------------------- the reference table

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
        e = sorted({num(r[err], 2) for r in runs if np.isfinite(r[err])}, key=float)
        if e:
            facts.append("fit standard error of one run %s" % " to ".join(e[::max(len(e) - 1, 1)]))
    if key in ("rhoC", "NC"):
        facts.append("with the unconverged states kept: %s" % cell(runs, key + "_all", p))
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
    b, db, n = pooled_fit(runs, b_points)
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


# ---------------------------------------------------------------- markdown

def table(head, rows):
    out = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    return out + ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]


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


def run_table(runs):
    rows = [[r["name"], r["cycle"], "%d (%d)" % (r["states"], r["unconv"]), num(r["rhoC"], 4), num(r["NC"]),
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


# ---------------------------------------------------------------- figures

def curves_figure(path, runs, panels, colour):
    """one panel per Panel, one colour per gamma_S (labelled once); series(run) gives
    (x, y, style) curves; log axes drop non-positive points; a log-log panel with a
    slope shows it as a dotted guide through the middle of the data"""
    fig, axes = plt.subplots(1, len(panels), figsize=(5.2 * len(panels), 4.0), squeeze=False)
    for ax, p in zip(axes[0], panels):
        labelled, pts = set(), []
        for r in runs:
            for x, y, style in p.series(r):
                x, y = np.asarray(x, float), np.asarray(y, float)
                keep = ((x > 0) | (p.xscale != "log")) & ((y > 0) | (p.yscale != "log"))
                if not keep.any():
                    continue
                lab = None if r["gamma"] in labelled else "γS = %g" % r["gamma"]
                labelled.add(r["gamma"])
                ax.plot(x[keep], y[keep], style, color=colour[r["gamma"]], label=lab, ms=3, lw=1)
                pts.append((x[keep], y[keep]))
        ax.set_xscale(p.xscale)
        ax.set_yscale(p.yscale)
        if p.slope and pts:
            x, y = (np.concatenate(v) for v in zip(*pts))
            xm, ym = np.exp(np.median(np.log(x))), np.exp(np.median(np.log(y)))
            xs = np.array([x.min(), x.max()])
            ax.plot(xs, ym * (xs / xm) ** p.slope, "k:", label="slope %g (paper)" % p.slope)
        ax.set_xlabel(p.xlabel)
        ax.set_ylabel(p.ylabel)
        if labelled:
            ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def cycle_series(j, jammed=False):
    """column j against rho over the measured cycle: compression solid, release
    dashed; jammed: only the states with P > PTH"""
    def series(r):
        out = []
        for part, style in ((r["a"]["comp"], "-o"), (r["a"]["rel"], "--")):
            m = part[:, 4] > (PTH if jammed else -np.inf)
            out.append((part[m, 2], part[m, j], style))
        return out
    return series


def pressure_series(r):
    c = r["a"]["comp"]
    return [(c[:, 2] - r["rhoC"], c[:, 4], "-o")]


def modulus_series(j):
    def series(r):
        m = r["mod"]
        if m is None:
            return []
        m = m[np.argsort(m[:, 0])]
        return [(m[:, 0] - r["rhoC"], m[:, j], "-o")]
    return series


def shear_series(i):
    """p_ii/P against the shear strain, one curve per compression state (branches 4, 0, 3)"""
    def series(r):
        s = r["strain"]
        if s is None:
            return []
        out = []
        for k in np.unique(s[:, SK]):
            t = s[(s[:, SK] == k) & np.isin(s[:, SBR], (0, 3, 4)) & (s[:, SCONV] == 1)]
            t = t[np.argsort(t[:, SEPS])]
            P0 = s[(s[:, SK] == k) & (s[:, SBR] == 0), SP]
            if len(t) and len(P0) and P0[0] > 0:
                out.append((100 * t[:, SEPS], -t[:, SXX + i] / P0[0], "-o"))
        return out
    return series


def set_figures(runs, prefix, figdir, colour):
    """draw the set's figures; [(file name, caption)]"""
    P = "P (K_B l0/L^4)"
    dx = "ρ - ρ_C"
    figs = [("cycle", "z and P against rho over the measured cycle (paper Fig. 2): compression solid, release dashed",
             [Panel("ρ", "z (contacts per fiber)", cycle_series(3)), Panel("ρ", P, cycle_series(4))]),
            ("P", "P against rho - rho_C on the measured compression (paper Fig. 3), linear and log-log",
             [Panel(dx, P, pressure_series), Panel(dx, P, pressure_series, "log", "log", 3)])]
    if any(r["mod"] is not None for r in runs):
        figs += [("B", "bulk modulus B against rho - rho_C (paper Fig. 4), log-log and linear",
                  [Panel(dx, "B (K_B l0/L^4)", modulus_series(1), "log", "log", 2),
                   Panel(dx, "B (K_B l0/L^4)", modulus_series(1))]),
                 ("G", "shear modulus G against rho - rho_C (paper Fig. 5), log-log and linear",
                  [Panel(dx, "G (K_B l0/L^4)", modulus_series(2), "log", "log", G_EXP),
                   Panel(dx, "G (K_B l0/L^4)", modulus_series(2))])]
    figs.append(("energy", "stretching and bending energy against rho over the measured cycle, jammed states "
                 "(P > %g): compression solid, release dashed" % PTH,
                 [Panel("ρ", "E_stretch (K_B)", cycle_series(5, jammed=True), yscale="log"),
                  Panel("ρ", "E_bend (K_B)", cycle_series(6, jammed=True), yscale="log")]))
    if any(r["strain"] is not None for r in runs):
        figs.append(("normal_stress", "normal pressures p_ii = -s_ii over the state's P against the shear strain "
                     "gamma_xy, one curve per moduli state",
                     [Panel("γ_xy (%)", "p_%s / P" % a, shear_series(i)) for i, a in enumerate(("xx", "yy", "zz"))]))
    out = []
    for name, caption, panels in figs:
        f = "results_%s_%s.png" % (prefix, name)
        curves_figure(os.path.join(figdir, f), runs, panels, colour)
        out.append((f, caption))
    return out


# ---------------------------------------------------------------- sections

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
    out += ["", subhead(h, "figures"), ""]
    for f, caption in set_figures(runs, prefix, figdir, colour):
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
    changed = [r for r in runs if not (np.isclose(r["rhoC"], r["rhoC_all"], rtol=0, atol=1e-9)
                                       and np.isclose(r["NC"], r["NC_all"], rtol=0, atol=1e-9))]
    if not changed:
        return "Keeping them would change no run's rho_C or N_C."
    return ("Keeping them (tools/analyze_cycle.py's default) changes rho_C and N_C in %d of %d runs, by up to %s "
            "and %s (per-run tables)." % (len(changed), len(runs),
                                          num(max(abs(r["rhoC"] - r["rhoC_all"]) for r in changed), 2),
                                          num(max(abs(r["NC"] - r["NC_all"]) for r in changed), 2)))


def tagged(runs, tag):
    return [r for r in runs if r["tag"] == tag]


def variants_of(runs, ref):
    """[(label, runs)] of the variants compared with the set of tag ref"""
    tags = sorted({r["tag"] for r in runs if set_of(r["tag"]) == "variant" and reference_tag(r["tag"]) == ref})
    return [(set_label(t), tagged(runs, t)) for t in tags]


def gamma_colours(runs):
    gs = set_gammas(runs)
    return {g: plt.get_cmap("tab10")(i % 10) for i, g in enumerate(gs)}


def results(runs, skipped, figdir, links, command, data, readme_link):
    paper, fast = tagged(runs, ""), tagged(runs, FAST)
    sets = [(set_label(""), paper)] + variants_of(runs, "") + variants_of(runs, FAST) + [(set_label(FAST), fast)]
    colour = gamma_colours(runs)
    out = ["*Generated by `%s` from the files in `%s` (how each was made: [%s](%s)). Do not edit by hand.*"
           % (command, data, readme_link, readme_link), "",
           "# FIBERFRIC against the paper", "",
           "Phys. Rev. E 80, 016115 (2009), \"Role of friction in the mechanics of nonbonded fibrous materials\", "
           "reproduced with the protocol of MODEL.md (\"The paper's protocol\").", "",
           "## What was run", ""] + protocol_text(runs) + [""] + what_was_run(sets)
    if skipped:
        out += ["", "Not used: " + "; ".join("%s: %s" % s for s in skipped) + "."]
    out += ["", "## The paper's set (250 fibers, N 4)", ""]
    out += set_section(paper, "paper", figdir, links, colour, [(set_label(FAST), fast)] + variants_of(runs, ""), "")
    out += ["", "## Beyond the paper: variants", ""] + variant_section(runs)
    out += ["", "## Fast tier (%s fibers, for tests and exploration)" % FAST[2:], "",
            "**Small system, fast runs**: %s fibers instead of the paper's 250. These numbers are for tests and "
            "exploration, not the reproduction, and are never mixed into the tables above." % FAST[2:], ""]
    out += set_section(fast, "fast", figdir, links, colour, [(set_label(""), paper)] + variants_of(runs, FAST),
                       "Fast tier: ")
    return "\n".join(out) + "\n"


# ---------------------------------------------------------------- doc/data/README.md

COLUMNS = """\
## Columns

`cycle.g<gamma_S>.s<seed>[.<tag>].dat` (examples/cycle/in.cycle's output): header lines start with `#`, the
first gives the settings (`gamma_S N Nf aspect seed dV/V K_S K_B k_n`). Until 2026-12-18 in.cycle wrote
the material set's k_n there, not the `-var kn` of the run; the four `kn` variants' headers were corrected
by hand to the k_n their runs used (their logs' `pair_coeff` lines, runs.tsv). One line per relaxed state:

| column | meaning |
|---|---|
| cycle | 1, 2, ... (the last is measured) |
| phase | 1 compression, -1 release |
| rho | volume fraction |
| z | contacts per fiber, 2 contacts / Nf (contacts carrying F_n > ftol = 1e-8) |
| P | pressure, K_B l0/L^4 |
| E_stretch, E_bend | stretching and bending energy, K_B |
| T_xx, T_yy, T_zz | texture tensor `3<n n>` over the segment directions (identity for isotropic) |
| contacts, sticking | force-bearing contacts, sticking friction springs |
| step | LAMMPS step at the end of the relaxation |
| converged | 1 if tools/relax.lmp reached equilibrium, 0 if not (left out of doc/results.md's quantities) |
| `fmax/<F_n>` | largest force on an atom over the mean contact force |

`moduli.g<gamma_S>.s<seed>[.<tag>].dat`: a `#` header naming the compression states k of the last cycle,
then one line per state (examples/moduli/in.moduli, strain up to ±eps in increments deps):

| column | meaning |
|---|---|
| rho | volume fraction of the relaxed state |
| B | bulk modulus -(P(+eps) - P(-eps))/(2 eps), K_B l0/L^4 |
| G | shear modulus (s_xy(+eps) - s_xy(-eps))/(2 eps), K_B l0/L^4 |
| P | pressure of the relaxed state |
| z | contacts per fiber |
| states, unconverged | relaxations of in.moduli for this state, and how many did not converge |

`strain.g<gamma_S>.s<seed>[.<tag>].dat` (when present): one line per relaxed increment of in.moduli:
`k` (the compression state), `branch` (0 relaxed state, 1 +volume, 2 -volume, 3 +shear, 4 -shear),
`strain`, `rho z P s_xy s_xx s_yy s_zz` (stresses s = -p, K_B l0/L^4), `E_stretch E_bend contacts sticking
converged`.

`runs.tsv`: one line per run, written by tools/paper_study.sh when the run finished: `file gamma_S seed Nf N
k_n k_t_factor LAMMPS cycle_s states unconverged moduli_s moduli_states moduli_unconverged finished command`
(times in seconds of wall clock, single-rank runs; `command` repeats the run alone).
"""


def readme(runs, skipped, tsv, command):
    names = {os.path.basename(f) for r in runs for f in r["files"].values()}
    rows = []
    for f, t in sorted(tsv.items()):
        rows.append(["`%s`" % f, set_of(parse_name(f)[1]), t["gamma_S"], t["seed"], t["Nf"], t["N"], t["k_n"],
                     t["k_t_factor"], t["LAMMPS"], t["cycle_s"], "%s (%s)" % (t["states"], t["unconverged"]),
                     t["moduli_s"], "%s (%s)" % (t["moduli_states"], t["moduli_unconverged"]), t["finished"],
                     "`%s`" % t["command"]])
    lost = sorted(n for n in names if n.startswith("cycle.") and n not in tsv)
    out = ["*Generated by `%s` from runs.tsv and the files here. Do not edit by hand.*" % command, "",
           "# doc/data: the data of doc/results.md", "",
           "Made by tools/paper_study.sh: per gamma_S and seed, examples/cycle/in.cycle (compression-release "
           "cycles), then examples/moduli/in.moduli at compression states of the last cycle; each finished run "
           "adds `cycle.<name>.dat`, `moduli.<name>.dat` (and `strain.<name>.dat` where present) and one line of "
           "runs.tsv. `<name>` is `g<gamma_S>.s<seed>[.<tag>]`: no tag = the paper's set (250 fibers, N 4), "
           "`%s` = fast tier, any other tag = a variant (`nf<fibers>`, `N<segments>`, `kn<factor on k_n>`, "
           "`kt<factor on k_t>`, joined with '.')." % FAST, "",
           "## Runs", ""]
    out += table(["file", "set", "gamma_S", "seed", "Nf", "N", "k_n", "k_t factor", "LAMMPS", "cycle s",
                  "states (unconverged)", "moduli s", "moduli states (unconverged)", "finished", "command"], rows)
    if lost:
        out += ["", "In this folder but not (yet) in runs.tsv: " + ", ".join("`%s`" % n for n in lost) + "."]
    if skipped:
        out += ["", "Not usable: " + "; ".join("`%s`: %s" % s for s in skipped) + "."]
    return "\n".join(out + ["", COLUMNS])


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("data", help="the folder of runs.tsv and the .dat files (doc/data)")
    ap.add_argument("-o", "--output", help="write the markdown here (default: stdout)")
    ap.add_argument("--figures", help="folder for the figures (default: figures/ beside the markdown)")
    a = ap.parse_args()
    doc = os.path.dirname(os.path.abspath(a.output)) if a.output else os.path.dirname(os.path.abspath(a.data))
    figdir = a.figures or os.path.join(doc, "figures")
    os.makedirs(figdir, exist_ok=True)
    command = "/usr/bin/python3 tools/make_results.py %s %s %s" % (
        a.data, "-o" if a.output else ">", a.output or os.path.relpath(os.path.join(doc, "results.md")))
    runs, skipped, tsv = load_runs(a.data)
    text = results(runs, skipped, figdir, os.path.relpath(figdir, doc), command, a.data,
                   os.path.relpath(os.path.join(a.data, "README.md"), doc))
    with open(os.path.join(a.data, "README.md"), "w") as f:
        f.write(readme(runs, skipped, tsv, command))
    if a.output:
        with open(a.output, "w") as f:
            f.write(text)
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main()
