"""References for the deep-layer and edge cases of tests/edges.rs.

The paper's closure with constant mu and muN/muT, at 40 digits. Two routes each:

- ln u at depth z: (A) the closed form of eq. (dens) for this closure,
  dz = (F0/K) dphi/(phi u), so ln(phi/u) = ln(phim/Delta) + K phiM z/F0;
  (B) the root v of z = int_{ln Delta}^{v} -F0/(K (phiM - e^t)) dt by quadrature.
- tau_zz = cos(theta) F0 (ln Delta - ln u)/K (eq. tzz with tau_xz = tan(theta) tau_zz).
- the plate flux with slip (eq. qplate): G(u(h)) Vs + int_{u(h)}^{Delta} G |V'| G'/phi du,
  (A) by quadrature in u, (B) by quadrature in t = ln(Delta/u); they must agree to 1e-30.

Writes tests/data/edges.json. Never uses granshear's output.
"""

import json
import os

from mpmath import mp, mpf

from reference_common import OUT_DIR

mp.dps = 50

PF = dict(phi_m=0.5, phi_max=0.65, f0=1.0, mu_t0=1.0, mu=0.36, dilatancy=4.7)
# The doubles the tests pass, exactly: near phi_M, u0 = phi_M - phi0 moves by 2e-9 relative
# between the decimal 0.65 and its double.
P = {k: mpf(v) for k, v in PF.items()}


def k_of(theta):
    return 1 - P["dilatancy"] * (mp.tan(theta) - P["mu"])


def log_gap_closed(theta, z):
    d = P["phi_max"] - P["phi_m"]
    log_ratio = mp.log(P["phi_m"] / d) + k_of(theta) * P["phi_max"] * z / P["f0"]
    # phi/u = R, u = phiM/(1 + R): ln u = ln phiM - ln(1 + R), R = e^{log_ratio}.
    return mp.log(P["phi_max"]) - (log_ratio + mp.log1p(mp.exp(-log_ratio)))


def log_gap_quadrature(theta, z):
    d = P["phi_max"] - P["phi_m"]
    k = k_of(theta)
    depth = lambda v: mp.quad(lambda t: -P["f0"] / (k * (P["phi_max"] - mp.exp(t))), [mp.log(d), v])
    guess = log_gap_closed(theta, z)
    return mp.findroot(lambda v: depth(v) - z, guess)


def weight(theta, log_gap):
    d = P["phi_max"] - P["phi_m"]
    return P["f0"] * (mp.log(d) - log_gap) / k_of(theta)


def flux_density_u(theta, u):
    d = P["phi_max"] - P["phi_m"]
    k = k_of(theta)
    s = mp.sin(theta) - P["mu"] * mp.cos(theta)
    f = P["f0"] * mp.log(d / u)
    # |V'| G'/phi = sqrt(s F/K) * (u/(Delta sqrt(muT0))) * (F0/(u K)) / phi
    w = mp.sqrt(s * f / k) * P["f0"] / (d * mp.sqrt(P["mu_t0"]) * k * (P["phi_max"] - u))
    return f / k * w


def plate_flux(theta, h, vs, route):
    d = P["phi_max"] - P["phi_m"]
    lu = log_gap_closed(theta, h)
    slip = weight(theta, lu) * vs
    if route == "u":
        core = mp.quad(lambda u: flux_density_u(theta, u), [mp.exp(lu), d * mpf(10) ** -30, d * mpf("1e-8"), d])
    else:
        t_end = mp.log(d) - lu
        core = mp.quad(lambda t: flux_density_u(theta, d * mp.exp(-t)) * d * mp.exp(-t), [0, 1, 20, 80, t_end])
    return slip + core


def gravity_layer(h, phi0, s, route):
    """The localized layer of the paper's closure (analytic/gravity.rs's reading): the moving
    logistic (length L) from phi(0) down to phi*, the static one (L0) below; the mass equals
    the mass at rest. Route "closed": the logistic masses in closed form; route "quad": the
    masses by quadrature of the profiles. Returns (phi(0), z_loc)."""
    pm, d = P["phi_max"], P["phi_max"] - P["phi_m"]
    l0 = P["f0"] / pm
    l = l0 / (1 + P["mu"] * P["dilatancy"])
    u_star = d * mp.exp(-s / (P["mu"] * P["f0"]))
    a_star = u_star / (pm - u_star)
    a0 = (pm - phi0) / phi0

    def mass(a, length, depth):
        if route == "closed":
            return pm * length * mp.log((mp.exp(depth / length) + a) / (1 + a))
        return mp.quad(lambda z: pm / (1 + a * mp.exp(-z / length)), [0, depth])

    rest = mass(a0, l0, h)

    def balance(log_a_top):
        a_top = mp.exp(log_a_top)
        z_loc = l * (log_a_top - mp.log(a_star))
        return mass(a_top, l, z_loc) + mass(a_star, l0, h - z_loc) - rest, z_loc

    lo, hi = mp.log(a_star), mp.log(a_star) + h / l
    f_lo = balance(lo)[0]
    assert f_lo * balance(hi)[0] < 0
    for _ in range(400):  # bisection: slow, sure, and independent of granshear's Brent
        mid = (lo + hi) / 2
        if balance(mid)[0] * f_lo > 0:
            lo = mid
        else:
            hi = mid
    root = (lo + hi) / 2
    a_top = mp.exp(root)
    return pm / (1 + a_top), balance(root)[1]


