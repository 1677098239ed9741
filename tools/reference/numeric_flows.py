#!/usr/bin/env python3
"""High-precision reference values for granshear's numeric flow solvers.

What it computes
----------------
This script is the quadrature / root-finding counterpart of ``closed_forms.py``.
For the parameter sets "3d", "2d" and "wide" it evaluates, straight from the
integral definitions of Josserand, Lagree & Lhuillier (paper labels such as
(eq. qplate) are cited next to each quantity), the quantities the Rust numeric
layer computes, and writes one JSON file per quantity into
``tests/data/numeric-<quantity>.json`` (path found from this file's location, so
run it from anywhere: ``python3 tools/reference/numeric_flows.py``). Units are
dimensionless (D = g = rho = 1), angles in radians.

Closures (everything written in u = phi_M - phi, Delta = phi_M - phi_m):

* "paper" (eq. eq:FmuT): F = F0 ln(Delta/u), F' = dF/dphi = F0/u,
  mu_T = mu_T0 (Delta/u)^2, mu_N = r mu_T with r = mu_N/mu_T ("dilatancy"),
  mu constant.
* "linear-friction": the same F, mu_T, r but
  mu(phi) = mu_dense + (mu_loose - mu_dense) u/Delta, so mu(phi_m) = mu_loose,
  mu(phi_M) = mu_dense, dmu/dphi = -(mu_loose - mu_dense)/Delta. The case
  carries "mu_loose" (the double params.mu + 0.1, as a Rust f64 sum gives it)
  and "mu_dense" (= params.mu); params.mu itself is not used by this closure.

Quantities and files (file tests/data/numeric-<name>.json)
----------------------------------------------------------
heap-velocity [theta, z]      V_heap(z) = int_{phi(z)}^{phi_M} (s F/(mu_T K))^(1/2) (F'/K) dphi/phi,
                              phi(z) from eq. plog (eq. velo, dens, vprof).
plate-flux [theta, h, vs]     eq. qplate.  Checked once against the direct double
                              integral int_0^h phi(z) [vs + int_z^h |V'| dz'] dz.
plate-sliding-angle [theta, q]  alpha = theta' - theta with Q_heap(theta') = q,
                              Q_heap from eq. qheap with the integral by quad. Cases
                              with q <= Q_heap(theta) (alpha <= 0: no immature sliding
                              flow, the paper defines alpha only for Q_plate > Q_heap)
                              are skipped and listed by the script.
gravity-phi-top, gravity-phi-bottom, gravity-localization-depth,
gravity-velocity-drop [h, phi0, s]   plane shear with gravity; reading below.
chute-velocity-jump, chute-layer-width [p, phi_w]   vertical chute, both closures.
heap-surface-velocity, heap-flux [theta]   general free-surface equations, both
                              closures.

Reading of the plane shear with gravity (section "With gravity")
----------------------------------------------------------------
z = 0 upper plate, z = h lower plate. Static profile phi0(z): F'(phi0) dphi0/dz = phi0,
phi0(0) = phi0, i.e. the logistic of length L0 = F0/phi_M. Static mass
M0 = int_0^h phi0 dz (quad). If S <= mu F(phi0) the layer is static: phi(0) = phi0,
phi(h) = phi0(h), localization depth 0, velocity drop 0 (state "static").
Otherwise phi* solves mu F(phi*) = S (findroot in ln u). For a trial top compaction
phi_t (0 < phi_t < phi*, possibly below phi_m) the moving profile solves
H'(phi) dphi/dz = phi, H = (r S + F)/(1 + mu r): the logistic of length
L = L0/(1 + mu r). If it reaches phi* at z_loc < h the layer below is static and
follows the static law from phi(z_loc) = phi* (logistic of length L0). The composite
profile's mass int_0^h phi dz (quad, split at z_loc) must equal M0; phi(0) is that
phi_t (bisection on w = ln(phi_M/phi_t - 1) to get a bracket, then findroot
"anderson" inside the bracket). State "localized" if z_loc < h (localization depth
= z_loc, the thickness of the sheared layer), else "moving" (localization depth
null). Velocity drop V(0) - V(h) = int_0^{min(z_loc, h)} sqrt((S - mu tau_zz)/mu_T) dz
with tau_zz = H(phi(z)), i.e. (1 + mu r) V'^2 = (S - mu F)/mu_T.

How it is independent of the Rust code
--------------------------------------
* mpmath 1.3.0 at ``mp.dps = 40``. Every input and parameter is a Python float
  converted exactly with mpf(float); the value written is float(result), the
  nearest double, printed with repr.
* Every integral is computed twice and the script aborts if the two differ by
  more than 1e-30 relative, or if a quad error estimate exceeds that:
  variant a is tanh-sinh in the natural variable (u, ln u or z) with splits that
  cluster toward the singular ends; variant b is Gauss-Legendre after a
  substitution that removes the end singularity (u = Delta exp(-y^2) for the
  free-surface integrals, u = u* exp(y^2) for the chute and the gravity velocity
  drop) or Gauss-Legendre with other splits (masses). Roots found with variant a
  are re-checked by a Newton step with variant b.
* No series, polylogarithm or closed-form integral is used for a value. The
  closed forms (paper's chute log width, closed-form gravity mass, explicit
  inverses for phi*, the factorised paper heap formulas) appear only as
  assertions.
* Precision guard: every value is recomputed at 60 digits (variant a only) and
  must agree to 1e-30 relative.
* Consistency checks (abort on failure): eq. qplate vs the direct double
  integral of phi V; the general free-surface integrals with mu' = 0 vs the
  factorised paper formulas (eq. vheap, qheap); the chute width vs the paper's
  log formula; the chute velocity jump of the paper closure in z (eq:phic) vs in
  phi vs the general-closure integral; the gravity mass quad vs the closed-form
  logistic mass; z_loc (log inversion) vs findroot of phi(z_loc) = phi*.

Output schema (one file per quantity), as closed_forms.py plus optional fields
-------------------------------------------------------------------------------
    {"quantity": ..., "generator": "tools/reference/numeric_flows.py",
     "mpmath_dps": 40, "definition": "<formula>",
     "cases": [{"set": "3d", ["closure": "paper"|"linear-friction",
                "mu_loose": x, "mu_dense": y,] "params": {...6 floats...},
                "inputs": {...}, "value": <float or null>, "cond": <float or null>,
                ["state": "static"|"moving"|"localized",] "note": "<text>"}, ...]}

"closure" is present only in files holding both closures (default "paper").
"cond" is the relative condition number sum_i |x_i df/dx_i| / |f| over the float
inputs and parameters (central differences with relative step 1e-20, 3 significant
digits; 0 when the value is 0, null when the value is null). For the
linear-friction closure mu_loose and mu_dense replace mu in that sum.

The output is deterministic: a second run writes identical bytes.
"""

import json
import os
import sys
import time

import mpmath
from mpmath import mp, mpf

# The model's helpers shared by every generator (no precision set there).
from reference_common import OUT_DIR, PARAM_KEYS, SETS  # noqa: E402
from reference_common import DomainError, K_of, case_line, check_theta, rel_diff, s_of, theta_max, theta_min  # noqa: E402
from reference_common import central_differences, write_cases  # noqa: E402

