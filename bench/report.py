#!/usr/bin/env python3
"""Write doc/performance.md (and doc/figures/*.png) from the results of
bench/run.sh: every part's report.py gives its section; this script adds the
header, LAMMPS's timing breakdown of real runs and the list of extreme-case
tests.

  py=$(tools/find-python.sh)
  $py bench/report.py --out doc/performance.md --figures doc/figures [--start DATE] [--load-start L]
"""
import argparse
import csv
import os
import platform
import re
import subprocess
import sys

import numpy as np

from fits import efficiencies, loglog_slope, size_exponent, sweeps, two_rank_efficiency  # bench/fits.py

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(here)

SECTIONS = [  # (part, report script, its input, its output heading if it was not run)
    ("tradeoff", "tradeoff/report.py", "tradeoff", "## 1. Speed against accuracy"),
    ("bending", "bending/report.py", "bending/results.tsv", "### Bending accuracy against N"),
    ("scaling", "scaling/report.py", "scaling/results.tsv", "## 2. Scaling"),
    ("beads", "beads/report.py", "beads", "## 3. Against the bead-chain alternative"),
]


def timing_breakdown(log):
    """sum of the 'avg time' column of every timing breakdown in a LAMMPS log"""
    tot = {}
    inside = False
    for line in open(log):
        if line.startswith("Section |"):
            inside = True
            continue
        if inside:
            m = re.match(r"^(\w+)\s+\|\s*[\d.e+-]*\s*\|\s*([\d.e+-]+)\s*\|", line)
            if m:
                tot[m.group(1)] = tot.get(m.group(1), 0.0) + float(m.group(2))
            elif not line.startswith("-"):
                inside = False
    return tot


def shares_table(logs):
    out = ["| run | Pair | Bond | Neigh | Comm | Modify (fixes) | Output | Other | total (s) |",
           "|---|---|---|---|---|---|---|---|---|"]
    for name, log in logs:
        if not os.path.exists(log):
            continue
        t = timing_breakdown(log)
        s = sum(t.values())
        if s <= 0:
            continue
        out.append("| %s | %s | %.4g |" % (name, " | ".join(
            "%.1f%%" % (100 * t.get(k, 0.0) / s) for k in ("Pair", "Bond", "Neigh", "Comm", "Modify",
                                                           "Output", "Other")), s))
    return "\n".join(out)


def read_rows(path):
    return list(csv.DictReader(open(path), delimiter="\t")) if os.path.exists(path) else []