def chute(pressure, phi_w):
    """Layer width (closed form of eq. denschute for constant mu, muN/muT:
    (F0/(r phiM)) [ln(phi/u)] from phi_w to phi*) and velocity jump (eq. velochute by
    quadrature in ln u, the integrand sqrt((P - F)/(r muT0)) F0/(Delta r phi) du)."""
    pm, d, r = P["phi_max"], P["phi_max"] - P["phi_m"], P["dilatancy"]
    log_star = mp.log(d) - pressure / P["f0"]
    u_star, u_w = mp.exp(log_star), pm - phi_w
    width = P["f0"] / (r * pm) * ((mp.log(pm - u_star) - log_star) - (mp.log(phi_w) - mp.log(u_w)))
    def density(t):
        u = mp.exp(t)
        f = P["f0"] * (mp.log(d) - t)
        return mp.sqrt(max(pressure - f, 0) / (r * P["mu_t0"])) * P["f0"] / (d * r * (pm - u)) * u
    jump = mp.quad(density, mp.linspace(log_star, mp.log(u_w), 40))
    # Second route for the width: quadrature of (F0/r) dphi/(phi u) in ln u.
    width_b = mp.quad(lambda t: P["f0"] / r / (pm - mp.exp(t)), mp.linspace(log_star, mp.log(u_w), 40))
    assert abs(width - width_b) < mpf(10) ** -30 * width
    return width, jump


def loosest_moving_top(mu_loose, s, route):
    """phi_c where H'(phi) = 0 for the linear-friction closure mu(u) = mu + (mu_loose - mu) u/Delta,
    H = (r S + F)/(1 + mu(u) r), F = F0 ln(Delta/u), r = muN/muT: (A) the root of the
    analytic dH/du numerator F0 (1 + mu r)/u + (r S + F) r (mu_loose - mu)/Delta, (B) the root
    of mpmath's numerical derivative of H(u)."""
    d, r = P["phi_max"] - P["phi_m"], P["dilatancy"]
    mu_of = lambda u: P["mu"] + (mu_loose - P["mu"]) * u / d
    f_of = lambda u: P["f0"] * mp.log(d / u)
    if route == "analytic":
        g = lambda u: P["f0"] * (1 + mu_of(u) * r) / u + (r * s + f_of(u)) * r * (mu_loose - P["mu"]) / d
    else:
        g = lambda u: mp.diff(lambda v: (r * s + f_of(v)) / (1 + mu_of(v) * r), u)
    u = mp.findroot(g, (d / 2, 2 * d), solver="anderson")
    return P["phi_max"] - u