assert mpmath.__version__ == "1.3.0", mpmath.__version__

DPS = 40
GUARD_DPS = 60
mp.dps = DPS
CHECK_REL = mpf(10) ** -30
GENERATOR = "tools/reference/numeric_flows.py"
MU_LOOSE_OFFSET = 0.1

VERBOSE = "-v" in sys.argv
LOG = []  # consistency-check outcomes, printed at the end


def abort(msg):
    sys.stderr.write("numeric_flows.py: CHECK FAILED: %s\n" % msg)
    sys.exit(1)


def bisect_then_findroot(f, lo, hi, bisections, label):
    """A root of f in [lo, hi], where f changes sign: `bisections` halvings keep the sign
    change, then findroot (anderson) inside the bracket, which the root must not leave."""
    low_positive = f(lo) > 0
    for _ in range(bisections):
        mid = (lo + hi) / 2
        if (f(mid) > 0) if low_positive else (f(mid) < 0):
            lo = mid
        else:
            hi = mid
    root = mp.findroot(f, (lo, hi), solver="anderson")
    if not (lo <= root <= hi):
        abort(label + ": root left its bracket")
    return root


def info(msg):
    if VERBOSE:
        sys.stderr.write(msg + "\n")


def require_close(a, b, what, tol=None):
    tol = CHECK_REL if tol is None else tol
    d = rel_diff(a, b)
    if d > tol:
        abort("%s: %s vs %s (rel. diff %s > %s)"
              % (what, mpmath.nstr(a, 40), mpmath.nstr(b, 40), mpmath.nstr(d, 3),
                 mpmath.nstr(tol, 3)))
    return d


def to_double(x):
    """Nearest double to an mpf (round-to-nearest, ties to even)."""
    v = mpmath.libmp.to_float(mpf(x)._mpf_, rnd=mpmath.libmp.round_nearest)
    if v != v or v in (float("inf"), float("-inf")):
        abort("non-finite value %r" % v)
    return v


def quad2(what, fa, pts_a, fb, pts_b, check, method_b="gauss-legendre"):
    """Variant a (tanh-sinh on pts_a); with check, also variant b and compare."""
    va, ea = mp.quad(fa, pts_a, method="tanh-sinh", error=True)
    if not check:
        return va
    vb, eb = mp.quad(fb, pts_b, method=method_b, error=True)
    require_close(va, vb, what + ": quad variant a vs b")
    for e, n in ((ea, "a"), (eb, "b")):
        # mpmath floors its estimate near 10^-dps absolute: ignore estimates below
        # mp.eps (the a/b agreement above is the relative check for tiny values)
        if e > CHECK_REL * abs(va) and e > mp.eps:
            abort("%s: quad error estimate of variant %s = %s (value %s)"
                  % (what, n, mpmath.nstr(e, 3), mpmath.nstr(va, 10)))
    return va


def steps(a, b, step, cap=None):
    """a, a + step, ..., b (at most cap interior points)."""
    pts = [a]
    k = 1
    while a + k * step < b and (cap is None or k <= cap):
        pts.append(a + k * step)
        k += 1
    pts.append(b)
    return pts


def geometric(a, b, ratio=2):
    """a, a*ratio, a*ratio^2, ..., b (0 < a < b)."""
    pts = [a]
    while pts[-1] * ratio < b:
        pts.append(pts[-1] * ratio)
    pts.append(b)
    return pts


def linspace(a, b, n):
    return [a + (b - a) * k / n for k in range(n + 1)]


# --------------------------------------------------------------------------
# Closures, written in u = phi_M - phi
# --------------------------------------------------------------------------

class Closure:
    def __init__(self, p):
        self.p = p
        self.pM = p["phi_max"]
        self.pm = p["phi_m"]
        self.d = p["phi_max"] - p["phi_m"]   # exact: difference of two doubles
        self.f0 = p["f0"]
        self.mt0 = p["mu_t0"]
        self.r = p["dilatancy"]

    def lnr(self, u):
        """ln(Delta/u) without cancellation near u = Delta."""
        if u < self.d / 2:
            return mp.log(self.d / u)
        return -mp.log1p((u - self.d) / self.d)

    def F(self, u):
        return self.f0 * self.lnr(u)

    def Fp(self, u):          # dF/dphi
        return self.f0 / u

    def muT(self, u):
        return self.mt0 * (self.d / u) ** 2

    def muN(self, u):
        return self.r * self.muT(u)


class PaperClosure(Closure):
    name = "paper"

    def mu(self, u):
        return self.p["mu"]

    def mup(self, u):         # dmu/dphi
        return mpf(0)

    def mu_range(self):
        return self.p["mu"], self.p["mu"]


class LinearFrictionClosure(Closure):
    name = "linear-friction"

    def mu(self, u):
        ml, md = self.p["mu_loose"], self.p["mu_dense"]
        return md + (ml - md) * u / self.d

    def mup(self, u):
        return -(self.p["mu_loose"] - self.p["mu_dense"]) / self.d

    def mu_range(self):       # (min, max) over [phi_m, phi_M]
        a, b = self.p["mu_dense"], self.p["mu_loose"]
        return min(a, b), max(a, b)


def closure_of(p):
    if p.get("closure", "paper") == "paper":
        return PaperClosure(p)
    return LinearFrictionClosure(p)


# --------------------------------------------------------------------------
# Free surface: angles, K, s (paper closure: constants)
# --------------------------------------------------------------------------

def heap_L(p, theta):
    return p["f0"] / (p["phi_max"] * K_of(p, theta))


def heap_u(p, theta, z):
    """u = phi_M - phi_heap(z) from eq. plog, without cancellation."""
    d = p["phi_max"] - p["phi_m"]
    if z == 0:
        return d                     # phi(0) = phi_m exactly
    a = d / p["phi_m"]               # phi_M/phi_m - 1
    ae = a * mp.exp(-z / heap_L(p, theta))
    return min(p["phi_max"] * ae / (1 + ae), d)


Y_PTS = [mpf(x) for x in (0, 0.25, 0.5, 1, 1.5, 2, 2.5, 3, 4, 5, 6, 7, 8, 10, 12)]


def paper_heap_integral(p, n, u_lo, u_hi, check, what):
    """int over u in [u_lo, u_hi] of (F^n/mu_T)^(1/2) F' / phi du  (paper closure;
    the phi-integral from phi_M - u_hi to phi_M - u_lo). u_lo = 0 or u_hi = Delta
    allowed."""
    c = PaperClosure(p)
    d, pM = c.d, c.pM

    def g_u(u):
        return mp.sqrt(c.F(u) ** n / c.muT(u)) * c.Fp(u) / (pM - u)

    # variant a: tanh-sinh in u, splits clustering to both ends
    pts = {u_hi}
    if u_lo == 0:
        pts.add(mpf(0))
        for x in (1e-12, 1e-4, 1e-2, 0.2, 0.6):
            pts.add(u_hi * mpf(x))
    else:
        pts.update(geometric(u_lo, u_hi, 4))
    gap = d - u_hi       # distance of the upper end to the u = Delta singularity
    if gap > d * mpf(10) ** -30:
        k = 1
        while u_hi - gap * k > (u_lo + u_hi) / 2:
            pts.add(u_hi - gap * k)
            k *= 4
    pts_a = sorted(pts)

    # variant b: u = Delta exp(-y^2), du = -2 y u dy; Gauss-Legendre in y
    def g_y(y):
        u = d * mp.exp(-y * y)
        return g_u(u) * 2 * y * u

    y_lo = mp.sqrt(c.lnr(u_hi)) if u_hi < d else mpf(0)
    if u_lo == 0:
        pts_b = [y_lo + t for t in Y_PTS] + [mp.inf]
    else:
        y_hi = mp.sqrt(c.lnr(u_lo))
        pts_b = linspace(y_lo, y_hi, 8)
    return quad2(what, g_u, pts_a, g_y, pts_b, check)


