"""The scipy peer (issue 6): the same scalars computed the way a physicist would in Python,
timed and checked against the same mpmath references, then granshear's criterion bench
`peer` run in the same session on the same machine; writes reports/peer.md side by side.

Not run by CI. Needs `pip install scipy mpmath` and cargo. Run from the crate root:

    python3 benches/peers/scipy_peer.py
"""
import json
import math
import os
import statistics
import subprocess
import timeit

from scipy.integrate import quad
from scipy.optimize import brentq

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
DATA = os.path.join(ROOT, "tests", "data")


def case(quantity, pick):
    with open(os.path.join(DATA, quantity + ".json")) as fh:
        return next(c for c in json.load(fh)["cases"] if pick(c))


P = dict(phi_m=0.5, phi_max=0.65, f0=1.0, mu_t0=1.0, mu=0.36, dilatancy=4.7)
HEAP = case("heap-flux", lambda c: c["set"] == "3d" and c["note"] == "f=0.5")
V0 = case("heap-surface-velocity", lambda c: c["set"] == "3d" and c["inputs"] == HEAP["inputs"])
LOC = case("gravity-layer-localized", lambda c: c["set"] == "3d" and c["inputs"]["h"] == 60.0)


def heap_integrals(theta, p=P):
    """V(0) and Q of eqs. (vheap), (qheap) by scipy.integrate.quad over phi."""
    phim, phiM, f0, mut0, mu, r = (p[k] for k in ("phi_m", "phi_max", "f0", "mu_t0", "mu", "dilatancy"))
    delta = phiM - phim
    k = 1 - r * (math.tan(theta) - mu)
    s = math.sin(theta) - mu * math.cos(theta)
    F = lambda phi: f0 * math.log(delta / (phiM - phi))
    muT = lambda phi: mut0 * (delta / (phiM - phi)) ** 2
    dens = lambda phi: math.sqrt(max(s * F(phi) / (muT(phi) * k), 0.0)) * f0 / ((phiM - phi) * k) / phi
    v0 = quad(dens, phim, phiM, epsabs=0, epsrel=1e-13, limit=200)[0]
    q = quad(lambda phi: F(phi) / k * dens(phi), phim, phiM, epsabs=0, epsrel=1e-13, limit=200)[0]
    return v0, q


def localized_phi_top(h, phi0, S, p=P):
    """phi(0) of the localized gravity layer: brentq on mass conservation, masses by quad."""
    phim, phiM, f0, mu, r = (p[k] for k in ("phi_m", "phi_max", "f0", "mu", "dilatancy"))
    delta = phiM - phim
    L0 = f0 / phiM
    L = L0 / (1 + mu * r)
    phistar = phiM - delta * math.exp(-S / (mu * f0))
    prof = lambda top, ell, z: phiM / (1 + (phiM / top - 1) * math.exp(-z / ell))
    mrest = quad(lambda z: prof(phi0, L0, z), 0, h, epsabs=0, epsrel=1e-13)[0]
    astar = phiM / phistar - 1

    def excess(top):
        zl = L * math.log((phiM / top - 1) / astar)
        moving = quad(lambda z: prof(top, L, z), 0, zl, epsabs=0, epsrel=1e-13)[0]
        resting = quad(lambda z: prof(phistar, L0, z - zl), zl, h, epsabs=0, epsrel=1e-13)[0]
        return moving + resting - mrest

    lo = phiM / (1 + astar * math.exp(h / L))
    return brentq(excess, lo, phistar, xtol=1e-15, rtol=8.9e-16)


def seconds_per_call(f, batches=11):
    number = max(1, int(0.05 / max(timeit.timeit(f, number=1), 1e-7)))
    return statistics.median(timeit.repeat(f, number=number, repeat=batches)) / number


def rel(got, want):
    return abs(got - want) / abs(want)


def main():
    theta = HEAP["inputs"]["theta"]
    h, phi0, s = (LOC["inputs"][k] for k in ("h", "phi0", "s"))
    v0, q = heap_integrals(theta)
    top = localized_phi_top(h, phi0, s)
    peer = {
        "heap V(0)": (rel(v0, V0["value"]), seconds_per_call(lambda: heap_integrals(theta)[0]) / 2),
        "heap Q": (rel(q, HEAP["value"]), seconds_per_call(lambda: heap_integrals(theta)) / 2),
        "gravity phi(0), localized": (rel(top, LOC["value"]), seconds_per_call(lambda: localized_phi_top(h, phi0, s))),
    }
    # granshear's side, in the same session: criterion medians and our errors.
    subprocess.run(["cargo", "bench", "--bench", "peer"], cwd=ROOT, check=True)
    with open(os.path.join(ROOT, "reports", "peer-ours.json")) as fh:
        ours = json.load(fh)
    lines = [
        "# granshear against a scipy peer",
        "",
        "Written by `python3 benches/peers/scipy_peer.py`: scipy (quad, brentq; median of 11 timeit batches)",
        "and granshear (criterion median, release build) measured in the same run on the same machine;",
        "errors relative to the mpmath references of `tests/data/`. scipy's heap times are half of one",
        "`heap_integrals` call (it computes V(0) and Q together).",
        "",
        "| scalar | granshear method | error | time | scipy error | scipy time | speed-up |",
        "|---|---|---|---|---|---|---|",
    ]
    for row in ours:
        e, t = peer[row["scalar"]]
        lines.append(
            f"| {row['scalar']} | {row['method']} | {row['error']:.1e} | {row['seconds'] * 1e6:.3g} µs "
            f"| {e:.1e} | {t * 1e6:.3g} µs | {t / row['seconds']:.0f}× |"
        )
    with open(os.path.join(ROOT, "reports", "peer.md"), "w") as fh:
        fh.write("\n".join(lines) + "\n")
    print("\n".join(lines))


main()
