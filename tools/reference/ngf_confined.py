#!/usr/bin/env python3
"""Reference values for the steady nonlocal granular fluidity (NGF) in confined flows.

Writes tests/data/ngf_confined.json: plane shear with gravity and the vertical chute.
Grain units (D = g = rho_p = 1); inputs and parameters are binary64 numbers taken exactly
(mpf(float)). The model (docs/MODEL.md): for friction mu and pressure P,

    g'' = (g - g_loc(mu, P)) / xi^2,   1/xi^2 = (mu_2 - mu_s)|mu - mu_s| / (A^2 (mu_2 - mu)),
    g_loc = I(mu) sqrt(P)/mu,  I = i0 (mu - mu_s)/(mu_2 - mu)  (g_loc = 0 for mu <= mu_s),

linear in g, with shear rate gamma_dot = mu g. Both 1/xi^2 and g_loc have a kink where
mu = mu_s, so g is C^1 with a jump in g'' at the yield point; every route splits the domain
there and works with the analytic continuation of each side's formula on that side.

* Gravity (plane shear under gravity): z in [0, h] is the depth below the upper plate,
  P = p + phi z, mu = s/P, wall condition (ngf_wall: g' = 0 "neumann" or g = 0
  "dirichlet") at z = 0 and z = h, yield depth z_y = (s/mu_s - p)/phi.
  ngf-gravity-velocity-drop = int_0^h mu g dz; ngf-gravity-velocity = int_z^h mu g dz';
  ngf-gravity-creep-length = -gamma_dot/gamma_dot' at depth zeta = z_y + z (z is the
  distance below the yield depth), gamma_dot' = mu' g + mu g', mu' = -s phi/P^2.
* Chute (vertical chute): x in [0, W] from the mid-plane, P = p, mu = phi x/p, g'(0) = 0
  and the wall condition at x = W; plug for x < x* = mu_s p/phi.
  ngf-chute-plug-velocity = int_0^W mu g dx; ngf-chute-velocity = int_x^W mu g / int_0^W mu g;
  ngf-chute-layer-width = d with int_{W-d}^W mu g = 0.99 int_0^W mu g (Newton's method on
  the route's own velocity, bracketed by its mesh/step points).

Two independent routes; a case is written only if they agree to AGREE = 1e-25 relative
(else it is dropped with a printed message). The value written is route 1's.

* Route 1, multidomain Chebyshev collocation. Each analytic piece (the two sides of the
  yield point) is cut into sub-intervals, bisected until an interval is shorter than half its
  distance to the nearest singularity of the coefficients (mu = mu_2, P = 0, and x = 0 for
  the chute's g_loc), than 4 xi (xi at the interval's ends, so e^{-y/xi} is resolved) and
  than 16. On each interval, N + 1 Chebyshev-Lobatto points, the second-derivative matrix
  and a dense LU solve (mpmath arithmetic) give a particular solution with g = 0 at both ends
  and the two homogeneous solutions with unit end values; continuity of g' at the joins and
  the wall conditions then form the global system for the join values, solved with
  mp.lu_solve. Integrals are Clenshaw-Curtis (the integrated Chebyshev interpolant of mu g),
  point values and g' come from the interpolant. N = 40, 56, 72, ... until every quantity of
  the configuration changes by less than 1e-30 relative (the higher N is kept). Working
  precision 50 digits plus the decimal digits of the creep decay int 1/xi over the plug.
* Route 2, Taylor-series shooting. The coefficients' power series at each expansion point
  are built exactly by series arithmetic (linear/linear ratio, binomial series of P^{3/2} or
  1/x) and the Taylor recurrence of g'' = c g - f gives the step; steps are at most 1/6 of
  the distance to the nearest singularity and 3 xi, with the order chosen for the working
  precision and checked on the tail. Runs start at the walls (the mid-plane for the chute)
  with a particular solution (zero data) plus a homogeneous one satisfying the condition
  there, and are matched in g and g' at the yield point (at h/2 when the gravity layer is
  sheared throughout). The plug side is homogeneous and integrated towards the yield point,
  the growing direction, so the deep creep keeps its relative accuracy; the sheared side's
  superposition cancels about e^{int 1/xi}, so the precision is 50 digits plus that many
  decimal digits. Integrals by mp.quad (Gauss-Legendre) over every Taylor step.

Also written per case: xi_min, xi at the wall where mu is largest (z = 0; x = W).
Run from the repository root: python3 tools/reference/ngf_confined.py (about 5 minutes on
two cores; pass -j1 to run serially). It prints one line per configuration (route-1 N, the
two precisions, the largest route difference) and every dropped case.
"""