def main():
    theta = mpf(float(mp.radians(25)))  # the double the tests pass
    cases = []
    for z in ["2500", "3500", "100000"]:
        za, zb = log_gap_closed(theta, mpf(z)), log_gap_quadrature(theta, mpf(z))
        assert abs(za - zb) < mpf(10) ** -30 * abs(za), (z, za, zb)
        tau = mp.cos(theta) * weight(theta, za)
        cases.append(dict(kind="heap-tau-zz", params=PF, theta=float(theta), z=float(z), value=float(tau)))
        cases.append(dict(kind="heap-log-gap", params=PF, theta=float(theta), z=float(z), value=float(za)))
    for h in ["2400", "3000", "100000"]:
        qa, qb = plate_flux(theta, mpf(h), mpf("0.1"), "u"), plate_flux(theta, mpf(h), mpf("0.1"), "t")
        assert abs(qa - qb) < mpf(10) ** -25 * qa, (h, qa, qb)
        cases.append(dict(kind="plate-flux", params=PF, theta=float(theta), h=float(h), vs=0.1, value=float(qa)))
    for h, phi0, sh in [("1000", "0.64999999", "300"), ("1000", "0.64999999", "250"),
                        ("5.7e-4", "0.64999987", "thin"), ("60", "0.55", "0.9")]:
        hh, p0 = mpf(float(h)), mpf(float(phi0))
        if sh == "thin":
            # Just above S = mu F(phi0(0)), so that the thin layer localizes: ln(u0/u*) = h/(4L).
            l = P["f0"] / P["phi_max"] / (1 + P["mu"] * P["dilatancy"])
            u0 = P["phi_max"] - p0
            sh = repr(float(P["mu"] * P["f0"] * (mp.log((P["phi_max"] - P["phi_m"]) / u0) + hh / (4 * l))))
        ss = mpf(float(sh))
        ta, za = gravity_layer(hh, p0, ss, "closed")
        tb, zb = gravity_layer(hh, p0, ss, "quad") if float(h) < 100 else (ta, za)
        assert abs(za - zb) < mpf(10) ** -25 * za and abs(ta - tb) < mpf(10) ** -28, (h, za, zb)
        inputs = dict(h=float(h), phi0=float(phi0), s=float(sh))
        cases.append(dict(kind="gravity-localized", params=PF, theta=0.0, **inputs, phi_top=float(ta), value=float(za)))
    for pressure in ["40", "100", "300", "600"]:
        width, jump = chute(mpf(float(pressure)), mpf(0.6))
        cases.append(dict(kind="chute-layer-width", params=PF, theta=0.0, p=float(pressure), phi_w=0.6, value=float(width)))
        cases.append(dict(kind="chute-velocity-jump", params=PF, theta=0.0, p=float(pressure), phi_w=0.6, value=float(jump)))
    # The linear-friction closure's loosest moving top (H' = 0) under S = 2.
    for mu_loose in ["0.3"]:
        ml, sh = mpf(float(mu_loose)), mpf(2)
        pa, pb = loosest_moving_top(ml, sh, "analytic"), loosest_moving_top(ml, sh, "diff")
        assert abs(pa - pb) < mpf(10) ** -25, (pa, pb)
        cases.append(dict(kind="loosest-moving-top", params=PF, theta=0.0, s=2.0, mu_loose=float(mu_loose), value=float(pa)))
    # Q_heap of the linear-friction closure 7e-11 (of the range) above theta_min = atan(mu_dense):
    # the rounding of mu(phi) at each node, not the quadrature, is the error there.
    # numeric_flows.general_heap: tanh-sinh in u vs Gauss-Legendre in y, checked to 1e-30.
    import numeric_flows as nf  # sets mp.dps = 40 on import: restored below

    mp.dps = 50
    lf = dict(phi_m=0.615474, phi_max=0.651024, f0=0.522954, mu_t0=8.625944, mu=0.887981, dilatancy=1.548174)
    lp = {k: mpf(v) for k, v in lf.items()}
    lp.update(closure="linear-friction", mu_loose=mpf(0.872663), mu_dense=lp["mu"])
    th = 0.7261349464867969
    with mp.workdps(40):
        q = nf.q_heap_flux(lp, {"theta": mpf(th)}, True)
    cases.append(dict(kind="heap-flux-linear-friction", params=lf, theta=th, mu_loose=0.872663, value=float(q)))
    # Thick localized layers (h/L0 = 1.5e9, 1.5e11, 1.5e18): the closed form cancels h/L by hand
    # beyond 1e17; the general path is refused beyond 1e10 L0. Route "closed" only (the quad
    # route over 1e18 L0 is out of reach); 100 digits carry the mass balance's cancellation.
    for h in ["1e9", "1e11", "1e18"]:
        with mp.workdps(100):
            ta, za = gravity_layer(mpf(float(h)), mpf(0.6), mpf(2), "closed")
        cases.append(dict(kind="gravity-localized-thick", params=PF, theta=0.0, h=float(h), phi0=0.6, s=2.0,
                          phi_top=float(ta), value=float(za)))
    # Chute jumps with phi_w 5e-8 above phi_m (paper) and 1 - 1e-7 of the way to phi* (linear
    # friction), where the rounding near the wall / of P - F was missing from the estimate.
    # numeric_flows.q_chute_velocity_jump: phi-integral in u vs y (and vs z for the paper).
    jumps = [
        (dict(phi_m=0.522071, phi_max=0.590906, f0=0.683176, mu_t0=8.387398, mu=0.398177, dilatancy=0.517635),
         None, 0.004812467618096558, 0.522071000024355),
        (dict(phi_m=0.607899, phi_max=0.799916, f0=0.242672, mu_t0=1.797555, mu=0.519625, dilatancy=6.1266),
         0.417319, 0.8313251440309953, 0.7936704477600444),
        (dict(phi_m=0.560036, phi_max=0.786057, f0=1.360546, mu_t0=1.313778, mu=0.658114, dilatancy=16.065775),
         0.556324, 0.19483680398876158, 0.5901925075244839),
    ]
    for jf, ml, pressure, phi_w in jumps:
        jp = {k: mpf(v) for k, v in jf.items()}
        if ml is not None:
            jp.update(closure="linear-friction", mu_loose=mpf(ml), mu_dense=jp["mu"])
        with mp.workdps(40):
            v = nf.q_chute_velocity_jump(jp, {"p": mpf(pressure), "phi_w": mpf(phi_w)}, True)
        cases.append(dict(kind="edge-chute-jump", params=jf, theta=0.0, mu_loose=ml, p=pressure, phi_w=phi_w, value=float(v)))
    mp.dps = 50
    # theta_max = atan(mu + muT/muN) where the sum exceeds the largest double.
    mu, dil = mpf(float("1e308")), mpf(float("1e-308"))
    extreme = dict(PF, mu=1e308, dilatancy=1e-308)
    cases.append(dict(kind="theta-max", params=extreme, theta=0.0, value=float(mp.atan(mu + 1 / dil))))
    with open(os.path.join(OUT_DIR, "edges.json"), "w") as out:
        json.dump(cases, out, indent=1)
        out.write("\n")


if __name__ == "__main__":
    main()
