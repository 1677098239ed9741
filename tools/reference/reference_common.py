"""Helpers of the paper's model shared by the reference generators.

Pure functions of the parameter dict ``p`` (keys phi_m, phi_max, f0, mu_t0, mu,
dilatancy) in mpmath arithmetic. This module sets no precision: each generator sets its
own ``mp.dps`` before computing.
"""

import json

from mpmath import mp, mpf


class DomainError(Exception):
    """The inputs are outside the model's domain: the case is skipped."""


def theta_min(p):
    return mp.atan(p["mu"])


def theta_max(p):
    return mp.atan(p["mu"] + 1 / p["dilatancy"])


def K_of(p, theta):
    return 1 - p["dilatancy"] * (mp.tan(theta) - p["mu"])


def s_of(p, theta):
    return mp.sin(theta) - p["mu"] * mp.cos(theta)


def check_theta(p, theta):
    if not (theta_min(p) < theta < theta_max(p)):
        raise DomainError("theta outside (theta_min, theta_max)")


def rel_diff(a, b):
    a, b = mpf(a), mpf(b)
    scale = max(abs(a), abs(b))
    return mpf(0) if scale == 0 else abs(a - b) / scale


def case_line(case):
    return json.dumps(case, separators=(", ", ": "))
