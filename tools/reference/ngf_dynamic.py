#!/usr/bin/env python3
"""Reference values for the dynamic form of the NGF on the rough incline (docs/MODEL.md,
"h_stop (our extension)").

Writes tests/data/ngf_dynamic.json. With mu = tan theta, c = I(mu) sqrt(phi cos theta)/mu and
xi = xi(mu) as in tools/reference/ngf.py, the flowing state solves

    xi^2 g'' + g - g^2/(c sqrt z) = 0 on (0, h),   g'(0) = 0,   g(h) = 0,

whose positive solution exists for h > h_stop = (pi/2) xi. V(z) = mu int_z^h g,
Q = phi mu int_0^h z g. Near z = 0, g = g0 + (4 g0^2/(3 c xi^2)) z^{3/2} + ...: g is analytic
in t = sqrt z (not in z). Each value is computed by two independent routes, which must agree
to 1e-25 (else the case is dropped with a message):

* route 1, spectral-element collocation in the reduced variables x = z/xi, g = c sqrt(xi) G(x),
  G'' + G - G^2/sqrt(x) = 0 (one parameter H = h/xi), written in t = sqrt(x):
  G_tt - G_t/t + 4 t^2 G - 4 t G^2 = 0, G_tt(0) = 0 (the Neumann condition: G_x = G_t/(2t)),
  G(sqrt H) = 0. The elements have their x-breakpoints at 1.5^k and H - 1.5^k (the surface and base
  layers are O(1) wide in x); Chebyshev-Lobatto nodes, value and slope continuous across
  interfaces. Newton's method in mpmath (50+ digits; each linear step solved by iterative
  refinement on a binary64 banded LU), started from a binary64 Newton solve whose guess is
  the weakly nonlinear cosine mode near h_stop or the steady form's solution. The degree is
  raised until the values stop changing (1e-32 relative); the positive branch is checked
  (G > 0 at every node above the base). Integrals: exact, on each element's Chebyshev series.
* route 2, shooting on g0 = g(0) in the physical variables: Frobenius series in sqrt(z) to
  z0 = min(xi/4, h/8), then an adaptive high-order Taylor integrator of g'' = (g^2/(c sqrt z)
  - g)/xi^2 to z = h at 40 + h/(2.3 xi) + 20 digits (the e^{h/xi} growth of the error);
  g(h; g0) = 0 solved by mp.findroot (secant). For h/xi <= 8 the start is found on its own
  (bisection on the sign of the first zero crossing); beyond, where only g0 to e^{-h/xi}
  keeps the trajectory finite, from route 1's g0. Integrals: mp.quad over the dense output.

cond: sum of |x d ln f/dx| over theta, h, (z) and mu_s, mu_2, i0, phi, ngf_a, by central
differences of route 1 at relative step 1e-12. Grain units (D = g = rho_p = 1). Inputs are
binary64 numbers taken exactly. Run from the repository root:
python3 tools/reference/ngf_dynamic.py (about twelve minutes on two cores).

h/h_stop goes up to 50 (h/xi = 78.5), not 100: route 2's start for h/xi > 8 needs route 1's
g0 to about e^{-h/xi}, which at h/xi = 157 costs route 1 several minutes per case.
"""

import json
import math
import os
import time

from mpmath import mp, mpf

from reference_common import NGF_GLASS, NGF_WIDE

mp.dps = 50
OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests", "data")
GENERATOR = "tools/reference/ngf_dynamic.py"

GLASS = dict(NGF_GLASS, ngf_form="dynamic")
WIDE = dict(NGF_WIDE, ngf_form="dynamic")
SETS = [("glass", GLASS), ("wide", WIDE)]
PKEYS = ("mu_s", "mu_2", "i0", "phi", "ngf_a")


def xi_of(p, mu):
    ms, m2 = mpf(p["mu_s"]), mpf(p["mu_2"])
    return mpf(p["ngf_a"]) * mp.sqrt((m2 - mu) / ((m2 - ms) * (mu - ms)))


