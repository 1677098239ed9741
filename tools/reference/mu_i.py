"""Reference values for the μ(I) closed forms and the paper's friction law.

Writes tests/data/mu_i_<quantity>.json, read by tests/mu_i.rs. mpmath at 40 digits.
Each value is computed by an independent route, never from the closed form the Rust
code uses; the closed forms appear only as assertions (and to estimate conditioning):

* incline (Bagnold): I_θ by findroot of μ(I) = tanθ; V(z) = ∫_z^h γ̇ dz' by quadrature of
  γ̇ = I_θ (φ cosθ z')^{1/2}; Q = ∫_0^h φ V dz by a second quadrature of the computed V.
* plane shear: I by findroot of μ(I) = S/P; γ̇ = I √P.
* chute: V(x) − Vw = √P ∫_x^W I(φx'/P) dx', with I(μ) by findroot of μ(I) = μ at every
  node of the quadrature (split at the plug edge x* = μs P/φ); the flux 2φ∫_0^W (V − Vw) dx
  by quadrature of the mpmath closed form of V (which the V cases check), not by the
  integration by parts the Rust code uses.
* friction law (paper's closure): u = φM − φ by findroot of μN(u) I² + F(u)/P − 1 = 0,
  then μ_eff = μ + μT(u) I²; the small-I coefficient dμ_eff/d(I²) at 0 by mp.diff of that
  root; I_max from the root's end at φm.

Grain units (D = g = ρp = 1). `cond` is the relative condition number Σ|x ∂ln f/∂x| over
the float inputs and parameters (numerical differentiation of the mpmath closed form),
so a double implementation should land within about cond·1.1e-16 of `value`.

Run from the repository root: python3 tools/reference/mu_i.py (about a minute).
"""

import json
import os
import sys

from mpmath import mp, mpf

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from reference_common import OUT_DIR, SETS, case_line, rel_diff  # noqa: E402

mp.dps = 40
GENERATOR = "tools/reference/mu_i.py"

GLASS = dict(mu_s=float(mp.tan(mp.radians(20.9))), mu_2=float(mp.tan(mp.radians(32.76))), i0=0.279, phi=0.6)
BASILISK = dict(mu_s=0.38, mu_2=0.64, i0=0.3, phi=1.0)
ROUGH = dict(mu_s=0.2, mu_2=0.9, i0=0.05, phi=0.85)
MUI_SETS = [("glass", GLASS), ("basilisk", BASILISK), ("rough", ROUGH)]


def friction(q, i):
    return mpf(q["mu_s"]) + (mpf(q["mu_2"]) - mpf(q["mu_s"])) * i / (mpf(q["i0"]) + i)


def inertial_number(q, mu):
    """I with μ(I) = mu, by findroot in ln I (never the rational inverse)."""
    mu = mpf(mu)
    if mu <= mpf(q["mu_s"]):
        return mpf(0)
    # A starting point from bisection on ln I over 80 decades keeps findroot in range.
    lo, hi = mpf(-60), mpf(20)
    for _ in range(60):
        mid = (lo + hi) / 2
        if friction(q, mp.exp(mid)) < mu:
            lo = mid
        else:
            hi = mid
    x = mp.findroot(lambda y: friction(q, mp.exp(y)) - mu, (lo + hi) / 2)
    return mp.exp(x)


def cond(f, args):
    """Σ |x ∂ln f/∂x| by mp.diff over the float arguments (dict name -> value)."""
    value = f(**{k: mpf(v) for k, v in args.items()})
    total = mpf(0)
    for name, x in args.items():
        if x == 0:
            continue

        def g(t, name=name):
            a = {k: mpf(v) for k, v in args.items()}
            a[name] = t
            return f(**a)

        total += abs(mpf(x) * mp.diff(g, mpf(x)) / value)
    return float(mp.nstr(total, 3))


def params_args_mp(q):
    return {k: mpf(v) for k, v in params_args(q).items()}


def params_args(q):
    return {k: q[k] for k in ("mu_s", "mu_2", "i0", "phi")}


# ---- incline ------------------------------------------------------------------------

