#!/usr/bin/env python3
"""High-precision reference values for granshear's closed forms.

What it computes
----------------
For four parameter sets ("3d", "2d", "wide", "loose") this script evaluates the
closed-form results of Josserand, Lagree & Lhuillier, "Stationary shear flows of
dense granular materials: a tentative continuum modelling" (paper labels such as
(eq. ltetha) are cited next to each quantity), and writes one JSON file per
quantity into ``tests/data/<quantity>.json`` (path found from this file's
location, so run it from anywhere, e.g. ``python3 tools/reference/closed_forms.py``
from the repository root). Units are dimensionless (D = g = rho = 1), angles in
radians. The closure is the paper's (eq. eq:FmuT), written in u = phi_M - phi:

    F = F0 ln(Delta/u),  F' = F0/u,  mu_T = mu_T0 (Delta/u)^2,  mu_N = r mu_T,
    Delta = phi_M - phi_m,  r = mu_N/mu_T ("dilatancy"),  mu constant.

How it is independent of the Rust code
--------------------------------------
* Everything is evaluated with mpmath at ``mp.dps = 50`` (about 166 bits).
* Every input and parameter is a Python float converted exactly with mpf(float);
  the value written is float(result), the nearest double, printed with repr so
  that it round-trips.
* The heap integrals (eq. qheap, vheap) are NOT evaluated through polylogarithms
  or any series: they are ``mpmath.quad`` of the paper's integrand in phi, once
  in u = phi_M - phi (tanh-sinh, split at 1e-12, 1e-4, 1e-2, 0.2, 0.6 of Delta)
  and once after the substitution u = Delta exp(-y^2) (Gauss-Legendre, split at
  14 points in y). The script aborts if the two differ by more than 1e-32
  relative, or if quad's own error estimate exceeds that.
* The shear-layer width of the vertical chute is the quad of eq. denschute,
  dz = dphi d/dphi[(mu + 1/r)F(phi*) - F(phi)/r] / phi, from phi* down to phi_w
  (tanh-sinh in ln u, and Gauss-Legendre in u with geometric splits; compared
  to 1e-32). The paper's logarithmic closed form is only used as an assertion.
* phi* (plane shear with gravity: S = mu F(phi*); chute: P = F(phi*)) comes from
  ``mpmath.findroot`` on the defining equation in the variable ln u; the
  explicit inverse is only used as an assertion.
* phi_top of the moving gravity profile comes from ``findroot`` on the mass
  balance int_0^h [phi(z) - phi0(z)] dz = 0 in which both integrals are
  ``mpmath.quad`` of the profiles (two split/rule choices compared to 1e-32);
  the closed-form mass integral is only used as an assertion and to compute the
  condition number (below).
* Precision guard: every value is re-evaluated with 90 digits. A closed form
  that loses digits to cancellation (heap-velocity-fit deep in the heap is
  1 - (1 - 1e-35)^(3/2)) takes the 90-digit value once a 130-digit evaluation
  confirms it. A quad-based value that disagrees aborts the script.
* The heap compaction profile (eq. plog) and the static/moving gravity and the
  chute profiles are checked against ``mpmath.odefun`` integrations of their
  differential equations (eq. dens, eq. denschute, and dP/dz = phi) for one case
  each; the script aborts on a disagreement larger than 1e-30.

Output schema (one file per quantity)
-------------------------------------
    {"quantity": ..., "generator": "tools/reference/closed_forms.py",
     "mpmath_dps": 50, "definition": "<formula>",
     "cases": [{"set": "3d", "params": {...6 floats...}, "inputs": {...},
                "value": <float>, "cond": <float>, "note": "<text>"}, ...]}

``note`` records how the case was built. "plug side" means z <= z* in
the chute: phi = phi* and the velocity fit is 1. "phi_top < phi_m" means the
mass-conserving moving profile leaves the dense regime at the top plate. For
S = float(mu*P0) the note says which branch the exact float lands on.

``cond`` is the relative condition number of the exact value with respect to
all float inputs and parameters, sum_i |x_i df/dx_i| / |f| (3 significant
digits; 0 when the value is 0 and locally constant). A backward-stable double
implementation is expected to be within roughly cond * 1.1e-16 of ``value``;
cases near theta_max, with S = float(mu P0), or with phi_w close to phi* are
intrinsically ill-conditioned and have a large ``cond``.

The output is deterministic: a second run writes identical bytes.
"""

import json
import os
import sys

import mpmath
from mpmath import mp, mpf

# The model's helpers shared by every generator (no precision set there).
from reference_common import OUT_DIR, PARAM_KEYS, SETS as COMMON_SETS  # noqa: E402
from reference_common import DomainError, K_of, case_line, check_theta, rel_diff, s_of, theta_max, theta_min  # noqa: E402
from reference_common import central_differences, write_cases  # noqa: E402

DPS = 50
mp.dps = DPS
CHECK_REL = mpf("1e-32")
GENERATOR = "tools/reference/closed_forms.py"
SETS = COMMON_SETS + [
    ("loose", dict(phi_m=0.02, phi_max=0.97, f0=0.7, mu_t0=3.0, mu=0.1, dilatancy=12.0)),
]