def targets_section():
    """the targets of the contact-core issue against this report's own results:
    (target, measured, met) rows; a part not run gives 'not measured'"""
    rows = []

    def add(target, measured, ok):
        rows.append((target, measured, "not measured" if ok is None else "met" if ok else "not met"))

    sc = read_rows(os.path.join(here, "scaling", "results.tsv"))
    one = {(r["style"], int(r["fibers"])): r for r in sc if r["ranks"] == "1" and r["fibers"] != "-"}
    two = {(r["style"], int(r["fibers"])): r for r in sc if r["ranks"] == "2" and r["fibers"] != "-"}
    # LAMMPS's lj/cut in the same run, as the scale of what this machine gives: from its size
    # nearest 4,000 fibers (20,000 atoms) up
    lj = {(r["ranks"], int(r["atoms"])): float(r["loop_ms_per_eval"]) for r in sc if r["style"] == "lj/cut"}
    lj_eff = ", ".join("%.2f (%d atoms)" % (two_rank_efficiency(lj[("1", n)], lj[("2", n)]), n)
                       for (nr, n) in sorted(lj) if nr == "2" and ("1", n) in lj and n >= 19000)
    lj1 = sorted(n for nr, n in lj if nr == "1")
    lj_exp = loglog_slope(lj1, [lj[("1", n)] for n in lj1])
    for style, bound in (("hertz", 0.65), ("history", 0.8)):
        r = one.get((style, 250))
        add("frozen 250 fibers, Pair per evaluation (%s) <= %g ms" % (style, bound),
            "%s ms (bench/scaling)" % r["pair_ms"] if r else "-", float(r["pair_ms"]) <= bound if r else None)
    if ("hertz", 250) in one and ("history", 250) in one:
        q = float(one[("history", 250)]["pair_ms"]) / float(one[("hertz", 250)]["pair_ms"])
        add("friction: Pair time <= 1.3 x frictionless (250 fibers)", "%.2f" % q, q <= 1.3)
    else:
        add("friction: Pair time <= 1.3 x frictionless (250 fibers)", "-", None)
    fr = os.path.join(here, "friction", "RESULTS.md")
    m = re.search(r"(\d+) bytes per contact", open(fr).read()) if os.path.exists(fr) else None
    add("friction: history memory <= 1 kB per contact", "%s bytes (bench/friction)" % m.group(1) if m else "-",
        int(m.group(1)) <= 1024 if m else None)
    # the table's sweep and its repeats: a target is judged on the median over the sweeps
    runs = sweeps(sc, os.path.join(here, "scaling", "repeats.tsv"))
    effs_of_runs = [efficiencies(w) for w in runs]
    for style in ("hertz", "history"):
        for key, what in (("loop_ms_per_eval", "time"), ("mem_MB_per_rank(max)", "memory")):
            e, rr = size_exponent(sc, style, key)
            es = [size_exponent(w, style, key)[0] for w in runs] if what == "time" else [e]
            add("scaling (%s): %s exponent <= 1.05" % (style, what),
                ("%.3f (%s to %s fibers)" % (e, rr[0]["fibers"], rr[-1]["fibers"]) if rr else "-") +
                ("; median of %d sweeps %.3f (%.3f to %.3f)" % (len(es), np.median(es), min(es), max(es))
                 if len(es) > 1 else "") +
                ("; lj/cut in the same run: %.2f" % lj_exp if what == "time" and len(lj1) > 1 else ""),
                np.median(es) <= 1.05 if rr else None)
        big = one.get((style, 100000))
        add("scaling (%s): 100,000 fibers in under 4 GB" % style,
            "%s MB" % big["mem_MB_per_rank(max)"] if big else "-",
            float(big["mem_MB_per_rank(max)"]) < 4096 if big else None)
        sizes = [n for (s2, n) in sorted(two) if s2 == style and n >= 4000 and (style, n) in one]
        key_of = {n: (style, float(one[(style, n)]["atoms"])) for n in sizes}
        effs = {n: [e[key_of[n]] for e in effs_of_runs if key_of[n] in e] for n in sizes}
        add("scaling (%s): 2-rank parallel efficiency >= 0.9 from 4,000 fibers" % style,
            (", ".join("%.2f (%d%s)" % (effs[n][0], n, "; median of %d sweeps %.2f, %.2f to %.2f" % (
                len(effs[n]), np.median(effs[n]), min(effs[n]), max(effs[n])) if len(effs[n]) > 1 else "")
                for n in sizes) or "-") +
            ("; lj/cut in the same run: " + lj_eff if lj_eff else ""),
            all(np.median(effs[n]) >= 0.9 for n in sizes) if sizes else None)
    cost = {r["model"] + " " + r["spacing_D"]: r for r in read_rows(os.path.join(here, "beads", "cost.tsv"))}
    d2 = cost.get("bead chain, gran/hertz/history (xmu 0.5) 0.5")
    for name in ("fiber/hertz -", "fiber/hertz/history (gamma_S 0.5) -"):
        r = cost.get(name)
        add("frozen 250 fibers, loop per evaluation: %s faster than the D/2 bead chain (same run)" % name[:-2],
            "%s ms against %s ms" % (r["loop_ms"], d2["loop_ms"]) if r and d2 else "-",
            float(r["loop_ms"]) < float(d2["loop_ms"]) if r and d2 else None)
    relax = read_rows(os.path.join(here, "beads", "relax.tsv"))
    fib = [r for r in relax if r["spacing_D"] == "-" and r["integrator"].startswith("cg")]
    beads = [r for r in relax if r["spacing_D"] != "-" and r["wall_s_to_ftolS"] != "NA"]
    if fib and beads:
        best = min(beads, key=lambda r: float(r["wall_s_to_ftolS"]))
        q = float(best["wall_s_to_ftolS"]) / float(fib[0]["wall_s_to_ftol"])
        add("relax one compression step: the fiber model at least as fast as the best bead chain (aim: 3x)",
            "fiber cg %s s, best bead chain (spacing %s D, %s) %s s: %.2gx faster" % (
                fib[0]["wall_s_to_ftol"], best["spacing_D"], best["integrator"], best["wall_s_to_ftolS"], q),
            q >= 1)
    else:
        add("relax one compression step: the fiber model at least as fast as the best bead chain", "-", None)
    return ("## 5. The contact core against its targets (issue 12)\n\nFrom the results above (same files); "
            "\"not measured\": that part has not been run.\n\n| target | measured | verdict |\n|---|---|---|\n" +
            "\n".join("| %s | %s | %s |" % r for r in rows) + "\n")


