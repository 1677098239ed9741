"""Helpers of the paper's model shared by the reference generators.

Pure functions of the parameter dict ``p`` (keys phi_m, phi_max, f0, mu_t0, mu,
dilatancy) in mpmath arithmetic. This module sets no precision: each generator sets its
own ``mp.dps`` before computing.
"""

import json
import os

from mpmath import mp, mpf

# Where the generators write: the crate's tests/data.
OUT_DIR = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests", "data"))

PARAM_KEYS = ("phi_m", "phi_max", "f0", "mu_t0", "mu", "dilatancy")

# The nonlocal fluidity's two parameter sets (ngf.py, ngf_dynamic.py, ngf_confined.py):
# glass beads (Jop's local law, Henann & Kamrin's A) and a wide set; each generator adds its
# ngf_form. tan 20.9° and tan 32.76° are rounded from 40 digits, whatever the caller's dps.
with mp.workdps(40):
    NGF_GLASS = dict(mu_s=float(mp.tan(mp.radians(20.9))), mu_2=float(mp.tan(mp.radians(32.76))), i0=0.279,
                     phi=0.6, ngf_a=0.48)
NGF_WIDE = dict(mu_s=0.38, mu_2=0.64, i0=0.3, phi=1.0, ngf_a=1.1)

# The parameter sets every generator covers (closed_forms.py adds a loose one).
SETS = [
    ("3d", dict(phi_m=0.5, phi_max=0.65, f0=1.0, mu_t0=1.0, mu=0.36, dilatancy=4.7)),
    ("2d", dict(phi_m=0.7, phi_max=0.8, f0=1.0, mu_t0=1.0, mu=0.36, dilatancy=4.7)),
    ("wide", dict(phi_m=0.3, phi_max=0.9, f0=2.5, mu_t0=0.4, mu=0.6, dilatancy=1.3)),
]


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


def central_differences(fn, p, x, deps, step):
    """The samples of a central-difference condition number: for each input of ``x`` (in
    sorted order), then each parameter named in ``deps``, that is nonzero, yields
    ``(base, h, fn(+h), fn(-h))`` with ``h = |base| step`` and ``fn(p, x)`` evaluated with
    that one value moved by +h and -h. ``step`` is passed by the caller (each generator
    has its own, and audit.py replaces them)."""
    for where, key in [("x", k) for k in sorted(x)] + [("p", k) for k in deps]:
        base = x[key] if where == "x" else p[key]
        if base == 0:
            continue
        h = abs(base) * step
        outs = []
        for sign in (1, -1):
            p2, x2 = dict(p), dict(x)
            (x2 if where == "x" else p2)[key] = base + sign * h
            outs.append(fn(p2, x2))
        yield base, h, outs[0], outs[1]


def write_cases(path, name, generator, dps, definition, cases):
    """Writes the reference file of quantity ``name`` to ``path`` (one case a line, so
    diffs stay readable) and returns ``(path, size in characters)``."""
    lines = ['{"quantity": %s, "generator": %s, "mpmath_dps": %d,'
             % (json.dumps(name), json.dumps(generator), dps),
             ' "definition": %s,' % json.dumps(definition),
             ' "cases": [']
    lines += ["  " + case_line(c) + ("," if i + 1 < len(cases) else "")
              for i, c in enumerate(cases)]
    lines.append(" ]}")
    text = "\n".join(lines) + "\n"
    json.loads(text)  # well-formed
    with open(path, "w", encoding="utf-8", newline="\n") as fh:
        fh.write(text)
    return path, len(text)
