"""Agreement with `granshear eval --json`, bit for bit, on every quantity at the committed
mpmath reference cases of tests/data/, and closeness to the mpmath values themselves.

Python evaluates each file's cases in one broadcast call (inputs and parameters as
arrays), the CLI one process per case; both must give the same float64, the same error
estimate, the same method and the same warnings. Reference angles are radians; both are
given degrees (math.degrees), which each converts back with the same f64::to_radians.
"""

import json
import math

import numpy as np
import pytest

import granshear
from conftest import reference_files

FILES = reference_files()
PARAMS = ("phi_m", "phi_max", "f0", "mu_t0", "mu", "dilatancy")


# The μ(I), glass-bead and friction-law quantities have their mpmath references in
# tests/data/mu_i_*.json, checked by the Rust tests (tests/mu_i.rs), not in the
# one-file-per-quantity layout this module reads; the NGF quantities likewise in
# tests/data/ngf_incline.json (tests/ngf.rs).
REFERENCED_BY_MU_I = ("mui-", "data-", "plane-effective-", "plane-max-inertial-number", "ngf-")


def test_every_quantity_has_reference_cases():
    covered = {data["quantity"] for _, data in FILES}
    missing = [
        q["name"]
        for q in granshear.quantities()
        if q["name"] not in covered and not q["name"].startswith(REFERENCED_BY_MU_I)
    ]
    assert missing == []


def groups(data):
    """Cases of one file by closure (mu_loose is one scalar per call)."""
    by_closure = {}
    for case in data["cases"]:
        key = case.get("mu_loose") if case.get("closure") == "linear-friction" else None
        by_closure.setdefault(key, []).append(case)
    return by_closure.items()


def cli_args(quantity, case, mu_loose, method):
    args = ["eval", quantity, "--json", "--method", method]
    for name, value in case["params"].items():
        args += [f"--{name.replace('_', '-')}", repr(float(value))]
    for name, value in case["inputs"].items():
        value = math.degrees(value) if name == "theta" else value
        args += [f"--{name.replace('_', '-')}", repr(float(value))]
    if mu_loose is not None:
        args += ["--mu-loose", repr(float(mu_loose))]
    return args


def same(a, b):
    return (a is None and math.isnan(b)) or (a is not None and a == b)


@pytest.mark.parametrize("file_name, data", FILES, ids=[f for f, _ in FILES])
def test_python_equals_cli(cli, file_name, data):
    quantity = data["quantity"]
    if quantity not in {q["name"] for q in granshear.quantities()}:
        pytest.skip(f"{quantity} is a reference of a library function, not a CLI quantity")
    methods = ["analytic", "numeric"] if file_name.startswith("numeric-") else ["analytic"]
    for method in methods:
        for mu_loose, cases in groups(data):
            kwargs = {name: np.array([c["params"][name] for c in cases]) for name in PARAMS}
            for name in cases[0]["inputs"]:
                column = np.array([c["inputs"][name] for c in cases])
                kwargs[name] = np.degrees(column) if name == "theta" else column
            try:
                result = granshear.eval(quantity, method=method, mu_loose=mu_loose, full=True, **kwargs)
            except ValueError as error:
                assert "is not available" in str(error) and method == "numeric"
                continue
            for i, case in enumerate(cases):
                code, out, err = cli(*cli_args(quantity, case, mu_loose, method))
                assert code == 0, err
                expected = json.loads(out)
                where = f"{file_name} case {i} ({method})"
                assert same(expected["value"], result["value"][i]), where
                assert same(expected["error_estimate"], result["error_estimate"][i]), where
                assert expected["method"] == (
                    result["method"] if isinstance(result["method"], str) else result["method"][i]
                ), where
                warnings = [m for (index, m) in result["warnings"] if index == (i,)]
                assert expected["warnings"] == warnings, where


@pytest.mark.parametrize("file_name, data", FILES, ids=[f for f, _ in FILES])
def test_python_near_mpmath(file_name, data):
    quantity = data["quantity"]
    if quantity not in {q["name"] for q in granshear.quantities()}:
        pytest.skip(f"{quantity} is a reference of a library function, not a CLI quantity")
    angle = next(q for q in granshear.quantities() if q["name"] == quantity)["unit"] == "deg"
    method = "numeric" if file_name.startswith("numeric-") else "analytic"
    for mu_loose, cases in groups(data):
        kwargs = {name: np.array([c["params"][name] for c in cases]) for name in PARAMS}
        for name in cases[0]["inputs"]:
            column = np.array([c["inputs"][name] for c in cases])
            kwargs[name] = np.degrees(column) if name == "theta" else column
        values = granshear.eval(quantity, method=method, mu_loose=mu_loose, **kwargs)
        for i, case in enumerate(cases):
            reference = case["value"]
            if reference is None:
                assert math.isnan(values[i]), f"{file_name} case {i}: exists, reference says none"
                continue
            if "either branch" in case.get("note", ""):
                continue  # S = μP0 to the last bit: a double evaluation may take either branch
            reference = math.degrees(reference) if angle else reference
            # A loose bound: the Rust tests hold each file to its own tolerance; this one
            # checks that the bindings pass the right inputs and parameters through.
            cond = case.get("cond") or 1.0
            tolerance = 1e-9 * max(1.0, cond) * max(abs(reference), 1e-300) + 1e-13
            assert abs(values[i] - reference) <= tolerance, f"{file_name} case {i}: {values[i]} vs {reference}"


@pytest.mark.parametrize("quantity", ["heap-flux", "heap-thickness", "heap-surface-velocity"])
def test_heap_batch_kernel_near_mpmath(quantity):
    # The batch kernel (full=False, one parameter set) at every reference angle, edges to
    # 1e-9 rad included. The reference θ (radians) reaches the kernel through degrees, which
    # may move it by an ulp (2.2e-16 relative): that, times the condition number, plus a few
    # ulps of the kernel's own.
    data = next(d for name, d in FILES if name == f"{quantity}.json")
    for (set_name, mu_loose), cases in _by_set(data).items():
        thetas = np.degrees([c["inputs"]["theta"] for c in cases])
        values = granshear.eval(quantity, theta=thetas, **cases[0]["params"])
        for value, case in zip(values, cases):
            tolerance = 4e-15 + 2.3e-16 * (case.get("cond") or 1.0)
            assert abs(value / case["value"] - 1) <= tolerance, (set_name, case["inputs"], value, case["value"])


def _by_set(data):
    out = {}
    for case in data["cases"]:
        out.setdefault((case["set"], None), []).append(case)
    return out