import json
import math
import os
import sys
import time
from bisect import bisect_right
from multiprocessing import Pool

from mpmath import mp, mpf

from reference_common import NGF_GLASS, NGF_WIDE

mp.dps = 40  # for the parameter sets, as in ngf.py; each route sets its own precision
OUT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tests", "data")
GENERATOR = "tools/reference/ngf_confined.py"
BASE_DPS = 50
AGREE = mpf(10) ** -25
CONVERGED = mpf(10) ** -30

GLASS = dict(NGF_GLASS)
WIDE = dict(NGF_WIDE)
SETS = {"glass": GLASS, "wide": WIDE}


# ---------------------------------------------------------------------------------------
# The two flows: coefficients c = 1/xi^2 and f = c g_loc on each side of the yield point.
# ---------------------------------------------------------------------------------------
class Flow:
    def __init__(self, kind, par, wall, inputs):
        self.kind, self.par, self.wall, self.inputs = kind, par, wall, inputs

    def consts(self):
        ms, m2, i0, phi, a = (mpf(self.par[k]) for k in ("mu_s", "mu_2", "i0", "phi", "ngf_a"))
        return ms, m2, i0, phi, (m2 - ms) / a ** 2

    def lin(self, x0):
        """(n0, n1, d0, d1) with mu - mu_s and mu_2 - mu proportional (same positive factor)
        to n0 + n1 t and d0 + d1 t, t = x - x0."""
        ms, m2, _, phi, _ = self.consts()
        if self.kind == "gravity":
            s, p = mpf(self.inputs["s"]), mpf(self.inputs["p"])
            big_p = p + phi * x0
            return s - ms * big_p, -ms * phi, m2 * big_p - s, m2 * phi
        p = mpf(self.inputs["p"])
        return phi * x0 - ms * p, phi, m2 * p - phi * x0, -phi

    def q(self, x):  # (mu - mu_s)/(mu_2 - mu)
        n0, _, d0, _ = self.lin(x)
        return n0 / d0

    def c(self, x, sigma):
        return self.consts()[4] * sigma * self.q(x)

    def w(self, x):  # g_loc = i0 q w
        if self.kind == "gravity":
            big_p = mpf(self.inputs["p"]) + mpf(self.par["phi"]) * x
            return big_p * mp.sqrt(big_p) / mpf(self.inputs["s"])
        p = mpf(self.inputs["p"])
        return p * mp.sqrt(p) / (mpf(self.par["phi"]) * x)

    def f(self, x, sheared):
        if not sheared:
            return mpf(0)
        _, _, i0, _, k = self.consts()
        qx = self.q(x)
        return k * i0 * qx * qx * self.w(x)

    def mu(self, x):
        phi = mpf(self.par["phi"])
        if self.kind == "gravity":
            return mpf(self.inputs["s"]) / (mpf(self.inputs["p"]) + phi * x)
        return phi * x / mpf(self.inputs["p"])

    def dmu(self, x):
        phi = mpf(self.par["phi"])
        if self.kind == "gravity":
            return -mpf(self.inputs["s"]) * phi / (mpf(self.inputs["p"]) + phi * x) ** 2
        return phi / mpf(self.inputs["p"])

    def yield_point(self):
        ms, _, _, phi, _ = self.consts()
        if self.kind == "gravity":
            return (mpf(self.inputs["s"]) / ms - mpf(self.inputs["p"])) / phi
        return ms * mpf(self.inputs["p"]) / phi

    def end(self):
        return mpf(self.inputs["h"] if self.kind == "gravity" else self.inputs["half_width"])

    def pieces(self):
        """[(lo, hi, sigma, sheared)]: sigma = sign(mu - mu_s) on the piece."""
        y, e = self.yield_point(), self.end()
        if self.kind == "gravity":
            if 0 < y < e:
                return [(mpf(0), y, 1, True), (y, e, -1, False)]
            assert y >= e, "no sheared layer"
            return [(mpf(0), e, 1, True)]
        assert 0 < y < e, "no sheared layer"
        return [(mpf(0), y, -1, False), (y, e, 1, True)]

    def walls(self):
        return ("neumann" if self.kind == "chute" else self.wall), self.wall

    def singularities(self, sheared):
        ms, m2, _, phi, _ = self.consts()
        if self.kind == "gravity":
            s, p = mpf(self.inputs["s"]), mpf(self.inputs["p"])
            out = [(s / m2 - p) / phi]
            if sheared:
                out.append(-p / phi)
            return out
        p = mpf(self.inputs["p"])
        out = [m2 * p / phi]
        if sheared:
            out.append(mpf(0))
        return out

    def series(self, x0, sigma, sheared, n):
        """Taylor coefficients (in t = x - x0, n + 1 terms) of c and f."""
        n0, n1, d0, d1 = self.lin(x0)
        _, _, i0, phi, k = self.consts()
        r = -d1 / d0
        e = [1 / d0]
        for _ in range(n):
            e.append(e[-1] * r)
        q = [n0 * e[0]] + [n0 * e[j] + n1 * e[j - 1] for j in range(1, n + 1)]
        c = [k * sigma * qj for qj in q]
        if not sheared:
            return c, [mpf(0)] * (n + 1)
        if self.kind == "gravity":
            big_p = mpf(self.inputs["p"]) + phi * x0
            u = phi / big_p
            w = [big_p * mp.sqrt(big_p) / mpf(self.inputs["s"])]
            a = mpf(3) / 2
            for j in range(1, n + 1):
                w.append(w[-1] * (a - j + 1) / j * u)
        else:
            p = mpf(self.inputs["p"])
            w = [p * mp.sqrt(p) / (phi * x0)]
            for j in range(1, n + 1):
                w.append(-w[-1] / x0)
        f = mul(mul(q, q), w)
        return c, [k * i0 * fj for fj in f]

    def lam(self, lo, hi, sigma):
        """int_lo^hi dx/xi (at low precision): the e-folds of the homogeneous solutions."""
        with mp.workdps(20):
            k = self.consts()[4]
            return float(mp.quad(lambda x: mp.sqrt(max(k * sigma * self.q(x), mpf(0))), [lo, hi]))

    def xi_min(self):
        x = mpf(0) if self.kind == "gravity" else self.end()
        return 1 / mp.sqrt(self.c(x, 1))


