#!/usr/bin/env python3
"""Summarize the relax-time runs of bench/beads/run.sh (logs of in.relax.fiber
and in.relax.beads) into a TSV table and a thinned fmax trace.

  relax_tsv.py relax.tsv relax_trace.tsv FTOL 'model|integrator|spacing|log|load' ...

FTOL is the fiber model's tolerance (largest force component, K_B/D). For
every run: the first thermo step (every 10 steps or iterations) after the
compression with fmax < FTOL, and with fmax < FTOL*S/l0 (the same residual
force per length; the stopping criterion of the bead runs), with the wall
time (thermo 'cpu', seconds since the run started), the CPU time estimated as
that wall time times the run's CPU use, and the pressure there; for the
fiber runs also the P of the equilibrium that cg reaches from the state the
run stopped in (settled_P, in.relax.fiber's SETTLED line).
Standard library only."""
import re
import sys

L0 = 4.75  # segment length of the paper_reduced set, N = 4, aspect 20


def num(s):
    return float(s)


def parse(path):
    txt = open(path).read().split("\n")
    r = {"trace": []}
    i = next(k for k, l in enumerate(txt) if l.startswith("RELAX"))
    for l in txt[:i]:
        w = l.split()
        if l.startswith("PARAMS"):
            r["params"] = {w[k]: w[k + 1] for k in range(1, len(w) - 1, 2)}
        elif l.startswith("START"):
            r["start"] = {w[k]: num(w[k + 1]) for k in range(1, len(w) - 1, 2)}
    in_thermo = False
    for l in txt[i:]:
        w = l.split()
        if w[:2] == ["Step", "CPU"]:
            in_thermo = True
            continue
        # thermo lines until the end of the run (fix halt writes a message
        # line before the last one)
        if in_thermo and w and re.fullmatch(r"-?\d+", w[0]) and len(w) == 5:
            r["trace"].append([int(w[0])] + [num(x) for x in w[1:]])
            continue
        if l.startswith("Loop time"):
            in_thermo = False
        m = re.match(r"Loop time of (\S+) on \d+ procs for (\d+) steps with (\d+) atoms", l)
        if m:
            r["loop"], r["steps"], r["atoms"] = num(m.group(1)), int(m.group(2)), int(m.group(3))
        m = re.match(r"(\S+)% CPU use", l)
        if m:
            r["cpufrac"] = num(m.group(1)) / 100
        m = re.match(r"\s*Iterations, force evaluations = (\d+) (\d+)", l)
        if m:
            r["evals"] = int(m.group(2))
        if l.startswith("RESULT"):
            r["result"] = {w[k]: num(w[k + 1]) for k in range(1, len(w) - 1, 2)}
            break
    if "evals" not in r:  # damped dynamics: one force evaluation per step + setup
        r["evals"] = r["steps"] + 1
    settled = [l.split() for l in txt if l.startswith("SETTLED")]
    if settled:  # in.relax.fiber: the equilibrium cg reaches from the state the run stopped in
        w = settled[0]
        r["settled"] = {w[k]: num(w[k + 1]) for k in range(1, len(w) - 1, 2)}
    return r


def first_below(trace, thr):
    for t in trace:
        if t[0] > 0 and t[2] < thr:
            return t
    return None


def main():
    out, trace_out, ftol = sys.argv[1], sys.argv[2], float(sys.argv[3])
    cols = ["model", "integrator", "spacing_D", "atoms", "dt", "gamma", "ftol", "ftolS",
            "start_fmax", "start_P", "prerelax_steps",
            "steps_to_ftol", "wall_s_to_ftol", "cpu_s_to_ftol", "P_at_ftol",
            "steps_to_ftolS", "wall_s_to_ftolS", "cpu_s_to_ftolS", "P_at_ftolS",
            "run_steps", "run_force_evals", "run_wall_s", "run_cpu_s", "ms_per_eval",
            "final_fmax", "final_P", "final_contacts", "stopped_on", "settled_P", "load"]
    rows, traces = [], []
    for spec in sys.argv[4:]:
        model, integ, s, log, load = spec.split("|")
        r = parse(log)
        p = r.get("params", {})
        sp = float(s) if s != "-" else L0
        ftolS = ftol * sp / L0
        st = r.get("start", {})
        row = {"model": model, "integrator": integ, "spacing_D": s, "atoms": r["atoms"],
               "dt": "%.4g" % float(p.get("dt", 0.05)),
               # fire runs: no damping in the timed relaxation
               "gamma": "%.4g" % float(p["gamma"]) if integ.startswith("md") else "-",
               "ftol": "%g" % ftol, "ftolS": "%.4g" % ftolS,
               "start_fmax": "%.3g" % st.get("fmax", float("nan")),
               "start_P": "%.4g" % st.get("P", float("nan")),
               "prerelax_steps": "%d" % st["steps"] if "steps" in st else "-"}
        cf = r.get("cpufrac", 1.0)
        for key, thr in (("ftol", ftol), ("ftolS", ftolS)):
            t = first_below(r["trace"], thr)
            if t is None:
                row.update({"steps_to_" + key: "NA", "wall_s_to_" + key: "NA",
                            "cpu_s_to_" + key: "NA", "P_at_" + key: "NA"})
            else:
                row.update({"steps_to_" + key: "%d" % t[0], "wall_s_to_" + key: "%.4g" % t[1],
                            "cpu_s_to_" + key: "%.4g" % (t[1] * cf), "P_at_" + key: "%.4g" % t[3]})
        res = r["result"]
        last = r["trace"][-1]
        row.update({"run_steps": r["steps"], "run_force_evals": r["evals"],
                    "run_wall_s": "%.4g" % r["loop"], "run_cpu_s": "%.4g" % (r["loop"] * cf),
                    "ms_per_eval": "%.3g" % (1e3 * r["loop"] / r["evals"]),
                    "final_fmax": "%.3g" % res["fmax"], "final_P": "%.4g" % res["P"],
                    "final_contacts": "%d" % round(res["contacts"]),
                    "stopped_on": "tolerance" if last[2] < ftolS else "step cap",
                    "settled_P": "%.6g" % r["settled"]["P"] if "settled" in r else "-",
                    "load": load})
        rows.append(row)
        tr = r["trace"]
        # thinned to every 10th thermo line (100 steps), first and last kept
        keep = [t for k, t in enumerate(tr) if k % 10 == 0 or k == len(tr) - 1]
        traces += [(model, integ, s, t) for t in keep]
    with open(out, "w") as f:
        f.write("\t".join(cols) + "\n")
        for row in rows:
            f.write("\t".join(str(row[c]) for c in cols) + "\n")
    with open(trace_out, "w") as f:
        f.write("model\tintegrator\tspacing_D\tstep\twall_s\tfmax\tP\n")
        for model, integ, s, t in traces:
            f.write("%s\t%s\t%s\t%d\t%.5g\t%.5g\t%.5g\n" % (model, integ, s, t[0], t[1], t[2], t[3]))


if __name__ == "__main__":
    main()