# --------------------------------------------------------------------------
# 1. heap-velocity  (eq. velo, dens, plog; eq. vprof numerator)
# --------------------------------------------------------------------------

def q_heap_velocity(p, x, check=True):
    th, z = x["theta"], x["z"]
    check_theta(p, th)
    if z < 0:
        raise DomainError("z < 0")
    K, s = K_of(p, th), s_of(p, th)
    u_z = heap_u(p, th, z)
    I = paper_heap_integral(p, 1, mpf(0), u_z, check, "heap-velocity")
    # (s F/(mu_T K))^(1/2) F'/K = (s/K)^(1/2)/K * (F/mu_T)^(1/2) F'
    return mp.sqrt(s / K) / K * I


# --------------------------------------------------------------------------
# 2. plate-flux  (eq. qplate)
# --------------------------------------------------------------------------

def q_plate_flux(p, x, check=True):
    th, h, vs = x["theta"], x["h"], x["vs"]
    check_theta(p, th)
    if not h > 0:
        raise DomainError("h <= 0")
    c = PaperClosure(p)
    K, s = K_of(p, th), s_of(p, th)
    u_h = heap_u(p, th, h)
    I = paper_heap_integral(p, 3, u_h, c.d, check, "plate-flux")
    return c.F(u_h) / K * vs + mp.sqrt(s) / K ** mpf(2.5) * I


def plate_flux_double_integral(p, x):
    """int_0^h phi(z) V(z) dz, V(z) = vs + int_z^h |V'(z')| dz' (eq. velo, plog),
    as a nested quad in z (no use of tau_zz = F/K)."""
    th, h, vs = x["theta"], x["h"], x["vs"]
    c = PaperClosure(p)
    K, s = K_of(p, th), s_of(p, th)

    def dv(z):                      # |V'(z)|
        u = heap_u(p, th, z)
        return mp.sqrt(s * c.F(u) / (c.muT(u) * K))

    def V(z):
        return vs + mp.quad(dv, [z, (z + h) / 2, h])

    def integrand(z):
        return (c.pM - heap_u(p, th, z)) * V(z)

    return mp.quad(integrand, [0, h / 4, h / 2, h])


# --------------------------------------------------------------------------
# 3. plate-sliding-angle  (Q_heap(theta + alpha) = q, eq. qheap)
# --------------------------------------------------------------------------

def heap_flux_paper(p, theta, check):
    c = PaperClosure(p)
    I3 = paper_heap_integral(p, 3, mpf(0), c.d, check, "Q_heap integral")
    return mp.sqrt(s_of(p, theta)) / K_of(p, theta) ** mpf(2.5) * I3, I3


def q_plate_sliding_angle(p, x, check=True):
    th, q = x["theta"], x["q"]
    check_theta(p, th)
    if not q > 0:
        raise DomainError("q <= 0")
    Qth, I3 = heap_flux_paper(p, th, check)
    if q <= Qth:
        raise DomainError("q <= Q_heap(theta): no immature sliding flow (alpha <= 0)")
    tmax = theta_max(p)
    lnq = mp.log(q / I3)

    def eq(t):      # ln Q_heap(t) - ln q, monotonic in t on (theta_min, theta_max)
        return mp.log(s_of(p, t)) / 2 - mpf(2.5) * mp.log(K_of(p, t)) - lnq

    # bracket by bisection, then findroot (anderson) inside the bracket
    lo, hi = th, tmax - (tmax - th) * mpf(10) ** -30
    if not (eq(lo) < 0 < eq(hi)):
        raise DomainError("no root in (theta, theta_max)")
    t = bisect_then_findroot(eq, lo, hi, 20, "plate-sliding-angle")
    if check:
        # residual with the flux itself, Q_heap(t) from a fresh checked quad
        Qt, _ = heap_flux_paper(p, t, True)
        require_close(Qt, q, "plate-sliding-angle residual Q_heap(theta') = q", mpf(10) ** -35)
    return t - th


# --------------------------------------------------------------------------
# 6. heap surface velocity and flux, general free-surface equations
# --------------------------------------------------------------------------

def general_theta_range(c):
    mn, mx = c.mu_range()
    return mp.atan(mx), mp.atan(mn + 1 / c.r)


def general_heap(p, x, kind, check=True):
    """kind "v": V(0) = int (s F/(mu_T K))^(1/2) G' dphi/phi (eq. velo, dens);
    kind "q": Q = int G (s F/(mu_T K))^(1/2) G' dphi/phi (eq. qheap), G = F/K,
    G' = F'/K - F K'/K^2, K' = r mu'(phi), over phi in (phi_m, phi_M)."""
    c = closure_of(p)
    th = x["theta"]
    lo, hi = general_theta_range(c)
    if not (lo < th < hi):
        raise DomainError("theta outside the stationary range of the closure")
    tn, sn, cs = mp.tan(th), mp.sin(th), mp.cos(th)
    r, d, pM = c.r, c.d, c.pM

    def g_u(u):
        mu = c.mu(u)
        K = 1 - r * (tn - mu)
        s = sn - mu * cs
        Kp = r * c.mup(u)
        F = c.F(u)
        G = F / K
        Gp = c.Fp(u) / K - F * Kp / K ** 2
        v = mp.sqrt(s * F / (c.muT(u) * K)) * Gp / (pM - u)
        return v if kind == "v" else G * v

    pts_a = [mpf(0)] + [d * mpf(t) for t in (1e-12, 1e-4, 1e-2, 0.2, 0.6)] + [d]

    def g_y(y):
        u = d * mp.exp(-y * y)
        return g_u(u) * 2 * y * u

    pts_b = Y_PTS + [mp.inf]
    return quad2("heap-%s (%s closure)" % (kind, c.name), g_u, pts_a, g_y, pts_b, check)


def q_heap_surface_velocity(p, x, check=True):
    return general_heap(p, x, "v", check)


def q_heap_flux(p, x, check=True):
    return general_heap(p, x, "q", check)


def check_general_vs_paper(p, th):
    """General integrals with mu' = 0 vs the factorised eq. vheap / qheap."""
    c = PaperClosure(p)
    K, s = K_of(p, th), s_of(p, th)
    I1 = paper_heap_integral(p, 1, mpf(0), c.d, True, "I1")
    I3 = paper_heap_integral(p, 3, mpf(0), c.d, True, "I3")
    v = general_heap(p, {"theta": th}, "v", True)
    q = general_heap(p, {"theta": th}, "q", True)
    d1 = require_close(v, mp.sqrt(s) / K ** mpf(1.5) * I1, "general V(0) vs eq. vheap")
    d2 = require_close(q, mp.sqrt(s) / K ** mpf(2.5) * I3, "general Q vs eq. qheap")
    return max(d1, d2)