def mul(a, b):
    n = len(a)
    return [mp.fsum(a[j] * b[k - j] for j in range(k + 1)) for k in range(n)]


# ---------------------------------------------------------------------------------------
# Quantities, evaluated on either route's solution (methods g, dg, vel, brackets).
# ---------------------------------------------------------------------------------------
class Solution:
    def finish(self):
        """breaks (ascending), seg[k] = int over [breaks[k], breaks[k+1]] of mu g."""
        self.tail = [mpf(0)] * (len(self.seg) + 1)
        for k in range(len(self.seg) - 1, -1, -1):
            self.tail[k] = self.tail[k + 1] + self.seg[k]

    def where(self, x):
        k = bisect_right(self.breaks, x) - 1
        return min(max(k, 0), len(self.seg) - 1)

    def vel(self, x):  # int_x^end mu g
        k = self.where(x)
        return self.partial(k, x) + self.tail[k + 1]

    def root_vel(self, target):
        """x with vel(x) = target (vel decreases): bracket by breaks, then safeguarded Newton."""
        k = max(j for j in range(len(self.seg)) if self.tail[j] >= target)
        lo, hi = self.breaks[k], self.breaks[k + 1]
        x = (lo + hi) / 2
        for _ in range(200):
            fx = self.partial(k, x) + self.tail[k + 1] - target
            if fx == 0:
                return x
            if fx > 0:
                lo = x
            else:
                hi = x
            step = fx / (self.flow.mu(x) * self.g(x))
            nx = x + step
            if not (lo <= nx <= hi):
                nx = (lo + hi) / 2
            if abs(nx - x) <= abs(x) * mpf(10) ** (-mp.dps + 3):
                return nx
            x = nx
        raise RuntimeError("layer-width root did not converge")


def quantities(flow, sol, specs):
    out = []
    for q, arg in specs:
        if q == "ngf-gravity-velocity-drop" or q == "ngf-chute-plug-velocity":
            out.append(sol.vel(mpf(0)))
        elif q == "ngf-gravity-velocity":
            out.append(sol.vel(mpf(arg)))
        elif q == "ngf-gravity-creep-length":
            zeta = flow.yield_point() + mpf(arg)
            g, dg, mu = sol.g(zeta), sol.dg(zeta), flow.mu(zeta)
            out.append(-mu * g / (flow.dmu(zeta) * g + mu * dg))
        elif q == "ngf-chute-velocity":
            out.append(sol.vel(mpf(arg)) / sol.vel(mpf(0)))
        elif q == "ngf-chute-layer-width":
            out.append(flow.end() - sol.root_vel(mpf("0.99") * sol.vel(mpf(0))))
        elif q == "decay":  # ln g(z_y)/g(zeta), for the notes
            y = flow.yield_point()
            out.append(mp.log(sol.g(y) / sol.g(y + mpf(arg))))
        else:
            raise ValueError(q)
    return out