def incline_closed(mu_s, mu_2, i0, phi, theta, h, z):
    t = mp.tan(theta)
    i = i0 * (t - mu_s) / (mu_2 - t)
    return mpf(2) / 3 * i * mp.sqrt(phi * mp.cos(theta)) * (h ** mpf(1.5) - z ** mpf(1.5))


def incline_velocity(q, theta, h, z):
    i = inertial_number(q, mp.tan(mpf(theta)))
    c = mp.sqrt(mpf(q["phi"]) * mp.cos(mpf(theta)))
    return mp.quad(lambda s: i * c * mp.sqrt(s), [mpf(z), mpf(h)])


def incline_flux(q, theta, h):
    return mp.quad(lambda z: mpf(q["phi"]) * incline_velocity(q, theta, h, z), [0, mpf(h)])


# ---- plane shear --------------------------------------------------------------------

def plane_closed(mu_s, mu_2, i0, phi, s, p):
    return i0 * (s - mu_s * p) / (mu_2 * p - s) * mp.sqrt(p)


# ---- chute --------------------------------------------------------------------------

def chute_closed(mu_s, mu_2, i0, phi, p, w, x):
    xs, xm = mu_s * p / phi, mu_2 * p / phi
    x = max(x, xs)
    span = xm - xs
    return i0 * mp.sqrt(p) * (span * mp.log((xm - x) / (xm - w)) - (w - x))


def chute_velocity(q, p, w, x):
    p, w, x = mpf(p), mpf(w), mpf(x)
    xs = mpf(q["mu_s"]) * p / mpf(q["phi"])
    if w <= xs:
        return mpf(0)
    lo = max(x, xs)
    return mp.sqrt(p) * mp.quad(lambda y: inertial_number(q, mpf(q["phi"]) * y / p), [lo, w])


# ---- friction law (paper's closure) --------------------------------------------------

def fl_residual(p, i2, pressure, u):
    delta = mpf(p["phi_max"]) - mpf(p["phi_m"])
    mu_n = mpf(p["dilatancy"]) * mpf(p["mu_t0"]) * (delta / u) ** 2
    return mu_n * i2 + mpf(p["f0"]) * mp.log(delta / u) / mpf(pressure) - 1


def fl_gap(p, i2, pressure):
    delta = mpf(p["phi_max"]) - mpf(p["phi_m"])
    # Bisection in ln u on (ln Δ − 800, ln Δ), then findroot.
    lo, hi = mp.log(delta) - 800, mp.log(delta)
    for _ in range(80):
        mid = (lo + hi) / 2
        if fl_residual(p, i2, pressure, mp.exp(mid)) > 0:
            lo = mid
        else:
            hi = mid
    y = mp.findroot(lambda y: fl_residual(p, i2, pressure, mp.exp(y)), (lo + hi) / 2)
    return mp.exp(y)


def fl_friction(p, i, pressure):
    i = mpf(i)
    u = fl_gap(p, i * i, pressure)
    delta = mpf(p["phi_max"]) - mpf(p["phi_m"])
    return mpf(p["mu"]) + mpf(p["mu_t0"]) * (delta / u) ** 2 * i * i, u


def fl_closed_inverse(p, friction, pressure):
    ex = friction - mpf(p["mu"])
    return mp.sqrt(ex / mpf(p["mu_t0"])) * mp.exp(mpf(pressure) / mpf(p["f0"]) * (mpf(p["dilatancy"]) * ex - 1))


def fl_cond(p, i, pressure):
    def f(i, pressure, **kw):
        return fl_friction(dict(p, **kw), i, pressure)[0]

    return cond(f, dict(i=i, pressure=pressure, **p))


# ---- output -------------------------------------------------------------------------

def write(quantity, definition, cases):
    path = os.path.join(OUT_DIR, "mu_i_%s.json" % quantity)
    head = json.dumps(dict(quantity=quantity, generator=GENERATOR, mpmath_dps=mp.dps, definition=definition))
    with open(path, "w") as out:
        out.write(head[:-1] + ',\n "cases": [\n')
        out.write(",\n".join("  " + case_line(c) for c in cases))
        out.write("\n]}\n")
    print("%-28s %4d cases" % (quantity, len(cases)))


