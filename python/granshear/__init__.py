"""granshear: the Josserand–Lagrée–Lhuillier model of dense granular shear flows, from NumPy.

The continuum model of Josserand, Lagrée & Lhuillier (Eur. Phys. J. E 14, 127–135 (2004))
keeps the compaction φ(z) between the loosest contact network φm and random close packing
φM, and the velocity V(z). This package evaluates every quantity of the ``granshear`` CLI
(``granshear.quantities()`` lists them) with the same numbers, over NumPy arrays.

Units are dimensionless: lengths in grain diameters D, velocities in √(gD), stresses in
ρgD, fluxes in D√(gD). Angles (θ, θmin, θmax, the sliding angle α) are in **degrees**, as
on the CLI.

>>> import numpy as np, granshear
>>> granshear.eval("heap-thickness", theta=25.0) > 1 / 0.65
True
>>> granshear.eval("heap-phi", theta=[22.0, 25.0], z=np.array([[0.0], [3.0]])).shape
(2, 2)
"""

from __future__ import annotations

from typing import Any, Dict, Iterator, List, Mapping, Optional, Sequence, Union

from . import _granshear as _core
from ._granshear import ConvergenceError, GranshearWarning, eval

__all__ = [
    "ConvergenceError",
    "GranshearWarning",
    "FitResult",
    "Params",
    "Profile",
    "eval",
    "fit",
    "profile",
    "quantities",
    "reproduce",
    "scene",
    "verify",
]

#: The code names of the model parameters, in the order of ``Params``.
PARAM_NAMES = tuple(_core.PARAM_NAMES)
#: The code names of the flow inputs (θ in degrees).
INPUT_NAMES = tuple(_core.INPUT_NAMES)


class Params:
    """The parameters of the paper's closure (eq. eq:FmuT), validated on construction.

    ============  ======  ===========================================================
    field         symbol  meaning
    ============  ======  ===========================================================
    ``phi_m``     φm      loosest compaction with a contact network, F(φm) = 0
    ``phi_max``   φM      random close packing, where F and μT diverge
    ``f0``        F0      scale of the contact stress F(φ) = F0 ln(Δ/(φM − φ))
    ``mu_t0``     μT0     scale of the Bagnold coefficient μT = μT0 (Δ/(φM − φ))²
    ``mu``        μ       Coulomb friction coefficient
    ``dilatancy`` μN/μT   Reynolds dilatancy ratio
    ============  ======  ===========================================================

    Defaults are the library's ``Params::default()`` (the 3D set of the paper's Fig. 4).
    Valid: 0 < φm < φM < 1, F0 > 0, μT0 > 0, μ ≥ 0, μN/μT > 0, all finite; otherwise
    ``ValueError`` names the first offending parameter and its range.

    >>> p = Params(mu=0.4)
    >>> granshear.eval("theta-min", **p.to_dict())  # doctest: +SKIP
    """

    __slots__ = PARAM_NAMES

    def __init__(self, **values: float) -> None:
        unknown = sorted(set(values) - set(PARAM_NAMES))
        if unknown:
            raise TypeError(f"Params() got unexpected parameters {unknown}; parameters are {', '.join(PARAM_NAMES)}")
        merged = dict(_core.default_params())
        merged.update(values)
        for name in PARAM_NAMES:
            object.__setattr__(self, name, float(merged[name]))
        _core.validate_params(*(getattr(self, n) for n in PARAM_NAMES))

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError("Params is immutable; build a new one: Params(**{**p.to_dict(), name: value})")

    def to_dict(self) -> Dict[str, float]:
        """The parameters by code name, ready for ``eval(..., **p.to_dict())``."""
        return {name: getattr(self, name) for name in PARAM_NAMES}

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Params) and self.to_dict() == other.to_dict()

    def __hash__(self) -> int:
        return hash(tuple(self.to_dict().values()))

    def __repr__(self) -> str:
        return "Params(" + ", ".join(f"{k}={v!r}" for k, v in self.to_dict().items()) + ")"


class Profile(Mapping[str, Any]):
    """One flow's profile across the gap or depth, as ``granshear profile`` prints it.

    ``columns`` maps ``z``, ``phi`` (φ), ``gap`` (u = φM − φ, exact where φ rounds to φM),
    ``velocity`` (V, √(gD)), ``tau_xz`` and ``tau_zz`` (ρgD) to float64 arrays; ``meta``
    holds the flow, the method, ``velocity_error`` (an estimate of the largest absolute
    error of V), ``evaluations``, ``warnings``, ``params``, ``inputs`` and the closure.
    ``p["velocity"]`` is ``p.columns["velocity"]``.
    """

    def __init__(self, columns: Dict[str, Any], meta: Dict[str, Any]) -> None:
        self.columns = columns
        self.meta = meta

    def __getitem__(self, name: str) -> Any:
        return self.columns[name]

    def __iter__(self) -> Iterator[str]:
        return iter(self.columns)

    def __len__(self) -> int:
        return len(self.columns)

    def __repr__(self) -> str:
        n = len(self.columns.get("z", ()))
        return f"Profile({self.meta.get('flow')!r}, {n} points, columns={list(self.columns)})"

    def to_pandas(self):
        """A ``pandas.DataFrame`` of the columns, with ``meta`` in ``DataFrame.attrs``."""
        try:
            import pandas
        except ImportError as error:  # pragma: no cover - depends on the environment
            raise ImportError("Profile.to_pandas() needs pandas: pip install pandas") from error
        frame = pandas.DataFrame({name: column for name, column in self.columns.items()})
        frame.attrs.update(self.meta)
        return frame

    @classmethod
    def from_pandas(cls, frame) -> "Profile":
        """The profile back from ``to_pandas()``'s frame (columns and ``attrs``)."""
        columns = {name: frame[name].to_numpy(dtype="float64") for name in frame.columns}
        return cls(columns, dict(frame.attrs))


