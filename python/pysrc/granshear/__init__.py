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

import html as _html
import typing as _typing
from collections.abc import Mapping as _Mapping
from collections.abc import Sequence as _Sequence

from . import _granshear as _core
from ._granshear import ConvergenceError, GranshearWarning, eval

if _typing.TYPE_CHECKING:  # names for the annotations only: dir(granshear) stays clean
    from typing import Any, Dict, Iterator, List, Optional, Union

__all__ = [
    "ConvergenceError",
    "DEFAULT_HEAP_DEPTH",
    "DEFAULT_POINTS",
    "FitResult",
    "GranshearWarning",
    "INPUT_NAMES",
    "MU_I_PARAM_NAMES",
    "PARAM_NAMES",
    "Params",
    "Profile",
    "VerifyReport",
    "eval",
    "fit",
    "profile",
    "quantities",
    "reproduce",
    "scene",
    "verify",
]

#: The package's version (the Rust crate's, which maturin also writes into the metadata).
__version__ = _core.__version__
#: The code names of the paper's parameters, in the order of ``Params``.
PARAM_NAMES = tuple(_core.PARAM_NAMES)
#: The code names of the μ(I) rheology's parameters (the ``mui-`` quantities and flows).
MU_I_PARAM_NAMES = tuple(_core.MU_I_PARAM_NAMES)
#: The code names of the flow inputs (θ in degrees).
INPUT_NAMES = tuple(_core.INPUT_NAMES)
#: The heap profile's extent when ``depth`` is not given, in units of L(θ).
DEFAULT_HEAP_DEPTH = _core.DEFAULT_HEAP_DEPTH
#: A profile's grid points when ``points`` is not given.
DEFAULT_POINTS = _core.DEFAULT_POINTS


def _cell(value: "Any") -> str:
    """One HTML table cell's text."""
    if isinstance(value, float):
        return _html.escape(f"{value:.6g}")
    return _html.escape(str(value))