# ---------------------------------------------------------------------------------------
# Route 1: multidomain Chebyshev collocation.
# ---------------------------------------------------------------------------------------
_CHEB = {}


def cheb(n):
    key = (n, mp.prec)
    if key not in _CHEB:
        t = [mp.cos(mp.pi * j / n) for j in range(n + 1)]
        w = [(2 if j in (0, n) else 1) * (-1) ** j for j in range(n + 1)]
        d = [[mpf(0)] * (n + 1) for _ in range(n + 1)]
        for i in range(n + 1):
            for j in range(n + 1):
                if i != j:
                    # t_i - t_j without cancellation
                    diff = -2 * mp.sin(mp.pi * (i + j) / (2 * n)) * mp.sin(mp.pi * (i - j) / (2 * n))
                    d[i][j] = mpf(w[i]) / w[j] / diff
            d[i][i] = -mp.fsum(d[i][j] for j in range(n + 1) if j != i)
        d2 = [[mp.fsum(d[i][k] * d[k][j] for k in range(n + 1)) for j in range(n + 1)] for i in range(n + 1)]
        cos_tab = [mp.cos(mp.pi * m / n) for m in range(2 * n)]
        _CHEB[key] = (t, d, d2, cos_tab)
    return _CHEB[key]


def lu_factor(a):
    """In-place LU with partial pivoting of a list-of-lists matrix."""
    n = len(a)
    piv = list(range(n))
    for k in range(n):
        m = max(range(k, n), key=lambda i: abs(a[i][k]))
        if m != k:
            a[k], a[m] = a[m], a[k]
            piv[k], piv[m] = piv[m], piv[k]
        pk = a[k][k]
        rowk = a[k]
        for i in range(k + 1, n):
            l = a[i][k] / pk
            a[i][k] = l
            if l:
                rowi = a[i]
                for j in range(k + 1, n):
                    rowi[j] -= l * rowk[j]
    return a, piv


def lu_apply(lu, piv, b):
    a = lu
    n = len(a)
    y = [b[piv[i]] for i in range(n)]
    for i in range(n):
        row = a[i]
        y[i] -= mp.fsum(row[j] * y[j] for j in range(i))
    for i in range(n - 1, -1, -1):
        row = a[i]
        y[i] = (y[i] - mp.fsum(row[j] * y[j] for j in range(i + 1, n))) / row[i]
    return y


def cheb_mesh(flow):
    ivs = []
    for lo, hi, sigma, sheared in flow.pieces():
        sing = flow.singularities(sheared)
        todo = [(lo, hi)]
        while todo:
            a, b = todo.pop()
            length = b - a
            dist = min(min(abs(s - a), abs(s - b)) for s in sing)
            cmax = max(flow.c(a, sigma), flow.c(b, sigma))
            too_long = length > dist / 2 or length > 16 or (cmax > 0 and length * mp.sqrt(cmax) > 4)
            if too_long:
                m = (a + b) / 2
                todo += [(m, b), (a, m)]
            else:
                ivs.append((a, b, sigma, sheared))
    ivs.sort(key=lambda iv: iv[0])
    return ivs