# --------------------------------------------------------------------------
# phi* from coef * F(phi*) = target (findroot in v = ln u)
# --------------------------------------------------------------------------

def solve_F_equals(p, target, coef, check=True):
    c = PaperClosure(p)
    if not (target > 0 and coef > 0):
        raise DomainError("target must be > 0")

    def eq(v):
        return coef * c.F(mp.exp(v)) - target

    v0 = mp.log(c.d / 2)
    v = mp.findroot(eq, (v0, v0 - 1), solver="secant")
    u = mp.exp(v)
    if check:
        u_inverse = c.d * mp.exp(-target / (coef * c.f0))   # assertion only
        require_close(u, u_inverse, "phi* findroot vs explicit inverse", mpf(10) ** -36)
    return u


# --------------------------------------------------------------------------
# 5. vertical chute: velocity jump and layer width (eq. velochute, denschute)
# --------------------------------------------------------------------------

def chute_setup(p, x, check):
    c = closure_of(p)
    P, phi_w = x["p"], x["phi_w"]
    u_s = solve_F_equals(p, P, mpf(1), check)       # F(phi*) = P
    phi_s = c.pM - u_s
    if not (c.pm < phi_w < phi_s):
        raise DomainError("phi_w outside (phi_m, phi*)")
    return c, P, u_s, phi_s, c.pM - phi_w


def chute_mJp(c, P, u):
    """-J'(phi) = F'/r - mu'(phi) P  (J = mu(phi) P + (P - F)/r = tau_xz)."""
    return c.Fp(u) / c.r - c.mup(u) * P


def chute_width_quad(c, P, u_s, u_w, check):
    """z_w - z* = int_{phi_w}^{phi*} (-J') dphi/phi = int_{u*}^{u_w} (-J')/(phi_M - u) du."""
    pM = c.pM
    f_u = lambda u: chute_mJp(c, P, u) / (pM - u)
    f_v = lambda v: f_u(mp.exp(v)) * mp.exp(v)
    va, vb = mp.log(u_s), mp.log(u_w)
    n = int(mp.ceil(vb - va)) + 1
    # variant a: tanh-sinh in v = ln u (at most 1 apart); variant b: Gauss-Legendre
    # in u with geometric splits of ratio 2
    return quad2("chute width (%s)" % c.name, f_v, linspace(va, vb, n),
                 f_u, geometric(u_s, u_w, 2), check)


def sqrt_pos(x, scale, what):
    """sqrt of a quantity that is >= 0 up to rounding (of the 40-digit end point;
    mp.quad works at a raised precision, so the bound is fixed, not mp.dps based)."""
    if x < 0:
        if -x > scale * mpf(10) ** -32:
            abort("%s: negative radicand %s" % (what, mpmath.nstr(x, 5)))
        return mpf(0)
    return mp.sqrt(x)


def chute_jump_phi(c, P, u_s, u_w, check):
    """int_{phi_w}^{phi*} ((P - F)/mu_N)^(1/2) (-J') dphi/phi (general closure)."""
    pM = c.pM

    def f_u(u):
        return sqrt_pos(P - c.F(u), P, "chute P - F") / mp.sqrt(c.muN(u)) \
            * chute_mJp(c, P, u) / (pM - u)

    # variant a: tanh-sinh in u, geometric splits from u* (sqrt end singularity)
    pts_a = [u_s + (u_w - u_s) * mpf(2) ** -k for k in range(40, 0, -1)]
    pts_a = [u_s] + pts_a + [u_w]

    # variant b: u = u* exp(y^2), du = 2 y u dy, Gauss-Legendre in y
    def f_y(y):
        u = u_s * mp.exp(y * y)
        return f_u(u) * 2 * y * u

    y_w = mp.sqrt(mp.log(u_w / u_s))
    return quad2("chute jump in phi (%s)" % c.name, f_u, pts_a, f_y, linspace(0, y_w, 8), check)


def chute_paper_u_of_t(c, u_s, t):
    """u = phi_M - phi at t = z - z* from eq. eq:phic, without cancellation."""
    Ls = c.f0 / (c.r * c.pM)
    bE = u_s / (c.pM - u_s) * mp.exp(t / Ls)        # (phi_M/phi* - 1) e^{(z-z*)/L*}
    return c.pM * bE / (1 + bE)


def chute_jump_z_paper(c, P, u_s, width, t0=0):
    """Paper closure: int_{z*+t0}^{z_w} ((F(phi*) - F(phi))/mu_N)^(1/2) dz with phi(z)
    from eq. eq:phic (eq. velochute), tanh-sinh in t = z - z*."""
    Ls = c.f0 / (c.r * c.pM)

    def f_t(t):
        u = chute_paper_u_of_t(c, u_s, t)
        return sqrt_pos(P - c.F(u), P, "chute P - F(z)") / mp.sqrt(c.muN(u))

    pts = [t0] + [t0 + (width - t0) * mpf(2) ** -k for k in range(30, 0, -1)] + [width]
    pts = sorted(set(pts + [t for t in steps(t0, width, Ls)]))
    return mp.quad(f_t, pts, method="tanh-sinh")


def q_chute_layer_width(p, x, check=True):
    c, P, u_s, phi_s, u_w = chute_setup(p, x, check)
    w = chute_width_quad(c, P, u_s, u_w, check)
    if check and c.name == "paper":
        Ls = c.f0 / (c.r * c.pM)
        closed = Ls * mp.log((c.pM / (c.pM - u_w) - 1) / (c.pM / phi_s - 1))
        d = require_close(w, closed, "chute width quad vs the paper's log formula")
        LOG.append(("chute width vs log formula", d))
    return w


def q_chute_velocity_jump(p, x, check=True):
    c, P, u_s, phi_s, u_w = chute_setup(p, x, check)
    if c.name == "paper":
        width = chute_width_quad(c, P, u_s, u_w, check)
        vz = chute_jump_z_paper(c, P, u_s, width)
        if check:
            vphi = chute_jump_phi(c, P, u_s, u_w, True)
            d = require_close(vz, vphi, "chute jump: z-integral (eq:phic) vs phi-integral")
            LOG.append(("chute jump paper z vs phi", d))
        return vz
    return chute_jump_phi(c, P, u_s, u_w, check)


def chute_fit_error(p, x, n=40):
    """max over z of |(V - V_w)/(V_plug - V_w) - eq. eq:fit| (paper closure)."""
    c, P, u_s, phi_s, u_w = chute_setup(p, x, False)
    width = chute_width_quad(c, P, u_s, u_w, False)
    total = chute_jump_z_paper(c, P, u_s, width)
    worst = (mpf(0), None)
    for k in range(1, n):
        t = width * k / n
        rel = chute_jump_z_paper(c, P, u_s, width, t) / total     # V(z) - V_w
        u = chute_paper_u_of_t(c, u_s, t)
        fit = 1 - ((u - u_s) / (u_w - u_s)) ** mpf(1.5)
        if abs(rel - fit) > worst[0]:
            worst = (abs(rel - fit), mpf(k) / n)
    return worst


