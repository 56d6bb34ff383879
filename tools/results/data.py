"""Reading doc/data for tools/make_results.py: the data files of each run, the
per-run quantities from them, and the sets the runs belong to."""
import os
import re

import numpy as np

import fiberdat
from analyze_cycle import analyse_run, loglog_fit, read_cycle, texture
from .exponents import halves_of, local_slope, pressure_exponents, window_fits



PTH = 1e-3                          # rho_C: P first above this (in.cycle's pth), K_B l0/L^4
FBAL = 1e-6                         # force balance: fmax/<F_n> at most this (tools/relax.lmp's fbal, issue 24)
FAR_OFF = 1e-2                      # fmax/<F_n> above this: far from balance, counted apart
GAMMAS = (0.0, 0.1, 0.2, 0.5, 0.8)  # tools/paper_study.sh's gamma_S
SEEDS = (1, 2, 3)                   # and its seeds
FAST = "nf40"
G_EXP = 2.5                         # the paper's exponent of G, fixed for the prefactor A_G
HALVES = ("lower", "upper")          # alpha of each half of a run's jammed compression states, by P
NAME = re.compile(r"^(cycle|moduli|strain)\.g([0-9.]+?)\.s(\d+)(?:\.(.+))?\.dat$")
# the columns used of the moduli and the strain files (k, then in.moduli's per-increment line)
MODULI = ("rho", "B", "G", "states", "unconverged")
LINEAR = ("B_linear", "G_linear")   # linear response (compute fiber/moduli), in the moduli files of newer runs
STRAIN = ("k", "branch", "strain", "P", "s_xy", "s_xx", "s_yy", "s_zz", "converged")
NORMAL = ("s_xx", "s_yy", "s_zz")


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


def present(path, names):
    """those of names that the data file has as columns (for columns newer runs add)"""
    return tuple(n for n in names if n in fiberdat.read(path).names)


def read_columns(path, names):
    """the columns names of a data file, None if absent or without data lines"""
    if not path:
        return None
    t = fiberdat.table(fiberdat.read(path), names)
    return t if len(t) else None


def normal(record):
    """s_xx, s_yy, s_zz of a strain file record"""
    return np.array([record[n] for n in NORMAL])


def positive_prefactor(dx, y, expo):
    """A of y = A dx^expo, least squares in log over the points with dx, y > 0"""
    m = (dx > 0) & (y > 0)
    return float(np.exp(np.mean(np.log(y[m]) - expo * np.log(dx[m])))) if m.any() else float("nan")


def cycle_quantities(path):
    """analyse_run on the converged states of the last cycle, plus the counts of
    all states and of the unconverged ones (every cycle), rho_C and N_C with the
    unconverged states kept (rhoC_all, NC_all), the force balance of the jammed
    states, the exponents of P with their windows (exponents.py) and the slips
    per state of the measured cycle (slip_counts)"""
    # slips: a column of newer runs only
    meta, raw = read_cycle(path, "converged", "fratio", *present(path, ("slips",)))
    a = analyse_run(path, None, PTH, converged_only=True)
    kept = analyse_run(path, None, PTH)
    first = analyse_run(path, 1, PTH, converged_only=True)
    T = texture(np.concatenate([a["comp"], a["rel"]]))
    halves = {"alpha_" + h: loglog_fit(*half)[0] for h, half in zip(HALVES, jammed_halves(a["comp"], a["rhoC"]))}
    measured = raw[(raw["cycle"] == a["cycle"]) & (raw["phase"] == 1)]
    jam = a["comp"][a["comp"]["P"] > PTH]
    return dict(halves, a=a, meta=meta, states=len(raw), unconv=int((raw["converged"] == 0).sum()),
                unconv_cycle=int(((raw["cycle"] == a["cycle"]) & (raw["converged"] == 0)).sum()),
                rhoC=a["rhoC"], NC=a["NC"], rhoC_all=kept["rhoC"], NC_all=kept["NC"], bracket=a["bracket"],
                alpha=a["alpha"], dalpha=a["dalpha"], npts=int((a["comp"]["P"] > PTH).sum()),
                fdiss=a["fdiss"], EsEb=a["Es"] / a["Eb"], Tdev=float(np.abs(T - 1).max()),
                Tspan=float((T.max(0) - T.min(0)).max()), Tend=texture(a["comp"])[-1],
                Pend=a["comp"]["P"][-1], cycle=a["cycle"], Nf=a["Nf"], rhoCf=a["rhoCf"],
                alphaf=a["alphaf"], rhoC1=first["rhoC"], measured=measured,
                # the jammed states accepted as converged, and those flagged converged = 0
                jam_fratio=raw["fratio"][(raw["P"] > PTH) & (raw["converged"] == 1)],
                jam_flagged=int(((raw["P"] > PTH) & (raw["converged"] == 0)).sum()),
                fit_fratio=measured["fratio"][(measured["P"] > PTH) & (measured["converged"] == 1)],
                **slip_counts(raw, a["cycle"]), **pressure_exponents(jam["rho"], jam["P"], a["rhoC"]))


