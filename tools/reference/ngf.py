#!/usr/bin/env python3
"""Reference values for the nonlocal granular fluidity (NGF) on the rough incline.

Writes tests/data/ngf_incline.json, read by tests/ngf.rs. mpmath at 40 digits. Each value is
computed by two independent routes, which must agree to 1e-25 before it is written:

* route 1, the erf/erfi closed form of variation of parameters (docs/ngf.md), evaluated
  directly in mpmath (erfi and e^{h/xi} are harmless at 40+ digits and arbitrary exponents;
  the working precision is raised by the digits the small-h/xi cancellation costs);
* route 2, a Green's-function quadrature: g(t) = int_0^h G(t,s) g_loc(s) ds / xi^2 with
  G(t,s) = xi cosh(t_</xi) sinh((h - t_>)/xi)/cosh(h/xi) (Neumann at the surface, Dirichlet
  at the base), so V(z) = mu int_z^h g dt and Q = phi mu int_0^h t g dt become single
  quadratures over s of g_loc(s) against the analytically integrated kernel.

Also written: h_stop = (pi/2) xi(tan theta), the dynamic form's onset (docs/MODEL.md),
from mpmath's xi. (The dynamic form's flowing state: tools/reference/ngf_dynamic.py.)

Grain units (D = g = rho_p = 1). Inputs are binary64 numbers taken exactly.
Run from the repository root: python3 tools/reference/ngf.py (a few minutes).
"""

import json
import os

from mpmath import mp, mpf

from reference_common import NGF_GLASS, NGF_WIDE

mp.dps = 40
OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests", "data")
GENERATOR = "tools/reference/ngf.py"

GLASS = dict(NGF_GLASS, ngf_form="steady")
WIDE = dict(NGF_WIDE, ngf_form="steady")
SETS = [("glass", GLASS), ("wide", WIDE)]


def xi_of(p, mu):
    ms, m2 = mpf(p["mu_s"]), mpf(p["mu_2"])
    return mpf(p["ngf_a"]) * mp.sqrt((m2 - mu) / ((m2 - ms) * abs(mu - ms)))


def incline(p, theta):
    """mu = tan theta, xi, c (g_loc = c sqrt z) and the velocity scale mu c."""
    th = mpf(theta)
    mu = mp.tan(th)
    ms, m2, i0, phi = (mpf(p[k]) for k in ("mu_s", "mu_2", "i0", "phi"))
    inertial = i0 * (mu - ms) / (m2 - mu)
    c = inertial * mp.sqrt(phi * mp.cos(th)) / mu
    return mu, xi_of(p, mu), c


# Route 1: the erf/erfi closed form.
def j_plus(y):  # int_0^y e^{y-u} sqrt(u) du
    return mp.exp(y) * mp.sqrt(mp.pi) / 2 * mp.erf(mp.sqrt(y)) - mp.sqrt(y)


def j_minus(y):  # int_0^y e^{-(y-u)} sqrt(u) du
    return mp.sqrt(y) - mp.exp(-y) * mp.sqrt(mp.pi) / 2 * mp.erfi(mp.sqrt(y))


def ss(y):
    return (j_plus(y) - j_minus(y)) / 2


def sc(y):
    return (j_plus(y) + j_minus(y)) / 2


def cosh_integral(X):
    """int_0^X cosh(u) sqrt(u) du, arranged so that no e^X cancels."""
    r = mp.sqrt(X)
    return (r * mp.exp(X) - mp.sqrt(mp.pi) / 2 * mp.erfi(r) + mp.sqrt(mp.pi) / 2 * mp.erf(r) - r * mp.exp(-X)) / 2


def closed(p, theta, h, z=None):
    mu, xi, c = incline(p, theta)
    X = mpf(h) / xi
    if z is None:
        with mp.workdps(80):
            b1 = cosh_integral(X) / mp.cosh(X)
            v0 = mp.mpf(2) / 3 * X ** mp.mpf(1.5) - b1
            q = mp.mpf(2) / 5 * X ** mp.mpf(2.5) - X * b1 + ss(X) / mp.cosh(X)
            return +(mu * c * xi ** 1.5 * v0), +(mpf(p["phi"]) * mu * c * xi ** 2.5 * q)
    # The profile's terms cancel to e^{-X}: carry the digits that costs.
    with mp.workdps(80 + int(0.45 * float(X))):
        x = mpf(z) / xi
        tc = lambda y: sc(y) - mp.mpf(2) / 3 * y ** mp.mpf(1.5)  # noqa: E731
        v = ss(X) * (mp.sinh(X) - mp.sinh(x)) / mp.cosh(X) - (tc(X) - tc(x))
        return +(mu * c * xi ** 1.5 * v)


# Route 2: Green's-function quadrature.
def kernel_v(s, z, h, xi):
    """K(z,s)/xi^2 = int_z^h G(t,s) dt / xi^2."""
    C = mp.cosh(h / xi)
    if s <= z:
        return mp.cosh(s / xi) * (mp.cosh((h - z) / xi) - 1) / C
    return (C - mp.sinh((h - s) / xi) * mp.sinh(z / xi) - mp.cosh(s / xi)) / C


def kernel_q(s, h, xi):
    """int_0^h t G(t,s) dt / xi^2."""
    C = mp.cosh(h / xi)
    # int_0^s t cosh(t/xi) dt = xi s sinh(s/xi) - xi^2 (cosh(s/xi) - 1)
    a = xi * s * mp.sinh(s / xi) - xi ** 2 * (mp.cosh(s / xi) - 1)
    # int_s^h t sinh((h-t)/xi) dt = [-xi t cosh((h-t)/xi) - xi^2 sinh((h-t)/xi)]_s^h
    b = (-xi * h) - (-xi * s * mp.cosh((h - s) / xi) - xi ** 2 * mp.sinh((h - s) / xi))
    return (a * mp.sinh((h - s) / xi) + b * mp.cosh(s / xi)) / (C * xi)


