"""Every error path: the exception type and the CLI's one-line message."""

import numpy as np
import pytest

import granshear


def cli_message(cli, *args):
    code, out, err = cli(*args)
    assert code == 2 and out == ""
    line = err.strip()
    assert line.startswith("granshear: ") and "\n" not in line
    return line[len("granshear: "):]


def test_unknown_quantity(cli):
    with pytest.raises(ValueError) as raised:
        granshear.eval("heap-flx", theta=25.0)
    # The CLI shortens this one message to its nearest names (at most 200 characters); the
    # package keeps the library's full list of known quantities. Both open the same way.
    opening = "unknown quantity `heap-flx`"
    assert str(raised.value).startswith(opening)
    assert cli_message(cli, "eval", "heap-flx", "--theta", "25").startswith(opening)


def test_missing_input(cli):
    with pytest.raises(ValueError) as raised:
        granshear.eval("heap-phi", theta=25.0)
    assert str(raised.value) == cli_message(cli, "eval", "heap-phi", "--theta", "25")


def test_theta_out_of_range_scalar(cli):
    with pytest.raises(ValueError) as raised:
        granshear.eval("heap-flux", theta=35.0)
    assert str(raised.value) == cli_message(cli, "eval", "heap-flux", "--theta", "35")
    assert "theta" in str(raised.value)


def test_theta_out_of_range_array_names_the_first_index(cli):
    thetas = np.array([[25.0, 26.0], [35.0, 40.0]])
    with pytest.raises(ValueError) as raised:
        granshear.eval("heap-flux", theta=thetas)
    expected = cli_message(cli, "eval", "heap-flux", "--theta", "35")
    assert str(raised.value) == f"{expected} (first offending element at index (1, 0))"


def test_nan_input_is_refused():
    with pytest.raises(ValueError, match="theta"):
        granshear.eval("heap-flux", theta=[25.0, float("nan")])


def test_bad_parameter_scalar(cli):
    with pytest.raises(ValueError) as raised:
        granshear.eval("heap-flux", theta=25.0, mu=-0.1)
    assert str(raised.value) == cli_message(cli, "eval", "heap-flux", "--theta", "25", "--mu", "-0.1")


def test_bad_parameter_in_an_array(cli):
    with pytest.raises(ValueError) as raised:
        granshear.eval("theta-min", phi_m=[0.5, 0.55, 0.7])
    expected = cli_message(cli, "eval", "theta-min", "--phi-m", "0.7")
    assert str(raised.value) == f"{expected} (first offending element at index (2,))"


def test_unused_input_is_refused():
    with pytest.raises(ValueError, match="heap-flux does not use the input z"):
        granshear.eval("heap-flux", theta=25.0, z=1.0)
    with pytest.raises(ValueError, match="theta-max does not use the input theta"):
        granshear.eval("theta-max", theta=25.0)


def test_unknown_keyword_is_a_type_error():
    with pytest.raises(TypeError, match="unexpected keyword argument 'thta'"):
        granshear.eval("heap-flux", thta=25.0)


def test_bad_types():
    with pytest.raises(TypeError, match="theta must be a number"):
        granshear.eval("heap-flux", theta="25")
    with pytest.raises(TypeError, match="not bool"):
        granshear.eval("heap-flux", theta=True)


def test_shape_mismatch():
    with pytest.raises(ValueError, match="cannot be broadcast together"):
        granshear.eval("heap-phi", theta=[22.0, 25.0], z=[1.0, 2.0, 3.0])


def test_bad_method_and_closure():
    # Worded once, by the request layer (granshear::api::Settings).
    with pytest.raises(ValueError, match="unknown method `exact`; methods: analytic, numeric"):
        granshear.eval("heap-flux", theta=25.0, method="exact")
    with pytest.raises(ValueError, match="unknown closure `rough`; closures: paper, linear-friction"):
        granshear.eval("heap-flux", theta=25.0, closure="rough")
    with pytest.raises(ValueError, match="the linear-friction closure needs the input mu_loose"):
        granshear.eval("heap-flux", theta=25.0, closure="linear-friction")
    with pytest.raises(ValueError, match="mu_loose is a parameter of the linear-friction closure"):
        granshear.eval("heap-flux", theta=25.0, closure="paper", mu_loose=0.3)
    with pytest.raises(TypeError, match="method must be a number or a name"):
        granshear.eval("heap-flux", theta=25.0, method=["numeric"])
    with pytest.raises(ValueError, match="points"):
        granshear.eval("heap-flux", theta=25.0, points=11)