def check(name, a, b, tol=mpf(10) ** -30):
    if rel_diff(a, b) > tol:
        raise SystemExit("%s: reference routes disagree: %s vs %s" % (name, a, b))


def main():
    incline, surface, flux, plane, chute, plug, chute_flux, law, law_small, law_max = ([] for _ in range(10))
    for set_name, q in MUI_SETS:
        t_low, t_high = mp.atan(q["mu_s"]), mp.atan(q["mu_2"])
        for frac in (0.001, 0.1, 0.5, 0.9, 0.999):
            theta = float(t_low + frac * (t_high - t_low))
            for h in (0.5, 10.0, 25.0, 1000.0):
                v0 = incline_velocity(q, theta, h, 0)
                check("incline", v0, incline_closed(**params_args(q), theta=mpf(theta), h=mpf(h), z=mpf(0)))
                c = cond(lambda theta, h, **kw: incline_closed(theta=theta, h=h, z=mpf(0), **kw), dict(theta=theta, h=h, **params_args(q)))
                inputs = dict(theta=theta, h=h)
                surface.append(dict(set=set_name, params=q, inputs=inputs, value=float(v0), cond=c, note="frac=%g" % frac))
                if frac in (0.1, 0.9):
                    qf = incline_flux(q, theta, h)
                    check("flux", qf, mpf(q["phi"]) * mpf(3) / 5 * v0 * mpf(h), mpf(10) ** -25)
                    flux.append(dict(set=set_name, params=q, inputs=inputs, value=float(qf), cond=c, note="frac=%g" % frac))
                for zfrac in (0.0, 0.3, 0.9, 1 - 1e-6):
                    z = h * zfrac
                    v = incline_velocity(q, theta, h, z)
                    cz = cond(lambda theta, h, z, **kw: incline_closed(theta=theta, h=h, z=z, **kw), dict(theta=theta, h=h, z=z, **params_args(q)))
                    incline.append(dict(set=set_name, params=q, inputs=dict(theta=theta, h=h, z=z), value=float(v), cond=cz, note="frac=%g z/h=%g" % (frac, zfrac)))
        for p in (0.01, 1.0, 40.0):
            for frac in (-0.2, 0.001, 0.3, 0.7, 0.999):
                ratio = mpf(q["mu_s"]) + frac * (mpf(q["mu_2"]) - mpf(q["mu_s"]))
                s = float(ratio * p)
                rate = inertial_number(q, mpf(s) / mpf(p)) * mp.sqrt(p)
                if s > q["mu_s"] * p:
                    check("plane", rate, plane_closed(**params_args(q), s=mpf(s), p=mpf(p)))
                    c = cond(lambda s, p, **kw: plane_closed(s=s, p=p, **kw), dict(s=s, p=p, **params_args(q)))
                else:
                    c = 0.0
                plane.append(dict(set=set_name, params=q, inputs=dict(s=s, p=p), value=float(rate), cond=c, note="frac=%g" % frac))
        for p in (0.5, 10.0, 200.0):
            xs, xm = mpf(q["mu_s"]) * p / mpf(q["phi"]), mpf(q["mu_2"]) * p / mpf(q["phi"])
            for wfrac in (0.01, 0.5, 0.99):
                w = float(xs + wfrac * (xm - xs))
                vp = chute_velocity(q, p, w, 0)
                check("chute plug", vp, chute_closed(**params_args(q), p=mpf(p), w=mpf(w), x=mpf(0)), mpf(10) ** -25)
                c = cond(lambda p, w, **kw: chute_closed(p=p, w=w, x=mpf(0), **kw), dict(p=p, w=w, **params_args(q)))
                qf = 2 * mpf(q["phi"]) * mp.quad(lambda x: chute_closed(**params_args_mp(q), p=mpf(p), w=mpf(w), x=x), [0, xs, mpf(w)])
                chute_flux.append(dict(set=set_name, params=q, inputs=dict(p=p, half_width=w), value=float(qf), cond=c, note="wall frac=%g (cond: the plug velocity's)" % wfrac))
                plug.append(dict(set=set_name, params=q, inputs=dict(p=p, half_width=w), value=float(vp), cond=c, note="wall frac=%g" % wfrac))
                for xfrac in (0.2, 0.9):
                    x = float(xs + xfrac * (mpf(w) - xs))
                    v = chute_velocity(q, p, w, x)
                    check("chute", v, chute_closed(**params_args(q), p=mpf(p), w=mpf(w), x=mpf(x)), mpf(10) ** -25)
                    c = cond(lambda p, w, x, **kw: chute_closed(p=p, w=w, x=x, **kw), dict(p=p, w=w, x=x, **params_args(q)))
                    chute.append(dict(set=set_name, params=q, inputs=dict(p=p, half_width=w, x=x), value=float(v), cond=c, note="wall frac=%g, x frac=%g" % (wfrac, xfrac)))
    for set_name, p in SETS:
        delta = mpf(p["phi_max"]) - mpf(p["phi_m"])
        i_max = 1 / mp.sqrt(mpf(p["dilatancy"]) * mpf(p["mu_t0"]))
        for pressure in (0.1, 1.0, 5.0, 30.0):
            # I_max: the root's gap reaches Δ (φ = φm) as I² → 1/μN(φm).
            check("i_max", fl_gap(p, i_max ** 2, pressure), delta, mpf(10) ** -25)
            law_max.append(dict(set=set_name, params=p, inputs=dict(p=pressure), value=float(i_max), cond=0.5, note=""))
            for frac in (0.0, 1e-4, 0.05, 0.5, 0.9, 0.999):
                i = float(frac * i_max)
                mu_eff, u = fl_friction(p, i, pressure)
                if i > 0:
                    check("friction law", fl_closed_inverse(p, mu_eff, pressure), mpf(i), mpf(10) ** -28)
                c = fl_cond(p, i, pressure)
                law.append(dict(set=set_name, params=p, inputs=dict(i=i, p=pressure), value=float(mu_eff), gap=float(u), cond=c, note="I/I_max=%g" % frac))
            with mp.workdps(80):  # a one-sided difference needs the extra digits
                small = +mp.diff(lambda x: mpf(p["mu"]) + mpf(p["mu_t0"]) * (delta / fl_gap(p, x, pressure)) ** 2 * x, 0, direction=1)
            small = +small
            check("small-I", small, mpf(p["mu_t0"]) * mp.exp(2 * mpf(pressure) / mpf(p["f0"])), mpf(10) ** -20)
            law_small.append(dict(set=set_name, params=p, inputs=dict(p=pressure), value=float(small), cond=float(mp.nstr(2 * pressure / p["f0"] * 2 + 1, 3)), note="d mu_eff/d(I^2) at I = 0"))
    write("incline_velocity", "V(z) = int_z^h I_theta sqrt(phi cos(theta) s) ds, mu(I_theta) = tan(theta) by findroot", incline)
    write("incline_surface_velocity", "V(0), as incline_velocity at z = 0", surface)
    write("incline_flux", "Q = int_0^h phi V(z) dz by quadrature of the quadrature", flux)
    write("plane_shear_rate", "I sqrt(P), mu(I) = S/P by findroot; 0 for S <= mu_s P", plane)
    write("chute_velocity", "V(x) - V_w = sqrt(P) int_x^W I(phi x'/P) dx', I by findroot", chute)
    write("chute_plug_velocity", "V_plug - V_w = chute_velocity at x = 0", plug)
    write("chute_flux", "Q = 2 phi int_0^W (V - V_w) dx by quadrature of the mpmath V closed form", chute_flux)
    write("friction_law", "mu_eff = mu + mu_T(u) I^2, u: mu_N(u) I^2 + F(u)/P = 1 by findroot (paper's closure); gap = u", law)
    write("friction_law_small_i", "d mu_eff/d(I^2) at I = 0 by mp.diff of the root", law_small)
    write("friction_law_max_i", "I_max: the root reaches phi_m (asserted by findroot); value 1/sqrt(mu_N(phi_m))", law_max)


if __name__ == "__main__":
    main()
