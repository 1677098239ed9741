"""The package as a physicist meets it: importable (and its tests runnable) from python/,
a version, a clean dir(), type stubs naming every input and parameter, and results that
render in Jupyter."""

import ast
import importlib.metadata
import inspect
import subprocess
import sys
from pathlib import Path

import numpy as np

import granshear

PYTHON = Path(__file__).resolve().parents[1]
NAMES = set(granshear._granshear.NAMES)


def test_importable_from_the_python_folder():
    code = "import granshear; print(granshear.eval('theta-min')); print(granshear.__version__)"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=PYTHON)
    assert done.returncode == 0, done.stderr
    assert float(done.stdout.split()[0]) > 0


def test_the_tests_are_collected_from_the_python_folder():
    done = subprocess.run(
        [sys.executable, "-m", "pytest", "--collect-only", "-q", "-p", "no:cacheprovider", "tests/test_nan.py"],
        capture_output=True,
        text=True,
        cwd=PYTHON,
    )
    assert done.returncode == 0, done.stdout + done.stderr


def test_version_is_the_packages():
    assert granshear.__version__ == importlib.metadata.version("granshear")
    assert granshear.__version__.count(".") >= 2


def test_dir_is_clean():
    public = {name for name in dir(granshear) if not name.startswith("_")}
    assert public == set(granshear.__all__), public ^ set(granshear.__all__)
    for typing_name in ("Any", "Dict", "List", "Optional", "Union", "annotations", "Mapping", "Sequence"):
        assert typing_name not in public


def stub_functions():
    tree = ast.parse((Path(granshear.__file__).parent / "_granshear.pyi").read_text(encoding="utf-8"))
    return {node.name: node for node in tree.body if isinstance(node, ast.FunctionDef)}


def keywords(node):
    return {a.arg for a in node.args.kwonlyargs}


def test_the_eval_stub_lists_every_name():
    stubs = stub_functions()
    assert keywords(stubs["eval"]) == (NAMES - {"points", "depth"}) | {"full"}
    assert keywords(stubs["_profile"]) == NAMES - {"method"}
    assert set(granshear.INPUT_NAMES) | set(granshear.PARAM_NAMES) | set(granshear.MU_I_PARAM_NAMES) <= NAMES


def test_the_python_signatures_list_every_name():
    profile = set(inspect.signature(granshear.profile).parameters) - {"flow", "other"}
    assert profile == NAMES - {"method"}
    verify = set(inspect.signature(granshear.verify).parameters) - {"other"}
    assert verify == set(granshear.PARAM_NAMES)


def test_jupyter_renders_profiles_fits_and_the_verify_table():
    profile = granshear.profile("heap", theta=25.0, points=20)
    html = profile._repr_html_()
    assert "<table" in html and "velocity" in html and "20 points" in html
    report = granshear.verify()
    assert report._repr_markdown_().startswith("| statement | we computed | status |")
    assert "<table" in report._repr_html_() and report[0]["label"] in report._repr_html_()
    theta = np.linspace(21.0, 27.0, 7)
    result = granshear.fit("heap-flux", {"theta": theta, "value": granshear.eval("heap-flux", theta=theta)}, free="f0")
    html = result._repr_html_()
    assert "<table" in html and "f0" in html and "χ²" in html
