"""NumPy broadcasting of inputs and parameters: shapes, types, and element-wise equality
with scalar calls (bit for bit, since each element is one library evaluation)."""

import numpy as np
import pytest

import granshear


def test_all_scalars_give_a_python_float():
    value = granshear.eval("heap-thickness", theta=25.0)
    assert type(value) is float
    assert value > 1 / 0.65  # L(θ) > F0/φM for θ > θmin (eq. ltetha)
    assert type(granshear.eval("heap-thickness", theta=25)) is float  # an int is a scalar too
    assert type(granshear.eval("heap-thickness", theta=np.float64(25.0))) is float


def test_zero_dimensional_array_gives_a_float():
    assert type(granshear.eval("heap-thickness", theta=np.array(25.0))) is float


def test_one_dimensional_matches_scalar_calls():
    thetas = np.linspace(20.0, 29.5, 7)
    values = granshear.eval("heap-flux", theta=thetas)
    assert isinstance(values, np.ndarray) and values.dtype == np.float64 and values.shape == (7,)
    expected = [granshear.eval("heap-flux", theta=float(t)) for t in thetas]
    # full=True is one library evaluation per element, as a scalar call: the same bits.
    assert granshear.eval("heap-flux", theta=thetas, full=True)["value"].tolist() == expected
    assert np.all(np.abs(values / expected - 1) <= 1e-14)  # the batch kernel
    assert np.all(np.diff(values) > 0)  # Q_heap grows with θ


def test_lists_are_arrays():
    assert granshear.eval("heap-phi", theta=[22.0, 25.0], z=2).tolist() == [
        granshear.eval("heap-phi", theta=22.0, z=2),
        granshear.eval("heap-phi", theta=25.0, z=2),
    ]


def test_two_dimensional_and_mixed_shapes():
    thetas = np.array([22.0, 25.0, 28.0])
    z = np.array([[0.0], [2.0], [5.0], [40.0]])
    phi = granshear.eval("heap-phi", theta=thetas, z=z)
    assert phi.shape == (4, 3)
    for i in range(4):
        for j in range(3):
            assert phi[i, j] == granshear.eval("heap-phi", theta=float(thetas[j]), z=float(z[i, 0]))
    assert np.all(phi[0] == 0.5)  # φ(0) = φm (eq. plog)
    assert np.all(np.diff(phi, axis=0) > 0)


def test_scalar_with_array_and_a_full_2d_input():
    z = np.arange(12.0).reshape(3, 4)
    phi = granshear.eval("heap-phi", theta=25.0, z=z)
    assert phi.shape == (3, 4)
    assert phi[2, 3] == granshear.eval("heap-phi", theta=25.0, z=11.0)


def test_non_contiguous_and_integer_arrays():
    z = np.arange(20.0)[::3]
    assert granshear.eval("heap-phi", theta=25.0, z=z).tolist() == granshear.eval(
        "heap-phi", theta=25.0, z=z.copy()
    ).tolist()
    z_int = np.arange(5)
    assert granshear.eval("heap-phi", theta=25.0, z=z_int).tolist() == granshear.eval(
        "heap-phi", theta=25.0, z=z_int.astype(float)
    ).tolist()


def test_parameters_broadcast_too():
    mus = np.array([0.3, 0.36, 0.4])
    tmin = granshear.eval("theta-min", mu=mus)
    assert tmin.shape == (3,)
    assert np.allclose(np.tan(np.radians(tmin)), mus, rtol=1e-15, atol=0)
    # An array parameter against an array input: a (3, 2) grid.
    flux = granshear.eval("heap-flux", theta=np.array([24.0, 25.0]), mu=mus[:, None])  # element path
    assert flux.shape == (3, 2)
    assert flux[1, 0] == granshear.eval("heap-flux", theta=24.0, mu=0.36)
    assert flux[2, 1] == granshear.eval("heap-flux", theta=25.0, mu=0.4)


def test_scalar_calls_are_the_clis_bits_for_the_heap_too():
    # A scalar call is one library evaluation (the CLI's); the batch kernel is for arrays.
    assert granshear.eval("heap-flux", theta=24.0) == granshear.eval("heap-flux", theta=24.0, full=True)["value"]


def test_heap_kernel_agrees_with_the_element_path():
    # full=False takes the batch kernel (angle differences, c_Q once); full=True evaluates
    # element by element as the CLI does. Different roundings, each a few ulps from exact:
    # the two agree to 1e-14 relative, right up to 1e-12 rad from θmin and θmax.
    theta_min, theta_max = np.radians(granshear.eval("theta-min")), np.radians(granshear.eval("theta-max"))
    edges = np.geomspace(1e-12, 1e-2, 40)
    thetas = np.concatenate(
        [np.linspace(19.81, 29.80, 501), np.degrees(theta_min + edges), np.degrees(theta_max - edges)]
    )
    for q in ("heap-flux", "heap-thickness", "heap-surface-velocity"):
        fast = granshear.eval(q, theta=thetas)
        slow = granshear.eval(q, theta=thetas, full=True)["value"]
        assert np.all(np.abs(fast / slow - 1) <= 1e-14), q


