#!/usr/bin/env python3
"""Speed against accuracy from bench/tradeoff/run.sh: errors of every run
against its knob's reference run, the Pareto front, a recommended setting.

  py=$(tools/find-python.sh)
  $py bench/tradeoff/report.py bench/tradeoff FIGDIR [--pth 5]  > section.md
  $py bench/tradeoff/report.py bench/tradeoff FIGDIR --tsv results.gamma0.tsv --tag _gamma0 \
      --heading "### ..."  > subsection.md      (run.sh with GAMMA=0)

Measures per run, on the compression-release cycle (tools/analyze_cycle.py):
  rho_C  volume fraction where P first exceeds pth on compression
  N_C    z at rho_C
  P(rho) RMS difference of the compression branches over their common rho
         range (linear interpolation), relative to the reference's largest P there
  A_P    area of the P-rho loop
Errors are relative to the reference run of the same knob (its finest
setting); the minimizer choice is compared with the reference of the stopping
rule. The skin rows change only the summation order, the seed rows the
assembly: they give the noise floor and the sample-to-sample scatter.
"""
import argparse
import csv
import os
import sys

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from analyze_cycle import analyse_run  # noqa: E402

# which knob's reference a knob is measured against
REF_OF = {"min": "fbal"}
KNOB_TEXT = {"base": "baseline", "N": "segments N", "dvv": "dV/V", "tol": "ftol/maxiter",
             "min": "minimizer", "kn": "k_n factor", "kt": "k_t factor", "skin": "skin (D)",
             "seed": "seed", "fbal": "fbal"}
RECOMMEND_ERR = 0.02  # largest |error in rho_C| accepted for the recommended setting


def curve_error(a, b):
    """RMS of P_a - P_b on the compression branches' common rho range, / max P_b there"""
    ra, pa = a["comp"]["rho"], a["comp"]["P"]
    rb, pb = b["comp"]["rho"], b["comp"]["P"]
    lo, hi = max(ra[0], rb[0]), min(ra[-1], rb[-1])
    if hi <= lo:
        return float("nan")
    g = np.linspace(lo, hi, 200)
    d = np.interp(g, ra, pa) - np.interp(g, rb, pb)
    return float(np.sqrt(np.mean(d * d)) / np.interp(g, rb, pb).max())


def rel(x, y):
    return (x - y) / y if np.isfinite(x) and np.isfinite(y) and y != 0 else float("nan")


