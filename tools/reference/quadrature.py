#!/usr/bin/env python3
"""40-digit reference values for granshear's quadrature tests.

Writes ``tests/data/quad_reference.json`` (path found from this file's location, so
run it from anywhere: ``python3 tools/reference/quadrature.py``). Needs mpmath 1.3.0.

How the values are made independent of the Rust code
----------------------------------------------------
* ``mp.dps = 40``. Every endpoint and every constant of an integrand is a Python
  float converted exactly with ``mpf(float)``, so the reference is the integral of
  exactly the integrand the Rust test evaluates (the Rust side rounds only inside
  its own arithmetic).
* Each value is computed twice, by two routes, and the script aborts if they
  differ by more than 1e-34 relative:
  - ``closed``: a closed form or a fast series (polylog-type series, Fresnel
    integral, incomplete gamma, Si), when there is one;
  - ``quad``: ``mpmath.quad`` (tanh-sinh) with the interval split at points that
    cluster toward the singular ends, or, for integrals without a closed form,
    a second ``mpmath.quad`` after a substitution that removes the singularity
    (Gauss-Legendre on the smooth transformed integrand).
* The value written is the 40-digit decimal string, plus ``hi`` = the nearest
  double and ``lo`` = the double nearest to value - hi, so a test can measure
  errors far below one ulp of the value.

Schema: {"generator", "mpmath_dps", "cases": [{"name", "a", "b" (strings that
Rust's f64::from_str parses, "inf" allowed), "value", "hi", "lo", "routes",
"agreement", "definition"}]}.
"""
import json
import os
import sys

import mpmath
from mpmath import mp, mpf

assert mpmath.__version__ == "1.3.0", mpmath.__version__
mp.dps = 40
AGREE = mpf(10) ** -34


def F(x):
    """Exact conversion of a Python float."""
    return mpf(float(x))


def geometric_splits(a, b, side, n=12):
    """Points between a and b that approach the singular end(s) geometrically."""
    a, b = mpf(a), mpf(b)
    pts = []
    w = b - a
    for k in range(1, n):
        d = w * mpf(10) ** (-3 * k)
        if side in ("a", "both"):
            pts.append(a + d)
        if side in ("b", "both"):
            pts.append(b - d)
    pts.append((a + b) / 2)
    return [a] + sorted(set(pts)) + [b]


def tsquad(f, a, b, side):
    return mp.quad(f, geometric_splits(a, b, side), maxdegree=10)


def two_sided(f_x, g_y, a, b):
    """int_a^b f = int_a^m f_x(x) dx + int_0^{b-m} g_y(y) dy with g_y(y) = f(b - y)
    written in y, so that nodes near b keep their distance to b exactly (in x they
    would round onto b at 40 digits)."""
    a, b = mpf(a), mpf(b)
    m = (a + b) / 2
    return tsquad(f_x, a, m, "a") + tsquad(g_y, 0, b - m, "a")


def series(term, n_max=400):
    s = mpf(0)
    for n in range(n_max):
        t = term(n)
        s += t
        if abs(t) < mpf(10) ** -50 * abs(s):
            return s
    raise RuntimeError("series did not converge")


cases = []


def add(name, a, b, definition, routes):
    vals = {k: mpf(v) for k, v in routes.items()}
    ref = list(vals.values())[0]
    worst = max(abs(v - ref) / abs(ref) for v in vals.values())
    if worst > AGREE:
        sys.exit(f"{name}: routes disagree: {vals} (rel {worst})")
    hi = float(ref)
    lo = float(ref - mpf(hi))
    cases.append({
        "name": name, "a": repr(float(a)) if a != mpmath.inf else "inf",
        "b": repr(float(b)) if b != mpmath.inf else "inf",
        "value": mpmath.nstr(ref, 40, min_fixed=1, max_fixed=0),
        "hi": repr(hi), "lo": repr(lo),
        "routes": sorted(vals.keys()), "agreement": mpmath.nstr(worst, 3),
        "definition": definition,
    })


# The two heap integrals of the model: 1/(A - B t) = sum_n B^n t^n / A^(n+1) and
# int_0^1 t^n (-ln t)^p dt = Gamma(p+1)/(n+1)^(p+1).
A, B = F(0.65), F(0.15)
for p, name in ((mpf(1) / 2, "heap_sqrt_log"), (mpf(3) / 2, "heap_log_pow_1_5")):
    closed = series(lambda n: mp.gamma(p + 1) * B ** n / A ** (n + 1) / (n + 1) ** (p + 1))
    quad = two_sided(lambda t: (-mp.log(t)) ** p / (A - B * t),
                     lambda y: (-mp.log1p(-y)) ** p / (A - B * (1 - y)), 0, 1)
    add(name, 0.0, 1.0, f"int_0^1 (-ln t)^{p} / (0.65 - 0.15 t) dt",
        {"closed": closed, "quad": quad})