def breakpoints(h, xi, z=None):
    pts = {mpf(0), mpf(h)}
    for k in (1, 4, 16, 64):
        for at in (k * xi, h - k * xi):
            if 0 < at < h:
                pts.add(at)
    if z is not None and 0 < z < h:
        pts.add(mpf(z))
        for k in (1, 4, 16):
            for at in (z - k * xi, z + k * xi):
                if 0 < at < h:
                    pts.add(at)
    return sorted(pts)


def green(p, theta, h, z=None):
    mu, xi, c = incline(p, theta)
    h = mpf(h)
    if z is None:
        v0 = mu * c * mp.quad(lambda s: mp.sqrt(s) * kernel_v(s, mpf(0), h, xi), breakpoints(h, xi))
        q = mpf(p["phi"]) * mu * c * mp.quad(lambda s: mp.sqrt(s) * kernel_q(s, h, xi), breakpoints(h, xi))
        return v0, q
    z = mpf(z)
    return mu * c * mp.quad(lambda s: mp.sqrt(s) * kernel_v(s, z, h, xi), breakpoints(h, xi, z))


def condition(f, p, theta, h, z=None):
    """Sum of |x d ln f/dx| over theta, h, z and the parameters (forward differences of
    route 1 at a relative step 1e-25, at 80+ digits): a double evaluation lands within about
    cond * 1.1e-16 of the value."""
    base = f(p, theta, h, z)
    total = mpf(0)
    delta = mpf(10) ** -25
    args = dict(theta=mpf(theta), h=mpf(h), z=None if z is None else mpf(z))
    for key in ("theta", "h", "z"):
        if args[key] is None or args[key] == 0:
            continue
        moved = dict(args, **{key: args[key] * (1 + delta)})
        total += abs((f(p, moved["theta"], moved["h"], moved["z"]) - base) / (delta * base))
    for key in ("mu_s", "mu_2", "i0", "ngf_a"):
        moved = dict(p, **{key: mpf(p[key]) * (1 + delta)})
        total += abs((f(moved, args["theta"], args["h"], args["z"]) - base) / (delta * base))
    return float(total)


def agree(a, b, what):
    assert abs(a - b) <= mpf(10) ** -25 * abs(a), (what, a, b)


def theta_grid(p):
    lo, hi = mp.atan(p["mu_s"]), mp.atan(p["mu_2"])
    return [("just above atan mu_s", float(lo + mpf("1e-6"))), ("low", float(lo + (hi - lo) / 10)),
            ("middle", float((lo + hi) / 2)), ("high", float(hi - (hi - lo) / 20))]


RATIOS = [1e-3, 0.05, 0.5, 1.4999, 1.5001, 3.0, 12.0, 100.0, 1e4, 1e6]


def incline_cases():
    cases = []
    for set_name, p in SETS:
        for label, theta in theta_grid(p):
            _, xi, _ = incline(p, theta)
            for ratio in RATIOS:
                h = float(ratio * xi)
                if h > 1e12 or h < 1e-9:
                    continue
                v0, q = closed(p, theta, h)
                g0, gq = green(p, theta, h)
                agree(v0, g0, ("v0", set_name, theta, h))
                agree(q, gq, ("q", set_name, theta, h))
                note = f"{label}, h/xi = {ratio:g}"
                base = dict(set=set_name, params=p, note=note)
                c0 = condition(lambda *a: closed(*a[:3])[0], p, theta, h)
                cq = condition(lambda *a: closed(*a[:3])[1], p, theta, h)
                cases.append(dict(base, quantity="ngf-plate-surface-velocity",
                                  inputs=dict(theta=theta, h=h), value=float(v0), cond=c0))
                cases.append(dict(base, quantity="ngf-plate-flux", inputs=dict(theta=theta, h=h), value=float(q),
                                  cond=cq))
                print(set_name, label, ratio, flush=True)
                if ratio > 200:
                    continue  # route 1 of the profile carries 0.45 h/xi digits: too slow beyond
                for frac in (0.1, 0.5, 0.9):
                    z = float(frac * h)
                    v = closed(p, theta, h, z)
                    agree(v, green(p, theta, h, z), ("v", set_name, theta, h, z))
                    cases.append(dict(base, quantity="ngf-plate-velocity",
                                      inputs=dict(theta=theta, h=h, z=z), value=float(v),
                                      cond=condition(closed, p, theta, h, z), note=note + f", z/h = {frac}"))
    return cases


def h_stop_cases():
    cases = []
    for set_name, p in SETS:
        for label, theta in theta_grid(p):
            _, xi, _ = incline(p, theta)
            cases.append(dict(set=set_name, params=p, quantity="ngf-h-stop", inputs=dict(theta=theta),
                              value=float(mp.pi / 2 * xi), note=label,
                              cond=condition(lambda q, t, h, z: mp.pi / 2 * incline(q, t)[1], p, theta, 1.0)))
    return cases


def write(name, cases):
    doc = {"generator": GENERATOR, "mp_dps": mp.dps, "cases": cases}
    path = os.path.join(OUT, name)
    with open(path, "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")
    print(f"wrote {len(cases)} cases to tests/data/{name}")


def main():
    write("ngf_incline.json", incline_cases() + h_stop_cases())


if __name__ == "__main__":
    main()
