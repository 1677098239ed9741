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

from typing import Any, Dict, Iterator, List, Mapping, Optional

from . import _granshear as _core
from ._granshear import ConvergenceError, GranshearWarning, eval

__all__ = [
    "ConvergenceError",
    "GranshearWarning",
    "Params",
    "Profile",
    "eval",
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
    """The profile of ``flow`` (heap, plate, plane, gravity, chute) at ``points`` points.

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
