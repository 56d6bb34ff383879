#!/usr/bin/env python3
"""Analyse compression-release cycles written by examples/cycle/in.cycle
(one cycle.dat per gamma_S and seed, e.g. from tools/sweep.sh) and, if
present, moduli written by examples/moduli/in.moduli.

  py=$(tools/find-python.sh)
  $py tools/analyze_cycle.py sweep [--cycle N] [--pth 1.0] [--figures doc/figures]
                                   [--md results_table.md] [--lammps result.lmp]

Arguments are cycle.dat files or folders searched recursively for cycle.dat
(and moduli*.dat: the gamma_S of a moduli file is read from its folder name
<gamma>_<seed>, as tools/sweep.sh names them).

Per run, on the measured cycle (the last one unless --cycle):
  rho_C  jamming density: where P first exceeds --pth on compression
         (linear interpolation between the two bracketing states; with
         in.cycle's refinement, rows of phase 2, between the two states of
         its bisection that bracket pth: rho_C (coarse) is the one of the
         coarse states)
  N_C    z of the first state with P > pth (z jumps there in converged runs)
  alpha  slope of log P against log(rho - rho_C) over the compression
         states with P > pth (least squares, with its standard error)
  A_P, A_z  hysteresis: area enclosed by the P-rho and z-rho loops
         (compression up, release down, closed by a straight line), shoelace
Per gamma_S: mean and the standard deviation over seeds (n = number of seeds).
Prints a table and writes it as markdown (--md).
"""
import argparse
import glob
import math
import os
import sys

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fiberdat  # noqa: E402

# the columns of cycle.dat that analyse_run uses
CYCLE = ("cycle", "phase", "rho", "z", "P", "E_stretch", "E_bend", "T_xx", "T_yy", "T_zz")
TEXTURE = ("T_xx", "T_yy", "T_zz")


def read_cycle(path, *more):
    """the settings of a cycle.dat (its '# gamma_S ...' line) and its columns CYCLE + more"""
    dat = fiberdat.read(path)
    return fiberdat.settings(dat, "gamma_S"), fiberdat.table(dat, CYCLE + more)


def texture(t):
    """the texture columns of cycle.dat records as an array of rows T_xx T_yy T_zz"""
    return np.column_stack([t[n] for n in TEXTURE])


def interp_cross(x, y, yth):
    """first x where y goes above yth (linear interpolation), index of it; nan and
    None when y starts above yth (the crossing is not bracketed: x[0] would only
    be an upper bound, as when a flagged release end is left out)"""
    for i in range(len(y)):
        if y[i] > yth:
            if i == 0:
                return float("nan"), None
            f = (yth - y[i - 1]) / (y[i] - y[i - 1])
            return x[i - 1] + f * (x[i] - x[i - 1]), i
    return float("nan"), None


def loglog_fit(dx, y):
    m = (dx > 0) & (y > 0)
    if m.sum() < 3:
        return float("nan"), float("nan"), float("nan")
    lx, ly = np.log(dx[m]), np.log(y[m])
    A = np.vstack([lx, np.ones_like(lx)]).T
    coef, res, _, _ = np.linalg.lstsq(A, ly, rcond=None)
    n = len(lx)
    r = ly - A @ coef
    s2 = (r @ r) / max(n - 2, 1)
    cov = s2 * np.linalg.inv(A.T @ A)
    return coef[0], math.sqrt(cov[0, 0]), math.exp(coef[1])


def loop_area(x, y):
    x, y = np.asarray(x), np.asarray(y)
    return 0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def refined(comp, i, fine, pth, rhoC, NC):
    """rho_C, N_C and the number of states of in.cycle's refinement (rows of
    phase 2), which bisects the step across pth from comp[i - 1] to comp[i]:
    the densest state at or below pth and the least dense one above it
    (beyond that) bracket rho_C, interpolated between them; N_C is z of the
    upper one. The coarse rhoC and NC without a refinement. Also the densities
    of the two ends of the bracket (nan without a crossing)."""
    if i is None:
        return rhoC, NC, len(fine), float("nan"), float("nan")
    coarse = rhoC, NC, len(fine), comp["rho"][i - 1], comp["rho"][i]
    if len(fine) == 0:
        return coarse
    states = np.concatenate([comp[i - 1:i + 1], fine])
    below = states[states["P"] <= pth]
    lo = below[np.argmax(below["rho"])]
    above = states[(states["P"] > pth) & (states["rho"] > lo["rho"])]
    if len(above) == 0:
        return coarse
    hi = above[np.argmin(above["rho"])]
    f = (pth - lo["P"]) / (hi["P"] - lo["P"])
    return lo["rho"] + f * (hi["rho"] - lo["rho"]), hi["z"], len(fine), lo["rho"], hi["rho"]


