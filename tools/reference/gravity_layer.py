"""mpmath references for the localized gravity layer (issue 6): phi(0) and the localization
depth, from mass conservation with every mass a 40-digit quadrature of the logistic
profiles (not the simplified closed form that src/analytic/gravity.rs solves).

Writes tests/data/gravity-layer-localized.json. Run: python3 tools/reference/gravity_layer.py
"""
import json
import os
from mpmath import mp, mpf, log, exp, quad, findroot

mp.dps = 40
SETS = {
    "3d": dict(phi_m=0.5, phi_max=0.65, f0=1.0, mu_t0=1.0, mu=0.36, dilatancy=4.7),
    "2d": dict(phi_m=0.7, phi_max=0.8, f0=1.0, mu_t0=1.0, mu=0.36, dilatancy=4.7),
    "wide": dict(phi_m=0.3, phi_max=0.9, f0=2.5, mu_t0=0.4, mu=0.6, dilatancy=1.3),
}


def solve(p, h, phi0, s):
    phim, phiM, f0, mu, rat = (mpf(p[k]) for k in ("phi_m", "phi_max", "f0", "mu", "dilatancy"))
    h, phi0, s = mpf(h), mpf(phi0), mpf(s)
    delta = phiM - phim
    L0 = f0 / phiM
    L = L0 / (1 + mu * rat)
    ustar = delta * exp(-s / (mu * f0))
    phistar = phiM - ustar
    prof = lambda top, ell, z: phiM / (1 + (phiM / top - 1) * exp(-z / ell))
    mrest = quad(lambda z: prof(phi0, L0, z), [0, h])
    astar = phiM / phistar - 1

    def g(top):
        zl = L * log((phiM / top - 1) / astar)
        moving = quad(lambda z: prof(top, L, z), [0, zl])
        resting = quad(lambda z: prof(phistar, L0, z - zl), [zl, h])
        return moving + resting - mrest, zl

    # Bracket: top = phi* (z_loc = 0) and the top reaching phi* at h.
    hi = phistar
    lo = phiM / (1 + astar * exp(h / L))
    top = findroot(lambda t: g(t)[0], (lo, hi), solver="illinois")
    return top, g(top)[1]


def main():
    cases = []
    for name, p in SETS.items():
        for h, red, s_factor in [(60.0, 0.33, 2.5), (5.0, 0.2, 1.3), (20.0, 0.5, 1.2), (200.0, 0.8, 1.05), (2.0, 0.0, 4.0)]:
            phi0 = p["phi_m"] + red * (p["phi_max"] - p["phi_m"])
            f = float(p["f0"] * log(mpf(p["phi_max"] - p["phi_m"]) / (mpf(p["phi_max"]) - mpf(phi0))))
            s = p["mu"] * (f * s_factor + 0.3)
            try:
                top, zl = solve(p, h, phi0, s)
            except (ValueError, ZeroDivisionError):
                continue  # not localized: no sign change in the bracket
            if not (0 < zl < h):
                continue
            inputs = {"h": h, "phi0": phi0, "s": s}
            cases.append({"set": name, "params": p, "inputs": inputs, "value": float(top),
                          "localization_depth": float(zl), "note": f"phi_top; depth {mp.nstr(zl, 20)}"})
    out = {"quantity": "gravity-layer-localized", "generator": "tools/reference/gravity_layer.py",
           "mpmath_dps": mp.dps,
           "definition": "phi(0) conserving mass of moving(L) + static(L0 from phi*) logistic profiles",
           "cases": cases}
    path = os.path.join(os.path.dirname(__file__), "..", "..", "tests", "data", "gravity-layer-localized.json")
    with open(path, "w") as fh:
        json.dump(out, fh, indent=1)
    print(len(cases), "cases")


main()