def profile(
    flow: str,
    *,
    points: int = 101,
    depth: Optional[float] = None,
    closure: Optional[str] = None,
    mu_loose: Optional[float] = None,
    **inputs_and_params: float,
) -> Profile:
    """The profile of ``flow`` (a flow of ``granshear profile``: heap, plate, … ; μ(I)'s
    ``mui-`` flows take the μ(I) parameters mu_s, mu_2, i0, phi and have no gap column) at
    ``points`` points; an unknown flow's ``ValueError`` lists them all.

    Inputs and parameters are scalars, by code name (θ in degrees); ``depth`` is the heap's
    extent in units of L(θ) (default 5). Same as ``granshear profile FLOW``.
    """
    columns, meta = _core.profile(
        flow, points=points, depth=depth, closure=closure, mu_loose=mu_loose, **inputs_and_params
    )
    return Profile(columns, meta)


def quantities() -> List[Dict[str, Any]]:
    """Every quantity: ``name``, ``inputs`` (code names), ``unit``, ``description``, ``closed_form``."""
    return _core.quantities()


def verify() -> List[Dict[str, Any]]:
    """Every row of ``granshear verify``: label, statement, route, computed, status, holds, expected_to_hold."""
    return _core.verify()


def scene(path: str, out: str = ".") -> List[str]:
    """Computes one scene (TOML) and writes its SVG and CSV into ``out``; the paths written."""
    return _core.scene(str(path), str(out))


def reproduce(out: str = "reports", scenes: str = "reports/scenes") -> List[str]:
    """Every scene of ``scenes`` into ``out``, with REPORT.md; the paths written."""
    return _core.reproduce(str(out), str(scenes))


class FitResult(Mapping[str, Any]):
    """What ``granshear.fit`` returns: the CLI's ``granshear fit --json``, as attributes.

    ``names`` are the free parameters and inputs; ``values`` and ``standard_errors`` map
    each name to its best fit and standard error (θ in degrees); ``correlation`` is the
    n × n correlation matrix (float64 ``ndarray``, rows and columns in ``names`` order).
    The standard errors come from C = s²(JᵀJ)⁻¹ at the optimum, J the Jacobian of the
    weighted residuals, s² = 1 with σ given and s² = χ²/ν (``reduced_chi2``) without.
    ``chi2`` is χ² = Σ rᵢ² (rᵢ = (model − value)/σᵢ, σᵢ = 1 without σ), ``dof`` is
    ν = points − free, ``residual_rms`` = √(χ²/points); ``iterations`` (Jacobians),
    ``evaluations`` (residual vectors), ``termination`` (why the solver stopped) and
    ``warnings`` say what the solver did. ``r["chi2"]`` is ``r.chi2``; ``to_dict()``
    gives plain Python types (the correlation as nested lists), as the CLI's JSON.
    """

    _FIELDS = (
        "names",
        "values",
        "standard_errors",
        "correlation",
        "chi2",
        "dof",
        "reduced_chi2",
        "residual_rms",
        "weighted",
        "iterations",
        "evaluations",
        "termination",
        "warnings",
    )

    def __init__(self, raw: Dict[str, Any]) -> None:
        self.names: List[str] = list(raw["names"])
        self.values: Dict[str, float] = dict(zip(self.names, raw["values"]))
        self.standard_errors: Dict[str, float] = dict(zip(self.names, raw["standard_errors"]))
        self.correlation = raw["correlation"]
        self.chi2: float = raw["chi2"]
        self.dof: int = raw["dof"]
        self.reduced_chi2: float = raw["reduced_chi2"]
        self.residual_rms: float = raw["residual_rms"]
        self.weighted: bool = raw["weighted"]
        self.iterations: int = raw["iterations"]
        self.evaluations: int = raw["evaluations"]
        self.termination: str = raw["termination"]
        self.warnings: List[str] = list(raw["warnings"])

    def __getitem__(self, name: str) -> Any:
        if name not in self._FIELDS:
            raise KeyError(name)
        return getattr(self, name)

    def __iter__(self) -> Iterator[str]:
        return iter(self._FIELDS)

    def __len__(self) -> int:
        return len(self._FIELDS)

    def to_dict(self) -> Dict[str, Any]:
        """Every field as plain Python types, the correlation as a list of rows."""
        out = {name: getattr(self, name) for name in self._FIELDS}
        out["values"] = dict(self.values)
        out["standard_errors"] = dict(self.standard_errors)
        out["correlation"] = self.correlation.tolist()
        out["names"] = list(self.names)
        out["warnings"] = list(self.warnings)
        return out

    def __repr__(self) -> str:
        fitted = ", ".join(f"{n}={self.values[n]:.6g}±{self.standard_errors[n]:.2g}" for n in self.names)
        return f"FitResult({fitted}; chi2={self.chi2:.6g}, dof={self.dof}, {self.termination!r})"