def abort(msg):
    sys.stderr.write("closed_forms.py: CHECK FAILED: %s\n" % msg)
    sys.exit(1)


def require_close(a, b, what, tol=CHECK_REL):
    d = rel_diff(a, b)
    if d > tol:
        abort("%s: %s vs %s (rel. diff %s > %s)"
              % (what, mpmath.nstr(a, 40), mpmath.nstr(b, 40), mpmath.nstr(d, 3), tol))


def to_double(x):
    """Nearest double to an mpf (round-to-nearest, ties to even)."""
    v = mpmath.libmp.to_float(mpf(x)._mpf_, rnd=mpmath.libmp.round_nearest)
    if v != v or v in (float("inf"), float("-inf")):
        abort("non-finite value %r" % v)
    return v


# --------------------------------------------------------------------------
# Closure (eq. eq:FmuT), written in u = phi_M - phi
# --------------------------------------------------------------------------

def delta(p):
    return p["phi_max"] - p["phi_m"]


def F_u(p, u):
    return p["f0"] * mp.log(delta(p) / u)


def Fp_u(p, u):
    return p["f0"] / u


def muT_u(p, u):
    return p["mu_t0"] * (delta(p) / u) ** 2


def check_params(p):
    if not (0 < p["phi_m"] < p["phi_max"] < 1 and p["f0"] > 0 and p["mu_t0"] > 0
            and p["mu"] >= 0 and p["dilatancy"] > 0):
        raise DomainError("invalid parameters")


def check_dense(p, phi, name):
    """phi_m <= phi < phi_M (dense regime)."""
    if not (p["phi_m"] <= phi < p["phi_max"]):
        raise DomainError("%s outside [phi_m, phi_M)" % name)


# --------------------------------------------------------------------------
# Free surface: angles, K, s
# --------------------------------------------------------------------------

def heap_L(p, theta):
    check_theta(p, theta)
    return p["f0"] / (p["phi_max"] * K_of(p, theta))


# --------------------------------------------------------------------------
# Heap integrals  I_n = int_{phi_m}^{phi_M} (F^n/mu_T)^{1/2} F' dphi/phi
# (n = 1: eq. vheap, n = 3: eq. qheap)
# --------------------------------------------------------------------------

_INT_CACHE = {}


def heap_integral(p, n, check=True):
    key = (n, p["phi_m"], p["phi_max"], p["f0"], p["mu_t0"])
    hit = _INT_CACHE.get(key)
    if hit is not None and (hit[1] or not check):
        return hit[0]
    d = delta(p)

    def g_u(u):  # the integrand in phi, evaluated at phi = phi_M - u
        phi = p["phi_max"] - u
        return (F_u(p, u) ** n / muT_u(p, u)) ** mpf(0.5) * Fp_u(p, u) / phi

    pts_a = [mpf(0)] + [d * mpf(x) for x in ("1e-12", "1e-4", "1e-2", "0.2", "0.6")] + [d]
    val_a, err_a = mp.quad(g_u, pts_a, method="tanh-sinh", error=True)
    if not check:
        _INT_CACHE[key] = (val_a, False)
        return val_a

    def g_y(y):  # u = Delta exp(-y^2), du = -2 y Delta exp(-y^2) dy
        e = mp.exp(-y * y)
        return g_u(d * e) * 2 * y * d * e

    pts_b = [mpf(x) for x in ("0", "0.25", "0.5", "1", "1.5", "2", "2.5", "3", "4",
                              "5", "6", "7", "8", "10", "12")] + [mp.inf]
    val_b, err_b = mp.quad(g_y, pts_b, method="gauss-legendre", error=True)
    require_close(val_a, val_b, "heap integral n=%d (u vs y substitution)" % n)
    for e in (err_a, err_b):
        if e > CHECK_REL * abs(val_a):
            abort("heap integral n=%d: quad error estimate %s" % (n, mpmath.nstr(e, 3)))
    _INT_CACHE[key] = (val_a, True)
    return val_a


# --------------------------------------------------------------------------
# phi* from F(phi*) = target (findroot in v = ln u)
# --------------------------------------------------------------------------

def solve_F_equals(p, target, coef, check=True):
    """u* = phi_M - phi* with coef * F(phi*) = target; returns u*."""
    if not (target > 0 and coef > 0):
        raise DomainError("target must be > 0")

    def eq(v):
        return coef * F_u(p, mp.exp(v)) - target

    v0 = mp.log(delta(p) / 2)
    v = mp.findroot(eq, (v0, v0 - 1), solver="secant")
    u = mp.exp(v)
    if check:
        u_inverse = delta(p) * mp.exp(-target / (coef * p["f0"]))  # assertion only
        require_close(u, u_inverse, "phi* findroot vs explicit inverse", mpf("1e-40"))
        require_close(coef * F_u(p, u), target, "phi* residual", mpf("1e-40"))
    return u


# --------------------------------------------------------------------------
# Quantities. Each takes (p, x, check) with p, x dicts of mpf.
# --------------------------------------------------------------------------

def q_theta_min(p, x, check=True):
    return theta_min(p)


