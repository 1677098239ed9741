"""NaN exactly where the quantity does not exist (the CLI's `null`), and nowhere else."""

import numpy as np

import granshear


def test_localization_depth_is_nan_where_the_whole_gap_moves():
    # h = 1: φ(0) < φm leaves the whole gap moving for large S (no localization depth);
    # h = 60 with S = 0.9 localizes (the lower part rests).
    h = np.array([1.0, 60.0])
    result = granshear.eval("gravity-localization-depth", h=h, phi0=0.55, s=0.9, full=True)
    values = granshear.eval("gravity-localization-depth", h=h, phi0=0.55, s=0.9)
    assert np.array_equal(np.isnan(values), ~result["exists"])
    assert result["exists"].tolist() == [False, True]
    assert 0 < values[1] < 60
    assert np.isnan(result["error_estimate"][0])


def test_scalar_none_is_nan():
    value = granshear.eval("gravity-localization-depth", h=1.0, phi0=0.55, s=0.9)
    assert type(value) is float and np.isnan(value)


def test_existing_values_are_never_nan():
    z = np.linspace(0, 200, 50)
    phi = granshear.eval("heap-phi", theta=25.0, z=z)
    assert np.all(np.isfinite(phi))
