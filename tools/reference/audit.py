#!/usr/bin/env python3
"""A seeded random audit of every quantity of ``granshear quantities``.

What it computes
----------------
For each quantity the flows declare (their ``flow!`` blocks in src/flows/) it draws ``N_CASES`` random
parameter sets and inputs over the space of issue 11, point 2 -- phi_m in [0.3, 0.8],
phi_M in (phi_m, 0.9], F0 in [0.2, 5], mu_T0 in [0.1, 10], mu_N/mu_T in [0.5, 20],
mu in [0.1, 1] (log-uniform for the positive scales), depths and thicknesses z/L, h/L
log-uniform in [1e-3, 1e3] of their length scale (L(theta) of the heap, L0 or L of the
gravity layer, L* of the chute) -- and puts every third draw at an edge: theta within
1e-12..1e-9 relative of theta_min or theta_max, phi0 (phi_top) within 1e-12..1e-6 of
Delta from phi_m or phi_M, phi_w within 1e-12..1e-6 (relative to phi* - phi_m) of phi_m
or phi*; quantities without inputs put their parameters at the ends of their ranges.
It writes ``tests/data/audit.json``, read by ``tests/audit.rs``. Run it from anywhere:
``nice -n 15 python3 tools/reference/audit.py`` (about 5-10 minutes).

How the references are computed (two routes per family)
-------------------------------------------------------
The model functions are NOT re-derived here: they are those of ``closed_forms.py``
(``cf``) and ``numeric_flows.py`` (``nf``), which implement every quantity from the
paper's definitions (read their docstrings). Each case takes route A and checks it
against an independent route B; a disagreement beyond 1e-28 relative rejects the case
(the reference is not trusted) and the rejection is listed by the script:

* heap and chute integrals (heap coefficients, V_heap(0), Q_heap, V_heap(z), Q_plate,
  chute width, chute jump): tanh-sinh in u vs Gauss-Legendre after a substitution
  (``cf.heap_integral``, ``nf.quad2``); the chute width also vs the paper's log form;
  the chute jump also vs the z-integral of eq. eq:phic where the layer is < 60 L* wide.
* phi* (gravity, chute): ``findroot`` in ln u vs the explicit inverse
  (``cf.solve_F_equals``); plug half-width mu F(phi*)/phi* vs mu P/phi* (explicit u*).
* profiles (eq. plog, static/moving logistic, eq. eq:phic) and the two fits: the closed
  form vs ``findroot`` on the integrated differential equation z(phi) (in ln u), the fits
  then evaluated in u with expm1/log1p; the closed form at a precision raised until two
  precisions agree (deep in the heap 1 - (1 - e)^(3/2) needs ~z/L/2.3 digits).
* plane shear: the closed forms vs ``findroot`` on S = mu P + (P - F(phi0))/r and
  dV/dz = ((P - F(phi0))/mu_N(phi0))^(1/2).
* angles: atan vs asin(m/sqrt(1 + m^2)); heap thickness: F0/(phi_M K) vs the form in
  sin and cos; lengths and the small-h plate form: the precision guard only (elementary).
* plate sliding angle: bisection then ``findroot`` on ln Q_heap(theta') = ln q, with a
  fresh quad of Q_heap(theta') as the residual check (``nf.q_plate_sliding_angle``).
* gravity layer (phi(0), phi(h), localization depth, velocity drop; one solve per draw):
  route A solves the mass balance with the closed-form logistic masses (bisection, then
  findroot on w = ln(phi_M/phi(0) - 1), ``nf.Gravity`` with the masses replaced); route B
  checks the root's mass balance with quadratures of both profiles (``nf.mass_quad``)
  and takes the velocity drop as Gauss-Legendre in y (u = u* e^(y^2)) vs tanh-sinh in z.
* uniform phi(0) (``gravity-phi-top-uniform``): closed-form masses + secant
  (``cf.phi_top_uniform_closed``) vs the quadrature mass balance at that root.

Every value is also recomputed at a higher precision (precision guard, 1e-30).

Condition numbers
-----------------
``cond`` is kappa = sum_i |x_i df/dx_i| / |f| over every float input and all six
parameters (central differences, ``cf.cond_number`` / ``nf.cond_multi``), 3 digits.
Rounding the inputs alone moves a double result by about kappa 2^-53 relative; the test
allows max(1e-12, 4 kappa 2^-53).

Output (deterministic: a rerun writes identical bytes)
------------------------------------------------------
    {"generator": ..., "seed": ..., "cases_per_quantity": ..., "cases": [
     {"quantity": q, "family": f, "edge": "<which edge, or empty>", "params": {6 floats},
      "inputs": {...}, "value": float | null, "cond": float | null, "tiny": bool}, ...]}

``value`` is the double nearest the exact value (null: the quantity does not exist, e.g.
no localization); ``tiny`` marks an exact value below the smallest normal double (the
double is subnormal or 0: the test then also accepts a flushed 0).
"""

