#!/usr/bin/env python3
"""High-precision reference values for tests/numeric_ode.rs.

Writes tests/data/ode_reference.json. Every value is computed with mpmath at 50
significant digits from a closed form, or (for the coupled non-smooth problem, which
has none) by tanh-sinh quadrature of the closed-form integrand, then rounded once to
the nearest double. scipy's DOP853 at rtol = 1e-13 is run alongside as an independent
sanity check of the problem definitions only (printed, not stored): it is no more
accurate than the integrator under test.

Usage (from the crate root):  python3 tools/reference/ode.py
Needs: mpmath==1.3.0, scipy (only for the sanity check).
"""
import json
import os

import mpmath as mp

mp.mp.dps = 50
HERE = os.path.dirname(os.path.abspath(__file__))
OUT = os.path.join(HERE, "..", "..", "tests", "data", "ode_reference.json")


def f64(v):
    return float(mp.mpf(v))


def grid(a, b, n):
    """n + 1 equally spaced points from a to b, as doubles (the test uses these exact
    doubles as its output points)."""
    return [float(mp.mpf(a) + (mp.mpf(b) - a) * i / n) for i in range(n + 1)]


problems = {}

# 1. y' = -y, y(0) = 1 on [0, 10].
xs = grid(0, 10, 20)
problems["exp_decay"] = {
    "x0": 0.0, "y0": [1.0], "x": xs,
    "y": [[f64(mp.exp(-mp.mpf(x)))] for x in xs],
}

# 2. Logistic y' = y (1 - y) / c, y(0) = 1e-4 on [0, 50], for c = 1 (saturates by
#    x ~ 10, then a long plateau) and c = 5 (growth all along: errors amplified).
for c in (1, 5):
    xs = grid(0, 50, 40)
    y0 = mp.mpf("1e-4")

    def logistic(x, c=c):
        return 1 / (1 + (1 / y0 - 1) * mp.exp(-mp.mpf(x) / c))

    problems[f"logistic_c{c}"] = {
        "x0": 0.0, "y0": [1e-4], "c": float(c), "x": xs,
        "y": [[f64(logistic(x))] for x in xs],
    }

# 3. Harmonic oscillator y1' = y2, y2' = -y1, (1, 0) at 0, over 10 periods.
xs = [float(k * mp.pi / 8) for k in range(161)]  # 0 .. 20 pi, quarter-periods/2
problems["oscillator"] = {
    "x0": 0.0, "y0": [1.0, 0.0], "x": xs,
    "y": [[f64(mp.cos(mp.mpf(x))), f64(-mp.sin(mp.mpf(x)))] for x in xs],
}

# 4. Non-smooth start: y' = -sqrt(x), y(0) = 0  =>  y = -(2/3) x^(3/2).
xs = [0.01, 0.04, 0.09, 0.25, 0.5, 1.0, 2.0, 3.0, 4.0]
problems["sqrt_start"] = {
    "x0": 0.0, "y0": [0.0], "x": xs,
    "y": [[f64(-mp.mpf(2) / 3 * mp.mpf(x) ** mp.mpf(1.5))] for x in xs],
}

# 5. Coupled, shaped like the model's flow equations: phi' = phi (1 - phi) (logistic),
#    V' = -sqrt(z phi) (square-root start at z = 0), phi(0) = 0.01, V(0) = 0.
#    phi has a closed form; V(z) = -int_0^z sqrt(t phi(t)) dt by tanh-sinh quadrature,
#    which is exact to working precision for the t^(1/2) endpoint behaviour.
phi0 = mp.mpf("0.01")


def phi(z):
    return 1 / (1 + (1 / phi0 - 1) * mp.exp(-mp.mpf(z)))


xs = [0.05, 0.1, 0.25, 0.5, 1.0, 2.0, 4.0, 6.0, 8.0]
ys = []
for z in xs:
    v = -mp.quad(lambda t: mp.sqrt(t * phi(t)), mp.linspace(0, z, 5))
    # Independent check: t = u^2 makes the integrand smooth, so Gauss-Legendre applies.
    w = -mp.quad(lambda u: 2 * u * u * mp.sqrt(phi(u * u)), [0, mp.sqrt(z)],
                 method="gauss-legendre")
    assert abs(v - w) < mp.mpf("1e-40") * abs(v), (z, v, w)
    ys.append([f64(phi(z)), f64(v)])
