"""The Python peer: granshear's Python package against a hand-written NumPy
closed form and against the library itself, all timed in one run on one machine; accuracy
against mpmath on a subsample. Writes reports/python-peer.md.

1. Q_heap over 10⁶ angles from 20° to 29.8° (θmax = 29.80°): `granshear.eval("heap-flux",
   theta=...)` against NumPy's s^{1/2} K^{-5/2} c_Q (eq. qheap) with c_Q computed once
   (from mpmath, to its last digit, so that the NumPy form's error is its own).
2. The overhead of one scalar call: `granshear.eval("heap-flux", theta=25.0)` (and two
   lighter quantities) against the library's own time per call in-process (`granshear eval
   ... --repeat N`, which times the request layer's `PreparedEval::evaluate`), alternating.
3. A 10⁴-point heap profile: `granshear.profile("heap", ...)` against the same library call
   timed in Rust (`python/examples/profile_timing.rs`).

Not run by CI. Needs the package installed (`pip install ./python`), numpy, mpmath and
cargo. Run from the crate root:

    python3 benches/peers/python_peer.py
"""
import json
import math
import os
import statistics
import subprocess
import time
import timeit

import mpmath as mp
import numpy as np

import granshear

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
P = granshear.Params().to_dict()
N = 10**6
THETA_LOW, THETA_HIGH = 20.0, 29.8


def flux_coefficient_mpmath(p):
    """c_Q = Γ(5/2) Li_{5/2}(x)/Δ, x = Δ/φM (eq. qheap with F0 = μT0 = 1), at 40 digits."""
    mp.mp.dps = 40
    delta = mp.mpf(p["phi_max"]) - mp.mpf(p["phi_m"])
    x = delta / mp.mpf(p["phi_max"])
    return mp.gamma(mp.mpf(5) / 2) * mp.polylog(mp.mpf(5) / 2, x) / delta


def flux_mpmath(theta_rad, p, c_q):
    """Q_heap at the double θ (radians) taken as exact, 40 digits."""
    t = mp.mpf(theta_rad)
    mu, r = mp.mpf(p["mu"]), mp.mpf(p["dilatancy"])
    k = 1 - r * (mp.tan(t) - mu)
    s = mp.sin(t) - mu * mp.cos(t)
    f0, mut0 = mp.mpf(p["f0"]), mp.mpf(p["mu_t0"])
    return mp.sqrt(s) / k ** mp.mpf(2.5) * f0 ** mp.mpf(2.5) / mp.sqrt(mut0) * c_q


def flux_numpy(theta_deg, p, c_q):
    """The closed form a physicist writes: s^{1/2} K^{-5/2} F0^{5/2} μT0^{-1/2} c_Q."""
    t = np.radians(theta_deg)
    k = 1.0 - p["dilatancy"] * (np.tan(t) - p["mu"])
    s = np.sin(t) - p["mu"] * np.cos(t)
    return np.sqrt(s) * k**-2.5 * (p["f0"] ** 2.5 / math.sqrt(p["mu_t0"]) * c_q)


def best_and_median(f, repeat, number=1):
    times = [t / number for t in timeit.repeat(f, number=number, repeat=repeat)]
    return min(times), statistics.median(times)


def relative_errors(values, thetas_deg, c_q_mp):
    out = []
    for v, t in zip(values, thetas_deg):
        want = flux_mpmath(float(np.radians(t)), P, c_q_mp)
        out.append(float(abs((mp.mpf(float(v)) - want) / want)))
    return np.array(out)