import json
import os
import random
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)

import mpmath  # noqa: E402
from mpmath import mp, mpf  # noqa: E402

import closed_forms as cf  # noqa: E402  (sets mp.dps = 50)
import numeric_flows as nf  # noqa: E402  (sets mp.dps = 40)
from reference_common import OUT_DIR, PARAM_KEYS, DomainError, rel_diff  # noqa: E402
from reference_common import theta_max, theta_min  # noqa: E402

SEED = 20261216
N_CASES = int(os.environ.get("AUDIT_CASES", "30"))
# the quadrature-based references cost ~100x more: fewer draws
N_EXPENSIVE = int(os.environ.get("AUDIT_CASES_EXPENSIVE", "20"))
EXPENSIVE = {"heap-velocity-coefficient", "heap-flux-coefficient", "heap-surface-velocity",
             "heap-flux", "heap-velocity", "plate-flux", "plate-sliding-angle", "chute-velocity-jump"}
ROUTE_REL = mpf(10) ** -22   # six orders beyond double precision
GENERATOR = "tools/reference/audit.py"
mp.dps = 40


class Rejected(Exception):
    """A reference check failed for this draw: the case is left out and listed."""


def require(a, b, what, tol=ROUTE_REL):
    if a is None or b is None:
        if a is not b:
            raise Rejected("%s: %s vs %s" % (what, a, b))
        return
    d = rel_diff(a, b)
    if d > tol:
        raise Rejected("%s: %s vs %s (rel. diff %s)" % (what, mpmath.nstr(a, 25), mpmath.nstr(b, 25),
                                                          mpmath.nstr(d, 3)))


def dbl(x):
    return mpmath.libmp.to_float(mpf(x)._mpf_, rnd=mpmath.libmp.round_nearest)


# --------------------------------------------------------------------------
# Draws
# --------------------------------------------------------------------------

def loguni(r, lo, hi):
    return float(mp.exp(mpf(r.uniform(float(mp.log(lo)), float(mp.log(hi))))))


def g6(x):
    return float("%.6g" % x)


RANGES = dict(phi_m=(0.3, 0.8), f0=(0.2, 5.0), mu_t0=(0.1, 10.0), dilatancy=(0.5, 20.0), mu=(0.1, 1.0))


def draw_params(r, extreme=False):
    if extreme:  # every parameter at one end of its range
        pick = lambda k: RANGES[k][r.randrange(2)]
        pf = {k: pick(k) for k in ("phi_m", "f0", "mu_t0", "mu", "dilatancy")}
        pf["phi_max"] = 0.9 if (pf["phi_m"] < 0.5 or r.random() < 0.5) else g6(pf["phi_m"] + 0.01)
    else:
        phi_m = g6(r.uniform(0.3, 0.8))
        pf = dict(phi_m=phi_m, phi_max=g6(r.uniform(phi_m + 0.005, 0.9)), f0=g6(loguni(r, 0.2, 5)),
                  mu_t0=g6(loguni(r, 0.1, 10)), mu=g6(r.uniform(0.1, 1.0)),
                  dilatancy=g6(loguni(r, 0.5, 20)))
    return {k: pf[k] for k in PARAM_KEYS}


def mpp(pf):
    return {k: mpf(pf[k]) for k in PARAM_KEYS}


def draw_theta(r, p, edge):
    lo, hi = theta_min(p), theta_max(p)
    while True:
        if edge:
            d = mpf(loguni(r, 1e-12, 1e-9))
            side = r.randrange(2)
            t, tag = (lo * (1 + d), "theta near theta_min") if side == 0 else (hi * (1 - d), "theta near theta_max")
        else:
            t, tag = lo + mpf(r.uniform(0.001, 0.999)) * (hi - lo), ""
        th = dbl(t)
        if lo < th < hi:
            return th, tag