add("cos_over_sqrt", 0.0, 1.0, "int_0^1 cos(x)/sqrt(x) dx",
    {"closed": mp.sqrt(2 * mp.pi) * mp.fresnelc(mp.sqrt(2 / mp.pi)),
     "quad": tsquad(lambda x: mp.cos(x) / mp.sqrt(x), 0, 1, "a")})
add("quarter_circle", 0.0, 1.0, "int_0^1 sqrt(1 - x^2) dx",
    {"closed": mp.pi / 4, "quad": two_sided(lambda x: mp.sqrt(1 - x * x), lambda y: mp.sqrt(y * (2 - y)), 0, 1)})
add("log_log", 0.0, 1.0, "int_0^1 ln(x) ln(1 - x) dx",
    {"closed": 2 - mp.pi ** 2 / 6,
     "quad": two_sided(lambda x: mp.log(x) * mp.log1p(-x), lambda y: mp.log1p(-y) * mp.log(y), 0, 1)})
P09 = F(-0.9)
add("power_m0_9", 0.0, 1.0, "int_0^1 x^-0.9 dx",
    # x = e^-y turns the algebraic singularity into a slowly decaying exponential,
    # which mp.quad maps to [0, inf) by itself; tanh-sinh in x would need nodes
    # closer than 1e-400 to 0.
    {"closed": 1 / (P09 + 1), "substituted": mp.quad(lambda y: mp.exp(-(1 + P09) * y), [0, 10, 100, mpmath.inf])})
add("log_over_sqrt", 0.0, 1.0, "int_0^1 ln(x)/sqrt(x) dx",
    {"closed": mpf(-4), "quad": tsquad(lambda x: mp.log(x) / mp.sqrt(x), 0, 1, "a")})
add("inv_sqrt_both_ends", 0.0, 1.0, "int_0^1 1/sqrt(x (1 - x)) dx",
    {"closed": mp.pi, "quad": two_sided(lambda x: 1 / mp.sqrt(x * (1 - x)), lambda y: 1 / mp.sqrt(y * (1 - y)), 0, 1)})
add("exp_0_3", 0.0, 3.0, "int_0^3 e^x dx",
    {"closed": mp.e ** 3 - 1, "quad": mp.quad(mp.exp, [0, 3])})
C25 = F(25.0)
add("runge", -1.0, 1.0, "int_-1^1 1/(1 + 25 x^2) dx",
    {"closed": 2 * mp.atan(5) / 5, "quad": mp.quad(lambda x: 1 / (1 + C25 * x * x), [-1, 0, 1])})
add("one_over_one_plus_x", 0.0, 1.0, "int_0^1 1/(1 + x) dx",
    {"closed": mp.log(2), "quad": mp.quad(lambda x: 1 / (1 + x), [0, 1])})
add("gauss_3", -3.0, 3.0, "int_-3^3 exp(-x^2) dx",
    {"closed": mp.sqrt(mp.pi) * mp.erf(3), "quad": mp.quad(lambda x: mp.exp(-x * x), [-3, 0, 3])})
K10 = F(10.0)
add("log_cos_10x", 0.0, 1.0, "int_0^1 ln(x) cos(10 x) dx (sign changes, cancellation)",
    {"closed": -mp.si(K10) / K10,
     "quad": tsquad(lambda x: mp.log(x) * mp.cos(K10 * x), 0, 1, "a")})

# sqrt(ln(u0/u)) on [u0 1e-12, u0]: with u = u0 s, s0 = a/u0, and s = e^-y this is
# u0 * lower_gamma(3/2, -ln s0) minus nothing (the lower end is regular).
U0 = F(2.5)
a_u = F(2.5 * 1e-12)
s0 = a_u / U0
add("sqrt_log_ratio", float(a_u), 2.5, "int_{u0 1e-12}^{u0} sqrt(ln(u0/u)) du, u0 = 2.5",
    {"closed": U0 * mp.gammainc(mpf(3) / 2, 0, -mp.log(s0)),
     "quad": two_sided(lambda u: mp.sqrt(mp.log(U0 / u)), lambda y: mp.sqrt(-mp.log1p(-y / U0)), a_u, U0)})