# --------------------------------------------------------------------------
# 4. plane shear with gravity
# --------------------------------------------------------------------------

def logistic_u(pM, b, z, L):
    """u = phi_M - phi for phi = phi_M/(1 + b e^{-z/L})."""
    be = b * mp.exp(-z / L)
    return pM * be / (1 + be)


def mass_quad(pM, b, z0, z1, L, scale, variant):
    """int_{z0}^{z1} phi_M/(1 + b e^{-(z - z0)/L}) dz.
    variant "a": tanh-sinh, splits every 2*scale; "b": Gauss-Legendre every 3*scale
    (at most 120 segments, then one tail segment)."""
    if z1 <= z0:
        return mpf(0)
    prof = lambda z: pM / (1 + b * mp.exp(-(z - z0) / L))
    step = scale * (2 if variant == "a" else 3)
    pts = steps(z0, z1, step, cap=120)
    method = "tanh-sinh" if variant == "a" else "gauss-legendre"
    return mp.quad(prof, pts, method=method)


def mass_closed(pM, b, z0, z1, L):
    """Closed form of the logistic mass (assertion only)."""
    return pM * L * mp.log((mp.exp((z1 - z0) / L) + b) / (1 + b))


class Gravity:
    def __init__(self, p, x, check):
        self.p, self.check = p, check
        self.c = c = PaperClosure(p)
        self.h, self.phi0, self.S = x["h"], x["phi0"], x["s"]
        if not self.h > 0:
            raise DomainError("h <= 0")
        if not (c.pm <= self.phi0 < c.pM):
            raise DomainError("phi0 outside [phi_m, phi_M)")
        if not self.S > 0:
            raise DomainError("S <= 0")
        self.pM, self.mu, self.r = c.pM, p["mu"], c.r
        self.L0 = c.f0 / c.pM
        self.L = self.L0 / (1 + self.mu * self.r)
        self.b0 = (c.pM - self.phi0) / self.phi0        # phi_M/phi0 - 1

    def static_mass(self, variant):
        return mass_quad(self.pM, self.b0, mpf(0), self.h, self.L0, self.L0, variant)

    def z_loc(self, w):
        """Depth where the moving profile with b_t = e^w reaches phi*:
        b_t e^{-z/L} = b*  =>  z = L (w - ln b*)."""
        return self.L * (w - self.lnbs)

    def mass(self, w, variant):
        zl = self.z_loc(w)
        if zl >= self.h:
            return mass_quad(self.pM, mp.exp(w), mpf(0), self.h, self.L, self.L, variant)
        return (mass_quad(self.pM, mp.exp(w), mpf(0), zl, self.L, self.L, variant)
                + mass_quad(self.pM, self.bs, zl, self.h, self.L0, self.L0, variant))

    def mass_closed(self, w):
        zl = self.z_loc(w)
        if zl >= self.h:
            return mass_closed(self.pM, mp.exp(w), 0, self.h, self.L)
        return (mass_closed(self.pM, mp.exp(w), 0, zl, self.L)
                + mass_closed(self.pM, self.bs, zl, self.h, self.L0))

    def solve(self, w_hint=None):
        c, h, S = self.c, self.h, self.S
        M0 = self.static_mass("a")
        if self.check:
            require_close(M0, self.static_mass("b"), "gravity static mass quad a vs b")
            require_close(M0, mass_closed(self.pM, self.b0, 0, h, self.L0),
                          "gravity static mass quad vs closed form")
        u0 = self.pM - self.phi0
        if S <= self.mu * c.F(u0):
            u_h = logistic_u(self.pM, self.b0, h, self.L0)
            return dict(state="static", phi_top=self.phi0, phi_bottom=self.pM - u_h,
                        z_loc=mpf(0), drop=mpf(0), w=None)
        self.us = us = solve_F_equals(self.p, S, self.mu, self.check)
        self.phis = self.pM - us
        self.bs = us / self.phis                       # phi_M/phi* - 1
        self.lnbs = mp.log(self.bs)
        G = lambda w: (self.mass(w, "a") - M0) / h    # decreasing in w
        if w_hint is not None:
            # re-solve near a known root (perturbed inputs, precision guard)
            w = mp.findroot(G, (w_hint, w_hint + mpf(10) ** -12), solver="secant")
        else:
            # bracket: w = ln b* (z_loc = 0, static from phi* > phi0: G > 0) and
            # steps of 1, 2, 4, ... above it until G < 0; then bisection.
            lo, step = self.lnbs, mpf(1)
            if not G(lo) > 0:
                abort("gravity: G(ln b*) <= 0")
            hi = lo + step
            while not G(hi) < 0:
                lo, step = hi, 2 * step
                hi = lo + step
                if step > 1e6:
                    abort("gravity: no bracket")
            w = bisect_then_findroot(G, lo, hi, 12, "gravity")
        if self.check:
            # variant b masses, Newton step with them; closed-form assertion
            M0b = self.static_mass("b")
            Gb = lambda w: (self.mass(w, "b") - M0b) / h
            dw = mpf(10) ** -15
            slope = (Gb(w + dw) - Gb(w - dw)) / (2 * dw)
            wb = w - Gb(w) / slope
            phit_a, phit_b = self.pM / (1 + mp.exp(w)), self.pM / (1 + mp.exp(wb))
            require_close(phit_a, phit_b, "gravity phi_top with quad variant b")
            require_close(self.mass(w, "a"), self.mass_closed(w),
                          "gravity composite mass quad vs closed form")
            require_close(self.mass(w, "a"), M0, "gravity mass balance residual")
        zl = self.z_loc(w)
        bt = mp.exp(w)
        if self.check:
            # z_loc by findroot of phi(z) = phi* (in u) vs the log inversion
            f = lambda z: logistic_u(self.pM, bt, z, self.L) / us - 1
            zr = mp.findroot(f, zl * (1 + mpf(10) ** -3) + mpf(10) ** -3, solver="newton")
            require_close(zl, zr, "gravity z_loc log inversion vs findroot", mpf(10) ** -35)
        if zl < h:
            state = "localized"
            u_h = logistic_u(self.pM, self.bs, h - zl, self.L0)
        else:
            state = "moving"
            u_h = logistic_u(self.pM, bt, h, self.L)
        drop = self.velocity_drop(w, min(zl, h))
        return dict(state=state, phi_top=self.pM / (1 + bt), phi_bottom=self.pM - u_h,
                    z_loc=zl if state == "localized" else None, drop=drop, w=w)

    def velocity_drop(self, w, zm):
        """int_0^zm sqrt((S - mu tau_zz)/mu_T) dz, tau_zz = H = (r S + F)/(1 + mu r)."""
        c, S, mu, r = self.c, self.S, self.mu, self.r
        bt = mp.exp(w)

        def radicand(u):
            return S - mu * (r * S + c.F(u)) / (1 + mu * r)

        def f_z(z):
            u = logistic_u(self.pM, bt, z, self.L)
            return sqrt_pos(radicand(u), S, "gravity S - mu tau_zz") / mp.sqrt(c.muT(u))

        pts = steps(mpf(0), zm, 2 * self.L, cap=120)
        # tanh-sinh copes with the sqrt end singularity at z_loc; two extra splits
        pts = sorted(set(pts + [zm - (zm - pts[-2]) * mpf(4) ** -k for k in (1, 2)]))
        va = mp.quad(f_z, pts, method="tanh-sinh")
        if not self.check:
            return va
        # variant b: in u = u* e^{y^2}; dphi/dz = phi u/(phi_M L) => dz = phi_M L du/(phi u)
        pM, L, us = self.pM, self.L, self.us

        def f_y(y):
            u = us * mp.exp(y * y)
            return sqrt_pos(radicand(u), S, "gravity radicand (y)") / mp.sqrt(c.muT(u)) \
                * pM * L / (pM - u) * 2 * y

        u_top = pM * bt / (1 + bt)
        u_bot = logistic_u(pM, bt, zm, L)
        y_top = mp.sqrt(mp.log(u_top / us))
        y_bot = mp.sqrt(sqrt_pos_arg(mp.log(u_bot / us)))
        vb = mp.quad(f_y, linspace(y_bot, y_top, 16), method="gauss-legendre")
        require_close(va, vb, "gravity velocity drop quad z vs y")
        return va