def draw_dense(r, p, edge, lo=None, hi=None):
    """A compaction in (lo, hi) (default (phi_m, phi_M)); at an edge within 1e-12..1e-6 of
    the span from either end."""
    lo = p["phi_m"] if lo is None else lo
    hi = p["phi_max"] if hi is None else hi
    while True:
        if edge:
            d = mpf(loguni(r, 1e-12, 1e-6))
            side = r.randrange(2)
            v = lo + d * (hi - lo) if side == 0 else hi - d * (hi - lo)
            tag = "near the lower end" if side == 0 else "near the upper end"
        else:
            v, tag = lo + mpf(r.uniform(0.001, 0.999)) * (hi - lo), ""
        x = dbl(v)
        if lo < x < hi:
            return x, tag


def depth(r, scale):
    return dbl(mpf(loguni(r, 1e-3, 1e3)) * scale)


def stress_ratio(r):
    """ln(Delta/u*) = P/F0 for phi* (chute P, gravity S/mu): log-uniform in [1e-3, 100]."""
    return mpf(loguni(r, 1e-3, 100))


# --------------------------------------------------------------------------
# References: each returns (value mpf | None, fast function for the condition number)
# --------------------------------------------------------------------------

def guarded(fn, p, x, dps=50):
    """fn at `dps` digits (with its own checks), confirmed by a re-evaluation 40 digits
    higher; the precision is raised until the two agree (cancelling closed forms)."""
    while True:
        with mp.workdps(dps):
            v = fn(p, x, check=True)
        with mp.workdps(dps + 40):
            hi = fn(p, x, check=False)
        if v is None or rel_diff(v, hi) <= mpf(10) ** -30:
            return +hi if v is not None else None
        if dps > 3000:
            raise Rejected("precision guard does not settle")
        dps *= 2


def invert_profile(z_of_v, z, v0):
    """v = ln u with z_of_v(v) = z (the integrated profile equation), by findroot."""
    try:
        return mp.findroot(lambda v: z_of_v(v) - z, (v0, v0 - mpf("0.5")), solver="secant")
    except (ValueError, ZeroDivisionError) as e:
        raise Rejected("profile inversion: %s" % e)


def heap_u_route_b(p, th, z):
    """u(z) of the heap from z = L [ln(phi/u) - ln(phi_m/Delta)] (eq. dens integrated)."""
    L = cf.heap_L(p, th)
    d, pM = cf.delta(p), p["phi_max"]
    if z == 0:
        return d
    c0 = mp.log(p["phi_m"] / d)
    return mp.exp(invert_profile(lambda v: L * (mp.log(pM - mp.exp(v)) - v - c0), z,
                                 mp.log(d) - z / L))


def logistic_u_route_b(pM, phi0, L, z):
    """u(z) of a logistic profile of length L through phi0: z = L [ln(phi/u) - ln(phi0/u0)]."""
    u0 = pM - phi0
    if z == 0:
        return u0
    c0 = mp.log(phi0 / u0)
    return mp.exp(invert_profile(lambda v: L * (mp.log(pM - mp.exp(v)) - v - c0), z,
                                 mp.log(u0) - z / L))


def fit_in_u(u_over_span):
    """1 - (1 - w)^(3/2) without cancellation for small w."""
    return -mp.expm1(mpf(1.5) * mp.log1p(-u_over_span))