def main():
    thetas = np.linspace(THETA_LOW, THETA_HIGH, N)
    c_q_mp = flux_coefficient_mpmath(P)
    c_q = float(c_q_mp)
    # Alternate the two so that both see the same machine load.
    ours_t, numpy_t = [], []
    for _ in range(5):
        start = time.perf_counter()
        ours = granshear.eval("heap-flux", theta=thetas)
        ours_t.append(time.perf_counter() - start)
        start = time.perf_counter()
        plain = flux_numpy(thetas, P, c_q)
        numpy_t.append(time.perf_counter() - start)
    ours_best, numpy_best = min(ours_t), min(numpy_t)

    # Accuracy on a subsample: 500 angles over the whole range and the last 500 grid
    # angles, within 0.005° of 29.8° (K ≈ 10⁻³ there; θmax − 29.8° ≈ 0.0026°).
    spread = np.linspace(0, N - 1, 500).astype(int)
    edge = np.arange(N - 500, N)
    err = {}
    for name, idx in (("whole range", spread), ("near θmax", edge)):
        err[name] = (
            relative_errors(ours[idx], thetas[idx], c_q_mp),
            relative_errors(plain[idx], thetas[idx], c_q_mp),
        )

    # One scalar call against the library's time per call, in-process, same run: rounds that
    # alternate the two so that both see the same load; the library's time is
    # `granshear eval … --repeat N` (the request layer's PreparedEval::evaluate, median
    # over batches), the binding's `timeit` of `granshear.eval` (best of each round's batches).
    cli = os.path.join(ROOT, "target", "release", "granshear")
    if not os.path.exists(cli):
        subprocess.run(["cargo", "build", "--release", "--quiet", "--bin", "granshear"], cwd=ROOT, check=True)

    def library_time(args):
        out = subprocess.run([cli, "eval", *args, "--json", "--repeat", "200000"], capture_output=True, text=True, check=True)
        return json.loads(out.stdout)["seconds_per_call"]

    scalar_rows = []
    for label, call, args in (
        ('eval("heap-flux", theta=25.0)', lambda: granshear.eval("heap-flux", theta=25.0), ["heap-flux", "--theta", "25"]),
        ('eval("heap-thickness", theta=25.0)', lambda: granshear.eval("heap-thickness", theta=25.0), ["heap-thickness", "--theta", "25"]),
        ('eval("theta-min")', lambda: granshear.eval("theta-min"), ["theta-min"]),
    ):
        ours_rounds, library_rounds = [], []
        for _ in range(5):
            ours_rounds.append(best_and_median(call, 5, 20000)[0])
            library_rounds.append(library_time(args))
        ours_s, library_s = min(ours_rounds), min(library_rounds)
        scalar_rows.append((label, ours_s, library_s, ours_s - library_s))

    # A 10⁴-point heap profile from Python against the same call timed in Rust.
    python_dir = os.path.join(ROOT, "python")
    subprocess.run(["cargo", "build", "--release", "--quiet", "--example", "profile_timing"], cwd=python_dir, check=True)
    example = os.path.join(python_dir, "target", "release", "examples", "profile_timing")
    profile_py, profile_rust = [], []
    for _ in range(3):
        profile_py.append(best_and_median(lambda: granshear.profile("heap", theta=25.0, points=10**4), 11, 5)[1])
        out = subprocess.run([example, "25", "10000", "5"], capture_output=True, text=True, check=True).stdout
        profile_rust.append(float(out.strip()))
    profile_py_t, profile_rust_t = min(profile_py), min(profile_rust)

    load = os.getloadavg()[0]
    ratio = ours_best / numpy_best
    lines = [
        "# Python package against NumPy and the library",
        "",
        "Written by `python3 benches/peers/python_peer.py`: every number of a row measured in the "
        f"same run on this machine (2 cores, shared; 1-minute load average {load:.2f} when it ended). "
        "Times are the best of several alternating runs; errors are relative, against mpmath at 40 digits "
        "with the double θ taken as exact.",
        "",
        "| what | granshear (Python) | baseline (same run) | ratio | target | met |",
        "|---|---|---|---|---|---|",
        f"| Q_heap, 10⁶ angles 20°–29.8° | {ours_best * 1e3:.1f} ms | NumPy closed form, c_Q once: {numpy_best * 1e3:.1f} ms "
        f"| {ratio:.2f}× | ≤ 1.5× NumPy | {'yes' if ratio <= 1.5 else 'no'} |",
    ]
    for label, ours_s, library_s, extra in scalar_rows:
        lines.append(
            f"| one scalar call `{label}` (best of 5 rounds) | {ours_s * 1e6:.2f} µs | the library in-process "
            f"(`--repeat`, best round): {library_s * 1e6:.2f} µs | overhead {extra * 1e6:.2f} µs "
            f"| overhead ≤ 1 µs | {'yes' if extra <= 1e-6 else 'no'} |"
        )
    lines += [
        f"| heap profile, 10⁴ points | {profile_py_t * 1e3:.2f} ms | the same `flow_profile` in Rust: "
        f"{profile_rust_t * 1e3:.2f} ms | {profile_py_t / profile_rust_t:.2f}× | ≤ 2× Rust "
        f"| {'yes' if profile_py_t <= 2 * profile_rust_t else 'no'} |",
        "",
        "| accuracy of Q_heap (500 angles each) | granshear: max / median | NumPy: max / median |",
        "|---|---|---|",
    ]
    for name, (ours_e, numpy_e) in err.items():
        lines.append(
            f"| {name} | {ours_e.max():.1e} / {np.median(ours_e):.1e} | {numpy_e.max():.1e} / {np.median(numpy_e):.1e} |"
        )
    lines += [
        "",
        "The NumPy form loses digits as θ → θmax because K = 1 − (μN/μT)(tanθ − μ) cancels "
        "(and s = sinθ − μ cosθ as θ → θmin). granshear's array path takes s = sin(θ − θmin)/cosθmin "
        "and K = (μN/μT) sin(θmax − θ)/(cosθ cosθmax) with θmin, θmax in double-double once per "
        "parameter set (`src/analytic/heap_batch.rs`): full relative precision up to the edges for "
        "three libm calls an angle. The scalar overhead is Python's keyword call (vectorcall, abi3 ≥ 3.10), "
        "matching the keywords against the last request's (a repeat reuses its checked `PreparedEval`, "
        "`python/src/last_request.rs`), the request layer's outcome and the float; the profile's is moving six 10⁴-arrays into NumPy (no copy) and the metadata dict.",
        "",
        "Under a heavy shared load single timings move by 2–3× between runs; each scalar row takes the best of five rounds on each side, alternated, and the `theta-min` row (the library's work there is one atan) measures the per-call overhead most directly.",
        "",
    ]
    text = "\n".join(lines)
    with open(os.path.join(ROOT, "reports", "python-peer.md"), "w") as fh:
        fh.write(text)
    print(text)


if __name__ == "__main__":
    main()