def sqrt_pos_arg(x):
    """Clamp a value that is >= 0 up to rounding (ln(u/u*) at z_loc)."""
    if x < 0:
        if -x > mpf(10) ** -32:
            abort("negative ln(u/u*) %s" % mpmath.nstr(x, 5))
        return mpf(0)
    return x


GRAV_KEYS = ("phi_top", "phi_bottom", "z_loc", "drop")


def gravity_all(p, x, check=True, w_hint=None):
    return Gravity(p, x, check).solve(w_hint)


# --------------------------------------------------------------------------
# Condition numbers and precision guard
# --------------------------------------------------------------------------

COND_STEP = mpf(10) ** -20


def cond_multi(fn, p, x, values, deps):
    """fn(p, x) -> dict of values; returns dict of cond (None for None values)."""
    totals = {k: mpf(0) for k in values}
    for base, hstep, plus, minus in central_differences(fn, p, x, deps, COND_STEP):
        for k in values:
            if values[k] is None or plus[k] is None or minus[k] is None:
                continue
            totals[k] += abs(base * (plus[k] - minus[k]) / (2 * hstep))
    res = {}
    for k, v in values.items():
        if v is None:
            res[k] = None
        elif v == 0:
            res[k] = 0.0
        else:
            res[k] = float("%.3g" % to_double(totals[k] / abs(v)))
    return res


def mp_params(pf, extra=None):
    p = {k: mpf(pf[k]) for k in PARAM_KEYS}
    if extra:
        for k, v in extra.items():
            p[k] = v if isinstance(v, str) else mpf(v)
    return p


def guard(fn_multi, pf, extra, xf, values):
    """Recompute at GUARD_DPS (variant a only) and compare."""
    with mp.workdps(GUARD_DPS):
        p = mp_params(pf, extra)
        x = {k: mpf(v) for k, v in xf.items()}
        hi = fn_multi(p, x)
        for k, v in values.items():
            if v is None:
                if hi[k] is not None:
                    abort("precision guard: %s None vs %s" % (k, hi[k]))
                continue
            require_close(v, hi[k], "precision guard (%d digits) %s" % (GUARD_DPS, k))


# --------------------------------------------------------------------------
# Case generation
# --------------------------------------------------------------------------

HEAP_F = (0.01, 0.3, 0.7, 0.99)
HEAP_ZL = (0.0, 0.01, 0.2, 1.0, 3.0, 10.0, 30.0)
PLATE_HL = (0.01, 0.2, 1.0, 5.0)
PLATE_VS = (0.0, 0.3)
SLIDE_F = (0.01, 0.3)
SLIDE_FT = (0.05, 0.5, 0.9)
GRAV_RED0 = (0.1, 0.5)
GRAV_H = (1.0, 10.0, 60.0)
GRAV_SRED = (0.3, 0.6, 0.9, 0.999)
CHUTE_U = ("0.5Delta", 1e-3)
CHUTE_W = (0.1, 0.5, 0.9)
GEN_F = (0.1, 0.5, 0.9)


def angle(p, f):
    tmin, tmax = theta_min(p), theta_max(p)
    return to_double(tmin + mpf(f) * (tmax - tmin))


def linear_extra(pf):
    return {"closure": "linear-friction", "mu_loose": pf["mu"] + MU_LOOSE_OFFSET,
            "mu_dense": pf["mu"]}


def heap_angles(p):
    """(f, theta, L(theta)) at each fraction f of HEAP_F of (theta_min, theta_max): the
    angles of the heap and plate cases, with the length their depths are scaled by."""
    for f in HEAP_F:
        th = angle(p, f)
        yield f, th, heap_L(p, mpf(th))


def cases_heap_velocity(pf, p):
    return [(None, {"theta": th, "z": to_double(mpf(c) * L)}, "f=%r, z=%r*L" % (f, c))
            for f, th, L in heap_angles(p) for c in HEAP_ZL]


def cases_plate(pf, p):
    return [(None, {"theta": th, "h": to_double(mpf(c) * L), "vs": vs},
             "f=%r, h=%r*L, vs=%r" % (f, c, vs))
            for f, th, L in heap_angles(p) for c in PLATE_HL for vs in PLATE_VS]


def cases_slide(pf, p):
    out = []
    for f in SLIDE_F:
        th = angle(p, f)
        for ft in SLIDE_FT:
            tt = angle(p, ft)
            q = to_double(heap_flux_paper(p, mpf(tt), True)[0])
            out.append((None, {"theta": th, "q": q},
                        "f=%r, q=float(Q_heap(theta at f=%r))" % (f, ft)))
    return out


def cases_gravity(pf, p):
    c = PaperClosure(p)
    out = []
    for red0 in GRAV_RED0:
        phi0 = to_double(c.pm + mpf(red0) * c.d)
        for h in GRAV_H:
            for red in GRAV_SRED:
                S = to_double(p["mu"] * c.F(c.d - mpf(red) * c.d))
                out.append((None, {"h": h, "phi0": phi0, "s": S},
                            "h=%r, reduced phi0=%r, S=mu*F(phi) at reduced phi=%r"
                            % (h, red0, red)))
            S = to_double(p["mu"] * c.F(c.pM - mpf(phi0)) / 2)
            out.append((None, {"h": h, "phi0": phi0, "s": S},
                        "h=%r, reduced phi0=%r, S=0.5*mu*F(phi0)" % (h, red0)))
    return out


def cases_gravity_extra(set_name):
    if set_name == "3d":
        return [(None, {"h": 60.0, "phi0": 0.55, "s": 0.9}, "h=60, phi0=0.55, S=0.9")]
    return []