def route_b(name, p, x):
    """The second, independent route of the elementary closed forms (None: guard only)."""
    pM, d = p["phi_max"], cf.delta(p)
    if name in ("theta-min", "theta-max"):
        m = p["mu"] + (0 if name == "theta-min" else 1 / p["dilatancy"])
        return mp.asin(m / mp.sqrt(1 + m * m))
    if name == "heap-thickness":
        th = x["theta"]
        return p["f0"] * mp.cos(th) / (pM * (mp.cos(th) - p["dilatancy"] * (mp.sin(th) - p["mu"] * mp.cos(th))))
    if name == "heap-phi":
        return pM - heap_u_route_b(p, x["theta"], x["z"])
    if name == "heap-velocity-fit":
        return fit_in_u(heap_u_route_b(p, x["theta"], x["z"]) / d)
    if name in ("plane-pressure", "plane-shear-rate", "plane-friction"):
        u0 = pM - x["phi0"]
        P0 = cf.F_u(p, u0)
        S, mu, r = x["s"], p["mu"], p["dilatancy"]
        if S <= mu * P0:
            P = P0
        else:
            P = mp.findroot(lambda P: mu * P + (P - P0) / r - S, (P0, P0 + 1), solver="secant")
        if name == "plane-pressure":
            return P
        if name == "plane-friction":
            return S / P
        return mp.sqrt((P - P0) / (r * cf.muT_u(p, u0))) if P > P0 else mpf(0)
    if name == "gravity-static-phi":
        return pM - logistic_u_route_b(pM, x["phi0"], p["f0"] / pM, x["z"])
    if name == "gravity-moving-phi":
        return pM - logistic_u_route_b(pM, x["phi_top"], cf.gravity_L(p), x["z"])
    if name in ("chute-phi", "chute-velocity-fit", "chute-plug-half-width"):
        u_s = d * mp.exp(-x["p"] / p["f0"])            # explicit inverse of P = F(phi*)
        phi_s = pM - u_s
        z_s = p["mu"] * x["p"] / phi_s                  # mu P/phi* (F(phi*) = P)
        if name == "chute-plug-half-width":
            return z_s
        Ls = p["f0"] / (p["dilatancy"] * pM)
        z = x["z"]
        if z <= z_s:
            u = u_s
        else:  # z - z* = L* [ln(phi*/u*) - ln(phi/u)]
            c0 = mp.log(phi_s / u_s)
            u = mp.exp(invert_profile(lambda v: z_s + Ls * (c0 - mp.log(pM - mp.exp(v)) + v), z,
                                      mp.log(u_s) + (z - z_s) / Ls))
        if name == "chute-phi":
            return pM - u
        u_w = pM - x["phi_w"]
        return fit_in_u((u_w - u) / (u_w - u_s)) if z > z_s else mpf(1)
    return None


# quantity -> its closed_forms.py function, q_ and the name with - as _
CF = {name: getattr(cf, "q_" + name.replace("-", "_")) for name in (
    "theta-min", "theta-max", "heap-thickness", "heap-phi", "heap-velocity-fit",
    "heap-velocity-coefficient", "heap-flux-coefficient", "heap-surface-velocity", "heap-flux",
    "plate-flux-small-h", "plane-pressure", "plane-shear-rate", "plane-friction",
    "gravity-static-length", "gravity-moving-length", "gravity-phi-star", "gravity-static-phi",
    "gravity-moving-phi", "chute-phi-star", "chute-plug-half-width", "chute-layer-length",
    "chute-layer-width", "chute-phi", "chute-velocity-fit",
)}
def heap_velocity(p, x, check=True):
    """V_heap(z) (eq. velo, dens, plog; eq. vprof): sqrt(s/K)/K int_0^{u(z)} (F/mu_T)^(1/2)
    F'/phi du. Route A: tanh-sinh after u = u(z) e^-t (smooth at any depth); route B:
    Gauss-Legendre after u = Delta e^(-y^2) near the surface (nf's variant b, which removes
    the square-root end point at u = Delta), Gauss-Legendre in t deeper down. nf's tanh-sinh in u itself keeps only ~19 digits below
    z ~ 200 L, so it is not used here."""
    th, z = x["theta"], x["z"]
    cf.check_theta(p, th)
    if z < 0:
        raise DomainError("z < 0")
    c = nf.PaperClosure(p)
    u_z = nf.heap_u(p, th, z)
    g = lambda u: mp.sqrt(c.F(u) / c.muT(u)) * c.Fp(u) / (c.pM - u)
    # u(z) is factored out: mp.quad's tolerance is absolute (~10^-dps), so an integrand
    # of size e^(-z/L) would stop it before any digit is right
    f_t = lambda t: g(u_z * mp.exp(-t)) * mp.exp(-t)
    ia = u_z * mp.quad(f_t, [0, 0.5, 1, 2, 4, 8, 16, 32, 64, 128])
    if check and u_z < c.d / 8:
        # deep (ln(Delta/u) > 2: no end point singularity in t): Gauss-Legendre in t
        ib = u_z * mp.quad(f_t, [0, 1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64, 96, 128],
                           method="gauss-legendre")
        require(ia, ib, "heap-velocity: tanh-sinh vs Gauss-Legendre in t")
    elif check:
        def g_y(y):
            u = c.d * mp.exp(-y * y)
            return g(u) * 2 * y * u
        y_lo = mp.sqrt(c.lnr(u_z)) if u_z < c.d else mpf(0)
        ib = mp.quad(g_y, [y_lo + t for t in nf.Y_PTS] + [mp.inf], method="gauss-legendre")
        require(ia, ib, "heap-velocity: tanh-sinh in t vs Gauss-Legendre in y")
    K, s = cf.K_of(p, th), cf.s_of(p, th)
    return mp.sqrt(s / K) / K * ia