def q_theta_max(p, x, check=True):
    return theta_max(p)


def q_heap_thickness(p, x, check=True):
    return heap_L(p, x["theta"])


def q_heap_phi(p, x, check=True):
    L = heap_L(p, x["theta"])
    if x["z"] < 0:
        raise DomainError("z < 0")
    a = p["phi_max"] / p["phi_m"] - 1
    return p["phi_max"] / (1 + a * mp.exp(-x["z"] / L))


def q_heap_velocity_fit(p, x, check=True):
    L = heap_L(p, x["theta"])
    if x["z"] < 0:
        raise DomainError("z < 0")
    a = p["phi_max"] / p["phi_m"] - 1
    e = mp.exp(-x["z"] / L)
    return 1 - ((1 - e) / (1 + a * e)) ** mpf(1.5)


def unit_scales(p):
    q = dict(p)
    q["f0"] = mpf(1)
    q["mu_t0"] = mpf(1)
    return q


def q_heap_velocity_coefficient(p, x, check=True):
    return heap_integral(unit_scales(p), 1, check)


def q_heap_flux_coefficient(p, x, check=True):
    return heap_integral(unit_scales(p), 3, check)


def q_heap_surface_velocity(p, x, check=True):
    th = x["theta"]
    check_theta(p, th)
    return mp.sqrt(s_of(p, th)) / K_of(p, th) ** mpf(1.5) * heap_integral(p, 1, check)


def q_heap_flux(p, x, check=True):
    th = x["theta"]
    check_theta(p, th)
    return mp.sqrt(s_of(p, th)) / K_of(p, th) ** mpf(2.5) * heap_integral(p, 3, check)


def q_plate_flux_small_h(p, x, check=True):
    th, h, vs = x["theta"], x["h"], x["vs"]
    check_theta(p, th)
    if not (h > 0 and vs >= 0):
        raise DomainError("h <= 0 or vs < 0")
    pm = p["phi_m"]
    return (pm * vs * h + mpf(2) / 5 * pm ** mpf(1.5)
            * mp.sqrt(s_of(p, th) / p["mu_t0"]) * h ** mpf(2.5))


def plane_state(p, x):
    phi0, S = x["phi0"], x["s"]
    check_dense(p, phi0, "phi0")
    if S < 0:
        raise DomainError("S < 0")
    u0 = p["phi_max"] - phi0
    P0 = F_u(p, u0)
    excess = S - p["mu"] * P0
    return u0, P0, excess


def q_plane_pressure(p, x, check=True):
    u0, P0, excess = plane_state(p, x)
    if excess <= 0:
        return P0
    return P0 + excess / (p["mu"] + 1 / p["dilatancy"])


def q_plane_shear_rate(p, x, check=True):
    u0, P0, excess = plane_state(p, x)
    if excess <= 0:
        return mpf(0)
    return mp.sqrt(excess / (muT_u(p, u0) * (1 + p["mu"] * p["dilatancy"])))


def q_plane_friction(p, x, check=True):
    P = q_plane_pressure(p, x, check)
    if P <= 0:
        raise DomainError("P = 0")
    return x["s"] / P


def q_gravity_static_length(p, x, check=True):
    return p["f0"] / p["phi_max"]


def gravity_L(p):
    return p["f0"] / (p["phi_max"] * (1 + p["mu"] * p["dilatancy"]))


def q_gravity_moving_length(p, x, check=True):
    return gravity_L(p)


def q_gravity_phi_star(p, x, check=True):
    u = solve_F_equals(p, x["s"], p["mu"], check)
    return p["phi_max"] - u


def logistic(p, phi_top, L, z):
    return p["phi_max"] / (1 + (p["phi_max"] / phi_top - 1) * mp.exp(-z / L))


def q_gravity_static_phi(p, x, check=True):
    check_dense(p, x["phi0"], "phi0")
    if x["z"] < 0:
        raise DomainError("z < 0")
    return logistic(p, x["phi0"], p["f0"] / p["phi_max"], x["z"])


def q_gravity_moving_phi(p, x, check=True):
    check_dense(p, x["phi_top"], "phi_top")
    if x["z"] < 0:
        raise DomainError("z < 0")
    return logistic(p, x["phi_top"], gravity_L(p), x["z"])


def mass_quad(p, phi_top, L, h, scale, variant):
    """int_0^h phi(z) dz for the logistic profile, by quad.

    variant "a": tanh-sinh, splits every 2*scale; "b": Gauss-Legendre, every 3*scale.
    """
    b = p["phi_max"] / phi_top - 1
    prof = lambda z: p["phi_max"] / (1 + b * mp.exp(-z / L))
    step = scale * (2 if variant == "a" else 3)
    pts = [mpf(0)]
    k = 1
    while k * step < h and k * step <= 160 * scale:
        pts.append(k * step)
        k += 1
    pts.append(h)
    method = "tanh-sinh" if variant == "a" else "gauss-legendre"
    return mp.quad(prof, pts, method=method)


def mass_closed(p, phi_top, L, h):
    """Closed form of int_0^h phi dz (assertions and condition numbers only)."""
    b = p["phi_max"] / phi_top - 1
    return p["phi_max"] * L * mp.log((mp.exp(h / L) + b) / (1 + b))