def cases_chute(pf, p):
    out = []
    c = PaperClosure(p)
    for extra in ({"closure": "paper"}, linear_extra(pf)):
        for spec in CHUTE_U:
            u = mpf(0.5) * c.d if spec == "0.5Delta" else mpf(spec)
            P = to_double(c.F(u))
            us = solve_F_equals(p, mpf(P), mpf(1), True)
            phis = c.pM - us
            tag = "phi_M-phi*=0.5*Delta" if spec == "0.5Delta" else "phi_M-phi*=%r" % spec
            for cw in CHUTE_W:
                pw = to_double(c.pm + mpf(cw) * (phis - c.pm))
                out.append((extra, {"p": P, "phi_w": pw},
                            "%s, (phi_w-phi_m)/(phi*-phi_m)=%r" % (tag, cw)))
    return out


def cases_general_heap(pf, p):
    out = []
    for extra in ({"closure": "paper"}, linear_extra(pf)):
        c = closure_of(mp_params(pf, extra))
        lo, hi = general_theta_range(c)
        for f in GEN_F:
            th = to_double(lo + mpf(f) * (hi - lo))
            rng = ("(theta_min, theta_max)" if extra["closure"] == "paper"
                   else "(atan(mu_loose), atan(mu_dense + 1/r))")
            out.append((extra, {"theta": th}, "f=%r of %s" % (f, rng)))
    return out


# --------------------------------------------------------------------------
# Quantities
# --------------------------------------------------------------------------

def single(fn):
    return lambda p, x, check=True: {"value": fn(p, x, check)}


PAPER_DEPS = PARAM_KEYS
LIN_DEPS = ("phi_m", "phi_max", "f0", "mu_t0", "dilatancy", "mu_loose", "mu_dense")

# (file name, multi-function, case generator, definition)
GROUPS = [
    ("heap-velocity", single(q_heap_velocity), cases_heap_velocity,
     {"heap-velocity": ("value",
      "V_heap(z) = int_{phi(z)}^{phi_M} (s F/(mu_T K))^(1/2) (F'/K) dphi/phi, "
      "phi(z) = phi_M/(1+(phi_M/phi_m-1)e^{-z/L}), K = 1 - r(tan(theta)-mu), "
      "s = sin(theta) - mu cos(theta), L = F0/(phi_M K)  (eq. velo, dens, plog, vprof)")}),
    ("plate-flux", single(q_plate_flux), cases_plate,
     {"plate-flux": ("value",
      "Q = F(phi_h)/K vs + s^(1/2)/K^(5/2) int_{phi_m}^{phi_h} (F^3/mu_T)^(1/2) F' dphi/phi, "
      "phi_h = phi_heap(h)  (eq. qplate)")}),
    ("plate-sliding-angle", single(q_plate_sliding_angle), cases_slide,
     {"plate-sliding-angle": ("value",
      "alpha = theta' - theta with Q_heap(theta') = q, Q_heap(theta') = "
      "s^(1/2)/K^(5/2) int_{phi_m}^{phi_M} (F^3/mu_T)^(1/2) F' dphi/phi  (eq. qheap)")}),
    ("gravity", None, cases_gravity, {
        "gravity-phi-top": ("phi_top",
         "phi(0): mass-conserving top compaction of the moving (possibly localized) "
         "profile; phi0 if static (section 'With gravity')"),
        "gravity-phi-bottom": ("phi_bottom",
         "phi(h): moving logistic (length L) at h, or the static logistic (length L0) "
         "from phi* at z_loc, or phi0(h) if static"),
        "gravity-localization-depth": ("z_loc",
         "z_loc with phi(z_loc) = phi* < phi(h) (localized); 0 if static; null if the "
         "whole gap moves"),
        "gravity-velocity-drop": ("drop",
         "V(0) - V(h) = int_0^{min(z_loc,h)} sqrt((S - mu tau_zz)/mu_T(phi)) dz, "
         "tau_zz = (r S + F)/(1 + mu r); 0 if static"),
    }),
    ("chute", None, cases_chute, {
        "chute-velocity-jump": ("jump",
         "V_plug - V_w = int_{phi_w}^{phi*} ((P - F)/mu_N)^(1/2) (-J') dphi/phi, "
         "-J' = F'/r - mu'(phi) P, F(phi*) = P; paper closure: int_{z*}^{z_w} "
         "((F(phi*) - F(phi))/mu_N)^(1/2) dz with phi(z) from eq:phic  (eq. velochute)"),
        "chute-layer-width": ("width",
         "z_w - z* = int_{phi_w}^{phi*} (-J') dphi/phi, -J' = F'/r - mu'(phi) P  "
         "(eq. denschute; paper closure = L* ln((phi_M/phi_w-1)/(phi_M/phi*-1)))"),
    }),
    ("general-heap", None, cases_general_heap, {
        "heap-surface-velocity": ("v",
         "V(0) = int_{phi_m}^{phi_M} (s F/(mu_T K))^(1/2) G' dphi/phi, G = F/K, "
         "K = 1 - r(tan(theta) - mu(phi)), s = sin(theta) - mu(phi) cos(theta)  "
         "(eq. velo, dens, vheap)"),
        "heap-flux": ("q",
         "Q = int_{phi_m}^{phi_M} G (s F/(mu_T K))^(1/2) G' dphi/phi, G = F/K  "
         "(eq. velo, dens, qheap)"),
    }),
]


def chute_multi(p, x, check=True):
    return {"jump": q_chute_velocity_jump(p, x, check),
            "width": q_chute_layer_width(p, x, check)}


def general_multi(p, x, check=True):
    return {"v": q_heap_surface_velocity(p, x, check), "q": q_heap_flux(p, x, check)}


# --------------------------------------------------------------------------
# Main
# --------------------------------------------------------------------------

def write_file(name, definition, cases):
    return write_cases(os.path.join(OUT_DIR, "numeric-" + name + ".json"), name, GENERATOR, DPS, definition, cases)