# A log singularity at phi -> phi_M. The second route substitutes u = phi_M - phi =
# W e^-y (W = phi_M - 0.3), making the integrand smooth and exponentially decaying
# in y, integrated by Gauss-Legendre on [0, 130].
PHIM, PHI0 = F(0.636), F(0.3)
W = PHIM - PHI0
g_phi = lambda u: -mp.log(u / PHIM) / (1 - PHIM + u)
add("phi_log", 0.3, 0.636, "int_0.3^phi_M -ln((phi_M - phi)/phi_M)/(1 - phi) dphi, phi_M = 0.636",
    {"quad": two_sided(lambda phi: -mp.log((PHIM - phi) / PHIM) / (1 - phi), lambda y: g_phi(y), PHI0, PHIM),
     "substituted": mp.quad(lambda y: g_phi(W * mp.exp(-y)) * W * mp.exp(-y),
                            mp.linspace(0, 130, 27), method="gauss-legendre")})

# e^-x sqrt(2 - x) on [0, 2]: y = 2 - x = v^2 gives 2 e^-2 int_0^sqrt2 v^2 e^{v^2} dv,
# smooth, Gauss-Legendre.
add("sqrt_zero_exp", 0.0, 2.0, "int_0^2 e^-x sqrt(2 - x) dx",
    {"quad": two_sided(lambda x: mp.exp(-x) * mp.sqrt(2 - x), lambda y: mp.exp(y - 2) * mp.sqrt(y), 0, 2),
     "substituted": 2 * mp.exp(-2) * mp.quad(lambda v: v * v * mp.exp(v * v),
                                             [0, mp.sqrt(2)], method="gauss-legendre")})

# 1/sqrt(x - a) on a short interval far from the origin: x - a by subtraction would
# lose 6 digits; the integrand must use the distance it is given.
a_off, b_off = 1000.0, 1000.001
add("offset_inv_sqrt", a_off, b_off, "int_1000^1000.001 1/sqrt(x - 1000) dx",
    {"closed": 2 * mp.sqrt(F(b_off) - F(a_off)),
     "quad": tsquad(lambda y: 1 / mp.sqrt(y), 0, F(b_off) - F(a_off), "a")})

# Semi-infinite.
# x = v^2 removes the 1/sqrt singularity for the quad route.
add("semi_exp_over_sqrt", 0.0, mpmath.inf, "int_0^inf e^-x / sqrt(x) dx",
    {"closed": mp.sqrt(mp.pi), "quad": 2 * mp.quad(lambda v: mp.exp(-v * v), [0, 1, 3, 10, mpmath.inf])})
add("semi_lorentz", 0.0, mpmath.inf, "int_0^inf 1/(1 + x^2) dx",
    {"closed": mp.pi / 2, "quad": mp.quad(lambda x: 1 / (1 + x * x), [0, 1, mpmath.inf])})
add("semi_log_over_square", 1.0, mpmath.inf, "int_1^inf ln(x)/x^2 dx",
    {"closed": mpf(1), "quad": mp.quad(lambda x: mp.log(x) / x ** 2, [1, 10, mpmath.inf])})
L3 = F(0.3)
prof = lambda z: mp.exp(-z / L3) * mp.log1p(z) / mp.sqrt(z)
add("semi_depth_profile", 0.0, mpmath.inf, "int_0^inf e^(-z/0.3) ln(1 + z)/sqrt(z) dz",
    {"quad": mp.quad(prof, [0, 1e-6, 1e-3, 0.3, 3, 30, mpmath.inf]),
     # z = v^2: 2 int_0^inf e^(-v^2/0.3) ln(1 + v^2) dv, smooth (Gauss-Legendre).
     "substituted": 2 * mp.quad(lambda v: mp.exp(-v * v / L3) * mp.log1p(v * v),
                                mp.linspace(0, 12, 25), method="gauss-legendre")})

here = os.path.dirname(os.path.abspath(__file__))
out = os.path.join(here, "..", "..", "tests", "data", "quad_reference.json")
with open(out, "w") as fh:
    json.dump({"generator": "tools/reference/quadrature.py", "mpmath_dps": mp.dps,
               "cases": cases}, fh, indent=1)
    fh.write("\n")
for c in cases:
    print(f"{c['name']:24s} {c['value']}  routes {c['routes']} agree {c['agreement']}")