def phi_top_uniform_closed(p, x):
    h, phi0 = x["h"], x["phi0"]
    L0, L = p["f0"] / p["phi_max"], gravity_L(p)
    M0 = mass_closed(p, phi0, L0, h)
    w0 = mp.log(p["phi_max"] / phi0 - 1)
    w = mp.findroot(lambda w: (mass_closed(p, p["phi_max"] / (1 + mp.exp(w)), L, h) - M0) / h,
                    (w0, w0 + mpf("0.1")), solver="secant")
    return p["phi_max"] / (1 + mp.exp(w))


def q_gravity_phi_top_uniform(p, x, check=True):
    if not check:  # condition numbers: closed-form mass balance (fast)
        return phi_top_uniform_closed(p, x)
    h, phi0 = x["h"], x["phi0"]
    check_dense(p, phi0, "phi0")
    if not h > 0:
        raise DomainError("h <= 0")
    L0, L = p["f0"] / p["phi_max"], gravity_L(p)
    M0 = mass_quad(p, phi0, L0, h, L, "a")
    phi_of_w = lambda w: p["phi_max"] / (1 + mp.exp(w))  # w = ln(phi_M/phi_top - 1)
    G = lambda w: (mass_quad(p, phi_of_w(w), L, h, L, "a") - M0) / h
    w0 = mp.log(p["phi_max"] / phi0 - 1)
    w = mp.findroot(G, (w0, w0 + mpf("0.1")), solver="secant")
    phi_top = phi_of_w(w)
    # convergence checks: the other quad variant for both masses
    M0b = mass_quad(p, phi0, L0, h, L, "b")
    require_close(M0, M0b, "static mass quad a vs b")
    Ma = mass_quad(p, phi_top, L, h, L, "a")
    Mb = mass_quad(p, phi_top, L, h, L, "b")
    require_close(Ma, Mb, "moving mass quad a vs b")
    # Newton correction of the root with variant b
    dw = mpf("1e-20")
    Gb = lambda w: (mass_quad(p, phi_of_w(w), L, h, L, "b") - M0b) / h
    slope = (Gb(w + dw) - Gb(w - dw)) / (2 * dw)
    phi_top_b = phi_of_w(w - Gb(w) / slope)
    require_close(phi_top, phi_top_b, "phi_top root with quad variant b")
    # assertion against the closed-form mass balance
    require_close(phi_top, phi_top_uniform_closed(p, x), "phi_top quad vs closed form")
    return phi_top


def chute_u_star(p, x, check=True):
    return solve_F_equals(p, x["p"], mpf(1), check)


def q_chute_phi_star(p, x, check=True):
    return p["phi_max"] - chute_u_star(p, x, check)


def q_chute_plug_half_width(p, x, check=True):
    u = chute_u_star(p, x, check)
    return p["mu"] * F_u(p, u) / (p["phi_max"] - u)


def q_chute_layer_length(p, x, check=True):
    return p["f0"] / (p["dilatancy"] * p["phi_max"])


def chute_width(p, u_star, u_w, check=True):
    """z_w - z* = int_{phi_w}^{phi*} F'(phi) / (r phi) dphi   (eq. denschute)."""
    r, pM = p["dilatancy"], p["phi_max"]
    # variant a: v = ln u, tanh-sinh, splits at most 1 apart in v
    va, vb = mp.log(u_star), mp.log(u_w)
    n = int(mp.ceil(vb - va)) + 1
    pts = [va + (vb - va) * k / n for k in range(n + 1)]
    f_v = lambda v: Fp_u(p, mp.exp(v)) / (r * (pM - mp.exp(v))) * mp.exp(v)
    wa = mp.quad(f_v, pts, method="tanh-sinh")
    if not check:
        return wa
    # variant b: in u directly, Gauss-Legendre, geometric splits (ratio 2)
    pts = [u_star]
    while pts[-1] * 2 < u_w:
        pts.append(pts[-1] * 2)
    pts.append(u_w)
    f_u = lambda u: Fp_u(p, u) / (r * (pM - u))
    wb = mp.quad(f_u, pts, method="gauss-legendre")
    require_close(wa, wb, "chute width quad a vs b")
    # assertion against the paper's closed form
    Ls = p["f0"] / (r * pM)
    closed = Ls * mp.log((pM / (pM - u_w) - 1) / (pM / (pM - u_star) - 1))
    require_close(wa, closed, "chute width quad vs closed form")
    return wa


def chute_layer(p, x, check=True):
    u_star = chute_u_star(p, x, check)
    phi_star = p["phi_max"] - u_star
    phi_w = x["phi_w"]
    if not (p["phi_m"] < phi_w < phi_star):
        raise DomainError("phi_w outside (phi_m, phi*)")
    return u_star, phi_star, chute_width(p, u_star, p["phi_max"] - phi_w, check)


def q_chute_layer_width(p, x, check=True):
    return chute_layer(p, x, check)[2]