def run_group(gname, fn, gen, outs):
    files = {fname: [] for fname in outs}
    skipped = []
    surprises = []
    states = {}
    for set_name, pf in SETS:
        p0 = mp_params(pf)
        gen_cases = gen(pf, p0)
        if gname == "gravity":
            gen_cases = gen_cases + cases_gravity_extra(set_name)
        for extra, xf, note in gen_cases:
            t0 = time.time()
            p = mp_params(pf, extra)
            x = {k: mpf(v) for k, v in xf.items()}
            deps = LIN_DEPS if extra and extra.get("closure") == "linear-friction" else PAPER_DEPS
            try:
                if gname == "gravity":
                    res = gravity_all(p, x, True)
                    w = res["w"]
                    vals = {k: res[k] for k in GRAV_KEYS}
                    fast = lambda p2, x2: {k: v for k, v in
                                           gravity_all(p2, x2, False, w).items()
                                           if k in GRAV_KEYS}
                elif gname == "chute":
                    vals = chute_multi(p, x, True)
                    fast = lambda p2, x2: chute_multi(p2, x2, False)
                elif gname == "general-heap":
                    vals = general_multi(p, x, True)
                    fast = lambda p2, x2: general_multi(p2, x2, False)
                else:
                    vals = fn(p, x, True)
                    fast = lambda p2, x2: fn(p2, x2, False)
            except DomainError as e:
                skipped.append("%s: %s: %s (%s)" % (gname, set_name, note, e))
                continue
            guard(lambda p2, x2: (
                {k: v for k, v in gravity_all(p2, x2, False, w).items() if k in GRAV_KEYS}
                if gname == "gravity" else fast(p2, x2)), pf, extra, xf, vals)
            conds = cond_multi(fast, p, x, vals, deps)
            for fname, (key, _) in outs.items():
                case = {"set": set_name}
                if extra and gname in ("chute", "general-heap"):
                    case["closure"] = extra["closure"]
                    if extra["closure"] == "linear-friction":
                        case["mu_loose"] = extra["mu_loose"]
                        case["mu_dense"] = extra["mu_dense"]
                case["params"] = {k: pf[k] for k in PARAM_KEYS}
                case["inputs"] = xf
                v = vals[key]
                case["value"] = None if v is None else to_double(v)
                case["cond"] = conds[key]
                n = note
                if gname == "gravity":
                    case["state"] = res["state"]
                    if res["phi_top"] < p["phi_m"]:
                        n += "; phi(0) < phi_m: the moving profile leaves the dense regime"
                case["note"] = n
                files[fname].append(case)
            if gname == "gravity":
                states[res["state"]] = states.get(res["state"], 0) + 1
                if res["phi_top"] < p["phi_m"]:
                    surprises.append("%s %s [%s]: phi(0) = %s < phi_m = %r"
                                     % (set_name, note, res["state"],
                                        mpmath.nstr(res["phi_top"], 8), pf["phi_m"]))
            info("%s %s %s: %s (%.1fs)" % (gname, set_name, note,
                                          {k: (None if v is None else mpmath.nstr(v, 12))
                                           for k, v in vals.items()}, time.time() - t0))
    if states:
        surprises.insert(0, "gravity states: %s" % ", ".join(
            "%s %d" % (k, states[k]) for k in sorted(states)))
    summary = []
    for fname, (key, definition) in outs.items():
        path, size = write_file(fname, definition, files[fname])
        summary.append((fname, len(files[fname]), size))
    return summary, skipped, surprises, files


def consistency_checks():
    out = []
    # eq. qplate vs the direct double integral int_0^h phi V dz
    pf = SETS[0][1]
    p = mp_params(pf)
    th = angle(p, 0.3)
    L = heap_L(p, mpf(th))
    x = {"theta": mpf(th), "h": mpf(to_double(L)), "vs": mpf(0.3)}
    q = q_plate_flux(p, x, True)
    qd = plate_flux_double_integral(p, x)
    d = require_close(q, qd, "eq. qplate vs direct double integral of phi V")
    out.append("plate-flux eq. qplate vs direct double integral (3d, f=0.3, h=1*L, vs=0.3): "
               "%s vs %s, rel. diff %s" % (mpmath.nstr(q, 25), mpmath.nstr(qd, 25),
                                          mpmath.nstr(d, 3)))
    # general free-surface integrals (mu' = 0) vs factorised paper formulas
    worst = mpf(0)
    for _, pf in SETS:
        p = mp_params(pf)
        for f in GEN_F:
            worst = max(worst, check_general_vs_paper(p, mpf(angle(p, f))))
    out.append("general heap integrals (mu'=0) vs eq. vheap/qheap factorised, all sets, "
               "f in %r: max rel. diff %s" % (GEN_F, mpmath.nstr(worst, 3)))
    # ODE check of the gravity composite profile below z_loc and of the moving law
    # (mpmath.odefun on dF/dz = phi and dH/dz = phi)
    p = mp_params(SETS[0][1])
    c = PaperClosure(p)
    r, mu = c.r, p["mu"]
    for factor, L in ((1, c.f0 / c.pM), (1 + mu * r, c.f0 / c.pM / (1 + mu * r))):
        y0 = mpf(0.55)
        sol = mp.odefun(lambda z, y, f=factor: f * y * (c.pM - y) / c.f0, 0, y0)
        for z in (mpf(0.3), mpf(3)):
            require_close(sol(z), c.pM - logistic_u(c.pM, (c.pM - y0) / y0, z, L),
                          "odefun gravity profile", mpf(10) ** -30)
    out.append("odefun of F'(phi) phi_z = phi and H'(phi) phi_z = phi vs the logistic "
               "profiles (3d, phi(0)=0.55, z=0.3, 3): agree to 1e-30")
    return out


def main():
    os.makedirs(OUT_DIR, exist_ok=True)
    t_start = time.time()
    report = consistency_checks()
    all_summary, all_skipped, all_surprises = [], [], []
    gravity_files = None
    for gname, fn, gen, outs in GROUPS:
        t0 = time.time()
        summary, skipped, surprises, files = run_group(gname, fn, gen, outs)
        if gname == "gravity":
            gravity_files = files
        all_summary += summary
        all_skipped += skipped
        all_surprises += surprises
        info("group %s: %.0fs" % (gname, time.time() - t0))
    # chute fit error (eq. eq:fit), paper closure
    fit_lines = []
    for set_name, pf in SETS:
        p = mp_params(pf, {"closure": "paper"})
        c = PaperClosure(p)
        for spec in CHUTE_U:
            u = mpf(0.5) * c.d if spec == "0.5Delta" else mpf(spec)
            P = to_double(c.F(u))
            us = solve_F_equals(p, mpf(P), mpf(1), False)
            for cw in (0.1, 0.5, 0.9):
                pw = to_double(c.pm + mpf(cw) * (c.pM - us - c.pm))
                e, at = chute_fit_error(p, {"p": mpf(P), "phi_w": mpf(pw)})
                fit_lines.append("%s, phi_M-phi*=%s, red. phi_w=%r: max |fit error| = %s "
                                 "at (z-z*)/(z_w-z*) = %s" % (set_name, spec, cw,
                                                              mpmath.nstr(e, 4), at))
    width = max(len(s[0]) for s in all_summary)
    print("%-*s  %5s  %8s" % (width, "file numeric-<quantity>.json", "cases", "bytes"))
    for name, n, size in all_summary:
        print("%-*s  %5d  %8d" % (width, name, n, size))
    for s in all_skipped:
        print("skipped %s" % s)
    print("consistency checks:")
    for line in report:
        print("  " + line)
    groups = {}
    for name, d in LOG:
        groups[name] = max(groups.get(name, mpf(0)), d)
    for name, d in sorted(groups.items()):
        print("  %s: max rel. diff %s" % (name, mpmath.nstr(d, 3)))
    for s in all_surprises:
        print("note: %s" % s)
    for case in gravity_files["gravity-localization-depth"]:
        if case["set"] == "3d" and case["inputs"] == {"h": 60.0, "phi0": 0.55, "s": 0.9}:
            print("note: 3d h=60 phi0=0.55 S=0.9: state %s, localization depth %r, "
                  "phi(0) = %r" % (case["state"], case["value"],
                                   [c2["value"] for c2 in gravity_files["gravity-phi-top"]
                                    if c2["inputs"] == case["inputs"] and c2["set"] == "3d"][0]))
    print("chute fit (eq. eq:fit) errors:")
    for line in fit_lines:
        print("  " + line)
    print("written to %s (%.0fs)" % (OUT_DIR, time.time() - t_start))


if __name__ == "__main__":
    main()
