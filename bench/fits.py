"""Fits and ratios shared by the bench report scripts."""
import csv
import os

import numpy as np


def loglog_slope(x, y):
    """least-squares exponent a of y ~ x^a; nan for fewer than two points"""
    return np.polyfit(np.log(x), np.log(y), 1)[0] if len(x) > 1 else float("nan")


def two_rank_efficiency(t1, t2):
    """parallel efficiency of 2 ranks from the times on 1 and on 2 ranks"""
    return t1 / (2 * t2)


def sweeps(rows, repeats_path):
    """the rows of a scaling sweep and of each repeated sweep in repeats_path
    (bench/scaling/repeats.tsv, a leading 'repeat' column), one list each"""
    rep = list(csv.DictReader(open(repeats_path), delimiter="\t")) if os.path.exists(repeats_path) else []
    return [rows] + [[r for r in rep if r["repeat"] == k] for k in dict.fromkeys(r["repeat"] for r in rep)]


def size_exponent(rows, style, key="loop_ms_per_eval"):
    """exponent of column key against atoms over the 1-rank rows of style, and those rows by size"""
    rr = sorted((r for r in rows if r["style"] == style and float(r["ranks"]) == 1), key=lambda r: float(r["atoms"]))
    return loglog_slope([float(r["atoms"]) for r in rr], [float(r[key]) for r in rr]), rr


def efficiencies(rows):
    """(style, atoms) -> 2-rank parallel efficiency of the loop time"""
    t = {(r["style"], float(r["atoms"]), float(r["ranks"])): float(r["loop_ms_per_eval"]) for r in rows}
    return {(s, n): two_rank_efficiency(t[(s, n, 1.0)], t[(s, n, 2.0)]) for (s, n, nr) in t
            if nr == 2 and (s, n, 1.0) in t}