def chute_profile(p, phi_star, z_star, z):
    """eq. eq:phic for z >= z*, the plug value phi* for z <= z*."""
    if z <= z_star:
        return phi_star
    Ls = p["f0"] / (p["dilatancy"] * p["phi_max"])
    return p["phi_max"] / (1 + (p["phi_max"] / phi_star - 1) * mp.exp((z - z_star) / Ls))


def q_chute_phi(p, x, check=True):
    u_star = chute_u_star(p, x, check)
    phi_star = p["phi_max"] - u_star
    z_star = p["mu"] * F_u(p, u_star) / phi_star
    if x["z"] < 0:
        raise DomainError("z < 0")
    phi = chute_profile(p, phi_star, z_star, x["z"])
    if phi < p["phi_m"]:
        raise DomainError("phi(z) < phi_m: z beyond the dense shear layer")
    return phi


def q_chute_velocity_fit(p, x, check=True):
    u_star, phi_star, width = chute_layer(p, x, check)
    z_star = p["mu"] * F_u(p, u_star) / phi_star
    z = x["z"]
    if not (0 <= z <= z_star + width):
        raise DomainError("z outside [0, z_w]")
    phi = chute_profile(p, phi_star, z_star, z)
    return 1 - ((phi_star - phi) / (phi_star - x["phi_w"])) ** mpf(1.5)


# --------------------------------------------------------------------------
# Case generation
# --------------------------------------------------------------------------

FRACS = (0.01, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99)
DELTAS = (1e-6, 1e-9)
Z_HEAP = (0.0, 1e-8, 0.01, 0.5, 2.0, 10.0, 60.0)
Z_HEAP_L = (0.2, 2.0)          # z = c * L(theta), rounded to double
PLATE_H = (1e-3, 0.1, 1.0, 5.0)
PLATE_VS = (0.0, 0.3)
PLANE_RED = (0.05, 0.5, 0.95, "1-1e-9")
GRAV_U = ("0.5Delta", 1e-3, 1e-8, "1e-12Delta")
GRAV_RED = (0.1, 0.5, 0.9)
GRAV_Z = (0.0, 0.3, 3.0, 30.0)
GRAV_H = (1e-6, 0.01, 1.0, 10.0, 60.0, 1000.0)
CHUTE_W = (1e-9, 0.3, 0.7, "1-1e-9")
CHUTE_Z_LSTAR = (0.0, 1e-6, 0.1, 0.5, 1.0, 3.0, 10.0)   # z = z* + c L*
CHUTE_Z_FRAC = (0.0, 0.1, 0.5, 0.9, 0.999)             # z = z* + c (z_w - z*)


def mpf_of(spec):
    """mpf from a float, or '1-1e-9'."""
    if spec == "1-1e-9":
        return 1 - mpf(1e-9)
    return mpf(spec)


def angle_cases(p):
    tmin, tmax = theta_min(p), theta_max(p)
    out = [(to_double(tmin + mpf(f) * (tmax - tmin)), "f=%r" % f) for f in FRACS]
    for d in DELTAS:
        out.append((to_double(tmax - mpf(d)), "theta_max-%r" % d))
        out.append((to_double(tmin + mpf(d)), "theta_min+%r" % d))
    return out


def u_targets(p):
    d = delta(p)
    out = []
    for spec in GRAV_U:
        if spec == "0.5Delta":
            out.append((mpf(0.5) * d, "phi_M-phi*=0.5*Delta"))
        elif spec == "1e-12Delta":
            out.append((mpf(1e-12) * d, "phi_M-phi*=1e-12*Delta"))
        else:
            out.append((mpf(spec), "phi_M-phi*=%r" % spec))
    return out


def cases_none(p):
    return [({}, "")]


def cases_theta(p):
    return [({"theta": th}, n) for th, n in angle_cases(p)]


def cases_theta_z(p):
    out = []
    for th, n in angle_cases(p):
        for z in Z_HEAP:
            out.append(({"theta": th, "z": z}, "%s, z=%r" % (n, z)))
        L = heap_L(p, mpf(th))
        for c in Z_HEAP_L:
            out.append(({"theta": th, "z": to_double(mpf(c) * L)}, "%s, z=%r*L" % (n, c)))
    return out


def cases_plate(p):
    out = []
    for th, n in angle_cases(p):
        for h in PLATE_H:
            for vs in PLATE_VS:
                out.append(({"theta": th, "h": h, "vs": vs}, "%s, h=%r, vs=%r" % (n, h, vs)))
    return out


def cases_plane(p):
    out = []
    for red in PLANE_RED:
        phi0 = to_double(p["phi_m"] + mpf_of(red) * delta(p))
        P0 = F_u(p, p["phi_max"] - mpf(phi0))
        muP0 = p["mu"] * P0
        for s, tag in ((mpf(0.5) * muP0, "S=0.5*mu*P0"), (muP0, "S=float(mu*P0)"),
                       (2 * muP0, "S=2*mu*P0"), (100 * muP0 + 1, "S=100*mu*P0+1")):
            S = to_double(s)
            note = "reduced phi0=%s, %s" % (red, tag)
            if tag == "S=float(mu*P0)":
                gap = (mpf(S) - muP0) / mpf(S)
                note += (" (lands on the %s side: S - mu*P0 = %s*S, below double"
                         " rounding, so a double evaluation may take either branch)"
                         % ("static" if gap <= 0 else "moving", mpmath.nstr(gap, 3)))
            out.append(({"phi0": phi0, "s": S}, note))
    return out


