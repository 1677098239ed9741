#!/usr/bin/env python3
"""Reference values for granshear::special (polylog, zeta, log-power integral, tan).

Computed with mpmath 1.3.0 at mp.dps = 50 (pip install mpmath==1.3.0) and
written to tests/data/special_*.json, relative to the crate root:

    python3 tools/reference/special_functions.py [crate_root]

A run takes about 6 minutes (mostly the 1420 quadratures of the polylog
cross-check) and is deterministic: a second run gives byte-identical files.
It stops with an AssertionError if any cross-check below fails.

Every input is a binary64 number, taken exactly by mpmath. Every number in the
JSON files is a *string* holding Python's repr of a float (shortest
round-trip form), so that the Rust tests parse it with `str::parse::<f64>`,
which rounds correctly; serde_json's default float parser may be off by an ulp,
too much for a reference value. Double-double values are pairs [hi, lo] with
hi = float(v) and lo = float(v - hi).

Independent checks made here before anything is written:
  * polylog: mp.polylog is compared, for every (s, x), with the integral
    Li_s(x) = x/Gamma(s) * int_0^inf u^(s-1) e^(-u) / (1 - x e^(-u)) du
    (mp.quad, with breakpoints resolving the u ~ 1 - x scale);
  * log-power integral: mp.quad of int_0^1 (-ln t)^a / (1 - x t) dt,
    after t = e^(-u), against Gamma(a+1) Li_{a+1}(x) / x;
  * zeta: mp.zeta against the functional equation at s < 0 and against
    eta(s)/(1 - 2^(1-s)) (eta by mp.nsum's alternating-series acceleration)
    at s > 0;
  * tan: against mp.sin/mp.cos.
"""

import json
import os
import random
import sys

import mpmath
from mpmath import mp, mpf

mp.dps = 50
assert mpmath.__version__ == "1.3.0", mpmath.__version__

ROOT = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..")
OUT = os.path.join(ROOT, "tests", "data")
SEED = 20240611


def f(v):
    """A float (or mpf, rounded to nearest) as its repr string."""
    return repr(float(v))


def dd(v):
    hi = float(v)
    lo = float(v - mpf(hi))
    return [repr(hi), repr(lo)]


def rel(a, b):
    return abs(a - b) / abs(b) if b != 0 else abs(a)


def breakpoints(x):
    """Quadrature breakpoints in u for int_0^inf u^a e^-u/(1 - x e^-u) du."""
    pts = [mpf(0)]
    if x > 0:
        gap = 1 - mpf(x)  # the integrand varies on the scale u ~ 1 - x near 0
        scale = gap
        while scale < 1:
            pts.append(scale)
            scale *= 10
    pts += [mpf(1), mpf(4), mpf(16), mpf(64), mp.inf]
    return pts


def u_integral(a, x):
    """int_0^inf u^a e^-u / (1 - x e^-u) du = int_0^1 (-ln t)^a/(1 - x t) dt.

    With u = v^(1/(a+1)) the factor u^a du becomes dv/(a+1): the integrand is
    then bounded at 0 also for a < 0, where tanh-sinh alone loses digits
    against the 1/(u + 1 - x) peak when x is within 1e-12 of 1.
    """
    a = mpf(a)
    x = mpf(x)
    p = 1 / (a + 1)

    def g(v):
        u = v**p
        return mp.exp(-u) / (1 - x * mp.exp(-u))

    return p * mp.quad(g, [b ** (a + 1) for b in breakpoints(x)])


def li(s, x):
    """mp.polylog, except s = 1, where mpmath's -ln(1 - x) loses all digits
    for tiny x (1 - 1e-300 rounds to 1 at 50 digits)."""
    s = mpf(s)
    x = mpf(x)
    return -mp.log1p(-x) if s == 1 else mp.polylog(s, x)


def write(name, payload):
    path = os.path.join(OUT, name)
    with open(path, "w") as fh:
        json.dump(payload, fh, indent=1)
        fh.write("\n")
    print("wrote", path, file=sys.stderr)


