"""The package against `granshear … --json` over the WHOLE quantity table and every
profile: the same values, units and meta by construction (both are clients of the
library's request layer, `granshear::api`), or the same error message.

Each quantity is evaluated at one shared set of valid inputs (those of the Rust suite's
`tests/common/mod.rs`, θ = 0.45 rad given in degrees); where these are not valid for a
quantity, the CLI's refusal and the package's ValueError must carry the same message.
"""

import json
import math
import warnings

import pytest

import granshear

THETA = math.degrees(0.45)
VALUES = {
    "theta": THETA,
    "z": 1.0,
    "h": 2.0,
    "vs": 0.1,
    "phi0": 0.55,
    "s": 0.9,
    "p": 3.0,
    "phi_w": 0.55,
    "q": 10.0,
    "phi_top": 0.52,
    "inertial_number": 0.1,
    "half_width": 2.5,
}


def inputs_for(row):
    values = dict(VALUES)
    if row["name"] in ("plane-pressure", "plane-shear-rate", "plane-friction"):
        values["s"] = 1.0
    if row["name"].startswith("ngf-gravity-"):
        values.update(h=20.0, s=1.0, p=2.0, z=3.0)  # a yield depth at 1.03, creep below
    if row["name"] == "data-flow-rule-velocity":
        values["h"] = 5.0  # above h_stop(0.45 rad) ≈ 2.7
    return {name: values[name] for name in row["inputs"]}


def flags(kwargs):
    out = []
    for name, value in kwargs.items():
        out += [f"--{name.replace('_', '-')}", value if isinstance(value, str) else repr(float(value))]
    return out


def python_and_cli(cli, quantity, kwargs):
    """(the package's full=True dict or its ValueError, its one warning's text or None,
    the CLI's exit code, stdout, stderr)."""
    code, out, err = cli("eval", quantity, "--json", *flags(kwargs))
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            got = granshear.eval(quantity, full=True, **kwargs)
        except ValueError as error:
            got = error
    ours = [w for w in caught if issubclass(w.category, granshear.GranshearWarning)]
    assert len(ours) <= 1, [str(w.message) for w in ours]
    return got, (str(ours[0].message) if ours else None), code, out, err


def assert_same(quantity, got, warned, code, out, err):
    if code != 0:
        assert code == 2 and isinstance(got, ValueError), (quantity, err, got)
        if str(got).startswith("unknown quantity"):
            # The CLI shortens this one message to the nearest names; both open alike.
            opening = f"unknown quantity `{quantity}`"
            assert str(got).startswith(opening) and err.startswith(f"granshear: {opening}")
            return
        assert err.strip() == f"granshear: {got}", quantity
        return
    assert not isinstance(got, ValueError), (quantity, got)
    expected = json.loads(out)
    value, estimate = expected.pop("value"), expected.pop("error_estimate")
    assert got.pop("exists") == (value is not None), quantity
    got_value, got_estimate = got.pop("value"), got.pop("error_estimate")
    assert (math.isnan(got_value) if value is None else got_value == value), (quantity, got_value, value)
    assert (math.isnan(got_estimate) if estimate is None else got_estimate == estimate), quantity
    assert got == expected, quantity  # quantity, unit, inputs, params, closure, method, warnings, schema
    cli_lines = [line[len("granshear: warning: "):] for line in err.strip().splitlines() if line]
    assert expected["warnings"] == got["warnings"]
    if len(expected["warnings"]) == 1:
        assert warned == expected["warnings"][0]
    elif expected["warnings"]:
        assert all(w in warned for w in expected["warnings"]), warned
    assert cli_lines == [] or cli_lines == expected["warnings"]


def test_the_quantity_table_is_the_clis(cli):
    code, out, _ = cli("quantities", "--json")
    assert code == 0
    table = json.loads(out)
    assert table["schema_version"] == granshear._granshear.SCHEMA_VERSION
    assert granshear.quantities() == table["quantities"]
    units = {row["unit"] for row in table["quantities"]}
    assert "dimensionless" not in units and {"D", "√(gD)", "deg"} <= units


def test_every_quantity_equals_the_cli(cli):
    rows = granshear.quantities()
    assert len(rows) > 40
    evaluated = 0
    for row in rows:
        got, warned, code, out, err = python_and_cli(cli, row["name"], inputs_for(row))
        assert_same(row["name"], got, warned, code, out, err)
        evaluated += code == 0
    assert evaluated >= len(rows) - 3  # nearly every quantity exists at the shared inputs