def cases_grav_s(p):
    return [({"s": to_double(p["mu"] * F_u(p, u))}, n) for u, n in u_targets(p)]


def cases_grav_profile(key):
    """The case generator of a gravity-layer profile whose top compaction is the input
    ``key`` (phi0 at rest, phi_top moving): each reduced compaction of GRAV_RED at each
    depth of GRAV_Z."""
    def cases(p):
        out = []
        for red in GRAV_RED:
            top = to_double(p["phi_m"] + mpf(red) * delta(p))
            out += [({key: top, "z": z}, "reduced %s=%r, z=%r" % (key, red, z)) for z in GRAV_Z]
        return out
    return cases


def cases_grav_top(p):
    out = []
    for h in GRAV_H:
        for red in GRAV_RED:
            phi0 = to_double(p["phi_m"] + mpf(red) * delta(p))
            out.append(({"h": h, "phi0": phi0}, "h=%r, reduced phi0=%r" % (h, red)))
    return out


def chute_p_cases(p):
    return [(to_double(F_u(p, u)), n) for u, n in u_targets(p)]


def cases_chute_p(p):
    return [({"p": P}, n) for P, n in chute_p_cases(p)]


def chute_w_cases(p):
    out = []
    for P, n in chute_p_cases(p):
        u_star = chute_u_star(p, {"p": mpf(P)})
        phi_star = p["phi_max"] - u_star
        for c in CHUTE_W:
            phi_w = to_double(p["phi_m"] + mpf_of(c) * (phi_star - p["phi_m"]))
            out.append((P, phi_w, u_star, "%s, (phi_w-phi_m)/(phi*-phi_m)=%s" % (n, c)))
    return out


def cases_chute_w(p):
    return [({"p": P, "phi_w": pw}, n) for P, pw, _, n in chute_w_cases(p)]


def cases_chute_z(p):
    out = []
    Ls = p["f0"] / (p["dilatancy"] * p["phi_max"])
    for P, n in chute_p_cases(p):
        u_star = chute_u_star(p, {"p": mpf(P)})
        z_star = p["mu"] * F_u(p, u_star) / (p["phi_max"] - u_star)
        for c in CHUTE_Z_LSTAR:
            z = to_double(z_star + mpf(c) * Ls)
            note = "%s, z=z*+%r*L*" % (n, c)
            if c == 0:
                note += " (%s)" % ("plug side: phi=phi*" if mpf(z) <= z_star else "layer side")
            out.append(({"p": P, "z": z}, note))
    return out


def cases_chute_vfit(p):
    out = []
    for P, pw, u_star, n in chute_w_cases(p):
        x = {"p": mpf(P), "phi_w": mpf(pw)}
        try:
            _, phi_star, width = chute_layer(p, x)
        except DomainError:
            continue
        z_star = p["mu"] * F_u(p, u_star) / phi_star
        for c in CHUTE_Z_FRAC:
            z = to_double(z_star + mpf(c) * width)
            note = "%s, z=z*+%r*(z_w-z*)" % (n, c)
            if c == 0:
                note += " (%s)" % ("plug side: value 1" if mpf(z) <= z_star else "layer side")
            out.append(({"p": P, "phi_w": pw, "z": z}, note))
    return out