problems["coupled_sqrt"] = {"x0": 0.0, "y0": [0.01, 0.0], "x": xs, "y": ys}

# 6. Stiff-ish but explicitly solvable (Prothero-Robinson), lambda = -200:
#    y' = lambda (y - sin x) + cos x, y(0) = 1  =>  y = sin x + exp(lambda x).
lam = -200
xs = grid(0, 10, 40)
problems["prothero_robinson"] = {
    "x0": 0.0, "y0": [1.0], "lambda": float(lam), "x": xs,
    "y": [[f64(mp.sin(mp.mpf(x)) + mp.exp(lam * mp.mpf(x)))] for x in xs],
}

# 7. Backward: y' = -y from x = 10 down to 0, y(10) = e^-10 (growing backwards).
xs = grid(10, 0, 20)
problems["exp_backward"] = {
    "x0": 10.0, "y0": [f64(mp.exp(-10))], "x": xs,
    "y": [[f64(mp.exp(-mp.mpf(x)))] for x in xs],
}

# 8. Backward to the square-root point: y' = -sqrt(x) from x = 4 down to 0.
xs = [3.0, 2.0, 1.0, 0.5, 0.25, 0.0]
problems["sqrt_backward"] = {
    "x0": 4.0, "y0": [f64(-mp.mpf(2) / 3 * 8)], "x": xs,
    "y": [[f64(-mp.mpf(2) / 3 * mp.mpf(x) ** mp.mpf(1.5))] for x in xs],
}

# 9. A final point that no step would land on by itself: logistic c = 1 to
#    x_end = 50/3 only (one output point).
x_end = float(mp.mpf(50) / 3)
problems["logistic_single_end"] = {
    "x0": 0.0, "y0": [1e-4], "c": 1.0, "x": [x_end],
    "y": [[f64(1 / (1 + (1 / mp.mpf("1e-4") - 1) * mp.exp(-mp.mpf(x_end))))]],
}

meta = {
    "generator": "tools/reference/ode.py",
    "mpmath": mp.__version__,
    "digits": mp.mp.dps,
    "note": "values are mpmath results rounded once to double",
}

with open(OUT, "w") as fh:
    json.dump({"meta": meta, "problems": problems}, fh, indent=1)
    fh.write("\n")
print("wrote", os.path.normpath(OUT))

# Sanity check of the definitions against scipy (not stored).
try:
    import numpy as np
    from scipy.integrate import solve_ivp

    rhs = {
        "exp_decay": lambda x, y: -y,
        "logistic_c1": lambda x, y: y * (1 - y),
        "logistic_c5": lambda x, y: y * (1 - y) / 5,
        "oscillator": lambda x, y: [y[1], -y[0]],
        "sqrt_start": lambda x, y: [-np.sqrt(x)],
        "coupled_sqrt": lambda x, y: [y[0] * (1 - y[0]), -np.sqrt(x * y[0])],
        "prothero_robinson": lambda x, y: lam * (y - np.sin(x)) + np.cos(x),
        "exp_backward": lambda x, y: -y,
        "sqrt_backward": lambda x, y: [-np.sqrt(max(x, 0.0))],
        "logistic_single_end": lambda x, y: y * (1 - y),
    }
    for name, p in problems.items():
        sol = solve_ivp(rhs[name], (p["x0"], p["x"][-1]), p["y0"], method="DOP853",
                        rtol=1e-13, atol=1e-15, t_eval=p["x"])
        ref = np.array(p["y"]).T
        scale = np.maximum(np.abs(ref).max(axis=0), 1e-3 * np.abs(ref).max())
        err = (np.abs(sol.y - ref) / scale).max()
        print(f"  scipy DOP853 vs reference {name:22s}: max rel. (to |y|_inf) {err:.1e}")
except ImportError:
    print("scipy not installed: sanity check skipped")