def pct(x):
    return "n/a" if not np.isfinite(x) else "%+.2f%%" % (100 * x)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dir")
    ap.add_argument("figdir")
    ap.add_argument("--pth", type=float, default=5.0, help="pressure threshold for rho_C (K_B l0/L^4)")
    ap.add_argument("--tsv", default="results.tsv", help="run.sh's table in dir")
    ap.add_argument("--tag", default="", help="appended to the figures' names")
    ap.add_argument("--heading", default="## 1. Speed against accuracy (`bench/tradeoff/run.sh`)")
    a = ap.parse_args()
    rows = list(csv.DictReader(open(os.path.join(a.dir, a.tsv)), delimiter="\t"))
    for r in rows:
        # states flagged unconverged (converged = 0) are left out, as in doc/results.md
        r.update(analyse_run(os.path.join(a.dir, r["dat"]), None, a.pth, converged_only=True))
        # already above pth at the first state: rho_C lies below the range
        r["below"] = r["comp"]["P"][0] > a.pth
        if r["below"]:
            r["rhoC"] = r["NC"] = float("nan")
        r["cpu"] = float(r["cpu_s"])
        r["wall"] = float(r["wall_s"])
    base = next(r for r in rows if r["knob"] == "base")
    refs = {r["knob"]: r for r in rows if r["ref"] == "1"}

    def errors(r, ref):
        return dict(e_rho=rel(r["rhoC"], ref["rhoC"]), e_nc=rel(r["NC"], ref["NC"]),
                    e_p=curve_error(r, ref), e_a=rel(r["AP"], ref["AP"]))

    # every non-reference run against its knob's reference; the baseline
    # against each reference (one line per knob)
    lines = []
    for r in rows:
        k = r["knob"]
        if k == "base":
            continue
        ref = refs.get(REF_OF.get(k, k))
        lines.append((r, ref, errors(r, ref) if ref is not None and ref is not r else None))
    base_err = {k: errors(base, ref) for k, ref in refs.items() if k != "skin"}

    P = print
    P(a.heading + "\n")
    frictionless = float(base.get("gamma", 0.5)) == 0.0
    relaxation = ("without friction fiber/newton in every round, at most 500 iterations, up to 6 "
                  "rounds, to the force-balance criterion fmax <= fbal <F_n> with fbal 1e-6 "
                  "(below jamming: no force-bearing contact and |P| < 1e-6)" if frictionless else
                  "with friction rounds of fiber/newton and cg in turn, cg first below jamming, at "
                  "most 1000 Newton or 5000 cg iterations a round, up to 6 rounds, to the "
                  "force-balance criterion fmax <= fbal <F_n> with fbal 1e-6 (below jamming: no "
                  "force-bearing contact and |P| < 1e-6); minimizer cg_fire: rounds of cg and fire "
                  "in turn, the rule before")
    intro = ("One compression-release cycle of %d fibers (N = %s, aspect 20, "
             "`potentials/paper_reduced`), gamma_S = %s, from the random assembly at volume "
             "fraction %.3f up to P > %g and back, run by `examples/cycle/in.cycle`. One knob at a "
             "time is changed from the baseline (in.cycle's relaxation: RELAXATION, "
             "doc/relaxation.md; N 4, dV/V 0.03, the set's k_n and "
             "default k_t, skin 0.5 D, seed 1). States that in.cycle flags unconverged are counted "
             "(column unconverged) and left out of every measure. "
             "rho_C is where P first exceeds %g K_B l0/L^4; alpha is the exponent of P = A (rho - "
             "rho_C)^alpha fitted above it (n/a: fewer than 4 states there). Errors are relative to the knob's reference "
             "run (its finest setting, marked *); the minimizer knob is compared with the reference of "
             "fbal; rho_C n/a: states next to the threshold are flagged, and the accepted "
             "states around it lie more than a volume step apart (tools/analyze_cycle.py); rho_C < x: P exceeds the threshold already at the first state. CPU = "
             "user+sys of the lmp process (whole run, including the relaxation of the random "
             "placement); force evaluations = those of the cycle. Load average at the start of each "
             "run in `bench/tradeoff/TSV`.\n"
             % (base["Nf"], base["N"], base.get("gamma"), base["comp"]["rho"][0],
                max(r["Pmax"] for r in rows), a.pth))
    P(intro.replace("RELAXATION", relaxation).replace("TSV", a.tsv))
    P("| knob | value | CPU (s) | wall (s) | force evaluations | states | unconverged | rho_C | N_C "
      "| alpha | error rho_C | error N_C | error P(rho) | error A_P | CPU / baseline |")
    P("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")

    def row(r, e, name, value):
        rho = ("< %.4f" % r["comp"]["rho"][0]) if r["below"] else (
            "%.4f" % r["rhoC"] if np.isfinite(r["rhoC"]) else "n/a")
        P("| %s | %s | %.1f | %.1f | %s | %d | %s | %s | %s | %s | %s | %s | %s | %s | %.2f |" % (
            name, value, r["cpu"], r["wall"], r["cycle_evals"], int(r["states"]), r["unconverged"], rho,
            ("%.2f" % r["NC"]) if np.isfinite(r["NC"]) else "n/a",
            ("%.2f" % r["alpha"]) if np.isfinite(r["alpha"]) and (r["comp"]["P"] > a.pth).sum() >= 4
            else "n/a",
            pct(e["e_rho"]) if e else "reference", pct(e["e_nc"]) if e else "",
            ("%.3f" % e["e_p"]) if e else "", pct(e["e_a"]) if e else "", r["cpu"] / base["cpu"]))

    row(base, None, "baseline", "-")
    for k, e in base_err.items():
        P("| (baseline vs %s ref) | | | | | | | | | | %s | %s | %.3f | %s | |" % (
            KNOB_TEXT[k], pct(e["e_rho"]), pct(e["e_nc"]), e["e_p"], pct(e["e_a"])))
    for r, ref, e in lines:
        if r["knob"] == "seed":
            continue
        row(r, e, KNOB_TEXT[r["knob"]], r["value"] + ("*" if r["ref"] == "1" else ""))

    seeds = [base] + [r for r in rows if r["knob"] == "seed"]
    rhos = np.array([r["rhoC"] for r in seeds])
    ncs = np.array([r["NC"] for r in seeds])
    skin = [(r, e) for r, ref, e in lines if r["knob"] == "skin" and e]
    alphas = np.array([r["alpha"] for r in seeds])
    floor_text = ("the skin runs (same physics, other summation order) differ from the skin "
                  "reference by %s in rho_C; " % ", ".join(pct(e["e_rho"]) for r, e in skin)
                  if skin else "")
    def spread(v):
        """mean, standard deviation and count of the seeds that give a value"""
        v = v[np.isfinite(v)]
        return (v.mean(), v.std(ddof=1), len(v)) if len(v) >= 2 else (np.nan, np.nan, len(v))

    (rm, rs, rn), (nm, ns, nn), (am, as_, an) = spread(rhos), spread(ncs), spread(alphas)
    P("\nNoise floor and scatter: %sseeds %s give rho_C = %.4f ± %.4f (%.1f%%, n %d), N_C = "
      "%.2f ± %.2f (n %d) and alpha = %.2f ± %.2f (n %d) (standard deviation over the seeds "
      "that give one). Errors below these are not resolved by a single run of this small "
      "system.\n" % (floor_text, ", ".join(str(r["seed"]) for r in seeds), rm, rs, 100 * rs / rm,
                     rn, nm, ns, nn, am, as_, an))

    # N = 1, 2: a bond must be shorter than half the box (minimum image), and
    # pair fiber/hertz asks for a box side > 2 segmax = 2.4 l0
    L = 19.0
    vfib = np.pi / 4 * L + np.pi / 6
    rho_end = max(r["comp"]["rho"].max() for r in rows)
    need = ", ".join("N = %d needs %.0f fibers" % (n, (2.4 * L / n) ** 3 * rho_end / vfib) for n in (1, 2))
    P("N = 1 and 2 are not in the table: the box side must exceed 2 segmax = 2.4 l0 (%.1f D and "
      "%.1f D) up to the densest state (rho = %.3f), where %d fibers fill a cube of %.1f D: %s at "
      "that density. `bench/bending` covers N = 2; `FiberExtremes.SegmentsOneAndSixtyFour` runs "
      "N = 1.\n" % (2.4 * L, 1.2 * L, rho_end, base["Nf"], (base["Nf"] * vfib / rho_end) ** (1 / 3),
                     need))

    # N: what the relaxation of the random placement leaves (first state)
    P("First state of the compression (after relaxing the random placement) against N: " + "; ".join(
        "N = %s: P = %.3g, E_bend = %.3g K_B, E_stretch = %.3g K_B, z = %.2f" % (
            r["N"], r["comp"]["P"][0], r["comp"]["E_bend"][0], r["comp"]["E_stretch"][0], r["comp"]["z"][0])
        for r in [base] + [r for r in rows if r["knob"] == "N"]) + ".\n")

    # Pareto front over (CPU, |error in rho_C|) for the numerical knobs (same
    # model); the baseline's error is its larger one against their references
    numeric = ("dvv", "tol", "min", "fbal")
    scatter = rs / rm
    # (a reference without rho_C, all its states near the threshold flagged, gives none)
    base_e = [abs(base_err[k]["e_rho"]) for k in numeric
              if k in base_err and np.isfinite(base_err[k]["e_rho"])]
    pts = [(base["cpu"], max(base_e), "baseline")] if base_e else []
    pts += [(r["cpu"], abs(e["e_rho"]), "%s %s" % (r["knob"], r["value"]))
            for r, ref, e in lines if e and r["knob"] in numeric and np.isfinite(e["e_rho"])]
    front = sorted([p for p in pts if not any(q[0] <= p[0] and q[1] <= p[1] and q != p for q in pts)])
    P("Pareto front of the numerical knobs (dV/V, stopping rule or fbal, minimizer; CPU time against "
      "|error in rho_C|, non-dominated runs): " +
      ", ".join("%s (%.1f s, %.2f%%)" % (n, c, 100 * e) for c, e, n in front) + ".\n")
    ok = [p for p in pts if p[1] <= scatter]
    if ok:
        c, e, n = min(ok)
        P("Cheapest numerical setting whose error in rho_C is below the seed scatter (%.1f%%): "
          "**%s** (%.1f s CPU, %.2f%%). N, k_n and k_t are choices of the model (its "
          "discretization and contact stiffnesses) rather than of how accurately it is solved: "
          "their rows give the sensitivity of the result to them.\n" % (
              100 * scatter, n, c, 100 * e))

    os.makedirs(a.figdir, exist_ok=True)
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for c, e, n in pts:
        ax.plot(c, max(e, 1e-5), "o", color="C0")
        ax.annotate(n, (c, max(e, 1e-5)), fontsize=7, xytext=(3, 3), textcoords="offset points")
    ax.plot([p[0] for p in front], [max(p[1], 1e-5) for p in front], "-", color="C3", label="Pareto front")
    ylo = 0.3 * min(max(p[1], 1e-5) for p in pts)
    floor = max(abs(e["e_rho"]) for r, e in skin) if skin else 0.0
    if floor > ylo:
        ax.axhline(floor, ls=":", color="gray", label="noise floor (skin)")
    ax.set_ylim(bottom=ylo)
    ax.set_xscale("log"); ax.set_yscale("log")
    ax.axhline(scatter, ls="--", color="C2", label="seed scatter")
    ax.set_xlabel("CPU time of one cycle (s)"); ax.set_ylabel("|relative error in rho_C|")
    ax.legend(fontsize=8); fig.tight_layout()
    fig.savefig(os.path.join(a.figdir, "tradeoff_pareto%s.png" % a.tag), dpi=120)

    knobs = [k for k in ("N", "dvv", "tol", "fbal", "kn", "kt", "seed") if any(r["knob"] == k for r in rows)]
    fig, axs = plt.subplots(2, 3, figsize=(11, 6.5), sharex=True, sharey=True)
    for ax, k in zip(axs.flat, knobs):
        for r in [base] + [r for r in rows if r["knob"] == k or (k == REF_OF["min"] and r["knob"] == "min")]:
            lab = "baseline" if r is base else "%s %s" % (r["knob"], r["value"])
            line, = ax.plot(r["comp"]["rho"], r["comp"]["P"], "-", lw=1, label=lab)
            ax.plot(r["rel"]["rho"], r["rel"]["P"], "--", lw=1, color=line.get_color())
        ax.set_yscale("log"); ax.set_title(KNOB_TEXT[k]); ax.legend(fontsize=7)
    for ax in axs[-1]:
        ax.set_xlabel("rho")
    for ax in axs[:, 0]:
        ax.set_ylabel("P (K_B l0/L^4)")
    fig.tight_layout()
    fig.savefig(os.path.join(a.figdir, "tradeoff_curves%s.png" % a.tag), dpi=110)
    P("![Pareto front](figures/tradeoff_pareto%s.png)\n" % a.tag)
    P("![P-rho cycles per knob (solid: compression, dashed: release)](figures/tradeoff_curves%s.png)\n"
      % a.tag)


if __name__ == "__main__":
    main()