# ---------------------------------------------------------------- polylog
def polylog_data(rng):
    s_main = [0.5, 1.0, 1.5, 2.0, 2.5, 3.5]
    # Orders near integers, between, and large: the cancellation-prone cases
    # of the expansion about x = 1, and the branch thresholds.
    s_extra = [0.75, 1.0000001, 1.25, 1.999999, 2.000001, 2.2, 3.0, 3.0001, 4.9, 5.0, 7.3, 12.5, 16.0, 20.0]
    x_fixed = [1e-300, 1e-12, 1e-3, 0.1, 0.2307692307692308, 0.125, 0.3, 0.49, 0.5, 0.51,
               0.7, 0.9, 0.99, 0.999, 1 - 1e-6, 1 - 1e-12]
    x_random = ([rng.random() for _ in range(20)]
                + [10 ** -rng.uniform(0, 12) for _ in range(15)]
                + [1 - 10 ** -rng.uniform(0, 12) for _ in range(15)])
    x_negative = [-1e-10, -0.1, -0.3, -0.49, -0.5]
    points = []
    for s in s_main + s_extra:
        xs = x_fixed + x_random + x_negative
        for x in xs:
            v = li(s, x)
            check = mpf(x) / mp.gamma(s) * u_integral(mpf(s) - 1, x)
            assert rel(v, check) < mpf(10) ** -30, (s, x, v, check)
            points.append({"s": f(s), "x": f(x), "li": f(v), "li_over_x": f(v / mpf(x))})
    write("special_polylog.json", {
        "description": "Li_s(x) and Li_s(x)/x at mp.dps = 50 (mpmath 1.3.0), cross-checked "
                       "against the Bose integral by mp.quad to 1e-30; 'random' holds further "
                       "seeded (s, x) pairs from mp.polylog alone; numbers are repr strings",
        "generator": "tools/reference/special_functions.py",
        "points": points,
        "random": random_polylog(rng),
    })


def random_polylog(rng):
    """Seeded (s, x) over the whole domain, weighted to the hard places: x near the
    branch switch (0.55-0.85) and near 1, s near integers and half-integers."""
    out = []
    for _ in range(1500):
        r = rng.random()
        if r < 0.35:
            s = rng.uniform(0.5, 4.0)
        elif r < 0.6:
            s = max(0.5, round(rng.uniform(0.5, 12.0) * 2) / 2 + rng.choice([0, 1e-12, -1e-9, 1e-6, -1e-4, 1e-2]))
        elif r < 0.8:
            s = rng.uniform(4.0, 20.0)
        else:
            s = rng.choice([1.5, 2.5])
        q = rng.random()
        if q < 0.4:
            x = rng.uniform(0.3, 0.95)
        elif q < 0.6:
            x = 1 - 10 ** -rng.uniform(0, 15)
        elif q < 0.8:
            x = rng.uniform(-0.5, 0.3)
        else:
            x = 10 ** -rng.uniform(0, 300)
        out.append({"s": f(s), "x": f(x), "li": f(li(s, x))})
    return out


# ---------------------------------------------------------------- log-power integral
def log_power_data():
    a_values = [0.5, 1.5, 0.0, 1.0, 2.2, 4.0, -0.5]
    x_values = [0.0, 1e-300, 1e-12, 1e-3, 0.1, 0.125, 0.2307692307692308, 0.3, 0.49, 0.5, 0.51,
                0.7, 0.9, 0.99, 0.999, 1 - 1e-6, 1 - 1e-12, -0.3, -0.5]
    points = []
    for a in a_values:
        for x in x_values:
            quad = u_integral(a, x)
            s = mpf(a) + 1  # exact: a + 1 in binary64 would round for some a
            if x == 0:
                formula = mp.gamma(s)
            else:
                formula = mp.gamma(s) * li(s, x) / mpf(x)
            diff = rel(quad, formula)
            assert diff < mpf(10) ** -35, (a, x, quad, formula)
            points.append({"a": f(a), "x": f(x), "value": f(formula),
                           "quad_vs_formula": mp.nstr(diff, 3)})
    rng = random.Random(SEED + 1)
    random_points = []
    for _ in range(800):
        a = rng.choice([0.5, 1.5, rng.uniform(-0.5, 4.0), rng.uniform(4.0, 30.0)])
        x = rng.choice([rng.uniform(-0.5, 1.0), 1 - 10 ** -rng.uniform(0, 15), 10 ** -rng.uniform(0, 300)])
        s = mpf(a) + 1
        random_points.append({"a": f(a), "x": f(x), "value": f(mp.gamma(s) * li(s, x) / mpf(x))})
    write("special_log_power_integral.json", {
        "description": "I_a(x) = int_0^1 (-ln t)^a/(1-x t) dt = Gamma(a+1) Li_{a+1}(x)/x at "
                       "mp.dps = 50; quad_vs_formula is the relative difference of the two routes; "
                       "'random' holds further seeded (a, x) by the formula alone",
        "generator": "tools/reference/special_functions.py",
        "points": points,
        "random": random_points,
    })