def test_heap_kernel_refuses_what_the_library_refuses():
    with pytest.raises(ValueError, match=r"theta = .* is outside .* \(first offending element at index \(2,\)\)"):
        granshear.eval("heap-flux", theta=[25.0, 26.0, 19.0, 35.0])


def test_empty_arrays():
    out = granshear.eval("heap-flux", theta=np.array([]))
    assert out.shape == (0,)
    assert granshear.eval("heap-phi", theta=np.zeros((0, 3)) + 25, z=np.ones(3)).shape == (0, 3)


def test_full_returns_arrays_of_the_broadcast_shape():
    result = granshear.eval("heap-flux", theta=[24.0, 25.0], method="numeric", full=True)
    assert set(result) == {"quantity", "value", "unit", "error_estimate", "exists", "method", "warnings"}
    assert (result["quantity"], result["unit"]) == ("heap-flux", "D√(gD)")
    assert result["value"].shape == result["error_estimate"].shape == result["exists"].shape == (2,)
    assert result["exists"].dtype == bool and result["exists"].all()
    assert np.all(result["error_estimate"] > 0) and np.all(result["error_estimate"] < 1e-10)
    assert result["method"] == "numeric: tanh-sinh on eq. qheap"
    assert result["warnings"] == []


def test_full_for_scalars_gives_scalars():
    result = granshear.eval("heap-flux", theta=25.0, full=True)
    assert type(result["value"]) is float and result["exists"] is True
    assert np.isnan(result["error_estimate"])  # closed forms give no estimate
    assert result["method"].startswith("closed form")


def test_angles_are_degrees():
    tmax = granshear.eval("theta-max")
    assert abs(np.tan(np.radians(tmax)) - (0.36 + 1 / 4.7)) < 1e-15


def test_linear_friction_closure():
    paper = granshear.eval("heap-flux", theta=25.0)
    linear = granshear.eval("heap-flux", theta=25.0, closure="linear-friction", mu_loose=0.3)
    implied = granshear.eval("heap-flux", theta=25.0, mu_loose=0.3)
    assert linear == implied and linear != paper
    # μ(φm) = μ(φM) is the paper's constant friction again, by the general path.
    same = granshear.eval("heap-flux", theta=25.0, mu_loose=0.36, full=True)
    assert abs(same["value"] / paper - 1) < 1e-13 and same["error_estimate"] > 0


def test_repeated_scalar_calls_equal_fresh_ones():
    # A repeat of the last call's quantity and names reuses its checked request (see
    # python/src/last_request.rs); values, errors and warnings must be a fresh call's.
    import warnings

    def fresh(quantity, **kwargs):
        granshear.eval("theta-max")  # another request in between: the next call is fresh
        return granshear.eval(quantity, **kwargs)

    for theta in (21.0, 25.0, 29.0, 25):
        assert granshear.eval("heap-flux", theta=theta) == fresh("heap-flux", theta=theta)
    for mu_s in (0.35, 0.4, 0.45):
        got = granshear.eval("mui-plate-flux", theta=25.0, h=10.0, mu_s=mu_s)
        assert got == fresh("mui-plate-flux", theta=25.0, h=10.0, mu_s=mu_s)
    # A bad number after a good one: the same error as a fresh request.
    granshear.eval("heap-flux", theta=25.0, mu=0.36)
    with pytest.raises(ValueError) as repeated:
        granshear.eval("heap-flux", theta=25.0, mu=-0.1)
    with pytest.raises(ValueError) as new:
        fresh("heap-flux", theta=25.0, mu=-0.1)
    assert str(repeated.value) == str(new.value)
    granshear.eval("mui-plate-flux", theta=25.0, h=10.0, mu_s=0.4)
    with pytest.raises(ValueError) as repeated:
        granshear.eval("mui-plate-flux", theta=25.0, h=10.0, mu_s=-1.0)
    with pytest.raises(ValueError) as new:
        fresh("mui-plate-flux", theta=25.0, h=10.0, mu_s=-1.0)
    assert str(repeated.value) == str(new.value)
    granshear.eval("heap-flux", theta=25.0)
    with pytest.raises(ValueError) as repeated:
        granshear.eval("heap-flux", theta=40.0)
    with pytest.raises(ValueError) as new:
        fresh("heap-flux", theta=40.0)
    assert str(repeated.value) == str(new.value)
    # Options are part of the key: another closure is another request.
    paper = granshear.eval("heap-flux", theta=25.0, mu_loose=None)
    linear = granshear.eval("heap-flux", theta=25.0, mu_loose=0.3)
    assert linear != paper and linear == fresh("heap-flux", theta=25.0, mu_loose=0.3)
    assert granshear.eval("heap-flux", theta=25.0, mu_loose=0.36) != linear
    # Warnings are issued on repeats too.
    for _ in range(2):
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            granshear.eval("gravity-phi-top", h=60.0, phi0=0.55, s=0.9)
        assert len(caught) == 1
    # A bool is not a number, on a repeat as on a first call.
    granshear.eval("heap-flux", theta=25.0)
    with pytest.raises(TypeError, match="not bool"):
        granshear.eval("heap-flux", theta=True)
