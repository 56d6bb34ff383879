"""Exponents with their windows (issue 25, item 3), the numerics for
tools/make_results.py: the local slope d ln y / d ln(rho - rho_C) of successive
states, log-log fits over stated windows of rho - rho_C, and van Wyk's
P = A (rho^3 - rho_0^3) fitted beside the power law P = A (rho - rho_C)^alpha.
Arrays in, numbers out: data.py applies these to each run (so that this module
needs none of the others and any of them may use it)."""
import numpy as np

from analyze_cycle import loglog_fit



DX_FAR = 0.03   # the window away from jamming: rho - rho_C above this
NEAR = 0.02     # states this close to rho_C are counted: how well the steps sample jamming
# (key, words) of the fit windows, in the order of the tables
WINDOWS = (("all", "all states"), ("far", "rho - rho_C > %g" % DX_FAR), ("upper", "upper half in rho - rho_C"))
# van Wyk's rho_0 is scanned through the gap rho_min^3 - rho_0^3, on a log grid from
# this fraction of rho_min^3 (rho_0 just below the first state) up to rho_min^3 (rho_0 = 0)
VW_GAPS = np.logspace(-8, 0, 4001)


def halves_of(v):
    """indices of the lower and the upper half of v by value; the middle one of an
    odd count is in both, so that each half of 3 or more states can be fitted"""
    o = np.argsort(v, kind="stable")
    n = len(o)
    return o[:(n + 1) // 2], o[n // 2:]


def positive(x, y):
    """the points with x, y > 0 (those a log-log fit can use), in order of x"""
    x, y = np.asarray(x, float), np.asarray(y, float)
    m = (x > 0) & (y > 0)
    o = np.argsort(x[m], kind="stable")
    return x[m][o], y[m][o]


def local_slope(x, y):
    """d ln y / d ln x by centred differences over successive positive points:
    (x, slope) at each inner point (a point's two neighbours, not the point, set it)"""
    x, y = positive(x, y)
    if len(x) < 3:
        return np.array([]), np.array([])
    lx, ly = np.log(x), np.log(y)
    return x[1:-1], (ly[2:] - ly[:-2]) / (lx[2:] - lx[:-2])


def ends(slope):
    """(x, local slope) at the first and at the last inner point of a local_slope,
    nan without one: the slope nearest to and farthest from jamming"""
    x, s = slope
    if not len(x):
        return (np.nan, np.nan), (np.nan, np.nan)
    return (x[0], s[0]), (x[-1], s[-1])


def window_masks(dx):
    """{window key: mask over the points dx}"""
    upper = np.zeros(len(dx), bool)
    upper[halves_of(dx)[1]] = True
    return {"all": np.ones(len(dx), bool), "far": dx > DX_FAR, "upper": upper}


def window_fits(dx, y):
    """{window key: (exponent, its standard error, points)}: loglog_fit over each
    window of the positive points (a window is taken among the points a fit can use,
    so that a negative modulus does not shrink the upper half below 3 states)"""
    dx, y = positive(dx, y)
    out = {}
    for w, m in window_masks(dx).items():
        e, de, _ = loglog_fit(dx[m], y[m])
        out[w] = (e, de, int(m.sum()))
    return out


def log_rms(y, fit):
    """rms of ln y - ln fit: both fits below have two free parameters, so their rms
    compare directly"""
    return float(np.sqrt(np.mean((np.log(y) - np.log(fit)) ** 2))) if len(y) else float("nan")


def vanwyk_fit(rho, P):
    """rho_0 and A of P = A (rho^3 - rho_0^3) by least squares in ln P, as loglog_fit
    fits the power law (P spans decades: each state counts by its relative error);
    for each rho_0 the best A is the geometric mean, so only rho_0 is scanned"""
    rho, P = np.asarray(rho, float), np.asarray(P, float)
    if len(P) < 3:
        return float("nan"), float("nan")
    r3 = rho.min() ** 3
    u = rho[None, :] ** 3 - r3 * (1 - VW_GAPS[:, None])     # rho^3 - rho_0^3 on the grid
    lnA = np.mean(np.log(P)[None, :] - np.log(u), axis=1)
    res = ((np.log(P)[None, :] - lnA[:, None] - np.log(u)) ** 2).sum(1)
    k = int(np.argmin(res))
    return float(np.cbrt(r3 * (1 - VW_GAPS[k]))), float(np.exp(lnA[k]))


def vanwyk(rho, rho0, A):
    return A * (rho ** 3 - rho0 ** 3)


def pressure_exponents(rho, P, rhoC):
    """on a run's jammed compression states (rho, P): the power law's window fits,
    local slope and residuals, and van Wyk's fit with its residuals"""
    rho, P = np.asarray(rho, float), np.asarray(P, float)
    dx = rho - rhoC
    fits = window_fits(dx, P)
    alpha, _, pref = loglog_fit(dx, P)
    rho0, A = vanwyk_fit(rho, P)
    power = pref * dx ** alpha if np.isfinite(alpha) else np.full(len(P), np.nan)
    wyk = vanwyk(rho, rho0, A) if np.isfinite(rho0) else np.full(len(P), np.nan)
    return dict(P_fits=fits, P_slope=local_slope(dx, P), P_dx=dx,
                P_res_power=np.log(P) - np.log(power), P_res_vw=np.log(P) - np.log(wyk),
                rms_power=log_rms(P, power), rms_vw=log_rms(P, wyk), rho0=rho0, A_vw=A,
                near=int(((dx > 0) & (dx < NEAR)).sum()))