# ---------------------------------------------------------------- zeta
def zeta_data():
    grid = [-40 + 0.25 * i for i in range(401)]
    extra = [1 - 1e-8, 1 + 1e-8, 1 - 1e-3, 1 + 1e-3, 1e-10, -1e-10, 0.1, 0.3, 0.4999, 0.5001,
             1.4999, 1.5001, -0.4999, -0.5001, -2 + 1e-6, -2 - 1e-6, -39.9, 63.9, 64.0,
             0.123456789, 2.718281828459045, 3.141592653589793, -7.7, -33.3]
    points = []
    for s in grid + extra:
        if s == 1:
            continue
        v = mp.zeta(mpf(s))
        if s < 0:
            z = mpf(s)
            fe = 2 * (2 * mp.pi) ** (z - 1) * mp.sinpi(z / 2) * mp.gamma(1 - z) * mp.zeta(1 - z)
            assert abs(v - fe) <= mpf(10) ** -40 * max(abs(v), 1), (s, v, fe)
        else:
            # Dirichlet eta by accelerated alternating series: independent of mp.zeta.
            eta = mp.nsum(lambda n: (-1) ** (n - 1) * n ** -mpf(s), [1, mp.inf], method="alternating")
            if s != 0:
                ser = eta / (1 - mpf(2) ** (1 - mpf(s)))
                assert rel(v, ser) < mpf(10) ** -40, (s, v, ser)
        points.append({"s": f(s), "zeta": f(v)})
    rng = random.Random(SEED + 2)
    random_points = [{"s": f(s), "zeta": f(mp.zeta(mpf(s)))}
                     for s in (rng.uniform(-40.0, 60.0) for _ in range(1000))]
    write("special_zeta.json", {
        "description": "Riemann zeta at mp.dps = 50 (mpmath 1.3.0); exact zeros at s = -2, -4, ...; "
                       "'random' holds further seeded s in [-40, 60] from mp.zeta alone",
        "generator": "tools/reference/special_functions.py",
        "points": points,
        "random": random_points,
    })


# ---------------------------------------------------------------- tan, sin, cos
def tan_data(rng):
    half_pi = 1.5707963267948966  # the last float below pi/2
    c = 0.36 + 1 / 4.7
    theta = float(mp.atan(mpf(c)))

    def nextafter(x, k):
        import math
        for _ in range(abs(k)):
            x = math.nextafter(x, math.inf if k > 0 else -math.inf)
        return x

    near_root = [nextafter(theta, k) for k in range(-3, 4)]
    xs = [1e-300, 1e-100, 1e-20, 1e-8, 1e-4, 1e-2, 0.7853981633974483, 0.5235987755982988,
          1.0471975511965976, half_pi, nextafter(half_pi, -1), nextafter(half_pi, -2),
          nextafter(half_pi, -1000), half_pi - 1e-8, half_pi - 1e-4, 0.7853981633974482,
          0.7853981633974484] + near_root
    while len(xs) < 100:
        xs.append(rng.uniform(0, half_pi))
    points = []
    for x in xs:
        assert 0 < x <= half_pi
        sx, cx, tx = mp.sin(mpf(x)), mp.cos(mpf(x)), mp.tan(mpf(x))
        assert rel(tx, sx / cx) < mpf(10) ** -45
        points.append({"x": f(x), "sin": dd(sx), "cos": dd(cx), "tan": dd(tx)})
    cancellation = [{"x": f(x), "c": f(c), "tan_minus_c": f(mp.tan(mpf(x)) - mpf(c))}
                    for x in near_root]
    write("special_tan.json", {
        "description": "sin, cos, tan of binary64 x in (0, pi/2] at mp.dps = 50 as double-double "
                       "[hi, lo] (hi = float(v), lo = float(v - hi)); 'cancellation' holds "
                       "tan(x) - c for the floats nearest atan(c), c = 0.36 + 1/4.7",
        "generator": "tools/reference/special_functions.py",
        "points": points,
        "cancellation": cancellation,
    })


def main():
    os.makedirs(OUT, exist_ok=True)
    rng = random.Random(SEED)
    tan_data(rng)
    zeta_data()
    log_power_data()
    polylog_data(rng)


if __name__ == "__main__":
    main()