class ChebSolution(Solution):
    def __init__(self, flow, n):
        self.flow = flow
        t, d, d2, cos_tab = cheb(n)
        ivs = cheb_mesh(flow)
        loc = []
        for a, b, sigma, sheared in ivs:
            mid, r = (a + b) / 2, (b - a) / 2
            xs = [mid + r * tj for tj in t]
            cs = [flow.c(x, sigma) for x in xs]
            fs = [flow.f(x, sheared) for x in xs]
            mat = [[d2[i][j] - (r * r * cs[i] if i == j else 0) for j in range(1, n)] for i in range(1, n)]
            lu, piv = lu_factor(mat)
            sols = []
            for rhs in ([-r * r * fs[i] for i in range(1, n)], [-d2[i][n] for i in range(1, n)],
                        [-d2[i][0] for i in range(1, n)]):
                sols.append(lu_apply(lu, piv, rhs))
            vp = [mpf(0)] + sols[0] + [mpf(0)]
            va = [mpf(0)] + sols[1] + [mpf(1)]  # unit value at x = a (j = n)
            vb = [mpf(1)] + sols[2] + [mpf(0)]  # unit value at x = b (j = 0)

            def ends(v):  # (g'(a), g'(b))
                return (mp.fsum(d[n][j] * v[j] for j in range(n + 1)) / r,
                        mp.fsum(d[0][j] * v[j] for j in range(n + 1)) / r)

            loc.append(dict(a=a, b=b, mid=mid, r=r, xs=xs, v=(vp, va, vb), dv=(ends(vp), ends(va), ends(vb))))
        nk = len(loc)
        left, right = flow.walls()
        m = mp.matrix(nk + 1, nk + 1)
        rhs = mp.matrix(nk + 1, 1)
        (dpa, _), (daa, _), (dba, _) = loc[0]["dv"]
        if left == "neumann":
            m[0, 0], m[0, 1], rhs[0] = daa, dba, -dpa
        else:
            m[0, 0] = 1
        for k in range(1, nk):
            (_, dpb), (_, dab), (_, dbb) = loc[k - 1]["dv"]
            (dpa, _), (daa, _), (dba, _) = loc[k]["dv"]
            m[k, k - 1], m[k, k], m[k, k + 1], rhs[k] = dab, dbb - daa, -dba, dpa - dpb
        (_, dpb), (_, dab), (_, dbb) = loc[-1]["dv"]
        if right == "neumann":
            m[nk, nk - 1], m[nk, nk], rhs[nk] = dab, dbb, -dpb
        else:
            m[nk, nk] = 1
        big_g = mp.lu_solve(m, rhs)
        self.breaks = [iv["a"] for iv in loc] + [loc[-1]["b"]]
        self.segs, self.seg = [], []
        for k, iv in enumerate(loc):
            vp, va, vb = iv["v"]
            g = [vp[j] + big_g[k] * va[j] + big_g[k + 1] * vb[j] for j in range(n + 1)]
            mg = [flow.mu(x) * gj for x, gj in zip(iv["xs"], g)]
            bg, bm = coeffs(g, cos_tab), coeffs(mg, cos_tab)
            integ = integral_coeffs(bm)
            f1 = mp.fsum(integ)
            self.segs.append(dict(mid=iv["mid"], r=iv["r"], bg=bg, dg=deriv_coeffs(bg), integ=integ, f1=f1))
            self.seg.append(iv["r"] * (f1 - clenshaw(integ, mpf(-1))))
        self.finish()

    def _t(self, x):
        k = self.where(x)
        s = self.segs[k]
        return s, (x - s["mid"]) / s["r"]

    def g(self, x):
        s, t = self._t(x)
        return clenshaw(s["bg"], t)

    def dg(self, x):
        s, t = self._t(x)
        return clenshaw(s["dg"], t) / s["r"]

    def partial(self, k, x):
        s = self.segs[k]
        t = (x - s["mid"]) / s["r"]
        return s["r"] * (s["f1"] - clenshaw(s["integ"], t))


def coeffs(v, cos_tab):
    """b_k with p(t) = sum b_k T_k(t) interpolating v_j at t_j = cos(pi j/n)."""
    n = len(v) - 1
    out = []
    for k in range(n + 1):
        s = mp.fsum((v[j] / 2 if j in (0, n) else v[j]) * cos_tab[(k * j) % (2 * n)] for j in range(n + 1))
        a = 2 * s / n
        out.append(a / 2 if k in (0, n) else a)
    return out


def deriv_coeffs(b):
    n = len(b) - 1
    aa = [2 * b[0]] + b[1:] + [mpf(0), mpf(0)]
    da = [mpf(0)] * (n + 2)
    for k in range(n, 0, -1):
        da[k - 1] = da[k + 1] + 2 * k * aa[k]
    return [da[0] / 2] + da[1:n]


def integral_coeffs(b):
    n = len(b) - 1
    aa = [2 * b[0]] + b[1:] + [mpf(0), mpf(0)]
    return [mpf(0)] + [(aa[k - 1] - aa[k + 1]) / (2 * k) for k in range(1, n + 2)]


def clenshaw(b, t):
    b1 = b2 = mpf(0)
    for k in range(len(b) - 1, 0, -1):
        b1, b2 = 2 * t * b1 - b2 + b[k], b1
    return t * b1 - b2 + b[0]


def route1(flow, specs, dps):
    with mp.workdps(dps):
        prev = None
        for n in range(40, 137, 16):
            vals = quantities(flow, ChebSolution(flow, n), specs)
            if prev is not None and all(abs(a - b) <= CONVERGED * abs(a) for a, b in zip(vals, prev)):
                return vals, n
            prev = vals
    raise RuntimeError("route 1 did not converge")