def analyse_run(path, cyc, pth, converged_only=False):
    """the quantities of the module docstring for one cycle.dat; converged_only:
    leave out the states flagged converged = 0"""
    meta, d = read_cycle(path, *(("converged",) if converged_only else ()))
    gamma = float(meta.get("gamma_S", "nan"))
    seed = int(meta.get("seed", "0"))
    c = int(d["cycle"].max()) if cyc is None else cyc
    # a later cycle starts where the release before it ended (no contact
    # left, P < Pmin): that state opens its compression, so that rho_C is
    # bracketed even when the first compression step already jams (a
    # flagged release end is left out as any flagged state, not replaced
    # by the release state before it)
    before = d[(d["cycle"] == c - 1) & (d["phase"] == -1)][-1:]
    if converged_only:
        d, before = d[d["converged"] == 1], before[before["converged"] == 1]
    dc = d[d["cycle"] == c]
    comp, rel = dc[dc["phase"] == 1], dc[dc["phase"] == -1]
    if len(before):
        comp = np.concatenate([before, comp])
    rho, z, P = comp["rho"], comp["z"], comp["P"]
    rhoC, i = interp_cross(rho, P, pth)
    # the contacts jump at jamming: N_C is z of the first jammed state
    NC = z[i] if i is not None else float("nan")
    rhoC_coarse, NC_coarse = rhoC, NC
    rhoC, NC, nfine, lo, hi = refined(comp, i, dc[dc["phase"] == 2], pth, rhoC, NC)
    # flagged states left out may leave two accepted states many volume steps
    # apart around the crossing: rho_C is not resolved there (N_C would be z
    # of a state far above jamming), and is n/a
    dvv = float(meta.get("dV/V", "nan"))
    if hi / lo > (1.0 + 1e-9) / (1.0 - dvv):
        rhoC = NC = rhoC_coarse = NC_coarse = float("nan")
    m = P > pth
    alpha, dalpha, pref = loglog_fit(rho[m] - rhoC, P[m])
    # 3-parameter fit P = A (rho - rho_C)^alpha over P > pth: scan rho_C below
    # the first fitted state, least squares in log-log for each
    rhoCf, alphaf, best = float("nan"), float("nan"), float("inf")
    if m.sum() >= 4:
        r0 = rho[m][0]
        for rc in np.linspace(r0 - 0.2, r0 - 1e-4, 800):
            dx = rho[m] - rc
            lx, ly = np.log(dx), np.log(P[m])
            cf = np.polyfit(lx, ly, 1)
            res = ((np.polyval(cf, lx) - ly) ** 2).sum()
            if res < best:
                best, rhoCf, alphaf = res, rc, cf[0]
    lx = np.concatenate([rho, rel["rho"]])
    AP = loop_area(lx, np.concatenate([P, rel["P"]]))
    # compression work, integral P drho (the loop over it needs jammed states: a
    # compression whose jammed states are all flagged has none)
    W = float(np.sum(0.5 * (P[1:] + P[:-1]) * np.diff(rho)))
    Az = loop_area(lx, np.concatenate([z, rel["z"]]))
    # monotonicity above jamming: largest relative drop of P between successive states
    Pj = P[m]
    drop = 0.0
    for k in range(1, len(Pj)):
        drop = max(drop, (Pj[k - 1] - Pj[k]) / Pj[k - 1])
    return dict(path=path, gamma=gamma, seed=seed, cycle=c, comp=comp, rel=rel, rhoC=rhoC, NC=NC,
                rhoC_coarse=rhoC_coarse, NC_coarse=NC_coarse, nfine=nfine, bracket=(lo, hi),
                rhoCf=rhoCf, alphaf=alphaf, fdiss=AP / W if W > 0 and m.sum() >= 2 else float("nan"),
                alpha=alpha, dalpha=dalpha, pref=pref, AP=AP, Az=Az, P0=P[0], z0=z[0],
                maxdrop=drop, Pmax=P.max(), Nf=int(meta.get("Nf", "0")),
                Es=comp["E_stretch"][-1], Eb=comp["E_bend"][-1], T=texture(comp))