NF = {  # quantity -> reference function (nf's check=True compares two quadratures)
    "heap-velocity": heap_velocity, "plate-flux": nf.q_plate_flux,
    "plate-sliding-angle": nf.q_plate_sliding_angle,
}


COND_DPS = 36
# central differences: the step must stay below the 1e-12 relative edge distances of theta;
# h^2 ~ 1e-32 and ~20 digits left at 36 digits
COND_STEP = mpf(10) ** -16
cf.COND_STEP = nf.COND_STEP = COND_STEP
CF_DEPS = {q[0]: q[3] for q in cf.QUANTITIES}
JUMP_DEPS = ("phi_m", "phi_max", "f0", "mu_t0", "dilatancy")


def cond_of(fn, p, x, value, deps=PARAM_KEYS):
    """kappa (3 digits) at COND_DPS digits: it needs only a few correct digits."""
    if value is None:
        return None
    if fn in CF.values():
        name = [k for k, f in CF.items() if f is fn][0]
        if name in ("heap-velocity-fit", "chute-velocity-fit"):
            # the closed form cancels deep in the layer; route B is in u, without cancellation
            fn = lambda p2, x2, check=False, name=name: route_b(name, p2, x2)
    try:
        with mp.workdps(COND_DPS):
            return cf.cond_number(fn, p, x, value, deps)[0]
    except (TypeError, ValueError, ZeroDivisionError):
        # e.g. the sliding angle's bracket ends 1e-30 below theta_max: 45 digits
        with mp.workdps(45):
            return cf.cond_number(fn, p, x, value, deps)[0]


def ref_single(name, p, x):
    fn = CF.get(name) or NF[name]
    if name == "plate-sliding-angle":
        # nf brackets the root 1e-30 (tmax - theta) below theta_max: with theta 1e-12 from
        # theta_max that needs more than 40 digits
        with mp.workdps(70):
            return ref_single_at(name, fn, p, x)
    return ref_single_at(name, fn, p, x)


def ref_single_at(name, fn, p, x):
    try:
        if name in CF and name in cf.QUAD_BASED:
            with mp.workdps(50):   # two quadratures compared to 1e-32 inside cf
                v = fn(p, x, check=True)
        elif name in CF:
            v = guarded(fn, p, x)
        else:
            with mp.workdps(max(40, mp.dps)):   # two quadratures compared inside (1e-30)
                v = fn(p, x, check=True)
        b = route_b(name, p, x)
        if b is not None:
            require(v, b, name + " route A vs route B")
    except SystemExit:
        raise Rejected(name + ": a check of closed_forms.py/numeric_flows.py failed (see stderr)")
    return v, cond_of(fn, p, x, v, CF_DEPS.get(name, PARAM_KEYS))


# -- chute velocity jump ------------------------------------------------------

def chute_jump(p, x, check=True):
    c, P, u_s, phi_s, u_w = nf.chute_setup(p, x, check)
    v = nf.chute_jump_phi(c, P, u_s, u_w, check)          # u (tanh-sinh) vs y (Gauss-Legendre)
    if check:
        width = nf.chute_width_quad(c, P, u_s, u_w, False)
        if width < 60 * c.f0 / (c.r * c.pM):
            require(v, nf.chute_jump_z_paper(c, P, u_s, width), "chute jump: phi vs z integral")
    return v


# -- gravity layer -------------------------------------------------------------