@pytest.mark.parametrize(
    "quantity, kwargs",
    [
        ("mui-plate-flux", {"theta": 25.0, "h": 10.0, "mu_s": 0.4}),
        ("mui-chute-plug-velocity", {"p": 4.0, "half_width": 3.0, "mu_2": 0.7, "i0": 0.3}),
        ("mui-chute-flux", {"p": 4.0}),  # unknown: the package gives the full list, the CLI its nearest
        ("heap-flux", {"theta": 25.0, "mu_loose": 0.3}),
        ("heap-flux", {"theta": 25.0, "closure": "linear-friction", "mu_loose": 0.3}),
        ("heap-flux", {"theta": 25.0, "method": "numeric"}),
        ("heap-flux", {"theta": 25.0, "closure": "paper", "mu": 0.4, "dilatancy": 4.0}),
        ("gravity-phi-top", {"h": 60.0, "phi0": 0.55, "s": 0.9}),
        # refusals, worded once by the request layer
        ("mui-plate-flux", {"theta": 25.0, "h": 10.0, "mu_t0": 2.0}),
        ("heap-flux", {"theta": 25.0, "mu_s": 0.4}),
        ("heap-flux", {"theta": 25.0, "closure": "paper", "mu_loose": 0.3}),
        ("heap-flux", {"theta": 25.0, "closure": "linear-friction"}),
        ("mui-plate-flux", {"theta": 25.0, "h": 10.0, "mu_loose": 0.3}),
        ("heap-flux", {"theta": 25.0, "z": 1.0}),
        ("heap-phi", {"theta": 25.0}),
    ],
)
def test_options_and_refusals_equal_the_cli(cli, quantity, kwargs):
    got, warned, code, out, err = python_and_cli(cli, quantity, kwargs)
    assert_same(quantity, got, warned, code, out, err)


def test_the_issues_mu_i_example():
    assert granshear.eval("mui-plate-flux", theta=25, h=10, mu_s=0.4) > 0
    values = granshear.eval("mui-plate-flux", theta=25, h=10, mu_s=[0.35, 0.4])
    assert values.shape == (2,)
    assert values[1] == granshear.eval("mui-plate-flux", theta=25, h=10, mu_s=0.4)


FLOWS = [
    ("heap", {"theta": 25.0}),
    ("heap", {"theta": 25.0, "depth": 3.0, "mu_loose": 0.3}),
    ("plate", {"theta": 25.0, "h": 3.0, "vs": 0.2}),
    ("plane", {"phi0": 0.6, "s": 2.0, "h": 10.0}),
    ("gravity", {"h": 60.0, "phi0": 0.55, "s": 0.9}),
    ("chute", {"p": 3.0, "phi_w": 0.55}),
    ("mui-plate", {"theta": 25.0, "h": 10.0}),
    ("mui-chute", {"p": 4.0, "half_width": 3.0, "mu_s": 0.4}),
    ("ngf-gravity", {"h": 20.0, "s": 1.0, "p": 2.0, "ngf_wall": "dirichlet"}),
    ("ngf-chute", {"p": 4.0, "half_width": 3.0, "ngf_a": 0.6}),
]


@pytest.mark.parametrize("flow, kwargs", FLOWS, ids=[f"{f}-{i}" for i, (f, _) in enumerate(FLOWS)])
def test_every_profile_equals_the_cli(cli, flow, kwargs):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        profile = granshear.profile(flow, points=41, **kwargs)
    code, out, err = cli("profile", flow, "--points", "41", "--format", "json", *flags(kwargs))
    assert code == 0, err
    doc = json.loads(out)
    assert profile.meta == doc["meta"]
    assert list(profile) == list(doc["columns"])
    for name in profile:
        assert profile[name].tolist() == doc["columns"][name], (flow, name)


def test_profile_meta_defaults():
    meta = granshear.profile("heap", theta=25.0).meta
    assert meta["closure"] == {"kind": "paper"}
    assert meta["points"] == granshear.DEFAULT_POINTS
    assert meta["depth"] == granshear.DEFAULT_HEAP_DEPTH
    assert meta["schema_version"] == 1
    linear = granshear.profile("heap", theta=25.0, points=11, mu_loose=0.3).meta["closure"]
    assert linear == {"kind": "linear-friction", "mu_loose": 0.3, "mu_dense": granshear.Params().mu}


def test_verify_equals_the_cli(cli):
    report = granshear.verify(mu=0.5)
    code, out, err = cli("verify", "--mu", "0.5", "--json")
    assert code in (0, 1), err
    assert report.to_dict() == json.loads(out)
    assert report.failures == json.loads(out)["failures"]
    assert isinstance(report[0], dict) and len(report) == len(json.loads(out)["rows"])
    code, table, _ = cli("verify", "--mu", "0.5")
    assert report._repr_markdown_().strip() == table.strip()


def test_verify_refuses_what_it_does_not_read():
    with pytest.raises(ValueError, match="verify"):
        granshear.verify(theta=25.0)
    with pytest.raises(ValueError, match="mu_s"):
        granshear.verify(mu_s=0.4)
    with pytest.raises(TypeError, match="unexpected keyword argument 'bogus'"):
        granshear.verify(bogus=1.0)
    with pytest.raises(ValueError, match="mu"):
        granshear.verify(mu=-1.0)


def test_verify_refuses_options_it_does_not_read():
    for option in ({"points": 11}, {"depth": 2.0}, {"method": "numeric"}, {"closure": "paper"}):
        with pytest.raises(ValueError, match="verify"):
            granshear.verify(**option)
