"""The figures of tools/make_results.py: the paper's figures drawn from one set's runs."""
import os
from collections import namedtuple

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

from .data import G_EXP, NORMAL, PTH, set_gammas



# levels: horizontal guides [(y, label)], for the panels of local slopes and residuals
Panel = namedtuple("Panel", "xlabel ylabel series xscale yscale slope levels",
                   defaults=("linear", "linear", None, ()))


def gamma_colours(runs):
    gs = set_gammas(runs)
    return {g: plt.get_cmap("tab10")(i % 10) for i, g in enumerate(gs)}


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
        for (y, label), ls in zip(p.levels, (":", "--", "-.")):
            ax.axhline(y, color="k", ls=ls, lw=0.8, label=label)
        ax.set_xlabel(p.xlabel)
        ax.set_ylabel(p.ylabel)
        if labelled:
            ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def cycle_series(name, jammed=False):
    """column name against rho over the measured cycle: compression solid, release
    dashed; jammed: only the states with P > PTH"""
    def series(r):
        out = []
        for part, style in ((r["a"]["comp"], "-o"), (r["a"]["rel"], "--")):
            m = part["P"] > (PTH if jammed else -np.inf)
            out.append((part["rho"][m], part[name][m], style))
        return out
    return series


def pressure_series(r):
    c = r["a"]["comp"]
    return [(c["rho"] - r["rhoC"], c["P"], "-o")]


def modulus_series(name):
    def series(r):
        m = r["mod"]
        if m is None:
            return []
        m = m[np.argsort(m["rho"])]
        return [(m["rho"] - r["rhoC"], m[name], "-o")]
    return series


def slope_series(key):
    """a run's local slope d ln y / d ln(rho - rho_C) (data.py: r[key] = (x, slope))"""
    def series(r):
        x, s = r[key]
        return [(x, s, "-o")] if len(x) else []
    return series


def residual_series(key):
    """ln P - ln(fit) on a run's jammed compression states (r[key]: exponents.py)"""
    def series(r):
        return [(r["P_dx"], r[key], "-o")]
    return series


def slope_panel(name, paper, more=()):
    """the local slope of name against rho - rho_C, with the paper's exponent as a guide"""
    return Panel("ρ - ρ_C", "local slope d ln %s / d ln(ρ - ρ_C)" % name, slope_series(name + "_slope"), "log",
                 levels=((paper, "%g (paper)" % paper),) + tuple(more))


def shear_series(i):
    """p_ii/P against the shear strain, one curve per compression state (branches 4, 0, 3)"""
    def series(r):
        s = r["strain"]
        if s is None:
            return []
        out = []
        for k in np.unique(s["k"]):
            t = s[(s["k"] == k) & np.isin(s["branch"], (0, 3, 4)) & (s["converged"] == 1)]
            t = t[np.argsort(t["strain"])]
            P0 = s["P"][(s["k"] == k) & (s["branch"] == 0)]
            if len(t) and len(P0) and P0[0] > 0:
                out.append((100 * t["strain"], -t[NORMAL[i]] / P0[0], "-o"))
        return out
    return series


def figure_name(prefix, name):
    """the file of a set's figure (prefix: paper or fast)"""
    return "results_%s_%s.png" % (prefix, name)


def set_figures(runs, prefix, figdir, colour):
    """draw the set's figures; [(file name, caption)]"""
    P = "P (K_B l0/L^4)"
    dx = "ρ - ρ_C"
    slope = ("; right: the local slope d ln y / d ln(rho - rho_C) by centred differences over successive "
             "states (converged, positive values)")
    figs = [("cycle", "z and P against rho over the measured cycle (paper Fig. 2): compression solid, release dashed",
             [Panel("ρ", "z (contacts per fiber)", cycle_series("z")), Panel("ρ", P, cycle_series("P"))]),
            ("P", "P against rho - rho_C on the measured compression (paper Fig. 3), linear and log-log" + slope +
             " of the jammed states (P > %g)" % PTH,
             [Panel(dx, P, pressure_series), Panel(dx, P, pressure_series, "log", "log", 3),
              slope_panel("P", 3, [(1.5, "1.5 (Hertz contacts, soft spheres)")])]),
            ("fits", "residual ln P - ln(fit) of each run's jammed compression states: left, the power law "
             "P = A (rho - rho_C)^alpha (rho_C from the threshold); right, van Wyk's P = A (rho^3 - rho_0^3) "
             "(rho_0 fitted); both fits least squares in ln P with two free parameters",
             [Panel(dx, "ln P - ln(A (ρ - ρ_C)^α)", residual_series("P_res_power"), "log", levels=((0, None),)),
              Panel(dx, "ln P - ln(A (ρ³ - ρ_0³))", residual_series("P_res_vw"), "log", levels=((0, None),))])]
    if any(r["mod"] is not None for r in runs):
        figs += [("B", "bulk modulus B against rho - rho_C (paper Fig. 4), log-log and linear" + slope,
                  [Panel(dx, "B (K_B l0/L^4)", modulus_series("B"), "log", "log", 2),
                   Panel(dx, "B (K_B l0/L^4)", modulus_series("B")), slope_panel("B", 2)]),
                 ("G", "shear modulus G against rho - rho_C (paper Fig. 5), log-log and linear" + slope,
                  [Panel(dx, "G (K_B l0/L^4)", modulus_series("G"), "log", "log", G_EXP),
                   Panel(dx, "G (K_B l0/L^4)", modulus_series("G")), slope_panel("G", G_EXP)])]
    figs.append(("energy", "stretching and bending energy against rho over the measured cycle, jammed states "
                 "(P > %g): compression solid, release dashed" % PTH,
                 [Panel("ρ", "E_stretch (K_B)", cycle_series("E_stretch", jammed=True), yscale="log"),
                  Panel("ρ", "E_bend (K_B)", cycle_series("E_bend", jammed=True), yscale="log")]))
    if any(r["strain"] is not None for r in runs):
        figs.append(("normal_stress", "normal pressures p_ii = -s_ii over the state's P against the shear strain "
                     "gamma_xy, one curve per moduli state",
                     [Panel("γ_xy (%)", "p_%s / P" % a, shear_series(i)) for i, a in enumerate(("xx", "yy", "zz"))]))
    out = []
    for name, caption, panels in figs:
        f = figure_name(prefix, name)
        curves_figure(os.path.join(figdir, f), runs, panels, colour)
        out.append((f, caption))
    return out