ALL = PARAM_KEYS
HEAPI = ("phi_m", "phi_max")
QUANTITIES = [
    # name, function, case generator, parameters it depends on, definition
    ("theta-min", q_theta_min, cases_none, ("mu",), "atan(mu)"),
    ("theta-max", q_theta_max, cases_none, ("mu", "dilatancy"), "atan(mu + 1/r)"),
    ("heap-thickness", q_heap_thickness, cases_theta, ("phi_max", "f0", "mu", "dilatancy"),
     "L = F0/(phi_M K), K = 1 - r(tan(theta) - mu)  (eq. ltetha)"),
    ("heap-phi", q_heap_phi, cases_theta_z, ALL,
     "phi_M/(1 + (phi_M/phi_m - 1) exp(-z/L(theta)))  (eq. plog)"),
    ("heap-velocity-fit", q_heap_velocity_fit, cases_theta_z, ALL,
     "1 - ((1 - e)/(1 + (phi_M/phi_m - 1) e))^(3/2), e = exp(-z/L(theta))  (eq. vsimpl)"),
    ("heap-velocity-coefficient", q_heap_velocity_coefficient, cases_none, HEAPI,
     "int_{phi_m}^{phi_M} (F/mu_T)^(1/2) F' dphi/phi with F0 = mu_T0 = 1  (eq. vheap)"),
    ("heap-flux-coefficient", q_heap_flux_coefficient, cases_none, HEAPI,
     "int_{phi_m}^{phi_M} (F^3/mu_T)^(1/2) F' dphi/phi with F0 = mu_T0 = 1  (eq. qheap)"),
    ("heap-surface-velocity", q_heap_surface_velocity, cases_theta, ALL,
     "s^(1/2)/K^(3/2) int (F/mu_T)^(1/2) F' dphi/phi, s = sin(theta) - mu cos(theta)  (eq. vheap)"),
    ("heap-flux", q_heap_flux, cases_theta, ALL,
     "s^(1/2)/K^(5/2) int (F^3/mu_T)^(1/2) F' dphi/phi  (eq. qheap)"),
    ("plate-flux-small-h", q_plate_flux_small_h, cases_plate, ("phi_m", "mu_t0", "mu"),
     "phi_m vs h + (2/5) phi_m^(3/2) (s/mu_T0)^(1/2) h^(5/2)  (eq. qsimp)"),
    ("plane-pressure", q_plane_pressure, cases_plane, ALL,
     "P0 = F(phi0) if S <= mu P0, else P0 + (S - mu P0)/(mu + 1/r)"),
    ("plane-shear-rate", q_plane_shear_rate, cases_plane, ALL,
     "0 if S <= mu P0, else sqrt((S - mu P0)/(mu_T(phi0) (1 + mu r)))"),
    ("plane-friction", q_plane_friction, cases_plane, ALL, "S/P(S)"),
    ("gravity-static-length", q_gravity_static_length, cases_none, ("phi_max", "f0"),
     "L0 = F0/phi_M"),
    ("gravity-moving-length", q_gravity_moving_length, cases_none,
     ("phi_max", "f0", "mu", "dilatancy"), "L = F0/(phi_M (1 + mu r))"),
    ("gravity-phi-star", q_gravity_phi_star, cases_grav_s, ("phi_m", "phi_max", "f0", "mu"),
     "phi* with S = mu F(phi*)"),
    ("gravity-static-phi", q_gravity_static_phi, cases_grav_profile("phi0"), ("phi_max", "f0"),
     "phi_M/(1 + (phi_M/phi0 - 1) exp(-z/L0))"),
    ("gravity-moving-phi", q_gravity_moving_phi, cases_grav_profile("phi_top"),
     ("phi_max", "f0", "mu", "dilatancy"), "phi_M/(1 + (phi_M/phi_top - 1) exp(-z/L))"),
    ("gravity-phi-top-uniform", q_gravity_phi_top_uniform, cases_grav_top,
     ("phi_max", "f0", "mu", "dilatancy"),
     "phi_top with int_0^h [phi(z; phi_top, L) - phi0(z; phi0, L0)] dz = 0 (no localization)"),
    ("chute-phi-star", q_chute_phi_star, cases_chute_p, ("phi_m", "phi_max", "f0"),
     "phi* with P = F(phi*)"),
    ("chute-plug-half-width", q_chute_plug_half_width, cases_chute_p,
     ("phi_m", "phi_max", "f0", "mu"), "z* = mu F(phi*)/phi*"),
    ("chute-layer-length", q_chute_layer_length, cases_none, ("phi_max", "f0", "dilatancy"),
     "L* = F0/(r phi_M)"),
    ("chute-layer-width", q_chute_layer_width, cases_chute_w,
     ("phi_m", "phi_max", "f0", "dilatancy"),
     "z_w - z* = int_{phi_w}^{phi*} F'(phi)/(r phi) dphi (eq. denschute)"
     " = L* ln((phi_M/phi_w - 1)/(phi_M/phi* - 1))"),
    ("chute-phi", q_chute_phi, cases_chute_z, ALL,
     "phi_M/(1 + (phi_M/phi* - 1) exp((z - z*)/L*)) for z > z*, phi* for z <= z*  (eq. eq:phic)"),
    ("chute-velocity-fit", q_chute_velocity_fit, cases_chute_vfit, ALL,
     "1 - ((phi* - phi(z))/(phi* - phi_w))^(3/2), phi(z) from eq. eq:phic  (eq. eq:fit)"),
]


# --------------------------------------------------------------------------
# Condition numbers
# --------------------------------------------------------------------------

COND_STEP = mpf("1e-20")


# Quantities whose value comes from quad (the precision guard must agree, and
# their condition numbers are computed at the base precision).
QUAD_BASED = {"heap-velocity-coefficient", "heap-flux-coefficient", "heap-surface-velocity",
              "heap-flux", "gravity-phi-top-uniform", "chute-layer-width", "chute-velocity-fit"}
EXTRA_DPS = 40


def evaluate(name, fn, p, x):
    """Value at DPS digits, guarded against cancellation by a re-evaluation with
    DPS + 40 digits. A closed form that loses digits (e.g. 1 - (1 - 1e-35)^(3/2) in
    heap-velocity-fit) takes the higher-precision value once two higher precisions
    agree; a quad-based value must agree with its re-evaluation."""
    val = fn(p, x, check=True)
    with mp.workdps(DPS + EXTRA_DPS):
        hi = fn(p, x, check=False)
    diff = rel_diff(val, hi)
    if diff <= mpf("1e-36") or (name in QUAD_BASED and diff <= CHECK_REL):
        return val
    if name in QUAD_BASED:
        abort("%s: precision guard %s vs %s" % (name, mpmath.nstr(val, 40), mpmath.nstr(hi, 40)))
    with mp.workdps(DPS + 2 * EXTRA_DPS):
        hh = fn(p, x, check=False)
    require_close(hi, hh, "%s: precision guard" % name, mpf("1e-36"))
    return +hi