# ---------------------------------------------------------------------------------------
# Route 2: Taylor-series shooting, matched at the yield point.
# ---------------------------------------------------------------------------------------
def horner(a, t):
    s = mpf(0)
    for x in reversed(a):
        s = s * t + x
    return s


def taylor_run(flow, piece, x_start, x_end, starts):
    """starts: [(g, g', forced)]. Returns steps [(x0, x1, [coefficients per solution])]."""
    _, _, sigma, sheared = piece
    sing = flow.singularities(sheared)
    eps_digits = mp.dps + 10
    x0, state, steps = x_start, [(mpf(a), mpf(b)) for a, b, _ in starts], []
    while x0 != x_end:
        rad = min(abs(x0 - s) for s in sing)
        cval = flow.c(x0, sigma)
        h = rad / 6
        if cval > 0:
            h = min(h, 3 / mp.sqrt(cval))
        rem = abs(x_end - x0)
        last = rem <= 1.2 * h
        if last:
            h = rem
        ratio = float(h) * float(mp.sqrt(cval)) if cval > 0 else 0.0
        n = int(math.ceil(eps_digits * math.log(10) / math.log(float(rad / h)))) + 4
        k = 1
        while ratio > 0 and k * math.log(ratio) - math.lgamma(k + 1) > -eps_digits * math.log(10):
            k += 1
        n = max(n, k + 4, 12)
        sgn = 1 if x_end > x0 else -1
        t1 = sgn * h
        while True:
            c, f = flow.series(x0, sigma, sheared, n)
            coef = []
            ok = True
            for (g0, g1), (_, _, forced) in zip(state, starts):
                a = [g0, g1]
                for j in range(n - 1):
                    acc = mp.fsum(c[i] * a[j - i] for i in range(j + 1))
                    if forced:
                        acc -= f[j]
                    a.append(acc / ((j + 1) * (j + 2)))
                terms = [abs(aj) * h ** j for j, aj in enumerate(a)]
                total = mp.fsum(terms)
                if total > 0 and max(terms[-4:]) > total * mpf(10) ** (-mp.dps - 3):
                    ok = False
                coef.append(a)
            if ok:
                break
            n = int(n * 1.5)
            if n > 1500:
                raise RuntimeError("Taylor order too high")
        x1 = x_end if last else x0 + t1
        t = x1 - x0
        state = [(horner(a, t), horner([j * a[j] for j in range(1, len(a))], t)) for a in coef]
        steps.append((x0, x1, coef))
        x0 = x1
    return steps, state


class TaylorSolution(Solution):
    def __init__(self, flow):
        self.flow = flow
        pieces = flow.pieces()
        left, right = flow.walls()
        hom = {"neumann": (1, 0), "dirichlet": (0, 1)}
        if len(pieces) == 2:
            pl, pr = pieces
            m = pl[1]
        else:
            pl = pr = pieces[0]
            m = (pl[0] + pl[1]) / 2
        starts_l = [hom[left] + (False,)] + ([(0, 0, True)] if pl[3] else [])
        starts_r = [hom[right] + (False,)] + ([(0, 0, True)] if pr[3] else [])
        steps_l, end_l = taylor_run(flow, pl, pl[0], m, starts_l)
        steps_r, end_r = taylor_run(flow, pr, pr[1], m, starts_r)
        (ul, dul), (ur, dur) = end_l[0], end_r[0]
        pl_, dpl = end_l[1] if len(end_l) > 1 else (0, 0)
        pr_, dpr = end_r[1] if len(end_r) > 1 else (0, 0)
        # alpha ul - beta ur = pr - pl ;  alpha dul - beta dur = dpr - dpl
        det = -ul * dur + ur * dul
        alpha = (-(pr_ - pl_) * dur + ur * (dpr - dpl)) / det
        beta = (ul * (dpr - dpl) - dul * (pr_ - pl_)) / det
        self.steps = []
        for steps, amp in ((steps_l, alpha), (steps_r, beta)):
            for x0, x1, coef in steps:
                a = [amp * u for u in coef[0]]
                if len(coef) > 1:
                    a = [u + v for u, v in zip(a, coef[1])]
                self.steps.append((min(x0, x1), max(x0, x1), x0, a))
        self.steps.sort(key=lambda s: s[0])
        self.breaks = [s[0] for s in self.steps] + [self.steps[-1][1]]
        self.seg = [self._quad(k, s[0]) for k, s in enumerate(self.steps)]
        self.finish()

    def _quad(self, k, x):
        _, xb, x0, a = self.steps[k]
        if x >= xb:
            return mpf(0)
        return mp.quad(lambda y: self.flow.mu(y) * horner(a, y - x0), [x, xb], method="gauss-legendre")

    def partial(self, k, x):
        return self._quad(k, x)

    def g(self, x):
        _, _, x0, a = self.steps[self.where(x)]
        return horner(a, x - x0)

    def dg(self, x):
        _, _, x0, a = self.steps[self.where(x)]
        return horner([j * a[j] for j in range(1, len(a))], x - x0)