class ClosedMassGravity(nf.Gravity):
    """nf.Gravity with the closed-form logistic masses (route A of the mass balance) and,
    without checks, the velocity drop by Gauss-Legendre in y only."""

    def static_mass(self, variant):
        return nf.mass_closed(self.pM, self.b0, 0, self.h, self.L0)

    def mass(self, w, variant):
        return self.mass_closed(w)

    def velocity_drop(self, w, zm):
        if self.check:
            return super().velocity_drop(w, zm)
        c, S, mu, r, pM, L, us = self.c, self.S, self.mu, self.r, self.pM, self.L, self.us
        bt = mp.exp(w)

        def f_y(y):
            u = us * mp.exp(y * y)
            rad = S - mu * (r * S + c.F(u)) / (1 + mu * r)
            return (mp.sqrt(rad) if rad > 0 else 0) / mp.sqrt(c.muT(u)) * pM * L / (pM - u) * 2 * y

        y_top = mp.sqrt(mp.log(pM * bt / (1 + bt) / us))
        lb = mp.log(nf.logistic_u(pM, bt, zm, L) / us)
        y_bot = mp.sqrt(lb) if lb > 0 else mpf(0)
        return mp.quad(f_y, nf.linspace(y_bot, y_top, 16), method="gauss-legendre")


GRAVITY = ("gravity-phi-top", "gravity-phi-bottom", "gravity-localization-depth", "gravity-velocity-drop")
GKEY = dict(zip(GRAVITY, ("phi_top", "phi_bottom", "z_loc", "drop")))


def ref_gravity(p, x):
    try:
        with mp.workdps(40):
            g = ClosedMassGravity(p, x, True)
            res = g.solve()
            if res["w"] is not None:
                # route B: the root's mass balance with quadratures of both profiles
                h = g.h
                m0 = nf.mass_quad(g.pM, g.b0, mpf(0), h, g.L0, g.L0, "a")
                zl = g.z_loc(res["w"])
                if zl >= h:
                    m = nf.mass_quad(g.pM, mp.exp(res["w"]), mpf(0), h, g.L, g.L, "a")
                else:
                    m = (nf.mass_quad(g.pM, mp.exp(res["w"]), mpf(0), zl, g.L, g.L, "a")
                         + nf.mass_quad(g.pM, g.bs, zl, h, g.L0, g.L0, "a"))
                require(m, m0, "gravity mass balance by quadrature at the closed-form root",
                        mpf(10) ** -30)
            w = res["w"]
            vals = {k: res[k] for k in GKEY.values()}
            fast = lambda p2, x2: {k: v for k, v in ClosedMassGravity(p2, x2, False).solve(w).items()
                                   if k in vals}
        with mp.workdps(COND_DPS):
            conds = nf.cond_multi(fast, p, x, vals, PARAM_KEYS)
    except SystemExit:
        raise Rejected("gravity: a check of numeric_flows.py failed (see stderr)")
    return {q: (vals[GKEY[q]], conds[GKEY[q]]) for q in GRAVITY}, res["state"]


def ref_uniform_top(p, x, check=True):
    with mp.workdps(40):
        top = cf.phi_top_uniform_closed(p, x)
        if check:
            L0, L = p["f0"] / p["phi_max"], cf.gravity_L(p)
            m0 = cf.mass_quad(p, x["phi0"], L0, x["h"], L, "a")
            m = cf.mass_quad(p, top, L, x["h"], L, "a")
            require(m, m0, "uniform phi(0): mass balance by quadrature", mpf(10) ** -30)
    return top


# --------------------------------------------------------------------------
# Inputs of each quantity (as its flow! declaration in src/flows/ states them)
# --------------------------------------------------------------------------

QUANTITIES = [
    ("theta-min", "angles", ()), ("theta-max", "angles", ()),
    ("heap-thickness", "heap", ("theta",)), ("heap-phi", "heap profile", ("theta", "z")),
    ("heap-velocity-fit", "heap profile", ("theta", "z")),
    ("heap-velocity-coefficient", "heap integrals", ()), ("heap-flux-coefficient", "heap integrals", ()),
    ("heap-surface-velocity", "heap integrals", ("theta",)), ("heap-flux", "heap integrals", ("theta",)),
    ("heap-velocity", "heap integrals", ("theta", "z")),
    ("plate-flux-small-h", "plate", ("theta", "h", "vs")), ("plate-flux", "plate", ("theta", "h", "vs")),
    ("plate-sliding-angle", "plate", ("theta", "q")),
    ("plane-pressure", "plane", ("phi0", "s")), ("plane-shear-rate", "plane", ("phi0", "s")),
    ("plane-friction", "plane", ("phi0", "s")),
    ("gravity-static-length", "lengths", ()), ("gravity-moving-length", "lengths", ()),
    ("gravity-phi-star", "phi*", ("s",)),
    ("gravity-static-phi", "gravity profile", ("phi0", "z")),
    ("gravity-moving-phi", "gravity profile", ("phi_top", "z")),
    ("gravity-phi-top-uniform", "gravity layer", ("h", "phi0")),
    ("gravity-layer", "gravity layer", ("h", "phi0", "s")),  # the four GRAVITY quantities
    ("chute-phi-star", "phi*", ("p",)), ("chute-plug-half-width", "phi*", ("p",)),
    ("chute-layer-length", "lengths", ()), ("chute-layer-width", "chute", ("p", "phi_w")),
    ("chute-phi", "chute profile", ("p", "z")), ("chute-velocity-fit", "chute profile", ("p", "phi_w", "z")),
    ("chute-velocity-jump", "chute", ("p", "phi_w")),
]