def cond_number(fn, p, x, value, deps):
    total = mpf(0)

    def unchecked(p2, x2):
        return fn(p2, x2, check=False)

    for base, h, plus, minus in central_differences(unchecked, p, x, deps, COND_STEP):
        total += abs(base * (plus - minus) / (2 * h))
    if value == 0:
        # 0 is only returned by the static branch of plane-shear-rate; a nonzero
        # difference means the case sits at the static/moving branch point.
        return 0.0, total != 0
    return float("%.3g" % to_double(total / abs(value))), False


# --------------------------------------------------------------------------
# ODE cross-checks of the profiles (mpmath.odefun)
# --------------------------------------------------------------------------

def ode_checks():
    with mp.workdps(40):
        tol = mpf("1e-30")
        pf = dict(SETS[0][1])
        p = {k: mpf(v) for k, v in pf.items()}
        pM = p["phi_max"]
        # heap (eq. dens): dphi/dz = phi / d/dphi[F/K] = phi K u / F0, phi(0) = phi_m
        th = mpf(angle_cases(p)[3][0])
        K = K_of(p, th)
        sol = mp.odefun(lambda z, y: y * K * (pM - y) / p["f0"], 0, p["phi_m"])
        for z in (mpf("0.5"), mpf(2)):
            require_close(sol(z), q_heap_phi(p, {"theta": th, "z": z}), "odefun heap-phi", tol)
        # gravity, static: d F(phi)/dz = phi;  moving: d[(F + r S)/(1 + mu r)]/dz = phi
        phi0 = p["phi_m"] + mpf("0.5") * delta(p)
        for factor, fn, key in ((1, q_gravity_static_phi, "phi0"),
                                (1 + p["mu"] * p["dilatancy"], q_gravity_moving_phi, "phi_top")):
            sol = mp.odefun(lambda z, y, f=factor: f * y * (pM - y) / p["f0"], 0, phi0)
            for z in (mpf("0.3"), mpf(3)):
                require_close(sol(z), fn(p, {key: phi0, "z": z}), "odefun gravity " + key, tol)
        # chute (eq. denschute): dphi/dz = phi / d/dphi[-F/r] = -r phi u / F0, phi(z*) = phi*
        P = mpf(chute_p_cases(p)[1][0])
        u_star = chute_u_star(p, {"p": P})
        phi_star = pM - u_star
        z_star = p["mu"] * F_u(p, u_star) / phi_star
        r = p["dilatancy"]
        sol = mp.odefun(lambda z, y: -r * y * (pM - y) / p["f0"], z_star, phi_star)
        for dz in (mpf("0.1"), mpf(1)):
            require_close(sol(z_star + dz), q_chute_phi(p, {"p": P, "z": z_star + dz}),
                          "odefun chute-phi", tol)


# --------------------------------------------------------------------------
# Main
# --------------------------------------------------------------------------

def write_file(name, definition, cases):
    return write_cases(os.path.join(OUT_DIR, name + ".json"), name, GENERATOR, DPS, definition, cases)


def main():
    os.makedirs(OUT_DIR, exist_ok=True)
    ode_checks()
    summary = []
    for name, fn, gen, deps, definition in QUANTITIES:
        cases, skipped = [], []
        for set_name, pf in SETS:
            p = {k: mpf(pf[k]) for k in PARAM_KEYS}
            check_params(p)
            for xf, note in gen(p):
                x = {k: mpf(v) for k, v in xf.items()}
                try:
                    val = evaluate(name, fn, p, x)
                except DomainError as e:
                    skipped.append("%s: %s (%s)" % (set_name, note, e))
                    continue
                if name in QUAD_BASED:
                    cond, _ = cond_number(fn, p, x, val, deps)
                else:
                    with mp.workdps(DPS + EXTRA_DPS):
                        cond, _ = cond_number(fn, p, x, val, deps)
                case = {"set": set_name, "params": {k: pf[k] for k in PARAM_KEYS},
                        "inputs": xf, "value": to_double(val), "cond": cond}
                if name == "gravity-phi-top-uniform" and val < p["phi_m"]:
                    note += "; phi_top < phi_m: the moving profile leaves the dense regime"
                if note:
                    case["note"] = note
                cases.append(case)
        path, size = write_file(name, definition, cases)
        summary.append((name, len(cases), len(skipped), size, skipped))
    width = max(len(s[0]) for s in summary)
    print("%-*s  %5s  %7s  %8s" % (width, "quantity", "cases", "skipped", "bytes"))
    for name, n, ns, size, _ in summary:
        print("%-*s  %5d  %7d  %8d" % (width, name, n, ns, size))
    for name, _, _, _, skipped in summary:
        for s in skipped:
            print("skipped %s: %s" % (name, s))
    print("written to %s" % OUT_DIR)


if __name__ == "__main__":
    main()