def _table(header: "List[str]", rows: "List[List[Any]]") -> str:
    head = "".join(f"<th>{_html.escape(h)}</th>" for h in header)
    body = "".join("<tr>" + "".join(f"<td>{_cell(v)}</td>" for v in row) + "</tr>" for row in rows)
    return f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"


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
    ``ValueError`` names the first offending parameter and its range (the request layer's
    check, the CLI's message).

    >>> import granshear
    >>> p = granshear.Params(mu=0.4)
    >>> granshear.eval("theta-min", **p.to_dict()) == granshear.eval("theta-min", mu=0.4)
    True
    """

    __slots__ = PARAM_NAMES

    def __init__(self, **values: float) -> None:
        unknown = sorted(set(values) - set(PARAM_NAMES))
        if unknown:
            raise TypeError(f"Params() got unexpected parameters {unknown}; parameters are {', '.join(PARAM_NAMES)}")
        for name, value in _core.validate_params(**values).items():
            object.__setattr__(self, name, float(value))

    def __setattr__(self, name: str, value: "Any") -> None:
        raise AttributeError("Params is immutable; build a new one: Params(**{**p.to_dict(), name: value})")

    def to_dict(self) -> "Dict[str, float]":
        """The parameters by code name, ready for ``eval(..., **p.to_dict())``."""
        return {name: getattr(self, name) for name in PARAM_NAMES}

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Params) and self.to_dict() == other.to_dict()

    def __hash__(self) -> int:
        return hash(tuple(self.to_dict().values()))

    def __repr__(self) -> str:
        return "Params(" + ", ".join(f"{k}={v!r}" for k, v in self.to_dict().items()) + ")"


class Profile(_Mapping):
    """One flow's profile across the gap or depth, as ``granshear profile`` prints it.

    ``columns`` maps ``z``, ``phi`` (φ), ``gap`` (u = φM − φ, exact where φ rounds to φM;
    absent for μ(I)'s flows), ``velocity`` (V, √(gD)), ``tau_xz`` and ``tau_zz`` (ρgD) to
    float64 arrays; ``meta`` is the CLI's ``meta`` object (``profile --format json``):
    ``flow``, ``method``, ``velocity_error`` (an estimate of the largest absolute error of
    V), ``evaluations``, ``warnings``, ``params``, ``inputs``, ``closure`` (``{"kind":
    "paper"}``, ``{"kind": "linear-friction", "mu_loose", "mu_dense"}`` or ``None``),
    ``points``, ``depth`` (the heap only) and ``schema_version``. ``p["velocity"]`` is
    ``p.columns["velocity"]``.
    """

    def __init__(self, columns: "Dict[str, Any]", meta: "Dict[str, Any]") -> None:
        self.columns = columns
        self.meta = meta

    def __getitem__(self, name: str) -> "Any":
        return self.columns[name]

    def __iter__(self) -> "Iterator[str]":
        return iter(self.columns)

    def __len__(self) -> int:
        return len(self.columns)

    def __repr__(self) -> str:
        n = len(self.columns.get("z", ()))
        return f"Profile({self.meta.get('flow')!r}, {n} points, columns={list(self.columns)})"

    def _repr_html_(self) -> str:
        """The meta and the first and last rows, for Jupyter."""
        names = list(self.columns)
        n = len(self.columns.get("z", ()))
        shown = list(range(min(n, 5))) + [k for k in range(max(5, n - 3), n)]
        rows = [[self.columns[c][k] for c in names] for k in shown]
        if n > 8:
            rows.insert(5, ["…"] * len(names))
        meta = {k: v for k, v in self.meta.items() if k not in ("warnings", "params")}
        info = ", ".join(f"{_html.escape(str(k))} = {_cell(v)}" for k, v in meta.items())
        warned = "".join(f"<li>{_html.escape(w)}</li>" for w in self.meta.get("warnings", []))
        return (
            f"<p><b>profile {_html.escape(str(self.meta.get('flow')))}</b>, {n} points ({info})</p>"
            + (f"<ul>{warned}</ul>" if warned else "")
            + _table(names, rows)
        )

    def to_pandas(self) -> "Any":
        """A ``pandas.DataFrame`` of the columns, with ``meta`` in ``DataFrame.attrs``."""
        try:
            import pandas
        except ImportError as error:  # pragma: no cover - depends on the environment
            raise ImportError("Profile.to_pandas() needs pandas: pip install pandas") from error
        frame = pandas.DataFrame({name: column for name, column in self.columns.items()})
        frame.attrs.update(self.meta)
        return frame

    @classmethod
    def from_pandas(cls, frame: "Any") -> "Profile":
        """The profile back from ``to_pandas()``'s frame (columns and ``attrs``)."""
        columns = {name: frame[name].to_numpy(dtype="float64") for name in frame.columns}
        return cls(columns, dict(frame.attrs))


def profile(
    flow: str,
    *,
    closure: "Optional[str]" = None,
    mu_loose: "Optional[float]" = None,
    points: "Optional[int]" = None,
    depth: "Optional[float]" = None,
    theta: "Optional[float]" = None,
    z: "Optional[float]" = None,
    h: "Optional[float]" = None,
    vs: "Optional[float]" = None,
    phi0: "Optional[float]" = None,
    s: "Optional[float]" = None,
    p: "Optional[float]" = None,
    phi_w: "Optional[float]" = None,
    q: "Optional[float]" = None,
    phi_top: "Optional[float]" = None,
    inertial_number: "Optional[float]" = None,
    half_width: "Optional[float]" = None,
    phi_m: "Optional[float]" = None,
    phi_max: "Optional[float]" = None,
    f0: "Optional[float]" = None,
    mu_t0: "Optional[float]" = None,
    mu: "Optional[float]" = None,
    dilatancy: "Optional[float]" = None,
    mu_s: "Optional[float]" = None,
    mu_2: "Optional[float]" = None,
    i0: "Optional[float]" = None,
    phi: "Optional[float]" = None,
    ngf_a: "Optional[float]" = None,
    ngf_form: "Optional[str]" = None,
    ngf_wall: "Optional[str]" = None,
    **other: "Any",
) -> Profile:
    """The profile of ``flow`` (a flow of ``granshear profile``: heap, plate, plane,
    gravity, chute, μ(I)'s ``mui-`` and NGF's ``ngf-`` flows, which have no gap column); an unknown flow's
    ``ValueError`` lists them all. Same as ``granshear profile FLOW --format json``, through
    the same request layer.

    Keywords (scalars, by code name; θ in degrees): the flow's inputs; the parameters of its
    model (the paper's ``phi_m``, ``phi_max``, ``f0``, ``mu_t0``, ``mu``, ``dilatancy``, or
    μ(I)'s ``mu_s``, ``mu_2``, ``i0``, ``phi``, with NGF's ``ngf_a``, ``ngf_form`` and,
    between walls, ``ngf_wall`` for the ``ngf-`` flows; the other model's are refused);
    ``closure`` / ``mu_loose`` as in ``eval``; ``points`` (default ``DEFAULT_POINTS``) and
    ``depth``, the heap's extent in units of L(θ) (default ``DEFAULT_HEAP_DEPTH``).

    >>> import granshear
    >>> p = granshear.profile("heap", theta=25.0, points=11)
    >>> p.meta["closure"], p.meta["points"], p.meta["depth"]
    ({'kind': 'paper'}, 11, 5.0)
    """
    given = {k: v for k, v in locals().items() if k not in ("flow", "other") and v is not None}
    columns, meta = _core._profile(flow, **given, **other)
    return Profile(columns, meta)


def quantities() -> "List[Dict[str, Any]]":
    """Every quantity, as ``granshear quantities --json`` lists them: ``name``, ``flow``,
    ``model`` (``paper``, ``mu(I)`` or ``data``), ``inputs`` (code names), ``unit`` (``D``,
    ``√(gD)``, ``D√(gD)``, ``ρgD``, ``√(g/D)``, ``1`` or ``deg``), ``summary``,
    ``closed_form`` and ``general_path``."""
    return _core.quantities()


class VerifyReport(_Sequence):
    """The verification table, as ``granshear verify --json`` gives it: a sequence of rows
    (dicts with ``label``, ``statement``, ``route``, ``computed``, ``status``, ``holds``,
    ``expected_to_hold``), with ``params`` (the parameters checked), ``failures`` (rows
    expected to hold that do not) and ``schema_version``. Renders as the CLI's Markdown
    table in Jupyter."""

    def __init__(self, raw: "Dict[str, Any]", markdown: str) -> None:
        self.rows: "List[Dict[str, Any]]" = list(raw["rows"])
        self.params: "Dict[str, float]" = dict(raw["params"])
        self.failures: int = raw["failures"]
        self.schema_version: int = raw["schema_version"]
        self._markdown = markdown

    def __getitem__(self, index: "Any") -> "Any":
        return self.rows[index]

    def __len__(self) -> int:
        return len(self.rows)

    def to_dict(self) -> "Dict[str, Any]":
        """The CLI's JSON object: params, rows, failures, schema_version."""
        return {
            "params": dict(self.params),
            "rows": [dict(r) for r in self.rows],
            "failures": self.failures,
            "schema_version": self.schema_version,
        }

    def __repr__(self) -> str:
        return f"VerifyReport({len(self.rows)} rows, {self.failures} failures)"

    def _repr_markdown_(self) -> str:
        return self._markdown

    def _repr_html_(self) -> str:
        rows = [[f"{r['label']}: {r['statement']}", f"{r['route']}: {r['computed']}", r["status"]] for r in self.rows]
        summary = f"<p><b>verify</b>: {len(self.rows)} checks, {self.failures} failures</p>"
        return summary + _table(["statement", "we computed", "status"], rows)


def verify(
    *,
    phi_m: "Optional[float]" = None,
    phi_max: "Optional[float]" = None,
    f0: "Optional[float]" = None,
    mu_t0: "Optional[float]" = None,
    mu: "Optional[float]" = None,
    dilatancy: "Optional[float]" = None,
    **other: "Any",
) -> VerifyReport:
    """The rows of ``granshear verify`` under the paper's parameters ``params`` (code names:
    ``phi_m``, ``phi_max``, ``f0``, ``mu_t0``, ``mu``, ``dilatancy``; the defaults for the
    rest). Inputs, closures and μ(I)'s parameters are refused (``ValueError``): the report
    checks the paper's closure.

    >>> import granshear
    >>> report = granshear.verify(mu=0.5)
    >>> report.params["mu"], report.failures
    (0.5, 0)
    """
    given = {k: v for k, v in locals().items() if k != "other" and v is not None}
    raw, markdown = _core._verify(**given, **other)
    return VerifyReport(raw, markdown)


def scene(path: str, out: str = ".") -> "List[str]":
    """Computes one scene (TOML) and writes its SVG and CSV into ``out``; the paths written."""
    return _core.scene(str(path), str(out))


def reproduce(out: str = "reports", scenes: str = "reports/scenes") -> "List[str]":
    """Every scene of ``scenes`` into ``out``, with REPORT.md; the paths written."""
    return _core.reproduce(str(out), str(scenes))


class FitResult(_Mapping):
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

    def __init__(self, raw: "Dict[str, Any]") -> None:
        self.names: "List[str]" = list(raw["names"])
        self.values: "Dict[str, float]" = dict(zip(self.names, raw["values"]))
        self.standard_errors: "Dict[str, float]" = dict(zip(self.names, raw["standard_errors"]))
        self.correlation = raw["correlation"]
        self.chi2: float = raw["chi2"]
        self.dof: int = raw["dof"]
        self.reduced_chi2: float = raw["reduced_chi2"]
        self.residual_rms: float = raw["residual_rms"]
        self.weighted: bool = raw["weighted"]
        self.iterations: int = raw["iterations"]
        self.evaluations: int = raw["evaluations"]
        self.termination: str = raw["termination"]
        self.warnings: "List[str]" = list(raw["warnings"])

    def __getitem__(self, name: str) -> "Any":
        if name not in self._FIELDS:
            raise KeyError(name)
        return getattr(self, name)

    def __iter__(self) -> "Iterator[str]":
        return iter(self._FIELDS)

    def __len__(self) -> int:
        return len(self._FIELDS)

    def to_dict(self) -> "Dict[str, Any]":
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

    def _repr_html_(self) -> str:
        """The fitted values with their standard errors, and the goodness of fit, for Jupyter."""
        rows = [[n, self.values[n], self.standard_errors[n]] for n in self.names]
        goodness = (
            f"χ² = {self.chi2:.6g}, ν = {self.dof}, χ²/ν = {self.reduced_chi2:.6g}, "
            f"rms residual = {self.residual_rms:.6g}; {self.iterations} iterations, "
            f"{self.evaluations} evaluations; {self.termination}"
        )
        warned = "".join(f"<li>{_html.escape(w)}</li>" for w in self.warnings)
        return (
            "<p><b>fit</b></p>"
            + _table(["parameter", "value", "standard error"], rows)
            + f"<p>{_html.escape(goodness)}</p>"
            + (f"<ul>{warned}</ul>" if warned else "")
        )


def _row_labels(data: "Any") -> "Optional[List[str]]":
    """A DataFrame's index labels, as messages about a row name them (None for a mapping)."""
    if isinstance(data, _Mapping) or not hasattr(data, "index"):
        return None
    return [str(label) for label in data.index]


def _data_columns(data: "Any", sigma: "Any") -> "List[Any]":
    """(name, 1-D float64 array) of each column of a DataFrame or a mapping of arrays."""
    import numpy as np

    if isinstance(data, _Mapping):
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
    quantity: "Optional[str]",
    data: "Any",
    *,
    free: "Union[str, List[str]]",
    start: "Optional[Dict[str, float]]" = None,
    sigma: "Any" = None,
    profile: "Optional[str]" = None,
    column: "Optional[str]" = None,
    **fixed_and_options: "Any",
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
    (θ in degrees) and, as in ``eval``, ``closure``, ``mu_loose`` and ``method``; all go
    through the request layer's names, as the CLI's flags do.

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
        labels=_row_labels(data),
        start=starts,
        profile=profile,
        column=column,
        **fixed_and_options,
    )
    return FitResult(raw)