DEEP = ("heap-velocity",)  # Q_plate at h/L > 500: nf's reference takes minutes a case


def draw_inputs(name, r, p, edge):
    """(inputs as floats, edge description)."""
    d, pM = cf.delta(p), p["phi_max"]
    x, tags = {}, []
    ins = dict((n, i) for n, _, i in QUANTITIES)[name]
    if "theta" in ins:
        x["theta"], t = draw_theta(r, p, edge)
        tags.append(t)
        L = cf.heap_L(p, mpf(x["theta"]))
        # half of the interior draws of V(z) (a third of all) are deep layers,
        # z/L in [500, 1000], where u and V leave the range of doubles
        deep = name in DEEP and not edge and r.random() < 0.5
        if deep:
            tags.append("deep layer")
        if "z" in ins:
            x["z"] = dbl(mpf(r.uniform(500, 1000)) * L) if deep else (0.0 if r.random() < 0.1 else depth(r, L))
        if "h" in ins:
            x["h"] = dbl(mpf(r.uniform(500, 1000)) * L) if deep else depth(r, L)
            x["vs"] = 0.0 if r.random() < 0.3 else loguni(r, 1e-3, 10)
        if "q" in ins:
            th = mpf(x["theta"])
            t2 = th + mpf(r.uniform(0.01, 0.99)) * (theta_max(p) - th)
            with mp.workdps(40):
                x["q"] = dbl(nf.heap_flux_paper(p, t2, False)[0])
    elif name in ("plane-pressure", "plane-shear-rate", "plane-friction"):
        x["phi0"], t = draw_dense(r, p, edge)
        tags.append(t and "phi0 " + t)
        muP0 = p["mu"] * cf.F_u(p, pM - mpf(x["phi0"]))
        ratio = r.uniform(0.05, 0.99) if r.random() < 0.3 else 1 + loguni(r, 1e-6, 100)
        x["s"] = dbl(muP0 * mpf(ratio))
    elif name == "gravity-phi-star":
        x["s"] = dbl(p["mu"] * p["f0"] * stress_ratio(r))
    elif name in ("gravity-static-phi", "gravity-moving-phi"):
        key = "phi0" if name == "gravity-static-phi" else "phi_top"
        x[key], t = draw_dense(r, p, edge)
        tags.append(t and key + " " + t)
        L = p["f0"] / pM if key == "phi0" else cf.gravity_L(p)
        x["z"] = 0.0 if r.random() < 0.1 else depth(r, L)
    elif name in ("gravity-phi-top-uniform", "gravity-layer"):
        x["h"] = depth(r, p["f0"] / pM)
        x["phi0"], t = draw_dense(r, p, edge)
        tags.append(t and "phi0 " + t)
        if name == "gravity-layer":
            u0 = pM - mpf(x["phi0"])
            if r.random() < 0.15:   # at rest
                x["s"] = dbl(p["mu"] * cf.F_u(p, u0) * mpf(r.uniform(0.3, 0.99)))
            else:                    # phi* above phi0: u* = u0 e^-y
                x["s"] = dbl(p["mu"] * cf.F_u(p, u0 * mp.exp(-mpf(loguni(r, 1e-6, 30)))))
    elif "p" in ins:
        x["p"] = dbl(p["f0"] * stress_ratio(r))
        u_s = d * mp.exp(-mpf(x["p"]) / p["f0"])
        phi_s = pM - u_s
        if "phi_w" in ins:
            x["phi_w"], t = draw_dense(r, p, edge, p["phi_m"], phi_s)
            tags.append(t and "phi_w " + t.replace("lower end", "phi_m").replace("upper end", "phi*"))
        if "z" in ins:
            z_s = p["mu"] * mpf(x["p"]) / phi_s
            Ls = p["f0"] / (p["dilatancy"] * pM)
            pw = mpf(x["phi_w"]) if "phi_w" in ins else p["phi_m"]
            width = Ls * mp.log((pM / pw - 1) / (pM / phi_s - 1))
            x["z"] = dbl(max(mpf(0), z_s + mpf(r.uniform(-0.2, 1.0)) * width))
    return {k: x[k] for k in sorted(x)}, "; ".join(t for t in tags if t)


