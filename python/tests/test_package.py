"""The rest of the API against the CLI: quantities, Params, profile, verify, scene,
reproduce, warnings, and a fresh interpreter's import."""

import json
import subprocess
import sys
import warnings

import numpy as np
import pytest

import granshear
from conftest import REPO


def test_quantities_match_the_cli_listing(cli):
    code, out, _ = cli("quantities")
    assert code == 0
    names = [line.split()[0] for line in out.strip().splitlines()]
    listed = granshear.quantities()
    assert [q["name"] for q in listed] == names
    for q in listed:
        assert set(q) == {"name", "flow", "model", "inputs", "unit", "summary", "closed_form", "general_path"}
    heap_phi = next(q for q in listed if q["name"] == "heap-phi")
    assert heap_phi["inputs"] == ["theta", "z"] and "eq. plog" in heap_phi["summary"]


def test_params_defaults_are_the_clis(cli):
    code, out, _ = cli("eval", "theta-min", "--json")
    assert code == 0
    assert granshear.Params().to_dict() == json.loads(out)["params"]
    p = granshear.Params(mu=0.4)
    assert p.mu == 0.4 and p.phi_m == granshear.Params().phi_m
    assert granshear.eval("theta-min", **p.to_dict()) == granshear.eval("theta-min", mu=0.4)
    with pytest.raises(AttributeError):
        p.mu = 0.5
    assert p == granshear.Params(mu=0.4) and p != granshear.Params()


def test_profile_matches_the_cli(cli):
    for flow, args in [
        ("heap", {"theta": 25.0}),
        ("plate", {"theta": 25.0, "h": 3.0, "vs": 0.2}),
        ("plane", {"phi0": 0.6, "s": 2.0, "h": 10.0}),
        ("gravity", {"h": 60.0, "phi0": 0.55, "s": 0.9}),
        ("chute", {"p": 3.0, "phi_w": 0.55}),
    ]:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            profile = granshear.profile(flow, points=41, **args)
        cli_args = [f"--{k.replace('_', '-')}={v!r}" for k, v in args.items()]
        code, out, err = cli("profile", flow, "--points", "41", "--format", "json", *cli_args)
        assert code == 0, err
        doc = json.loads(out)
        columns, expected = doc["columns"], doc["meta"]
        for name in ("z", "phi", "gap", "velocity", "tau_xz", "tau_zz"):
            assert profile[name].dtype == np.float64 and profile[name].shape == (41,)
            assert profile[name].tolist() == columns[name], (flow, name)
        assert profile.meta == expected
        assert profile.meta["params"] == granshear.Params().to_dict()
        assert profile.meta["inputs"] == args


def test_mu_i_profiles_match_the_cli_without_a_gap_column(cli):
    for flow, args in [
        ("mui-plate", {"theta": 25.0, "h": 10.0}),
        ("mui-chute", {"p": 4.0, "half_width": 3.0, "mu_s": 0.4}),
    ]:
        profile = granshear.profile(flow, points=41, **args)
        cli_args = [f"--{k.replace('_', '-')}={v!r}" for k, v in args.items()]
        code, out, err = cli("profile", flow, "--points", "41", "--format", "json", *cli_args)
        assert code == 0, err
        doc = json.loads(out)
        assert list(profile) == list(doc["columns"]) == ["z", "phi", "velocity", "tau_xz", "tau_zz"]
        for name in profile:
            assert profile[name].tolist() == doc["columns"][name], (flow, name)
        assert profile.meta["params"] == doc["meta"]["params"]
        assert profile.meta["closure"] is None and doc["meta"]["closure"] is None
    with pytest.raises(ValueError, match="mu_t0"):
        granshear.profile("mui-plate", theta=25.0, h=10.0, mu_t0=2.0)
    with pytest.raises(ValueError, match="closure"):
        granshear.profile("mui-plate", theta=25.0, h=10.0, mu_loose=0.3)
    with pytest.raises(ValueError, match="method"):
        granshear.profile("heap", theta=25.0, method="numeric")
    with pytest.raises(TypeError, match="scalar"):
        granshear.profile("heap", theta=[25.0, 26.0])


