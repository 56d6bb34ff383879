"""Reading doc/data for tools/make_results.py: the data files of each run, the
per-run quantities from them, and the sets the runs belong to."""
import os
import re

import numpy as np

import fiberdat
from analyze_cycle import analyse_run, loglog_fit, read_cycle, texture



PTH = 1e-3                          # rho_C: P first above this (in.cycle's pth), K_B l0/L^4
GAMMAS = (0.0, 0.1, 0.2, 0.5, 0.8)  # tools/paper_study.sh's gamma_S
SEEDS = (1, 2, 3)                   # and its seeds
FAST = "nf40"
G_EXP = 2.5                         # the paper's exponent of G, fixed for the prefactor A_G
HALVES = ("lower", "upper")          # alpha of each half of a run's jammed compression states, by P
NAME = re.compile(r"^(cycle|moduli|strain)\.g([0-9.]+?)\.s(\d+)(?:\.(.+))?\.dat$")
# the columns used of the moduli and the strain files (k, then in.moduli's per-increment line)
MODULI = ("rho", "B", "G", "states", "unconverged")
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
    all states and of the unconverged ones (every cycle), and rho_C, N_C with the
    unconverged states kept (rhoC_all, NC_all)"""
    meta, raw = read_cycle(path, "converged")
    a = analyse_run(path, None, PTH, converged_only=True)
    kept = analyse_run(path, None, PTH)
    first = analyse_run(path, 1, PTH, converged_only=True)
    T = texture(np.concatenate([a["comp"], a["rel"]]))
    halves = {"alpha_" + h: loglog_fit(*half)[0] for h, half in zip(HALVES, jammed_halves(a["comp"], a["rhoC"]))}
    return dict(halves, a=a, meta=meta, states=len(raw), unconv=int((raw["converged"] == 0).sum()),
                unconv_cycle=int(((raw["cycle"] == a["cycle"]) & (raw["converged"] == 0)).sum()),
                rhoC=a["rhoC"], NC=a["NC"], rhoC_all=kept["rhoC"], NC_all=kept["NC"],
                alpha=a["alpha"], dalpha=a["dalpha"], npts=int((a["comp"]["P"] > PTH).sum()),
                fdiss=a["fdiss"], EsEb=a["Es"] / a["Eb"], Tdev=float(np.abs(T - 1).max()),
                Tspan=float((T.max(0) - T.min(0)).max()), Tend=texture(a["comp"])[-1],
                Pend=a["comp"]["P"][-1], cycle=a["cycle"], Nf=a["Nf"], rhoCf=a["rhoCf"],
                alphaf=a["alphaf"], rhoC1=first["rhoC"])


def jammed_halves(comp, rhoC):
    """(rho - rho_C, P) of the lower and the upper half (by P) of the compression
    states with P > PTH; the middle state of an odd count is in both"""
    m = comp["P"] > PTH
    dx, P = comp["rho"][m] - rhoC, comp["P"][m]
    o = np.argsort(P)
    n = len(o)
    lo, hi = o[:(n + 1) // 2], o[n // 2:]
    return (dx[lo], P[lo]), (dx[hi], P[hi])


def moduli_quantities(path, rhoC):
    """fits of the moduli lines (rho B G P z states unconverged) whose strain
    paths all converged"""
    d = read_columns(path, MODULI)
    if d is None:
        return dict(mod=None, mod_n=0, mod_bad=0, mod_states=0, mod_unconv=0, beta=np.nan, dbeta=np.nan,
                    g=np.nan, dg=np.nan, AG=np.nan, GB=np.array([]), GBdx=np.array([]), GBmax=np.nan)
    ok = d[d["unconverged"] == 0]
    dx = ok["rho"] - rhoC
    beta, dbeta, _ = loglog_fit(dx, ok["B"])
    g, dg, _ = loglog_fit(dx, ok["G"])
    GB = np.abs(ok["G"]) / ok["B"]
    return dict(mod=ok, GBdx=dx, mod_n=len(d), mod_bad=len(d) - len(ok), mod_states=int(d["states"].sum()),
                mod_unconv=int(d["unconverged"].sum()), beta=beta, dbeta=dbeta, g=g, dg=dg,
                AG=positive_prefactor(dx, ok["G"], G_EXP), GB=GB, GBmax=GB.max() if len(GB) else np.nan)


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
        moduli, strain = files.get("moduli"), files.get("strain")
        r.update((moduli and guarded(skipped, moduli_quantities, moduli, r["rhoC"])) or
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


def tagged(runs, tag):
    return [r for r in runs if r["tag"] == tag]


def variants_of(runs, ref):
    """[(label, runs)] of the variants compared with the set of tag ref"""
    tags = sorted({r["tag"] for r in runs if set_of(r["tag"]) == "variant" and reference_tag(r["tag"]) == ref})
    return [(set_label(t), tagged(runs, t)) for t in tags]