def machine():
    cpu = "unknown CPU"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    mem = ""
    try:
        kb = int(open("/proc/meminfo").readline().split()[1])
        mem = ", %.0f GB memory" % (kb / 2 ** 20)
    except (OSError, ValueError, IndexError):
        pass
    return "%s, %d cores%s, %s" % (cpu, os.cpu_count(), mem, platform.platform())


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=os.path.join(root, "doc", "performance.md"))
    ap.add_argument("--figures", default=os.path.join(root, "doc", "figures"))
    ap.add_argument("--start", default="")
    ap.add_argument("--load-start", default="")
    a = ap.parse_args()

    times = {}
    if os.path.exists(os.path.join(here, "times.tsv")):
        for line in open(os.path.join(here, "times.tsv")):
            k, v = line.split()
            times[k] = int(v)
    parts = []
    for part, script, arg, heading in SECTIONS:
        src = os.path.join(here, arg)
        if not (os.path.exists(src) and os.path.exists(os.path.join(here, script))):
            parts.append("%s\n\nNot run: %s is missing (run bench/%s/run.sh).\n" % (heading, src, part))
            continue
        r = subprocess.run([sys.executable, os.path.join(here, script), src, a.figures],
                           stdout=subprocess.PIPE, universal_newlines=True, check=True)
        parts.append(r.stdout)

    lmp_version = ""
    log = os.path.join(here, "tradeoff", "dat", "log.base")
    if os.path.exists(log):
        lmp_version = open(log).readline().strip()

    md = ["# FIBERFRIC performance: speed against accuracy, scaling, the bead-chain alternative", "",
          "Written by `bench/run.sh` (every benchmark, then `bench/report.py`); nothing here is "
          "edited by hand. Machine: %s. %s. Started %s at load average %s; wall time per part: %s." % (
              machine(), lmp_version, a.start or "(not recorded)", a.load_start or "?",
              ", ".join("%s %d s" % kv for kv in sorted(times.items())) or "not recorded"), ""]
    md.append(parts[0])
    newton_tradeoff = os.path.join(here, "tradeoff", "results.gamma0.tsv")
    if os.path.exists(newton_tradeoff):
        md.append(subprocess.run(
            [sys.executable, os.path.join(here, "tradeoff", "report.py"), os.path.join(here, "tradeoff"),
             a.figures, "--tsv", "results.gamma0.tsv", "--tag", "_gamma0", "--heading",
             "### Without friction: fiber/newton and its force-balance tolerance "
             "(`GAMMA=0 PMAX=140 bench/tradeoff/run.sh`)"],
            stdout=subprocess.PIPE, universal_newlines=True, check=True).stdout)
    md.append("### Where the time goes (LAMMPS's timing breakdown)\n")
    md.append("Summed over every minimization of a run: the trade-off baseline (40 fibers, "
              "gamma_S = 0.5, 1 rank) and the main job as shipped in examples/cycle (250 fibers, "
              "frictionless, 2 ranks). Modify is fix fiber/affine (and the minimizer's own fixes).\n")
    md.append(shares_table([("trade-off baseline (bench/tradeoff/dat/log.base)", log),
                            ("main job (bench/relax/log.main.23Dec26.cycle.g++.2)",
                             os.path.join(root, "bench", "relax", "log.main.23Dec26.cycle.g++.2"))]))
    md.append("")
    md += parts[1:3]
    friction = os.path.join(here, "friction", "RESULTS.md")
    if os.path.exists(friction):
        text = open(friction).read().split("\n", 1)[1]
        md.append("### Cost of friction on a relaxed assembly (`bench/friction/run.sh`)\n" + text)
    md += parts[3:]
    md.append("## 4. Stability at the extremes (tests, not timings)\n")
    md.append("Each extreme of the issue is a GoogleTest in `unittest/test_fiber_extremes.cpp` "
              "(`ctest -R FiberExtremes`): stiff fibers (K_S/K_B = 1e6), soft contacts, gamma_S = 0 "
              "and 10, fibers bent near folding, aspect ratios 5 and 200, N = 1 and N = 64, "
              "overlaps of half the diameter, a box just larger than the cutoff, fibers longer than "
              "half the box, and a long random sequence of compression, shear and release steps on "
              "a frictional assembly (finite energy and forces, no spring beyond the Coulomb bound, "
              "identical continuation from every restart). Each either runs with bounded energy and "
              "no NaN or stops with a LAMMPS error naming the limit crossed.\n")
    md.append(targets_section())
    newton = os.path.join(here, "newton", "RESULTS.md")
    if os.path.exists(newton):
        text = open(newton).read().split("\n", 1)[1]
        md.append("## 6. The equilibrium solver against size (`bench/newton/run.sh`)\n" + text)
        md.append(open(os.path.join(here, "newton", "plan.md")).read())
    with open(a.out, "w") as f:
        f.write("\n".join(md))


if __name__ == "__main__":
    main()