def slip_counts(raw, cycle):
    """the mean and the largest slips column (springs broken, or slid under slip
    truncate, in one state's relaxation) over every row of the measured cycle:
    compression, release and the rho_C refinement's phase 2 rows, converged or
    not, as each is a relaxation that slips; nan for files without the column"""
    if "slips" not in raw.dtype.names or not (raw["cycle"] == cycle).any():
        return dict(slips_state=np.nan, slips_max=np.nan)
    s = raw["slips"][raw["cycle"] == cycle]
    return dict(slips_state=float(s.mean()), slips_max=float(s.max()))


def run_cost(tsv, states):
    """runs.tsv's cycle_s and moduli_s (nan without the run's line) and cycle_s per
    row of the cycle file: every row, of phase 2 or unconverged too, is a relaxed
    state that took time (cycle_s also holds the placement's relaxation, no row)"""
    def seconds(key):
        try:
            return float(tsv[key])
        except (TypeError, KeyError, ValueError):
            return np.nan
    c = seconds("cycle_s")
    return dict(cycle_s=c, moduli_s=seconds("moduli_s"), s_state=c / states if states else np.nan)


def jammed_halves(comp, rhoC):
    """(rho - rho_C, P) of the lower and the upper half (by P) of the compression
    states with P > PTH; the middle state of an odd count is in both"""
    m = comp["P"] > PTH
    dx, P = comp["rho"][m] - rhoC, comp["P"][m]
    lo, hi = halves_of(P)
    return (dx[lo], P[lo]), (dx[hi], P[hi])


def p_points(r):
    """(rho - rho_C, P) of a run's jammed states of the measured compression"""
    c = r["a"]["comp"]
    m = c["P"] > PTH
    return c["rho"][m] - r["rhoC"], c["P"][m]


def modulus_points(r, name):
    """(rho - rho_C, modulus name) of a run's moduli states, empty without a moduli file"""
    m = r["mod"]
    return (m["rho"] - r["rhoC"], m[name]) if m is not None else (np.array([]), np.array([]))


def moduli_quantities(path, rhoC, measured=None):
    """fits of the moduli lines (rho B G P z states unconverged [B_linear G_linear])
    whose strain paths all converged: over all of them (beta, g) and over the windows
    of exponents.py, the local slopes, |G|/B (and linear-response |G|/B where the
    file has it), and fratio of the cycle state each was measured from (measured:
    the states of the measured compression; None: not applicable, nan)"""
    d = read_columns(path, MODULI + present(path, LINEAR)) if path else None
    if d is None:
        none = (np.array([]), np.array([]))
        return dict(mod=None, mod_n=0, mod_bad=0, mod_states=0, mod_unconv=0, beta=np.nan, dbeta=np.nan,
                    g=np.nan, dg=np.nan, AG=np.nan, GB=np.array([]), GBdx=np.array([]), GBmax=np.nan,
                    B_fits=window_fits(*none), G_fits=window_fits(*none), B_slope=none, G_slope=none,
                    GB_linear=np.array([]), mod_fratio=np.array([]), G_neg=0)
    ok = d[d["unconverged"] == 0]
    dx = ok["rho"] - rhoC
    beta, dbeta, _ = loglog_fit(dx, ok["B"])
    g, dg, _ = loglog_fit(dx, ok["G"])
    GB = np.abs(ok["G"]) / ok["B"]
    lin = np.abs(ok["G_linear"]) / ok["B_linear"] if "G_linear" in ok.dtype.names else np.array([])
    return dict(mod=ok, GBdx=dx, mod_n=len(d), mod_bad=len(d) - len(ok), mod_states=int(d["states"].sum()),
                mod_unconv=int(d["unconverged"].sum()), beta=beta, dbeta=dbeta, g=g, dg=dg,
                AG=positive_prefactor(dx, ok["G"], G_EXP), GB=GB, GBmax=GB.max() if len(GB) else np.nan,
                B_fits=window_fits(dx, ok["B"]), G_fits=window_fits(dx, ok["G"]),
                B_slope=local_slope(dx, ok["B"]), G_slope=local_slope(dx, ok["G"]), G_neg=int((ok["G"] <= 0).sum()),
                GB_linear=lin[np.isfinite(lin)], mod_fratio=source_fratio(ok["rho"], measured))