def test_profile_mapping_and_pandas_round_trip():
    pandas = pytest.importorskip("pandas")
    profile = granshear.profile("heap", theta=25.0, points=50, depth=3.0)
    assert list(profile) == ["z", "phi", "gap", "velocity", "tau_xz", "tau_zz"]
    assert len(profile) == 6 and profile["velocity"] is profile.columns["velocity"]
    # The grid spans depth·L(θ), L from the general path: the closed form's to rounding.
    assert abs(profile["z"][-1] / (3.0 * granshear.eval("heap-thickness", theta=25.0)) - 1) < 1e-12
    frame = profile.to_pandas()
    assert isinstance(frame, pandas.DataFrame) and frame.shape == (50, 6)
    assert frame.attrs["flow"] == "heap" and frame.attrs["depth"] == 3.0
    back = granshear.Profile.from_pandas(frame)
    for name in profile:
        assert back[name].tobytes() == profile[name].tobytes()
    assert back.meta == profile.meta


def test_linear_friction_profile():
    paper = granshear.profile("heap", theta=25.0, points=11)
    linear = granshear.profile("heap", theta=25.0, points=11, mu_loose=0.3)
    assert linear.meta["closure"] == {"kind": "linear-friction", "mu_loose": 0.3, "mu_dense": 0.36}
    assert not np.array_equal(linear["velocity"], paper["velocity"])


def test_verify_rows_match_the_cli(cli):
    rows = granshear.verify()
    assert rows.failures == 0 and rows.params == granshear.Params().to_dict()
    code, out, _ = cli("verify")
    assert code == 0
    table = [line for line in out.splitlines() if line.startswith("| **")]
    assert len(rows) == len(table)
    for row, line in zip(rows, table):
        assert line.startswith(f"| **{row['label'].replace('|', chr(92) + '|')}**")
        assert line.rstrip().endswith(f"| {row['status']} |")
        assert row["holds"] or not row["expected_to_hold"]


def test_scene_and_reproduce_write_what_the_cli_writes(cli, tmp_path):
    scene = sorted((REPO / "reports" / "scenes").glob("*.toml"))[0]
    ours, theirs = tmp_path / "py", tmp_path / "cli"
    written = granshear.scene(scene, ours)
    assert cli("scene", scene, "--out", theirs)[0] == 0
    assert sorted(p.rsplit("/", 1)[-1] for p in written) == sorted(p.name for p in theirs.iterdir())
    for path in theirs.iterdir():
        assert (ours / path.name).read_bytes() == path.read_bytes()
    full = tmp_path / "reproduce"
    files = granshear.reproduce(full, scenes=REPO / "reports" / "scenes")
    assert any(f.endswith("REPORT.md") for f in files)
    for path in full.iterdir():
        assert path.read_bytes() == (REPO / "reports" / path.name).read_bytes(), path.name


def test_batch_calls_release_the_gil():
    import threading
    import time

    thetas = np.linspace(20.0, 29.8, 200_000)
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    thread = threading.Thread(target=count)
    thread.start()
    time.sleep(0.01)
    before = len(ticks)
    granshear.eval("heap-phi", theta=thetas, z=1.0)
    during = len(ticks) - before
    stop.set()
    thread.join()
    assert during >= 3  # the other thread ran while Rust computed


def test_fresh_interpreter_import():
    code = (
        "import granshear, numpy; "
        "v = granshear.eval('heap-flux', theta=numpy.array([22.0, 25.0])); "
        "assert v.shape == (2,) and v[1] > v[0]; "
        "print(granshear.__all__)"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd="/")
    assert done.returncode == 0, done.stderr
    assert "eval" in done.stdout


def test_type_stubs_are_installed():
    from importlib import resources

    files = resources.files("granshear")
    assert (files / "py.typed").is_file()
    assert (files / "__init__.pyi").is_file() or (files / "_granshear.pyi").is_file()