def read_moduli(path):
    """the moduli of a finished moduli.dat (its last line, '# B ...') and its strain increments"""
    dat = fiberdat.read(path)
    kv = {k: float(v) for k, v in fiberdat.settings(dat, "B").items()}
    name = os.path.basename(os.path.dirname(os.path.abspath(path)))
    try:
        gamma = float(name.split("_")[0])
    except ValueError:
        gamma = float("nan")
    if not kv:
        return None
    return dict(path=path, gamma=gamma, seed=name.split("_")[-1], B=kv["B"], G=kv["G"], rho=kv["rho"],
                steps=fiberdat.table(dat, ("branch", "strain", "P", "s_xy")))


def ms(v):
    v = np.asarray([x for x in v if np.isfinite(x)])
    if len(v) == 0:
        return float("nan"), float("nan"), 0
    return v.mean(), (v.std(ddof=1) if len(v) > 1 else float("nan")), len(v)


def fmt(m, s, p=3):
    if not np.isfinite(m):
        return "n/a"
    if not np.isfinite(s):
        return "%.*g" % (p, m)
    return "%.*g ± %.2g" % (p, m, s)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("inputs", nargs="+")
    ap.add_argument("--cycle", type=int, default=None, help="cycle to measure (default: the last)")
    ap.add_argument("--pth", type=float, default=1.0,
                    help="pressure threshold for rho_C, K_B l0/L^4 (default 1: above the residual "
                         "pressure of unconverged minimizations below jamming)")
    ap.add_argument("--figures", default=None, help="folder for PNG figures")
    ap.add_argument("--md", default=None, help="write the table as markdown here")
    ap.add_argument("--lammps", default=None,
                    help="write the first run's rho_C, N_C and alpha as LAMMPS variables "
                         "(rhoC, NC, rhoCcoarse, NCcoarse, alpha, rhoCfit, alphafit) to this file, for in.cycle to "
                         "include; its own run is still going, so its log is not checked")
    a = ap.parse_args()

    files, mfiles = [], []
    for x in a.inputs:
        if os.path.isdir(x):
            files += sorted(glob.glob(os.path.join(x, "**", "cycle.dat"), recursive=True))
            mfiles += sorted(glob.glob(os.path.join(x, "**", "moduli*.dat"), recursive=True))
        else:
            files.append(x)
    if not files:
        sys.exit("no cycle.dat found")
    def finished(f):  # a run still going (log without its final line) is left out
        log = os.path.join(os.path.dirname(f), "log.lammps")
        if os.path.exists(log):
            with open(log) as fh:
                if "Total wall time" not in fh.read():
                    print("# skipped (run not finished): %s" % f)
                    return False
        return True
    if not a.lammps:
        files = [f for f in files if finished(f)]
    runs = [analyse_run(f, a.cycle, a.pth) for f in files]
    mods = [m for m in (read_moduli(f) for f in mfiles) if m is not None]
    gammas = sorted(set(r["gamma"] for r in runs))

    rows = []
    for g in gammas:
        rr = [r for r in runs if r["gamma"] == g]
        row = dict(gamma=g, n=len(rr), seeds=",".join(str(r["seed"]) for r in rr),
                   Nf=rr[0]["Nf"], cycle=",".join(sorted(set(str(r["cycle"]) for r in rr))))
        for k in ("rhoC", "NC", "rhoC_coarse", "NC_coarse", "alpha", "rhoCf", "alphaf", "fdiss", "AP", "Az", "P0", "z0", "maxdrop", "Es", "Eb"):
            row[k] = ms([r[k] for r in rr])
        row["dalpha_fit"] = max([r["dalpha"] for r in rr if np.isfinite(r["dalpha"])] or [float("nan")])
        row["Tdev"] = ms([np.abs(r["T"] - 1).max() for r in rr])
        mm = [m for m in mods if m["gamma"] == g]
        row["mod"] = mm
        rows.append(row)

    hdr = ("| gamma_S | runs (seeds) | cycle | rho_C | N_C | rho_C (coarse) | N_C (coarse) | alpha | P-rho loop area | loop area / compression work | z-rho loop area "
           "| P at start | z at start | E_s/E_b at Pmax | max \\|T-1\\| | rho_C (3-par fit) | alpha (3-par fit) |")
    lines = [hdr, "|" + "---|" * 17]
    for r in rows:
        es = r["Es"][0] / r["Eb"][0] if r["Eb"][0] > 0 else float("nan")
        lines.append("| %g | %d (%s) | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %.2g | %s | %s | %s |" % (
            r["gamma"], r["n"], r["seeds"], r["cycle"], fmt(*r["rhoC"][:2]), fmt(*r["NC"][:2]),
            fmt(*r["rhoC_coarse"][:2]), fmt(*r["NC_coarse"][:2]),
            fmt(*r["alpha"][:2]), fmt(*r["AP"][:2]), fmt(*r["fdiss"][:2]), fmt(*r["Az"][:2]), fmt(*r["P0"][:2]),
            fmt(*r["z0"][:2]), es, fmt(*r["Tdev"][:2], p=2), fmt(*r["rhoCf"][:2]), fmt(*r["alphaf"][:2])))
    lines.append("")
    lines.append("Nf = %d; mean ± standard deviation over seeds; rho_C where P first exceeds "
                 "%g K_B l0/L^4 on compression (refined where in.cycle refined it; coarse: from the "
                 "compression states alone); alpha from log P vs log(rho - rho_C) over P > %g "
                 "(largest fit standard error of one run: %s); loop areas in rho x (K_B l0/L^4) and "
                 "rho x contacts per fiber." % (rows[0]["Nf"], a.pth, a.pth,
                 ", ".join("%g: %.2g" % (r["gamma"], r["dalpha_fit"]) for r in rows)))
    if mods:
        lines += ["", "| gamma_S | state (seed) | rho | rho - rho_C | B | G | G/B |", "|---|---|---|---|---|---|---|"]
        for r in rows:
            for m in sorted(r["mod"], key=lambda m: m["rho"]):
                rc = r["rhoC"][0]
                lines.append("| %g | %s (%s) | %.4f | %.4f | %.4g | %.4g | %.3g |" % (
                    r["gamma"], os.path.basename(m["path"]), m["seed"], m["rho"], m["rho"] - rc,
                    m["B"], m["G"], m["G"] / m["B"] if m["B"] else float("nan")))
        lines.append("")
        for r in rows:
            mm = r["mod"]
            if len(mm) >= 3:
                dx = np.array([m["rho"] for m in mm]) - r["rhoC"][0]
                bB = loglog_fit(dx, np.array([m["B"] for m in mm]))
                bG = loglog_fit(dx, np.array([m["G"] for m in mm]))
                lines.append("gamma_S %g: B ~ (rho - rho_C)^beta, beta = %s; G ~ (rho - rho_C)^g, g = %s "
                             "(log-log fit over the states with positive values, ± fit standard error)"
                             % (r["gamma"], fmt(bB[0], bB[1]), fmt(bG[0], bG[1])))
        lines.append("")
        lines.append("B = -(P(+1%) - P(-1%))/0.02, G = (s_xy(+1%) - s_xy(-1%))/0.02, in K_B l0/L^4.")
    text = "\n".join(lines)
    print(text)
    for r in runs:
        print("# %s: gamma %g seed %d cycle %d rho_C %.4f N_C %.2f (coarse %.4f %.2f, %d refinement states) alpha %.2f ± %.2f A_P %.3g A_z %.3g "
              "largest P drop above jamming %.1f%%; 3-par fit rho_C %.4f alpha %.2f" % (r["path"], r["gamma"],
              r["seed"], r["cycle"], r["rhoC"], r["NC"], r["rhoC_coarse"], r["NC_coarse"], r["nfine"], r["alpha"], r["dalpha"], r["AP"], r["Az"],
              100 * r["maxdrop"], r["rhoCf"], r["alphaf"]))
    if a.md:
        with open(a.md, "w") as f:
            f.write(text + "\n")
    if a.lammps:
        r = runs[0]
        with open(a.lammps, "w") as f:
            for name, v in (("rhoC", r["rhoC"]), ("NC", r["NC"]), ("rhoCcoarse", r["rhoC_coarse"]),
                            ("NCcoarse", r["NC_coarse"]), ("alpha", r["alpha"]),
                            ("rhoCfit", r["rhoCf"]), ("alphafit", r["alphaf"])):
                f.write("variable %s string %.4g\n" % (name, v))

    if a.figures:
        os.makedirs(a.figures, exist_ok=True)
        cmap = plt.get_cmap("viridis")
        col = {g: cmap(i / max(len(gammas) - 1, 1)) for i, g in enumerate(gammas)}
        fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
        done = set()
        for r in runs:
            lab = None if r["gamma"] in done else "γS = %g" % r["gamma"]
            done.add(r["gamma"])
            for k, name in enumerate(("z", "P")):
                ax[k].plot(r["comp"]["rho"], r["comp"][name], "-o", ms=2.5, color=col[r["gamma"]], label=lab)
                ax[k].plot(r["rel"]["rho"], r["rel"][name], "--", color=col[r["gamma"]])
        ax[0].set_ylabel("z (contacts per fiber)")
        ax[1].set_ylabel("P  (K_B l0 / L^4)")
        ax[1].set_yscale("symlog", linthresh=1.0)
        for x in ax:
            x.set_xlabel("ρ")
        ax[0].legend(fontsize=8)
        ax[0].set_title("cycle %s: compression (solid), release (dashed)" % rows[0]["cycle"], fontsize=9)
        fig.tight_layout()
        fig.savefig(os.path.join(a.figures, "cycle_z_P.png"), dpi=110)
        plt.close(fig)

        fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
        done = set()
        for r in runs:
            lab = None if r["gamma"] in done else "γS = %g" % r["gamma"]
            done.add(r["gamma"])
            dx = r["comp"]["rho"] - r["rhoC"]
            P = r["comp"]["P"]
            ax[0].plot(dx, P, "-o", ms=2.5, color=col[r["gamma"]], label=lab)
            m = dx > 0
            ax[1].loglog(dx[m], P[m], "o", ms=3, color=col[r["gamma"]], label=lab)
        xs = np.logspace(-2.3, -0.7, 20)
        ax[1].loglog(xs, 140 * (xs / xs[-1]) ** 3, "k:", label="slope 3 (paper)")
        for x in ax:
            x.set_xlabel("ρ - ρ_C")
            x.set_ylabel("P  (K_B l0 / L^4)")
        ax[0].axhline(a.pth, color="gray", lw=0.5)
        ax[0].legend(fontsize=8)
        ax[1].legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(a.figures, "P_vs_rho_minus_rhoC.png"), dpi=110)
        plt.close(fig)

        if mods:
            fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
            done = set()
            for r in rows:
                for m in r["mod"]:
                    lab = None if r["gamma"] in done else "γS = %g" % r["gamma"]
                    done.add(r["gamma"])
                    dx = m["rho"] - r["rhoC"][0]
                    ax[0].plot(dx, m["B"], "o", color=col[r["gamma"]], label=lab)
                    ax[1].plot(dx, m["G"], "s", color=col[r["gamma"]], label=lab)
            for x, n in zip(ax, ("B", "G")):
                x.set_xlabel("ρ - ρ_C")
                x.set_ylabel("%s  (K_B l0 / L^4)" % n)
                x.set_xscale("symlog", linthresh=1e-2)
                x.set_yscale("symlog", linthresh=1.0)
                x.legend(fontsize=8)
            fig.tight_layout()
            fig.savefig(os.path.join(a.figures, "moduli.png"), dpi=110)
            plt.close(fig)

            # stress-strain curves of the moduli runs
            fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
            for m in mods:
                s = m["steps"]
                c = col.get(m["gamma"], "k")
                for br in (1, 2):
                    t = s[(s["branch"] == br) | (s["branch"] == 0)]
                    ax[0].plot(t["strain"], t["P"], "-o", ms=2, color=c)
                for br in (3, 4):
                    t = s[(s["branch"] == br) | (s["branch"] == 0)]
                    ax[1].plot(t["strain"], t["s_xy"], "-o", ms=2, color=c)
            ax[0].set_xlabel("ε_v"); ax[0].set_ylabel("P")
            ax[1].set_xlabel("γ_xy"); ax[1].set_ylabel("σ_xy = -p_xy")
            fig.tight_layout()
            fig.savefig(os.path.join(a.figures, "moduli_strain.png"), dpi=110)
            plt.close(fig)


if __name__ == "__main__":
    main()