def route2(flow, specs, dps):
    with mp.workdps(dps):
        return quantities(flow, TaylorSolution(flow), specs)


# ---------------------------------------------------------------------------------------
# Cases.
# ---------------------------------------------------------------------------------------
# Gravity: (h, s, p, note, {wall: (creep-length z below z_y, velocity depths z)})
N, D = "neumann", "dirichlet"
GRAVITY = {
    "glass": [
        (20.0, 1.0, 2.0, "yield depth near the top", {N: ((2.0, 12.0), (0.5, 3.0)), D: ((), ())}),
        (100.0, 0.5, 1.0, "deep creep", {N: ((30.0, 60.0, 75.0), (10.0,)), D: ((), ())}),
        (10.0, 1.28, 2.0, "s/p just below mu_2", {N: ((1.0,), (0.05,))}),
        (10.0, 0.77, 2.0, "s/p just above mu_s, z_y small", {D: ((3.0,), ())}),
        (0.9, 0.6, 1.0, "sheared throughout, s/(p+phi h) just above mu_s", {N: ((), (0.45,))}),
        (1.0, 0.6, 1.0, "s/(p+phi h) just below mu_s, yield near the bottom", {N: ((), ())}),
        (0.25, 0.12, 0.2, "h < xi", {D: ((), (0.1,))}),
        (40.0, 6.0, 10.0, "thick sheared layer", {D: ((5.0,), ())}),
        (100.0, 63.0, 100.0, "sheared throughout, h >> xi", {N: ((), (50.0,)), D: ((), ())}),
    ],
    "wide": [
        (40.0, 1.0, 2.0, "yield depth near the top", {N: ((), ()), D: ((3.0, 25.0), (0.3, 5.0))}),
        (250.0, 0.5, 1.0, "deep creep", {N: ((), ()), D: ((60.0, 120.0, 170.0), (20.0,))}),
        (20.0, 1.27, 2.0, "s/p just below mu_2", {D: ((2.0,), (0.02,))}),
        (40.0, 0.765, 2.0, "s/p just above mu_s, z_y small", {N: ((10.0,), ())}),
        (0.55, 0.6, 1.0, "sheared throughout, s/(p+phi h) just above mu_s", {D: ((), (0.2,))}),
        (0.6, 0.6, 1.0, "s/(p+phi h) just below mu_s, yield near the bottom", {D: ((), ())}),
        (0.4, 0.3, 0.5, "h < xi", {N: ((), (0.2,))}),
        (60.0, 12.0, 20.0, "thick sheared layer", {N: ((5.0,), ())}),
        (60.0, 63.0, 100.0, "sheared throughout, h >> xi", {N: ((), ()), D: ((), (30.0,))}),
    ],
}
# Chute: (p, W, note, {wall: normalized-velocity positions x})
CHUTE = {
    "glass": [
        (10.0, 6.4, "W - x* << xi", {N: (), D: ()}),
        (10.0, 8.0, "W - x* ~ xi", {N: (3.0, 7.5), D: ()}),
        (100.0, 100.0, "W - x* >> xi", {N: (95.0,)}),
        (10.0, 10.7, "phi W/p near mu_2", {D: ()}),
    ],
    "wide": [
        (10.0, 3.85, "W - x* << xi", {D: ()}),
        (10.0, 5.5, "W - x* ~ xi", {N: (), D: (2.0, 5.0)}),
        (100.0, 60.0, "W - x* >> xi", {D: ()}),
        (10.0, 6.39, "phi W/p near mu_2", {N: (6.0,)}),
    ],
}


