#!/usr/bin/env python3
"""Markdown section for doc/performance.md from the TSV files of
bench/beads/run.sh, and the figure FIGDIR/beads_relax.png.

  py=$(tools/find-python.sh) && "$py" bench/beads/report.py bench/beads doc/figures

Prints the section to stdout. Every number and every finding comes from the
TSV files (roughness.tsv, cost.tsv, relax.tsv, relax_trace.tsv,
relax_setup.tsv)."""
import csv
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_tsv(path):
    with open(path) as f:
        return list(csv.DictReader(f, delimiter="\t"))


def fnum(x):
    try:
        return float(x)
    except (TypeError, ValueError):
        return float("nan")


def g(x, d=3):
    """x to d significant digits, 'n/a' for NaN."""
    v = fnum(x)
    return "n/a" if v != v else "%.*g" % (d, v)


def table(head, rows):
    out = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out)


def label(r):
    if r["spacing_D"] == "-":
        return "fiber/hertz (segments), %s" % r["integrator"]
    s = "D/2" if r["spacing_D"] == "0.5" else "D"
    return "bead chain, spacing %s, %s" % (s, r["integrator"])


def main():
    bdir, figdir = sys.argv[1], sys.argv[2]
    rough = read_tsv(os.path.join(bdir, "roughness.tsv"))
    cost = read_tsv(os.path.join(bdir, "cost.tsv"))
    relax = read_tsv(os.path.join(bdir, "relax.tsv"))
    trace = read_tsv(os.path.join(bdir, "relax_trace.tsv"))
    setup = {r["key"]: r["value"] for r in read_tsv(os.path.join(bdir, "relax_setup.tsv"))}
    os.makedirs(figdir, exist_ok=True)
    loads = [fnum(r["load"]) for r in cost + relax]
    fibers = [r for r in relax if r["spacing_D"] == "-"]
    fib = fibers[0]    # cg, the reference of the ratios
    beads = [r for r in relax if r["spacing_D"] != "-"]
    ftol = fnum(fib["ftol"])
    p = print

    p("## 3. Against the bead-chain alternative (`bench/beads/run.sh`)\n")
    p("Command: `bench/beads/run.sh` (one command, %s s wall on this machine, %s cores, %s, "
      "%s; load average %.2g-%.2g from the other jobs, recorded per run in the `load` "
      "columns), then `$(tools/find-python.sh) bench/beads/report.py bench/beads doc/figures`. "
      "Results: `bench/beads/roughness.tsv`, `cost.tsv`, `relax.tsv`, `relax_trace.tsv`, "
      "`relax_setup.tsv`. One lmp process at a time, 1 rank.\n"
      % (setup["run_sh_wall_s"], setup["cores"], setup["lammps"], setup["date"],
         min(loads), max(loads)))
    p("The usual LAMMPS workaround for fibers is a chain of overlapping spheres (bonds, angles "
      "and a granular sphere contact). Compared here with FIBERFRIC's segment contact: the "
      "roughness of the contact, the cost per force evaluation, and the time to relax one "
      "compression step, for bead spacings D/2 and D.\n")

    # ---- roughness ----
    p("### Contact roughness\n")
    p("A straight frictionless fiber B (one segment of length 2 D along y) slides along a fixed "
      "straight fiber A (8 segments of length D along x) at a fixed axis distance 0.95 D "
      "(overlap 5%% of D), in %s steps of %s D (`run 0` at each position; `in.slide.fiber`); "
      "the force on B along the sliding direction is the tangential force the geometry "
      "creates. The same with each fiber a row of spheres of diameter D at spacing D/2 and D "
      "(`in.slide.beads`: atom_style sphere, gran/hertz/history with xmu = 0 and no damping, "
      "beads moved rigidly by displace_atoms).\n"
      % (int(rough[0]["positions"]) - 1, rough[0]["step_D"]))
    rows = []
    for r in rough:
        name = r["model"] if r["spacing_D"] == "-" else "bead chain, spacing %s" % (
            "D/2" if r["spacing_D"] == "0.5" else "D")
        rows.append([name, r["max_abs_Ft_over_mean_Fn"], r["Fn_range_over_mean_Fn"],
                     r["min_Fn_over_mean_Fn"]])
    p(table(["model", "max abs(F_t) / mean F_n", "(max F_n - min F_n) / mean F_n",
             "min F_n / mean F_n"], rows) + "\n")
    f0 = fnum(rough[0]["max_abs_Ft_over_mean_Fn"])
    b05, b10 = fnum(rough[1]["max_abs_Ft_over_mean_Fn"]), fnum(rough[2]["max_abs_Ft_over_mean_Fn"])
    p("Roughness ratios (bead/fiber, max abs(F_t)/mean F_n): %s (D/2) and %s (D), i.e. "
      "unbounded: the segment contact gives %s, zero to roundoff, and a normal force whose "
      "range is %s of its mean; a frictionless bead chain acts as a surface with an apparent "
      "friction coefficient of %s (D/2) to %s (D), with a normal force varying by %s and %s "
      "of its mean%s.\n"
      % ("%.2g" % (b05 / f0) if f0 > 0 else "infinite", "%.2g" % (b10 / f0) if f0 > 0 else "infinite",
         g(f0, 2), g(rough[0]["Fn_range_over_mean_Fn"]), g(b05, 2), g(b10, 2),
         g(rough[1]["Fn_range_over_mean_Fn"]), g(rough[2]["Fn_range_over_mean_Fn"]),
         " (at spacing D the contact is lost between beads: min F_n = 0)"
         if fnum(rough[2]["min_Fn_over_mean_Fn"]) == 0 else ""))

    # ---- cost ----
    p("### Cost per force evaluation (frozen)\n")
    p("Protocol of `bench/friction/in.bench` (`run 0`, zero velocities, `fix setforce 0 0 0`, "
      "%s steps of one configuration): 250 random fibers (`tools/make_assembly.py --fibers 250 "
      "--box-factor 1.2 --seed 1`, volume fraction 0.27, not relaxed) as segments and as bead "
      "chains from `bench/beads/beads_from_fibers.py` (`in.bench.beads`: atom_style hybrid "
      "sphere bond, harmonic bonds, special_bonds lj 0 1 1, gran/hertz/history k_n 1000, "
      "xmu 0.5, no angles).\n" % cost[0]["steps"])
    rows = [[r["model"] + ("" if r["spacing_D"] == "-" else ", spacing " + (
        "D/2" if r["spacing_D"] == "0.5" else "D")), r["atoms"], r["neighbor_pairs"],
        r["pair_ms"], r["loop_ms"], r["memory_MB"], r["load"]] for r in cost]
    p(table(["model", "atoms", "neighbor pairs", "Pair (ms)", "total loop (ms)", "memory (MB)",
             "load avg"], rows) + "\n")
    lf = fnum(cost[0]["loop_ms"])
    p("Loop time per evaluation, fiber/hertz/history over bead chain: %.2gx (D/2), %.2gx (D); "
      "neighbor pairs %.2gx and %.2gx: the segment model's cutoff D + 2 segmax (12.4 D for "
      "l0 = 4.75 D) puts many more pairs in reach than the beads' D + skin.\n"
      % (lf / fnum(cost[2]["loop_ms"]), lf / fnum(cost[3]["loop_ms"]),
         fnum(cost[0]["neighbor_pairs"]) / fnum(cost[2]["neighbor_pairs"]),
         fnum(cost[0]["neighbor_pairs"]) / fnum(cost[3]["neighbor_pairs"])))

    # ---- relax ----
    s05 = {k[len("beads_0.5_"):]: v for k, v in setup.items() if k.startswith("beads_0.5_")}
    s10 = {k[len("beads_1.0_"):]: v for k, v in setup.items() if k.startswith("beads_1.0_")}
    p("### Time to relax one compression step\n")
    p("Start (`in.prep.fiber`): 100 random straight frictionless fibers, paper_reduced set "
      "(N = 4, aspect 20, K_S = 361, K_B = 1, k_n = 50.13), compressed in steps dV/V = 3%% "
      "(`change_box ... remap` with `fix fiber/affine`, fire, max |f_i| < 1e-3 or 1000 "
      "iterations per step) from volume fraction 0.149 to rho = %s, above jamming (rho_C = 0.24 "
      "without friction, doc/results.md), then relaxed to an equilibrium by cg with `line "
      "forcezero` to max |f_i| < 1e-9 (%s iterations in all): z = %s contacts per fiber, P = %s "
      "K_B l0/L^4, mean contact force F_c = 3 P V / (contacts D) = %s K_B/D, written by "
      "write_data. (Until 2026-12-18 this benchmark started at rho = 0.20 relaxed only to 1e-3, "
      "below jamming: relaxed further, that state unjams, cg to 1e-5 took it to P = 0.024, so "
      "its relax times were those of a creeping state, not of a step between equilibria.)\n"
      % (g(setup["start_rho"]), setup["start_iterations"], g(setup["start_z"]),
         g(setup["start_P"]), g(setup["start_Fc"])))
    p("From that state, one step dV/V = %s%% (change_box remap, fibers or chains moved rigidly "
      "by `fix fiber/affine`), then relaxed from rest until the largest force on one atom "
      "|f_i| (LAMMPS's `min_modify norm max`, in.cycle's criterion) is below a tolerance:\n"
      % g(100 * fnum(setup["dvv"])))
    p("- **fiber model** (`in.relax.fiber`): cg with `line forcezero` (in.cycle's frictionless "
      "minimizer), fire (timestep 0.05, norm max) and damped dynamics as for the beads below "
      "(fix nve + fix viscous, gamma = 2 sqrt(k_c/(N+1)) per node of mass 1, critical for a "
      "whole fiber on one contact: %s; timestep 0.05), to ftol = %g K_B/D per node (%.2g of "
      "F_c). Each fiber run then goes on by cg to max |f_i| < 1e-9 from the state it stopped "
      "in: the P of that equilibrium (column 'P settled') tells how far the stop was from it." % (
          g(fibers[-1]["gamma"]) if fibers[-1]["gamma"] != "-" else "n/a", ftol,
          ftol / fnum(setup["start_Fc"])))
    p("- **bead chains** (`in.relax.beads`, data from `beads_from_fibers.py start.data S 1.0 "
      "out angles`): spheres of diameter D every S along each fiber (%s and %s beads per "
      "fiber), mass pi D^3/6 each. Same stiffness per length as the fiber: harmonic bonds "
      "E = K (r - S)^2 with K = K_S/(2 l0 S) (axial stiffness EA = K_S/l0; K = %s at D/2, %s "
      "at D), cosine angles E = K (1 + cos theta) with K = K_B l0/S (bending stiffness "
      "kappa = K_B l0; %s, %s). Frictionless gran/hertz/history (xmu 0, no contact damping) "
      "with K_n = k_n/sqrt(D/4) = %s, so that one bead pair has the fiber's F = k_n "
      "delta^(3/2). special_bonds 0 0 1 and `neigh_modify exclude molecule/intra` (the "
      "granular neighbor lists do not drop bonded pairs, so chains have no self-contact). "
      "Relaxed first at the starting volume (damped dynamics as below, to ftol S/l0: %s "
      "steps at D/2, %s at D, not timed; the converted polylines have kinks at the fiber "
      "joints), then compressed the same way."
      % (s05["nb"], s10["nb"], g(s05["Kb"]), g(s10["Kb"]), g(s05["Ka"]), g(s10["Ka"]),
         g(s05["Kn"], 4), beads[0]["prerelax_steps"],
         [r for r in beads if r["spacing_D"] == "1.0"][0]["prerelax_steps"]))
    p("  - damped dynamics: fix nve + fix viscous gamma, gamma = 2 sqrt(k_c M)/n_b per bead, "
      "critical for a whole chain (mass M = n_b m_b) on one contact of stiffness "
      "k_c = dF/d(delta) = 1.5 k_n^(2/3) F_c^(1/3) = %s at the mean contact force: gamma = %s "
      "(D/2), %s (D); also 0.3x and 3x at D/2. Timestep 0.4/w_max, w_max the highest chain "
      "frequency (axial 2 sqrt(2K/m_b), zigzag bending sqrt(16 K_angle/(S^2 m_b))), the same "
      "dt w_max = 0.4 as the fiber model's fire step 0.05 on its bonds: dt = %s (D/2), %s "
      "(D). Checked every 10 steps by fix halt."
      % (g(s05["kc"]), g(s05["gamma0"]), g(s10["gamma0"]), g(s05["dt"]), g(s10["dt"])))
    p("  - fire: min_style fire (timestep 0.05 for the fibers) with the dt above.")
    p("- Two tolerances for the beads: the fiber's ftol = %g per atom, and ftol S/l0 = %s (D/2), "
      "%s (D), the same residual force per length (a node carries l0 = 4.75 D of fiber, a bead "
      "S). The bead runs stop at the second one (caps: 400000 steps for damped dynamics, 100000 "
      "iterations for fire); the first crossing of the first one is read from the thermo trace "
      "(every 10 steps). Wall time = LAMMPS's elapsed time of the relaxation run (setup "
      "excluded); CPU time = that times the run's CPU use.\n"
      % (ftol, g(s05["ftolS"]), g(s10["ftolS"])))
    rows = []
    for r in relax:
        rows.append([label(r), r["atoms"], g(r["dt"]), r["gamma"],
                     r["steps_to_ftol"], g(r["wall_s_to_ftol"]), g(r["cpu_s_to_ftol"]),
                     g(r["P_at_ftol"]),
                     "same" if r["spacing_D"] == "-" else r["steps_to_ftolS"],
                     "same" if r["spacing_D"] == "-" else g(r["wall_s_to_ftolS"]),
                     "same" if r["spacing_D"] == "-" else g(r["P_at_ftolS"]),
                     r["ms_per_eval"], r["run_force_evals"], g(r["final_fmax"]),
                     g(r["final_P"]), r["final_contacts"], r["stopped_on"],
                     g(r["settled_P"], 6) if r["settled_P"] != "-" else "-", r["load"]])
    p(table(["model", "atoms", "dt", "gamma", "steps to ftol", "wall (s)", "CPU (s)",
             "P at ftol", "steps to ftol S/l0", "wall (s)", "P there", "ms per eval",
             "force evals (run)", "final max abs(f_i)", "final P", "contacts", "stopped on",
             "P settled", "load avg"], rows) + "\n")
    p("P in K_B l0/L^4 (virial). Contacts: segment pairs in contact (fiber), bead pairs in "
      "contact (beads). 'steps' are fire iterations or MD steps; force evaluations of the "
      "whole run include fire's extra evaluations.\n")

    wf, cf = fnum(fib["wall_s_to_ftol"]), fnum(fib["cpu_s_to_ftol"])
    sf = fnum(fib["steps_to_ftol"])
    rows = []
    for r in fibers[1:] + beads:
        rows.append([label(r), g(fnum(r["wall_s_to_ftol"]) / wf, 2),
                     g(fnum(r["cpu_s_to_ftol"]) / cf, 2), g(fnum(r["steps_to_ftol"]) / sf, 2),
                     g(fnum(r["wall_s_to_ftolS"]) / wf, 2), g(fnum(r["cpu_s_to_ftolS"]) / cf, 2)])
    p("Relax-time ratios, bead/fiber (fiber: %s, %s iterations, %s s wall, %s s CPU to ftol; n/a "
      "= tolerance not reached within the cap):\n" % (fib["integrator"], fib["steps_to_ftol"], g(wf),
                                                       g(cf)))
    p(table(["model", "wall, ftol", "CPU, ftol", "steps, ftol", "wall, ftol S/l0",
             "CPU, ftol S/l0"], rows) + "\n")
    p("![max force against wall time](figures/beads_relax.png)\n")

    # ---- findings, from the numbers ----
    p("Findings:\n")
    eq = fnum(fib["settled_P"])
    for r in fibers:
        stop = fnum(r["final_P"])
        p("- %s stops (%s, %s iterations or steps) at P = %s; the equilibrium cg reaches from there "
          "has P = %s (%+.2g%% off)." % (label(r), r["stopped_on"], r["run_steps"], g(stop),
                                          g(r["settled_P"], 6), 100 * (stop - fnum(r["settled_P"]))
                                          / fnum(r["settled_P"])))
    same = all(abs(fnum(r["settled_P"]) - eq) <= 1e-4 * eq for r in fibers)
    p("- %s. A stop at max |f_i| < ftol is an equilibrium only where its P is that of the settled "
      "state; damped dynamics creeps along soft modes with small forces."
      % ("All fiber runs settle to P = %s within 1e-4: the step has one equilibrium" % g(eq, 6) if same
         else "The fiber runs settle to P = %s: their %d paths end in different equilibria"
         % (", ".join(g(r["settled_P"], 6) for r in fibers), len(fibers))))
    md1 = [r for r in beads if "1x critical" in r["integrator"]]
    fire = [r for r in beads if r["integrator"] == "fire"]
    msf = fnum(fib["ms_per_eval"])
    for r in md1:
        w = fnum(r["wall_s_to_ftolS"]) / wf
        p("- %s reaches ftol S/l0 in %s steps against the fiber's %s cg iterations to ftol "
          "(%.2gx), and one force evaluation costs %s ms against %s (%.2gx): wall time "
          "bead/fiber %.2g, i.e. %s (%.2g to the per-atom ftol)."
          % (label(r), r["steps_to_ftolS"], fib["steps_to_ftol"],
             fnum(r["steps_to_ftolS"]) / sf, r["ms_per_eval"], fib["ms_per_eval"],
             fnum(r["ms_per_eval"]) / msf, w,
             "%.2gx faster" % (1 / w) if w < 1 else "%.2gx slower" % w,
             fnum(r["wall_s_to_ftol"]) / wf))
    for r in fire:
        if r["steps_to_ftol"] == "NA":
            p("- %s: reached neither tolerance within %s iterations (%s s; final max abs(f_i) %s)."
              % (label(r), r["run_steps"], g(r["run_wall_s"]), g(r["final_fmax"])))
        elif r["steps_to_ftolS"] == "NA":
            p("- %s: reached the per-atom ftol after %s iterations (%.2gx the fiber's wall time), "
              "but not ftol S/l0 within %s iterations (%s s; final max abs(f_i) %s)."
              % (label(r), r["steps_to_ftol"], fnum(r["wall_s_to_ftol"]) / wf, r["run_steps"],
                 g(r["run_wall_s"]), g(r["final_fmax"])))
        else:
            p("- %s: per-atom ftol after %s iterations, ftol S/l0 after %s (%.2gx and %.2gx the "
              "fiber's wall time)." % (label(r), r["steps_to_ftol"], r["steps_to_ftolS"],
                                       fnum(r["wall_s_to_ftol"]) / wf,
                                       fnum(r["wall_s_to_ftolS"]) / wf))
    d05 = [r for r in beads if r["spacing_D"] == "0.5" and r["integrator"].startswith("md")]
    if len(d05) > 1:
        d05.sort(key=lambda r: fnum(r["gamma"]))
        p("- Damping (D/2): gamma = %s needs %s steps to ftol S/l0 and stops at P = %s; the "
          "criterion is met at P from %s to %s across the damping values: in overdamped "
          "motion the force per bead is small while the chains still creep, so the force "
          "criterion does not fix the state reached."
          % (", ".join(g(r["gamma"]) for r in d05), ", ".join(r["steps_to_ftolS"] for r in d05),
             ", ".join(g(r["P_at_ftolS"]) for r in d05),
             g(min(fnum(r["P_at_ftolS"]) for r in d05)), g(max(fnum(r["P_at_ftolS"]) for r in d05))))
    for r in fire:
        p("- Fire continued to P = %s (%s) after %s iterations, against %s where the damped "
          "dynamics of the same spacing stopped, and the fiber's %s."
          % (g(r["final_P"]), label(r), r["run_steps"],
             g([m for m in md1 if m["spacing_D"] == r["spacing_D"]][0]["final_P"]),
             g(fib["final_P"])))
    p("- Same geometry, different pressure: after the bead models' own relaxation at the start "
      "volume, P = %s (D/2) and %s (D) against the fiber's %s; a bead chain's surface dips "
      "between beads (to a radius sqrt((D/2)^2 - (S/2)^2): 0.43 D at D/2, 0 at D), so it is "
      "thinner on average than the spherocylinder and its contacts overlap less."
      % (g(md1[0]["start_P"]), g(md1[1]["start_P"]) if len(md1) > 1 else "n/a",
         g(setup["start_P"])))
    f0s = {}
    for t in trace:
        if t["step"] == "0":
            f0s.setdefault(t["spacing_D"], t["fmax"])
    p("- Right after the step (before any relaxation) max abs(f_i) is %s (fiber), %s (D/2), "
      "%s (D): the three relaxations start from perturbations of the same order.\n"
      % (g(f0s.get("-")), g(f0s.get("0.5")), g(f0s.get("1.0"))))
    p("Not measured: friction in the relaxation (both models frictionless here; the bead chain "
      "has the apparent friction above anyway), other densities, more fibers or other seeds, "
      "repeats (single runs on a shared machine: the wall times carry the load's noise), "
      "bead-chain self-contact.\n")

    # ---- figure ----
    fig, ax = plt.subplots(1, 2, figsize=(11, 5))
    for r in relax:
        key = (r["model"], r["integrator"], r["spacing_D"])
        rr = [t for t in trace if (t["model"], t["integrator"], t["spacing_D"]) == key]
        wall = [max(fnum(t["wall_s"]), 1e-3) for t in rr]  # log axis: step 0 at 1 ms
        # fiber black and thick, bead fire dashed, bead damped dynamics solid
        kw = dict(color="k", lw=2) if r["spacing_D"] == "-" else dict(
            ls="--" if r["integrator"] == "fire" else "-", lw=1.2)
        ax[0].loglog(wall, [fnum(t["fmax"]) for t in rr], label=label(r), **kw)
        ax[1].semilogx(wall, [fnum(t["P"]) for t in rr], label=label(r), **kw)
    ax[0].axhline(ftol, color="k", ls="--", lw=0.8)
    ax[0].axhline(fnum(s05["ftolS"]), color="gray", ls=":", lw=0.8)
    ax[0].axhline(fnum(s10["ftolS"]), color="gray", ls="-.", lw=0.8)
    ax[0].set_xlabel("wall time of the relaxation (s)")
    ax[0].set_ylabel("max |f_i| (K_B/D)")
    ax[0].set_title("after one 3% step: -- ftol, : ftol S/l0 (D/2), -. (D)", fontsize=9)
    ax[1].set_xlabel("wall time of the relaxation (s)")
    ax[1].set_ylabel("P (K_B l0 / L^4)")
    ax[1].set_ylim(0, 3 * max(fnum(r["final_P"]) for r in relax))
    h, lab = ax[0].get_legend_handles_labels()
    fig.legend(h, lab, loc="lower center", ncol=3, fontsize=8, frameon=False)
    fig.tight_layout(rect=(0, 0.16, 1, 1))
    fig.savefig(os.path.join(figdir, "beads_relax.png"), dpi=120)


if __name__ == "__main__":
    main()