def source_fratio(rho, measured):
    """fmax/<F_n> of the cycle state each moduli state was measured from: the state
    of the measured compression nearest in rho (in.moduli relaxes it again, and its
    files record no fratio, so this is the balance its starting state had)"""
    if measured is None or not len(measured):
        return np.full(len(rho), np.nan)
    return np.array([measured["fratio"][np.argmin(np.abs(measured["rho"] - x))] for x in rho])


def normal_stress(path):
    """per compression state k of a strain file: the change of the normal
    pressures p_ii = -s_ii (xx, yy, zz) from zero shear to the largest +shear and
    -shear strain, over the state's P; states with an unconverged end point are
    left out (counted)"""
    s = read_columns(path, STRAIN)
    if s is None:
        return dict(strain=None, shear=[], shear_bad=0)
    out, bad = [], 0
    for k in np.unique(s["k"]):
        t = s[s["k"] == k]
        base, plus, minus = t[t["branch"] == 0], t[t["branch"] == 3], t[t["branch"] == 4]
        if not (len(base) and len(plus) and len(minus)) or base[0]["P"] <= 0:
            continue
        ends = [plus[np.argmax(plus["strain"])], minus[np.argmin(minus["strain"])]]
        if base[0]["converged"] == 0 or any(e["converged"] == 0 for e in ends):
            bad += 1
            continue
        p0, P0 = -normal(base[0]), base[0]["P"]
        out.append(dict(eps=ends[0]["strain"], plus=(-normal(ends[0]) - p0) / P0,
                        minus=(-normal(ends[1]) - p0) / P0))
    return dict(strain=s, shear=out, shear_bad=bad)


def shear_linearity(path):
    """per compression state k of a strain file whose shear branches converged:
    G from the first increments (+-deps) over G from the last (+-eps), and the
    relaxed state's residual shear stress |s_xy|/P"""
    s = read_columns(path, STRAIN)
    ratio, resid = [], []
    for k in (np.unique(s["k"]) if s is not None else []):
        t = s[(s["k"] == k) & (s["converged"] == 1)]
        base, plus, minus = t[t["branch"] == 0], t[t["branch"] == 3], t[t["branch"] == 4]
        if len(plus) < 2 or len(minus) < 2 or not len(base) or base[0]["P"] <= 0:
            continue
        plus, minus = plus[np.argsort(plus["strain"])], minus[np.argsort(-minus["strain"])]
        g_first = (plus[0]["s_xy"] - minus[0]["s_xy"]) / (plus[0]["strain"] - minus[0]["strain"])
        g_last = (plus[-1]["s_xy"] - minus[-1]["s_xy"]) / (plus[-1]["strain"] - minus[-1]["strain"])
        ratio.append(g_first / g_last if g_last != 0 else np.nan)
        resid.append(abs(base[0]["s_xy"]) / base[0]["P"])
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
        r.update(run_cost(r["tsv"], r["states"]))
        moduli, strain = files.get("moduli"), files.get("strain")
        # under the criterion (no accepted jammed state out of balance) in.moduli
        # relaxes each state again to it and flags what fails: the cycle state's
        # own balance then says nothing of the moduli state (it may be a flagged one)
        source = r["measured"] if (r["jam_fratio"] > FBAL).any() else None
        r.update((moduli and guarded(skipped, moduli_quantities, moduli, r["rhoC"], source)) or
                 moduli_quantities(None, r["rhoC"]))
        r.update((strain and guarded(skipped, normal_stress, strain)) or normal_stress(None))
        r.update((strain and guarded(skipped, shear_linearity, strain)) or shear_linearity(None))
        runs.append(r)
    return runs, skipped, tsv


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
    for key, v in re.findall(r"(nf|N|kn|kt|truncate)([0-9.]*?)(?=\.(?:nf|N|kn|kt|truncate)|$)", tag):
        words.append({"nf": "%s fibers", "N": "N = %s segments", "kn": "k_n x %s", "kt": "k_t x %s",
                      "truncate": "slip truncate%s"}[key] % v)
    return ", ".join(words) or tag


def by_gamma(runs):
    out = {}
    for r in sorted(runs, key=lambda r: (r["gamma"], r["seed"])):
        out.setdefault(r["gamma"], []).append(r)
    return out


def set_gammas(runs):
    """gamma_S of a set's rows: the study's list and any other present"""
    return sorted({r["gamma"] for r in runs} | set(GAMMAS))


def tagged(runs, tag):
    return [r for r in runs if r["tag"] == tag]


def variants_of(runs, ref):
    """[(label, runs)] of the variants compared with the set of tag ref"""
    tags = sorted({r["tag"] for r in runs if set_of(r["tag"]) == "variant" and reference_tag(r["tag"]) == ref})
    return [(set_label(t), tagged(runs, t)) for t in tags]
