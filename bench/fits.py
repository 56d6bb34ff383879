"""Fits and ratios shared by the bench report scripts."""
import numpy as np


def loglog_slope(x, y):
    """least-squares exponent a of y ~ x^a; nan for fewer than two points"""
    return np.polyfit(np.log(x), np.log(y), 1)[0] if len(x) > 1 else float("nan")


def two_rank_efficiency(t1, t2):
    """parallel efficiency of 2 ranks from the times on 1 and on 2 ranks"""
    return t1 / (2 * t2)
