"""Warnings: one GranshearWarning per call, with the count of elements and distinct
messages, reported at the line of the user's code that made the call — in a function, at
module level, through the package's Python wrappers and in an IPython cell."""

import subprocess
import sys
import textwrap
import warnings

import numpy as np

import granshear

WARNS = {"h": 60.0, "phi0": 0.55, "s": 0.9}  # gravity-phi-top warns at these inputs


def line_of(marker):
    """The line number of the line of this file that ends with `marker`."""
    with open(__file__, encoding="utf-8") as source:
        for number, line in enumerate(source, start=1):
            if line.rstrip().endswith(marker) and "line_of(" not in line:
                return number
    raise AssertionError(marker)


def caught_warnings(call):
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        call()
    return [w for w in caught if issubclass(w.category, granshear.GranshearWarning)]


def evaluates_in_a_function():
    return granshear.eval("gravity-phi-top", **WARNS)  # <- eval in a function


def profiles_in_a_function():
    return granshear.profile("gravity", points=11, **WARNS)  # <- profile in a function


def test_a_call_in_a_function_is_reported_at_that_line():
    [w] = caught_warnings(evaluates_in_a_function)
    assert (w.filename, w.lineno) == (__file__, line_of("# <- eval in a function"))


def test_a_wrapped_call_is_reported_at_the_users_line():
    [w] = caught_warnings(profiles_in_a_function)
    assert (w.filename, w.lineno) == (__file__, line_of("# <- profile in a function"))


def test_an_array_call_in_a_function_is_reported_at_that_line():
    def arrays():
        granshear.eval("gravity-phi-top", h=[60.0, 60.0, 1.0], phi0=0.55, s=0.9)  # <- array call

    [w] = caught_warnings(arrays)
    assert (w.filename, w.lineno) == (__file__, line_of("# <- array call"))
    assert "at 2 of 3 elements, first at index (0,)" in str(w.message)


def test_one_warning_per_call_with_counts():
    s = np.linspace(0.85, 0.95, 20)
    [w] = caught_warnings(lambda: granshear.eval("gravity-phi-top", h=60.0, phi0=0.55, s=s))
    text = str(w.message)
    full = granshear.eval("gravity-phi-top", h=60.0, phi0=0.55, s=s, full=True)
    distinct = {message for _, message in full["warnings"]}
    elements = {index for index, _ in full["warnings"]}
    assert len(distinct) > 1
    assert text.startswith(f"{len(distinct)} distinct warnings at {len(elements)} of 20 elements")
    assert text.count("\n  - ") == min(len(distinct), 6)


def test_a_scalar_call_with_one_message_says_it_as_the_cli(cli):
    [w] = caught_warnings(lambda: granshear.eval("gravity-phi-top", **WARNS))
    code, _, err = cli("eval", "gravity-phi-top", "--h", "60", "--phi0", "0.55", "--s", "0.9")
    assert code == 0
    lines = [line[len("granshear: warning: "):] for line in err.strip().splitlines()]
    if len(lines) == 1:
        assert str(w.message) == lines[0]
    else:
        assert str(w.message).startswith(f"{len(lines)} warnings:")
        assert all(line in str(w.message) for line in lines)


def test_an_ipython_cell_gets_the_cells_line():
    script = textwrap.dedent(
        """
        from IPython.core.interactiveshell import InteractiveShell
        shell = InteractiveShell.instance()
        cell = (
            "import warnings, granshear\\n"
            "with warnings.catch_warnings(record=True) as caught:\\n"
            "    warnings.simplefilter('always')\\n"
            "    granshear.eval('gravity-phi-top', h=60.0, phi0=0.55, s=0.9)\\n"
        )
        assert shell.run_cell(cell).success
        [w] = shell.user_ns["caught"]
        print(w.filename)
        print(w.lineno)
        """
    )
    try:
        import IPython  # noqa: F401
    except ImportError:
        import pytest

        pytest.skip("IPython is not installed")
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    filename, lineno = done.stdout.strip().splitlines()[-2:]
    assert "IPython" not in filename and "interactiveshell" not in filename, filename
    assert lineno == "4"
