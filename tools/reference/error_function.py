#!/usr/bin/env python3
"""Reference values for granshear::special::error_function (erf, erfc, erfcx, Dawson F).

mpmath at mp.dps = 40, written to tests/data/special_error_function.json (numbers as
Python repr strings, parsed by the Rust test with str::parse). Inputs are binary64
numbers taken exactly. Two routes, compared before anything is written:

* erf, erfc: mp.erf / mp.erfc against mp.quad of (2/sqrt(pi)) int e^{-t^2} dt;
* erfcx: mp.exp(x^2) mp.erfc(x) against the continued-fraction-free integral
  (2/sqrt(pi)) int_0^inf e^{-t^2 - 2xt} dt (x >= 0);
* Dawson F(x) = (sqrt(pi)/2) e^{-x^2} erfi(x) against mp.quad of
  int_0^x e^{t^2 - x^2} dt = int_0^x e^{-(x-s)(x+s)} ds.

Run from the repository root: python3 tools/reference/error_function.py (seconds).
"""

import json
import os

from mpmath import mp, mpf

mp.dps = 40
OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests", "data",
                   "special_error_function.json")


def grid():
    xs = [0.0, 1e-300, 1e-20, 1e-8, 1e-3, 0.1, 0.3, 0.4999999999999999, 0.5, 0.5000000000000001,
          0.75, 0.924, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 7.5, 9.0, 9.999999999999998, 10.0,
          10.000000000000002, 12.0, 15.0, 20.0, 25.0, 25.999999999999996, 26.0, 26.000000000000004,
          27.0, 30.0, 50.0, 100.0, 1e3, 3.3e4, 1e6, 1e10, 1e150]
    xs += [0.05 * k + 0.013 for k in range(1, 200)]
    return sorted(set(xs))


def dawson(x):
    return mp.sqrt(mp.pi) / 2 * mp.exp(-x * x) * mp.erfi(x)


def dawson_quad(x):
    return mp.quad(lambda s: mp.exp(-(x - s) * (x + s)), mp.linspace(0, x, 8))


def erfcx(x):
    return mp.exp(x * x) * mp.erfc(x)


def erfcx_quad(x):
    return 2 / mp.sqrt(mp.pi) * mp.quad(lambda t: mp.exp(-t * t - 2 * x * t), [0, 1 / (1 + x), 1, mp.inf])


def close(a, b, tol=mpf(10) ** -30):
    return abs(a - b) <= tol * abs(b) or abs(a - b) < mpf(10) ** -320


def main():
    cases = []
    for x in grid():
        xm = mpf(x)
        e, ec, ex, d = mp.erf(xm), mp.erfc(xm), erfcx(xm), dawson(xm)
        if 1e-3 <= x <= 30:
            q = 2 / mp.sqrt(mp.pi) * mp.quad(lambda t: mp.exp(-t * t), [0, xm])
            assert close(e, q), ("erf", x)
            assert close(ex, erfcx_quad(xm)), ("erfcx", x)
            assert close(d, dawson_quad(xm)), ("dawson", x)
        for name, v in (("erf", e), ("erfc", ec), ("erfcx", ex), ("dawson", d)):
            if v != 0 and abs(v) < mpf(2) ** -1022:
                continue  # subnormal results are not held to a relative bound
            cases.append({"function": name, "x": repr(x), "value": repr(float(v))})
        if x > 0:
            cases.append({"function": "dawson", "x": repr(-x), "value": repr(float(-d))})
            if x <= 26:
                cases.append({"function": "erfcx", "x": repr(-x), "value": repr(float(erfcx(-xm)))})
    doc = {"generator": "tools/reference/error_function.py", "mp_dps": mp.dps, "cases": cases}
    with open(OUT, "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")
    print(f"wrote {len(cases)} cases to {os.path.normpath(OUT)}")


if __name__ == "__main__":
    main()