def _data_columns(data: Any, sigma: Any) -> List[Any]:
    """(name, 1-D float64 array) of each column of a DataFrame or a mapping of arrays."""
    import numpy as np

    if isinstance(data, Mapping):
        keys = list(data.keys())
    elif hasattr(data, "columns") and hasattr(data, "__getitem__"):  # a pandas DataFrame
        keys = list(data.columns)
    else:
        raise TypeError(f"data must be a pandas DataFrame or a dict of arrays, not {type(data).__name__}")
    columns = []
    for key in keys:
        name = str(key)
        try:
            array = np.asarray(data[key], dtype=np.float64)
        except (TypeError, ValueError) as error:
            raise ValueError(f"data column `{name}` is not numeric: {error}") from None
        if array.ndim != 1:
            raise ValueError(f"data column `{name}` must be one-dimensional, not of shape {array.shape}")
        columns.append((name, np.ascontiguousarray(array)))
    if sigma is not None:
        if any(name == "sigma" for name, _ in columns):
            raise ValueError("sigma is given twice: as a data column and as sigma=")
        array = np.asarray(sigma, dtype=np.float64)
        if array.ndim == 0 and columns:
            array = np.full(len(columns[0][1]), float(array))
        if array.ndim != 1:
            raise ValueError(f"sigma must be a scalar or one-dimensional, not of shape {array.shape}")
        columns.append(("sigma", np.ascontiguousarray(array)))
    return columns


def fit(
    quantity: Optional[str],
    data: Any,
    *,
    free: Union[str, Sequence[str]],
    start: Optional[Mapping[str, float]] = None,
    closure: Optional[str] = None,
    mu_loose: Optional[float] = None,
    sigma: Any = None,
    profile: Optional[str] = None,
    column: Optional[str] = None,
    method: Optional[str] = None,
    **fixed: float,
) -> FitResult:
    """Fit the model's free parameters to data, as ``granshear fit`` does (Levenberg–Marquardt).

    ``quantity`` is any name of ``granshear.quantities()``; or ``None`` with
    ``profile=FLOW`` (a flow of ``profile``: heap, plate, …) and ``column=`` (velocity, phi,
    gap, tau_xz, tau_zz; default velocity) to fit a profile column over depth ``z``.
    ``data`` is a pandas ``DataFrame`` or a dict of 1-D arrays: one column per swept input
    (``theta`` in degrees, ``z``, ``s``, …), ``value`` (angle-valued quantities in
    degrees) and optionally ``sigma`` (standard deviations: the residuals are divided by
    them); ``sigma=`` gives σ separately (a scalar or an array). ``free`` names the free
    parameters (φm ``phi_m``, φM ``phi_max``, F0 ``f0``, μT0 ``mu_t0``, μ ``mu``, μN/μT
    ``dilatancy``) and inputs, as a list or a comma-separated string; ``start`` overrides
    start values by name; ``**fixed`` sets the other parameters and the fixed inputs
    (θ in degrees); ``closure``, ``mu_loose`` and ``method`` are as in ``eval``.

    Bounds are each parameter's valid range, by transformation. Returns a ``FitResult``.
    Raises ``ValueError`` with the CLI's message for bad input (an unknown quantity or
    parameter, a free parameter the quantity does not depend on, fewer points than free
    parameters, non-finite data, a fit that leaves the valid range, a singular Jacobian
    naming the degenerate parameters) and ``ConvergenceError`` if the solver fails. The fit
    runs with the GIL released.

    >>> import numpy as np, granshear
    >>> theta = np.linspace(21.0, 27.0, 13)
    >>> q = granshear.eval("heap-flux", theta=theta, f0=1.3)
    >>> r = granshear.fit("heap-flux", {"theta": theta, "value": q}, free=["f0"])
    >>> abs(r.values["f0"] / 1.3 - 1) < 1e-8
    True
    """
    names = [n.strip() for n in free.split(",")] if isinstance(free, str) else [str(n) for n in free]
    starts = [(str(k), float(v)) for k, v in (start or {}).items()]
    raw = _core.fit(
        quantity,
        _data_columns(data, sigma),
        free=names,
        start=starts,
        closure=closure,
        mu_loose=mu_loose,
        method=method,
        profile=profile,
        column=column,
        **fixed,
    )
    return FitResult(raw)