def incline(p, theta):
    th = mpf(theta)
    mu = mp.tan(th)
    ms, m2, i0, phi = (mpf(p[k]) for k in ("mu_s", "mu_2", "i0", "phi"))
    assert ms < mu < m2, (p, theta)
    inertial = i0 * (mu - ms) / (m2 - mu)
    c = inertial * mp.sqrt(phi * mp.cos(th)) / mu
    return mu, xi_of(p, mu), c


# ---------------------------------------------------------------------------------------
# Route 1: spectral-element collocation in t = sqrt(z/xi).

_CHEB = {}


def cheb(n):
    """Lobatto nodes s_j = -cos(pi j/n) (ascending), D, D^2, values -> Chebyshev coefficients;
    in mpmath (current precision) and as binary64."""
    key = (n, mp.prec)
    if key in _CHEB:
        return _CHEB[key]
    s = [-mp.cos(mp.pi * j / n) for j in range(n + 1)]
    s[0], s[n] = mpf(-1), mpf(1)
    if n % 2 == 0:
        s[n // 2] = mpf(0)
    w = [(-1) ** j * (mpf(1) / 2 if j in (0, n) else mpf(1)) for j in range(n + 1)]
    D = [[mpf(0)] * (n + 1) for _ in range(n + 1)]
    for i in range(n + 1):
        for j in range(n + 1):
            if i != j:
                D[i][j] = (w[j] / w[i]) / (s[i] - s[j])
        D[i][i] = -mp.fsum(D[i][j] for j in range(n + 1) if j != i)
    cols = [[D[k][j] for k in range(n + 1)] for j in range(n + 1)]
    D2 = [[mp.fdot(D[i], cols[j]) for j in range(n + 1)] for i in range(n + 1)]
    C = []
    for k in range(n + 1):
        row = [(-1) ** k * mp.cos(mp.pi * k * j / n) * 2 / n * (mpf(1) / 2 if j in (0, n) else 1)
               for j in range(n + 1)]
        if k in (0, n):
            row = [x / 2 for x in row]
        C.append(row)
    out = dict(n=n, s=s, D=D, D2=D2, C=C, Df=[[float(x) for x in r] for r in D],
               D2f=[[float(x) for x in r] for r in D2])
    _CHEB[key] = out
    return out


def mesh(H, n):
    H = mpf(H)
    xb = {mpf(0), H}
    k = mpf(1)
    while k <= H / 2:
        xb.add(k)
        xb.add(H - k)
        k *= mpf(1.5)
    tb = [mp.sqrt(x) for x in sorted(xb)]
    ch = cheb(n)
    els = []
    for a, b in zip(tb[:-1], tb[1:]):
        m, r = (a + b) / 2, (b - a) / 2
        els.append((m, r, [m + r * sj for sj in ch["s"]]))
    els[0][2][0] = mpf(0)
    return dict(H=H, n=n, ch=ch, els=els, N=len(els) * (n + 1))


def residual(u, M, linear_at=None, steady=False):
    """F(u) (linear_at None) or J(linear_at) u, in mpmath, or in binary64 when u holds floats."""
    n, ch, els = M["n"], M["ch"], M["els"]
    isf = isinstance(u[0], float)
    D, D2 = (ch["Df"], ch["D2f"]) if isf else (ch["D"], ch["D2"])
    dot = (lambda a, b: math.fsum(x * y for x, y in zip(a, b))) if isf else mp.fdot
    F = [None] * M["N"]
    E = len(els)
    for e, (m, r, ts) in enumerate(els):
        if isf:
            m, r, ts = float(m), float(r), [float(t) for t in ts]
        b = e * (n + 1)
        ue = u[b:b + n + 1]
        for j in range(1, n):
            t = ts[j]
            d1 = dot(D[j], ue) / r
            d2 = dot(D2[j], ue) / (r * r)
            if steady:
                F[b + j] = d2 - d1 / t - 4 * t * t * ue[j] + 4 * t * t * t
            elif linear_at is None:
                F[b + j] = d2 - d1 / t + 4 * t * t * ue[j] - 4 * t * ue[j] ** 2
            else:
                F[b + j] = d2 - d1 / t + 4 * t * t * ue[j] - 8 * t * linear_at[b + j] * ue[j]
        if e == 0:
            F[0] = dot(D2[0], ue) / (r * r)
        else:
            F[b] = u[b - 1] - ue[0]
        if e < E - 1:
            r2 = els[e + 1][1]
            if isf:
                r2 = float(r2)
            F[b + n] = dot(D[n], ue) / r - dot(D[0], u[b + n + 1:b + 2 * n + 2]) / r2
        else:
            F[b + n] = ue[n]
    return F


def jacobian_float(u, M, steady=False):
    n, ch, els = M["n"], M["ch"], M["els"]
    D, D2 = ch["Df"], ch["D2f"]
    N = M["N"]
    A = [[0.0] * N for _ in range(N)]
    E = len(els)
    for e, (m, r, ts) in enumerate(els):
        r = float(r)
        b = e * (n + 1)
        for j in range(1, n):
            t = float(ts[j])
            row = A[b + j]
            for k in range(n + 1):
                row[b + k] = D2[j][k] / (r * r) - D[j][k] / (r * t)
            row[b + j] += -4 * t * t if steady else 4 * t * t - 8 * t * u[b + j]
        if e == 0:
            for k in range(n + 1):
                A[0][k] = D2[0][k] / (r * r)
        else:
            A[b][b - 1], A[b][b] = 1.0, -1.0
        if e < E - 1:
            r2 = float(els[e + 1][1])
            for k in range(n + 1):
                A[b + n][b + k] = D[n][k] / r
                A[b + n][b + n + 1 + k] = -D[0][k] / r2
        else:
            A[b + n][b + n] = 1.0
    return A


def lu_band(A, kl, ku):
    """In-place banded LU with partial pivoting (LAPACK gbtrf layout: L not permuted)."""
    N = len(A)
    piv = []
    for k in range(N):
        last = min(N, k + kl + 1)
        p = max(range(k, last), key=lambda i: abs(A[i][k]))
        end = min(N, k + kl + ku + 1)
        if p != k:
            A[k][k:end], A[p][k:end] = A[p][k:end], A[k][k:end]
        piv.append(p)
        pk = A[k]
        inv = 1.0 / pk[k]
        seg = pk[k + 1:end]
        for i in range(k + 1, last):
            ai = A[i]
            f = ai[k] * inv
            ai[k] = f
            if f:
                ai[k + 1:end] = [x - f * y for x, y in zip(ai[k + 1:end], seg)]
    return A, piv, kl, ku


def lu_solve(LU, b):
    A, piv, kl, ku = LU
    N = len(A)
    b = list(b)
    for k in range(N):
        p = piv[k]
        if p != k:
            b[k], b[p] = b[p], b[k]
        bk = b[k]
        if bk:
            for i in range(k + 1, min(N, k + kl + 1)):
                b[i] -= A[i][k] * bk
    for k in range(N - 1, -1, -1):
        end = min(N, k + kl + ku + 1)
        row = A[k]
        b[k] = (b[k] - math.fsum(row[j] * b[j] for j in range(k + 1, end))) / row[k]
    return b


def factor(u, M, steady=False):
    n = M["n"]
    return lu_band(jacobian_float(u, M, steady), n + 1, n + 2)


def initial_guess(M):
    """Binary64 starting profile: the cosine mode near h_stop, else the steady form's G."""
    H = float(M["H"])
    ts = [float(t) for (_, _, tt) in M["els"] for t in tt]
    k = math.pi / (2 * H)
    if H < 1.25 * math.pi / 2:
        with mp.workdps(20):
            num = mp.quad(lambda x: mp.cos(k * x) ** 2, [0, H])
            den = mp.quad(lambda x: mp.cos(k * x) ** 3 / mp.sqrt(x), [0, H])
        a = (1 - k * k) * float(num / den)
        return [a * math.cos(k * t * t) for t in ts]
    u0 = [0.0] * M["N"]
    F = residual(u0, M, steady=True)
    d = lu_solve(factor(u0, M, steady=True), [-x for x in F])
    return d


def newton_float(M, u):
    fnorm = lambda v: max(abs(x) for x in v)  # noqa: E731
    F = residual(u, M)
    dprev = 1.0
    for it in range(60):
        LU = factor(u, M)
        d = lu_solve(LU, [-x for x in F])
        lam = 1.0
        while True:
            v = [a + lam * b for a, b in zip(u, d)]
            Fv = residual(v, M)
            if fnorm(Fv) < fnorm(F) or lam < 1e-3:
                break
            lam /= 2
        u, F = v, Fv
        dn = max(abs(x) for x in d) / max(abs(x) for x in u)
        if lam == 1.0 and (dn < 1e-11 or (dn < 1e-7 and dn > dprev / 10)):
            return u, factor(u, M)
        dprev = dn
    if dn < 1e-6:
        return u, factor(u, M)  # binary64 round-off floor: the mpmath Newton goes on
    raise RuntimeError("binary64 Newton did not converge, H = %s" % M["H"])


def newton_mp(M, u, LU):
    """Newton's method at the working precision; each step J d = -F by iterative refinement."""
    eps = mpf(10) ** (-(mp.dps - 6))
    u = [mpf(x) for x in u]
    for it in range(12):
        F = residual(u, M)
        d = [mpf(0)] * M["N"]
        rhs = [-x for x in F]
        for inner in range(30):
            Jd = residual(d, M, linear_at=u)
            res = [a - b for a, b in zip(rhs, Jd)]
            scale = max(abs(x) for x in res)
            if scale == 0:
                break
            cf = lu_solve(LU, [float(x / scale) for x in res])
            corr = [mpf(x) * scale for x in cf]
            d = [a + b for a, b in zip(d, corr)]
            if max(abs(x) for x in corr) <= eps * max(max(abs(x) for x in d), eps):
                break
        u = [a + b for a, b in zip(u, d)]
        if max(abs(x) for x in d) <= eps * max(abs(x) for x in u):
            return u
    raise RuntimeError("Newton did not converge, H = %s" % M["H"])


def series_mul_x(cf, m, r):
    """Chebyshev coefficients of (m + r s) p(s)."""
    out = [mpf(0)] * (len(cf) + 1)
    for k, a in enumerate(cf):
        out[k] += m * a
        if k == 0:
            out[1] += r * a
        else:
            out[k + 1] += r * a / 2
            out[k - 1] += r * a / 2
    return out


def series_int(cf):
    n = len(cf)
    tmp = [mpf(0)] * (n + 1)
    tmp[1] = cf[0]
    if n > 1:
        tmp[2] = cf[1] / 4
    for j in range(2, n):
        tmp[j + 1] = cf[j] / (2 * (j + 1))
        tmp[j - 1] -= cf[j] / (2 * (j - 1))
    return tmp


def clenshaw(cf, s):
    b1 = b2 = mpf(0)
    for a in reversed(cf[1:]):
        b1, b2 = 2 * s * b1 - b2 + a, b1
    return s * b1 - b2 + cf[0]


def integrals(u, M, zetas):
    """int_0^H G dx, int_0^H x G dx and int_zeta^H G dx (dx = 2 t dt)."""
    n, ch = M["n"], M["ch"]
    I0 = I1 = mpf(0)
    Iz = [mpf(0) for _ in zetas]
    tz = [mp.sqrt(z) for z in zetas]
    for e, (m, r, ts) in enumerate(M["els"]):
        ue = u[e * (n + 1):(e + 1) * (n + 1)]
        cf = [mp.fdot(row, ue) for row in ch["C"]]
        g1 = series_mul_x(cf, 2 * m * r, 2 * r * r)  # 2 t G dt/ds
        a0 = series_int(g1)
        g3 = series_mul_x(series_mul_x(g1, m, r), m, r)  # t^2 (2 t G) dt/ds
        a1 = series_int(g3)
        full0 = clenshaw(a0, mpf(1)) - clenshaw(a0, mpf(-1))
        I0 += full0
        I1 += clenshaw(a1, mpf(1)) - clenshaw(a1, mpf(-1))
        lo, hi = m - r, m + r
        for i, t in enumerate(tz):
            if t <= lo:
                Iz[i] += full0
            elif t < hi:
                Iz[i] += clenshaw(a0, mpf(1)) - clenshaw(a0, (t - m) / r)
    return I0, I1, Iz


def solve_reduced(H, n, seed=None):
    M = mesh(H, n)
    if seed is not None and len(seed[0]) == M["N"]:
        u0, LU = seed
    else:
        u0, LU = newton_float(M, initial_guess(M))
    u = newton_mp(M, u0, LU)
    # the positive branch: G > 0 at every node above the base
    assert all(x > 0 for x in u[:-1]), ("not the positive branch", H)
    return M, u, LU


def route1(p, theta, h, zs=(), n=None, seed=None):
    """(V0, Q, [V(z)], G0, (u, LU)) at the current precision with degree n."""
    mu, xi, c = incline(p, theta)
    H = mpf(h) / xi
    M, u, LU = solve_reduced(H, n, seed)
    I0, I1, Iz = integrals(u, M, [mpf(z) / xi for z in zs])
    s = mu * c * xi ** mpf(1.5)
    return dict(v0=s * I0, q=mpf(p["phi"]) * s * xi * I1, vz=[s * x for x in Iz], g0=c * mp.sqrt(xi) * u[0],
                seed=([float(x) for x in u], LU))


def reldiff(a, b):
    return abs(a - b) / abs(b)


def route1_converged(p, theta, h, zs):
    """Raise the degree until V0, Q, V(z) change by < 1e-32 (and g0 by < 1e-(8 + H/2.3),
    which route 2's start needs). Returns the values, the degree for cond and g0."""
    _, xi, _ = incline(p, theta)
    H = float(mpf(h) / xi)
    need = max(32, 8 + H / 2.3)
    dps = int(max(50, need + 16))
    prev = None
    n_cond = None
    with mp.workdps(dps):
        for n in range(24, 400, 8):
            cur = route1(p, theta, h, zs, n)
            if prev is not None:
                dv = max([reldiff(cur["v0"], prev["v0"]), reldiff(cur["q"], prev["q"])]
                         + [reldiff(a, b) for a, b in zip(cur["vz"], prev["vz"])])
                dg = reldiff(cur["g0"], prev["g0"])
                if n_cond is None and dv < mpf(10) ** -32:
                    n_cond = n
                if n_cond is not None and dg < mpf(10) ** -need and dv < mpf(10) ** -34:
                    return cur, n_cond, n
            prev = cur
    raise RuntimeError("route 1 did not converge")


# ---------------------------------------------------------------------------------------
# Route 2: shooting on g0 with a Frobenius start and a Taylor integrator, physical units.

def frobenius(g0, c, xi, t0):
    """Coefficients b_k of g = sum b_k t^k, t = sqrt z, until the terms at t0 are negligible."""
    eps = mpf(10) ** (-mp.dps - 5)
    b = [mpf(g0), mpf(0), mpf(0)]
    m = 1
    small = 0
    while True:
        conv = mp.fdot(b[:m], b[m - 1::-1]) if m >= 1 else mpf(0)
        prev = b[m - 2] if m >= 2 else mpf(0)
        b.append((4 / c * conv - 4 * prev) / (xi ** 2 * m * (m + 2)))
        m += 1
        small = small + 1 if abs(b[-1]) * t0 ** (len(b) - 1) < eps * abs(g0) else 0
        if small > 6 or len(b) > 4000:
            return b


def shoot(g0, p, theta, h, keep=False):
    """Integrate from the surface. Returns (g(h), steps) or (None, sign) on a crossing/blow-up."""
    mu, xi, c = incline(p, theta)
    h = mpf(h)
    z0 = min(xi / 4, h / 8)
    t0 = mp.sqrt(z0)
    b = frobenius(g0, c, xi, t0)
    # series valid at t0: terms decay (checked)
    terms = [bk * t0 ** k for k, bk in enumerate(b)]
    assert abs(terms[-1]) < mpf(10) ** (-mp.dps) * abs(g0), "Frobenius series not converged at z0"
    g = mp.fsum(terms)
    dg = mp.fsum(k * bk * t0 ** (k - 1) for k, bk in enumerate(b) if k) / (2 * t0)
    K = int(1.1 * mp.dps) + 10
    tol = mpf(10) ** (-mp.dps - 3)
    steps = []
    z = z0
    ixi2 = 1 / xi ** 2
    scale = abs(g0) + c * mp.sqrt(h)  # order of g
    while z < h:
        a = [g, dg]
        # w_k: Taylor coefficients of (z + tau)^(-1/2) / (c xi^2)
        w = [1 / (mp.sqrt(z) * c * xi ** 2)]
        for k in range(1, K + 1):
            w.append(-w[-1] * (2 * k - 1) / (2 * k * z))
        g2 = []
        for k in range(K - 1):
            g2.append(mp.fdot(a[:k + 1], a[k::-1]))
            rhs = mp.fdot(g2, w[k::-1]) - a[k] * ixi2
            a.append(rhs / ((k + 1) * (k + 2)))
        S = max(abs(a[0]), scale * tol)
        hs = min(h - z, z / 2 * 1.8)
        for k in (K - 3, K - 2, K - 1):
            if a[k]:
                hs = min(hs, (tol * S / abs(a[k])) ** (mpf(1) / k))
        if h - z < hs * mpf("1.0000001"):
            hs = h - z
        gn = mp.polyval(a[::-1], hs)
        dgn = mp.polyval([k * a[k] for k in range(len(a) - 1, 0, -1)], hs)
        steps.append((z, hs, a))
        z = z + hs if hs != h - z else h
        g, dg = gn, dgn
        if z < h and g <= 0:
            return None, -1, steps
        if abs(g) > 1e6 * scale:
            return None, +1, steps
        if len(steps) > 200000:
            raise RuntimeError("too many steps")
    return g, 0, (steps, b, z0)


def route2(p, theta, h, zs, seed_g0):
    mu, xi, c = incline(p, theta)
    H = float(mpf(h) / xi)
    dps = int(40 + H / 2.3 + 20)
    with mp.workdps(dps):
        mu, xi, c = incline(p, theta)
        if H <= 8:
            # independent start: bisection on the sign (first zero before h, or not)
            lo, hi = mpf(0), c * mp.sqrt(xi) * 4
            with mp.workdps(25 + int(H / 2.3)):
                for _ in range(int(1.44 * H + 30)):
                    mid = (lo + hi) / 2
                    val, sg, _ = shoot(mid, p, theta, h)
                    sg = sg if val is None else (1 if val > 0 else -1)
                    if sg > 0:
                        hi = mid
                    else:
                        lo = mid
            x0, x1 = lo, hi
            start = "bisection"
        else:
            x0 = mpf(seed_g0)
            x1 = x0 * (1 + mpf(10) ** (-int(H / 2.3) - 8))
            start = "route 1"

        def f(g0):
            val, sg, _ = shoot(g0, p, theta, h)
            assert val is not None, ("shooting left the linear regime", sg)
            return val

        g0 = mp.findroot(f, (x0, x1), solver="secant", tol=mpf(10) ** (-(dps - 8)), verify=False, maxsteps=40)
        val, _, (steps, b, z0) = shoot(g0, p, theta, h)
        assert abs(val) < mpf(10) ** (-(dps - 12 - H / 2.3)) * abs(g0), ("g(h) != 0", val)
        assert all(st[2][0] > 0 for st in steps), "route 2 not the positive branch"

        def piece(fz, lo_, hi_, poly=None):
            if hi_ <= lo_:
                return mpf(0)
            return mp.quad(fz, [lo_, hi_], method="gauss-legendre" if poly else "tanh-sinh")

        def g_series(zz):
            return mp.polyval(b[::-1], mp.sqrt(zz))

        def integral(weight, zlo):
            tot = piece(lambda zz: weight(zz) * g_series(zz), zlo, z0)
            for (za, hs, a) in steps:
                lo_, hi_ = max(za, zlo), za + hs
                if hi_ > lo_:
                    tot += piece(lambda zz, za=za, a=a: weight(zz) * mp.polyval(a[::-1], zz - za), lo_, hi_, True)
            return tot

        one = lambda zz: 1  # noqa: E731
        v0 = mu * integral(one, mpf(0))
        q = mpf(p["phi"]) * mu * integral(lambda zz: zz, mpf(0))
        vz = [mu * integral(one, mpf(z)) for z in zs]
        return dict(v0=v0, q=q, vz=vz, g0=g0, start=start, steps=len(steps), dps=dps)


# ---------------------------------------------------------------------------------------

def cond_all(p, theta, h, zs, n, base):
    """Central differences (relative step 1e-12) of route 1, every quantity at once."""
    delta = mpf(10) ** -12
    keys = [("v0", None), ("q", None)] + [("vz", i) for i in range(len(zs))]
    pick = lambda r, k: r[k[0]] if k[1] is None else r[k[0]][k[1]]  # noqa: E731
    tot = {k: mpf(0) for k in keys}
    seed = base["seed"]

    def run(pp, th, hh, zz):
        return route1(pp, th, hh, zz, n, seed)

    moves = [("theta", None), ("h", None)] + [("z", i) for i in range(len(zs))] + [(k, "p") for k in PKEYS]
    for name, what in moves:
        res = []
        for sgn in (1, -1):
            fac = 1 + sgn * delta
            pp, th, hh, zz = p, mpf(theta), mpf(h), [mpf(z) for z in zs]
            if name == "theta":
                th = th * fac
            elif name == "h":
                hh = hh * fac
            elif name == "z":
                zz = list(zz)
                zz[what] = zz[what] * fac
            else:
                pp = dict(p, **{name: mpf(p[name]) * fac})
            res.append(run(pp, th, hh, zz))
        for k in keys:
            if name == "z" and k != ("vz", what):
                continue
            d = (pick(res[0], k) - pick(res[1], k)) / (2 * delta * pick(base, k))
            tot[k] += abs(d)
    return {k: float(v) for k, v in tot.items()}


def theta_grid(p):
    lo, hi = mp.atan(p["mu_s"]), mp.atan(p["mu_2"])
    return {"just above atan mu_s": float(lo + mpf("1e-4")), "middle": float((lo + hi) / 2),
            "near atan mu_2": float(hi - (hi - lo) / 20)}


# (theta label, h/h_stop, z fractions for ngf-plate-velocity)
PLAN = [("just above atan mu_s", 1.001, ()), ("just above atan mu_s", 1.1, ()),
        ("just above atan mu_s", 5.0, (0.3, 0.7)), ("just above atan mu_s", 20.0, ()),
        ("middle", 1.01, ()), ("middle", 1.5, (0.3, 0.7)), ("middle", 2.0, ()), ("middle", 50.0, ()),
        ("near atan mu_2", 1.001, ()), ("near atan mu_2", 5.0, ())]


def one_combo(job):
    """Both routes and cond for one (set, theta, h) and its z values: (cases, messages)."""
    set_name, label, ratio, fracs = job
    p = dict(SETS)[set_name]
    t_case = time.time()
    theta = theta_grid(p)[label]
    _, xi, _ = incline(p, theta)
    h = float(ratio * mp.pi / 2 * xi)
    zs = [float(f * h) for f in fracs]
    r1, n_cond, n_fin = route1_converged(p, theta, h, zs)
    r2 = route2(p, theta, h, zs, r1["g0"])
    with mp.workdps(50):
        base = route1(p, theta, h, zs, n_cond)
        conds = cond_all(p, theta, h, zs, n_cond, base)
    note = f"{label}, h = {ratio:g} h_stop"
    items = [("ngf-plate-surface-velocity", dict(theta=theta, h=h), r1["v0"], r2["v0"], ("v0", None), note),
             ("ngf-plate-flux", dict(theta=theta, h=h), r1["q"], r2["q"], ("q", None), note)]
    for i, (f, z) in enumerate(zip(fracs, zs)):
        items.append(("ngf-plate-velocity", dict(theta=theta, h=h, z=z), r1["vz"][i], r2["vz"][i], ("vz", i),
                      note + f", z = {f:g} h"))
    cases, dropped, dis_all = [], [], []
    for quantity, inputs, v1, v2, key, nt in items:
        dis = reldiff(v2, v1)
        if dis > mpf(10) ** -25:
            dropped.append(f"DROPPED {set_name} {quantity} {nt}: routes differ by {mp.nstr(dis, 3)}")
            continue
        dis_all.append((float(dis), f"{set_name} {quantity} {nt}"))
        cases.append(dict(set=set_name, params=p, note=nt, h_over_h_stop=ratio, quantity=quantity, inputs=inputs,
                          value=float(v1), cond=conds[key]))
    log = (f"{set_name:5s} {note:40s} H = {float(h / xi):8.3f} n = {n_cond}/{n_fin} "
           f"route 2: {r2['start']}, {r2['steps']} steps at {r2['dps']} digits; "
           f"max |r1 - r2|/r1 = {max(d for d, _ in dis_all) if dis_all else float('nan'):.3g}; "
           f"{time.time() - t_case:.1f} s")
    print(log, flush=True)
    return cases, dropped, dis_all, log


def main():
    import multiprocessing
    t_start = time.time()
    jobs = [(s, label, ratio, fracs) for s, _ in SETS for label, ratio, fracs in PLAN]
    # the longest jobs first, two workers; results kept in the plan's order
    order = sorted(range(len(jobs)), key=lambda i: -jobs[i][2])
    with multiprocessing.Pool(2) as pool:
        done = dict(zip(order, pool.map(one_combo, [jobs[i] for i in order], chunksize=1)))
    cases, dropped, dis_all = [], [], []
    for i in range(len(jobs)):
        c, d, a, _ = done[i]
        cases += c
        dropped += d
        dis_all += a
    for msg in dropped:
        print(msg)
    doc = {"generator": GENERATOR, "mp_dps": mp.dps, "cases": cases}
    path = os.path.join(OUT, "ngf_dynamic.json")
    with open(path, "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")
    worst = max(dis_all)
    counts = {}
    for c in cases:
        counts[c["quantity"]] = counts.get(c["quantity"], 0) + 1
    print(f"wrote {len(cases)} cases to tests/data/ngf_dynamic.json {counts}; largest route disagreement "
          f"{worst[0]:.3g} ({worst[1]}); dropped {len(dropped)}; {time.time() - t_start:.0f} s")


if __name__ == "__main__":
    main()