def run():
    t_start = time.time()
    cases, rejected, timing = [], [], []
    only = os.environ.get("AUDIT_ONLY")
    cache = os.environ.get("AUDIT_CACHE")  # development only: per-quantity results kept there
    for name, family, ins in QUANTITIES:
        if only and name not in only.split(","):
            continue
        t0 = time.time()
        part = cache and os.path.join(cache, name + ".json")
        if part and os.path.exists(part):
            with open(part, encoding="utf-8") as fh:
                saved = json.load(fh)
            cases += saved["cases"]
            rejected += saved["rejected"]
            continue
        first = len(cases)
        first_rejected = len(rejected)
        r = random.Random("%d:%s" % (SEED, name))
        n_done, tries = 0, 0
        wanted = N_EXPENSIVE if name in EXPENSIVE else N_CASES
        while n_done < wanted and tries < 3 * wanted:
            tries += 1
            edge = n_done % 3 == 0
            pf = draw_params(r, extreme=edge and not ins)
            p = mpp(pf)
            xf = {}
            try:
                xf, tag = draw_inputs(name, r, p, edge)
                if edge and not ins:
                    tag = "parameters at the ends of their ranges"
                x = {k: mpf(v) for k, v in xf.items()}
                if name == "gravity-layer":
                    out, state = ref_gravity(p, x)
                    tag = (tag + "; " if tag else "") + "state " + state
                    items = [(q, v, c) for q, (v, c) in out.items()]
                elif name == "gravity-phi-top-uniform":
                    v = ref_uniform_top(p, x)
                    items = [(name, v, cond_of(ref_uniform_top, p, x, v))]
                elif name == "chute-velocity-jump":
                    with mp.workdps(40):
                        v = chute_jump(p, x)
                    items = [(name, v, cond_of(chute_jump, p, x, v, JUMP_DEPS))]
                else:
                    v, c = ref_single(name, p, x)
                    items = [(name, v, c)]
            except SystemExit:
                rejected.append("%s %s %s: a check of closed_forms.py/numeric_flows.py failed"
                                " (printed above)" % (name, json.dumps(pf), json.dumps(xf)))
                continue
            except (DomainError, Rejected, TypeError, ValueError, ZeroDivisionError) as e:
                rejected.append("%s %s %s: %s" % (name, json.dumps(pf), json.dumps(xf), e))
                continue
            for q, v, c in items:
                case = {"quantity": q, "family": family, "edge": tag, "params": pf, "inputs": xf,
                        "value": None if v is None else dbl(v), "cond": c,
                        "tiny": v is not None and v != 0 and abs(v) < mpf(2) ** -1022}
                cases.append(case)
            n_done += 1
        timing.append((name, n_done, time.time() - t0))
        if part:
            os.makedirs(cache, exist_ok=True)
            with open(part, "w", encoding="utf-8") as fh:
                json.dump({"cases": cases[first:], "rejected": rejected[first_rejected:]}, fh)
        sys.stderr.write("%-28s %3d cases %6.1fs\n" % (name, n_done, time.time() - t0))
    lines = [json.dumps(c, separators=(",", ":")) for c in cases]
    text = ('{"generator":"%s","seed":%d,"cases_per_quantity":[%d,%d],"route_rel":"1e-22","cases":[\n'
            % (GENERATOR, SEED, N_CASES, N_EXPENSIVE)) + ",\n".join(lines) + "\n]}\n"
    json.loads(text)
    path = os.path.join(OUT_DIR, "audit.json")
    with open(path, "w", encoding="utf-8", newline="\n") as fh:
        fh.write(text)
    print("%d cases written to %s (%.0f s)" % (len(cases), path, time.time() - t_start))
    for line in rejected:
        print("rejected: " + line)


if __name__ == "__main__":
    run()
