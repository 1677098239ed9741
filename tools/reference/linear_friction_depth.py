"""References for V_heap(z) and Q_plate(h, Vs = 0) of the linear-friction closure, at depth,
for tests/edges.rs: the general free-surface path's u(z) comes from an ODE there, and its
error estimate must cover the error (it once fell 1.5x short).

The closure: F = F0 ln(Delta/u), muT = muT0 (Delta/u)^2, mu(u) = mu + (mu_loose - mu) u/Delta
(mu_loose at phi_m, mu at phi_M), K(u) = 1 - (muN/muT)(tan(theta) - mu(u)), G = F/K. With
|V'| = (s F/(muT K))^(1/2), s = sin(theta) - mu cos(theta):

- the depth of gap u: z(u) = int_u^Delta G'(phi)/phi du (eq. dens), u(z) its root;
- V(z) = int_0^{u(z)} |V'| G'/phi du (eq. velo), Q_plate(h) = int_{u(h)}^Delta G |V'| G'/phi du.

Two routes, which must agree to 1e-25: (A) quadrature in u, (B) quadrature in t = ln u (the
root in t too). 40 digits. Seeded draws over the audit's parameter space, angles at
theta_min + eps (theta_max - theta_min) for eps = 1e-9 ... 0.5. Writes
tests/data/linear-friction-depth.json. Never uses granshear's output.
"""

import json
import os
import random

from mpmath import mp, mpf

from reference_common import OUT_DIR

mp.dps = 40


def closure(p, mu_loose, theta):
    pm, pM, f0, mt0, md, r = [mpf(p[k]) for k in ("phi_m", "phi_max", "f0", "mu_t0", "mu", "dilatancy")]
    ml, d, th = mpf(mu_loose), pM - pm, mpf(theta)
    tn, sn, cs = mp.tan(th), mp.sin(th), mp.cos(th)
    mu = lambda u: md + (ml - md) * u / d
    F = lambda u: f0 * mp.log(d / u)
    K = lambda u: 1 - r * (tn - mu(u))
    G = lambda u: F(u) / K(u)
    Gp = lambda u: (f0 / u) / K(u) + F(u) * ((ml - md) / d * r) / K(u) ** 2
    rate = lambda u: mp.sqrt((sn - mu(u) * cs) * F(u) * (u / d) ** 2 / (mt0 * K(u)))
    dens = lambda u: Gp(u) / (pM - u)
    return d, G, rate, dens


def points(a, b, d):
    inner = [d * mpf(10) ** -k for k in (20, 12, 8, 4, 2, 1)]
    return [a] + [x for x in inner if a < x < b] + [b]


def solve(p, mu_loose, theta, depth, kind, route):
    d, G, rate, dens = closure(p, mu_loose, theta)
    if route == "u":
        z_of = lambda lu: mp.quad(dens, points(mp.exp(lu), d, d))
    else:
        z_of = lambda lu: mp.quad(lambda t: dens(mp.exp(t)) * mp.exp(t), [lu, (lu + mp.log(d)) / 2, mp.log(d)])
    f = lambda lu: z_of(lu) - depth
    hi = mp.log(d)
    lo = hi - 1
    while f(lo) < 0:
        lo -= 2 * (hi - lo)
    lu = mp.findroot(f, (lo, hi), solver="anderson")
    u = mp.exp(lu)
    if kind == "heap-velocity":
        g = lambda w: rate(w) * dens(w)
        if route == "u":
            return mp.quad(g, points(mpf(0), u, d))
        return mp.quad(lambda t: g(mp.exp(t)) * mp.exp(t), [-mp.inf, lu - 40, lu - 10, lu])
    g = lambda w: G(w) * rate(w) * dens(w)
    if route == "u":
        return mp.quad(g, points(u, d, d))
    return mp.quad(lambda t: g(mp.exp(t)) * mp.exp(t), [lu, (lu + hi) / 2, hi])


def main():
    # Seed 7's first draw is the parameter set where the ODE's estimate of ln u fell short.
    rng = random.Random(7)
    cases = []
    while len(cases) < 48:
        pm = rng.uniform(0.3, 0.75)
        p = dict(phi_m=pm, phi_max=pm + rng.uniform(0.03, 0.15), f0=rng.uniform(0.2, 5),
                 mu_t0=rng.uniform(0.1, 10), mu=rng.uniform(0.1, 1.0), dilatancy=rng.uniform(0.5, 20))
        mu_loose = p["mu"] * rng.uniform(0.8, 1.2)
        lo = mp.atan(max(mpf(p["mu"]), mpf(mu_loose)))
        hi = mp.atan(min(mpf(p["mu"]), mpf(mu_loose)) + 1 / mpf(p["dilatancy"]))
        if hi <= lo:
            continue
        for eps in ("1e-9", "1e-5", "1e-2", "0.5"):
            theta = float(lo + (hi - lo) * mpf(eps))
            for kind, name in (("heap-velocity", "z"), ("plate-flux", "h")):
                depth = (0.5, 2.0, 8.0)[len(cases) % 3]
                a = solve(p, mu_loose, theta, mpf(depth), kind, "u")
                b = solve(p, mu_loose, theta, mpf(depth), kind, "t")
                assert abs(a - b) <= mpf(10) ** -25 * abs(a), (kind, p, mu_loose, theta, a, b)
                inputs = {"theta": theta, name: depth}
                if kind == "plate-flux":
                    inputs["vs"] = 0.0
                cases.append(dict(quantity=kind, params=p, mu_loose=mu_loose, inputs=inputs, value=float(a)))
    with open(os.path.join(OUT_DIR, "linear-friction-depth.json"), "w") as out:
        json.dump(cases, out, indent=1)
        out.write("\n")


if __name__ == "__main__":
    main()