def test_the_other_models_parameters_are_refused():
    with pytest.raises(ValueError, match="heap-flux does not use the input mu_s"):
        granshear.eval("heap-flux", theta=25.0, mu_s=0.4)
    with pytest.raises(ValueError, match="mui-plate-flux does not use the input mu_t0"):
        granshear.eval("mui-plate-flux", theta=25.0, h=10.0, mu_t0=[1.0, 2.0])


def test_a_bad_mu_i_parameter_in_an_array_names_its_index():
    with pytest.raises(ValueError, match=r"mu_s.*first offending element at index \(1,\)"):
        granshear.eval("mui-plate-flux", theta=25.0, h=10.0, mu_s=[0.4, -1.0])
    with pytest.raises(ValueError, match=r"mu_s.*first offending element at index \(0,\)"):
        granshear.eval("mui-plate-flux", theta=25.0, h=10.0, mu_s=[-1.0, 0.4])


def test_unknown_names_list_the_known_ones():
    with pytest.raises(TypeError) as raised:
        granshear.eval("heap-flux", theta=25.0, mu_n=1.0)
    assert "unexpected keyword argument 'mu_n'" in str(raised.value)
    assert "i0" in str(raised.value) and "phi_top" in str(raised.value)


def test_bad_mu_loose(cli):
    with pytest.raises(ValueError) as raised:
        granshear.eval("heap-flux", theta=25.0, mu_loose=-1.0)
    assert str(raised.value) == cli_message(cli, "eval", "heap-flux", "--theta", "25", "--mu-loose", "-1")


def test_numeric_method_unavailable(cli):
    with pytest.raises(ValueError) as raised:
        granshear.eval("heap-velocity-fit", theta=25.0, z=1.0, method="numeric")
    expected = cli_message(cli, "eval", "heap-velocity-fit", "--theta", "25", "--z", "1", "--method", "numeric")
    assert str(raised.value) == expected


def test_convergence_error_is_a_runtime_error():
    assert issubclass(granshear.ConvergenceError, RuntimeError)
    assert not issubclass(granshear.ConvergenceError, ValueError)


def test_params_validation():
    with pytest.raises(ValueError, match="phi_m"):
        granshear.Params(phi_m=0.7)
    with pytest.raises(TypeError, match="unexpected parameters"):
        granshear.Params(mu_n=1.0)


def test_profile_errors(cli):
    with pytest.raises(ValueError, match="profile heep is not available: no such flow; did you mean heap[?]; flows: heap, plate"):
        granshear.profile("heep", theta=25.0)
    with pytest.raises(ValueError, match=r"profile heap does not use the input z \(it reads: theta\)"):
        granshear.profile("heap", theta=25.0, z=3.0)
    with pytest.raises(ValueError) as raised:
        granshear.profile("chute", p=3.0, phi_w=0.55, depth=2.0)
    assert str(raised.value) == cli_message(cli, "profile", "chute", "--p", "3", "--phi-w", "0.55", "--depth", "2")
    with pytest.raises(TypeError, match="scalar inputs"):
        granshear.profile("heap", theta=[25.0, 26.0])
    with pytest.raises(ValueError) as raised:
        granshear.profile("heap", points=101)
    assert str(raised.value) == cli_message(cli, "profile", "heap")
    with pytest.raises(ValueError) as raised:
        granshear.profile("heap", theta=25.0, points=1)
    assert str(raised.value) == cli_message(cli, "profile", "heap", "--theta", "25", "--points", "1")


def test_scene_errors(tmp_path):
    with pytest.raises(ValueError, match="missing.toml"):
        granshear.scene(tmp_path / "missing.toml", tmp_path)
    bad = tmp_path / "bad.toml"
    bad.write_text("title = 3\n")
    with pytest.raises(ValueError, match="bad.toml"):
        granshear.scene(bad, tmp_path)
