#!/usr/bin/env python3
"""Write doc/performance.md (and doc/figures/*.png) from the results of
bench/run.sh: every part's report.py gives its section; this script adds the
header, LAMMPS's timing breakdown of real runs and the list of extreme-case
tests.

  py=$(tools/find-python.sh)
  $py bench/report.py --out doc/performance.md --figures doc/figures [--start DATE] [--load-start L]
"""
import argparse
import os
import platform
import re
import subprocess
import sys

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
    md.append("### Where the time goes (LAMMPS's timing breakdown)\n")
    md.append("Summed over every minimization of a run: the trade-off baseline (40 fibers, "
              "gamma_S = 0.5, 1 rank) and the main job as shipped in examples/cycle (250 fibers, "
              "frictionless, 2 ranks). Modify is fix fiber/affine (and the minimizer's own fixes).\n")
    md.append(shares_table([("trade-off baseline (bench/tradeoff/dat/log.base)", log),
                            ("main job (examples/cycle/log.18Dec26.cycle.g++.2)",
                             os.path.join(root, "examples", "cycle", "log.18Dec26.cycle.g++.2"))]))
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
    with open(a.out, "w") as f:
        f.write("\n".join(md))


if __name__ == "__main__":
    main()