def configs():
    out = []
    for set_name in ("glass", "wide"):
        for h, s, p, note, walls in GRAVITY[set_name]:
            for wall, (creep, vel) in walls.items():
                specs = [("ngf-gravity-velocity-drop", None)]
                specs += [("ngf-gravity-creep-length", z) for z in creep]
                specs += [("ngf-gravity-velocity", z) for z in vel]
                specs += [("decay", z) for z in creep]
                out.append(dict(set=set_name, kind="gravity", wall=wall, inputs=dict(h=h, s=s, p=p), note=note,
                                specs=specs))
        for p, w, note, walls in CHUTE[set_name]:
            for wall, xs in walls.items():
                specs = [("ngf-chute-plug-velocity", None), ("ngf-chute-layer-width", None)]
                specs += [("ngf-chute-velocity", x) for x in xs]
                out.append(dict(set=set_name, kind="chute", wall=wall, inputs=dict(p=p, half_width=w), note=note,
                                specs=specs))
    # longest first, so that the two workers finish together
    out.sort(key=lambda c: -c["inputs"].get("h", c["inputs"].get("half_width")))
    return out


def run_config(cfg):
    t0 = time.time()
    par = SETS[cfg["set"]]
    flow = Flow(cfg["kind"], par, cfg["wall"], cfg["inputs"])
    with mp.workdps(30):
        pieces = flow.pieces()
        forced = sum(flow.lam(lo, hi, sg) for lo, hi, sg, sh in pieces if sh)
        creep = sum(flow.lam(lo, hi, sg) for lo, hi, sg, sh in pieces if not sh)
        xi_min = float(flow.xi_min())
        ratio = float(flow.end()) / xi_min
        layer = float(flow.end() - flow.yield_point()) / xi_min
    dps1 = BASE_DPS + int(math.ceil(creep / math.log(10)))
    dps2 = BASE_DPS + int(math.ceil(forced / math.log(10)))
    r1, n1 = route1(flow, cfg["specs"], dps1)
    r2 = route2(flow, cfg["specs"], dps2)
    params = dict(par, ngf_form="steady", ngf_wall=cfg["wall"])
    if cfg["kind"] == "gravity":
        base_note = f"{cfg['note']}, h/xi_min = {ratio:.3g}"
    else:
        base_note = f"{cfg['note']}, W/xi_min = {ratio:.3g}, (W - x*)/xi_min = {layer:.3g}"
    decays = {arg: v for (q, arg), v in zip(cfg["specs"], r1) if q == "decay"}
    cases, log, worst = [], [], mpf(0)
    for (q, arg), a, b in zip(cfg["specs"], r1, r2):
        if q == "decay":
            continue
        inputs = dict(cfg["inputs"])
        note = base_note
        if q == "ngf-gravity-creep-length":
            inputs["z"] = arg
            note += f", zeta - z_y = {arg:g}, ln g(z_y)/g(zeta) = {float(decays[arg]):.1f}"
        elif q == "ngf-gravity-velocity":
            inputs["z"] = arg
            note += f", z = {arg:g}"
        elif q == "ngf-chute-velocity":
            inputs["x"] = arg
            note += f", x = {arg:g}"
        rel = abs(a - b) / abs(a)
        worst = max(worst, rel)
        if rel > AGREE:
            log.append(f"DROPPED {q} {cfg['set']} {cfg['wall']} {inputs}: routes differ by {float(rel):.2e}"
                       f" ({mp.nstr(a, 30)} vs {mp.nstr(b, 30)})")
            continue
        cases.append(dict(set=cfg["set"], params=params, note=note, quantity=q, inputs=inputs, value=float(a),
                          xi_min=xi_min))
    log.append(f"{cfg['set']:5s} {cfg['kind']:7s} {cfg['wall']:9s} {cfg['inputs']}: N = {n1}, dps {dps1}/{dps2}, "
               f"max rel diff {float(worst):.1e}, {time.time() - t0:.1f} s")
    return cases, log, float(worst)


def main():
    jobs = 1 if "-j1" in sys.argv else 2
    t0 = time.time()
    cfgs = configs()
    if jobs == 1:
        results = map(run_config, cfgs)
    else:
        results = Pool(jobs).imap(run_config, cfgs)
    cases, worst = [], 0.0
    for c, log, w in results:
        cases += c
        worst = max(worst, w)
        for line in log:
            print(line, flush=True)
    doc = {"generator": GENERATOR, "mp_dps": BASE_DPS, "cases": cases}
    path = os.path.join(OUT, "ngf_confined.json")
    with open(path, "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")
    counts = {}
    for c in cases:
        counts[c["quantity"]] = counts.get(c["quantity"], 0) + 1
    print(f"wrote {len(cases)} cases to tests/data/ngf_confined.json: {counts}")
    print(f"largest route-1/route-2 relative difference {worst:.2e}; {time.time() - t0:.0f} s")


if __name__ == "__main__":
    main()
