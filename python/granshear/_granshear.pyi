"""Type stubs of the Rust extension behind `granshear` (import `granshear`, not this module)."""

from typing import Any, Dict, List, Literal, Optional, Sequence, Tuple, Union, overload

import numpy as np
import numpy.typing as npt

ArrayLike = Union[float, int, Sequence[float], npt.NDArray[np.floating[Any]], npt.NDArray[np.integer[Any]]]

PARAM_NAMES: List[str]
INPUT_NAMES: List[str]

class ConvergenceError(RuntimeError):
    """A numerical method did not converge (or found no bracket) for these inputs."""

class GranshearWarning(UserWarning):
    """A validity warning, e.g. a compaction outside the dense range (φm, φM)."""

@overload
def eval(
    quantity: str,
    *,
    method: Optional[Literal["analytic", "numeric"]] = None,
    closure: Optional[Literal["paper", "linear-friction"]] = None,
    mu_loose: Optional[float] = None,
    full: Literal[False] = False,
    **inputs_and_params: ArrayLike,
) -> Union[float, npt.NDArray[np.float64]]: ...
@overload
def eval(
    quantity: str,
    *,
    method: Optional[Literal["analytic", "numeric"]] = None,
    closure: Optional[Literal["paper", "linear-friction"]] = None,
    mu_loose: Optional[float] = None,
    full: Literal[True],
    **inputs_and_params: ArrayLike,
) -> Dict[str, Any]: ...
def eval(
    quantity: str,
    *,
    method: Optional[Literal["analytic", "numeric"]] = None,
    closure: Optional[Literal["paper", "linear-friction"]] = None,
    mu_loose: Optional[float] = None,
    full: bool = False,
    **inputs_and_params: ArrayLike,
) -> Any:
    """One quantity of ``granshear quantities``, over NumPy-broadcast inputs and parameters.

    Inputs (code names; each quantity reads only its own, any other is a ``ValueError``):
    ``theta`` θ (degrees), ``z`` (D), ``h`` (D), ``vs`` Vs (√(gD)), ``phi0`` φ0, ``s`` S
    (ρgD), ``p`` P (ρgD), ``phi_w`` φw, ``q`` Q (D√(gD)), ``phi_top`` φ(0). Parameters:
    ``phi_m`` φm, ``phi_max`` φM, ``f0`` F0, ``mu_t0`` μT0, ``mu`` μ, ``dilatancy`` μN/μT
    (defaults: ``granshear.Params()``).

    ``method``: ``"analytic"`` (closed forms of the paper's closure where they exist, the
    default) or ``"numeric"`` (the general path). ``closure``: ``"paper"`` (constant μ) or
    ``"linear-friction"`` with ``mu_loose`` = μ(φm) (μ linear up to μ(φM) = ``mu``).

    Returns a ``float`` when every argument is a scalar, else a float64 array of the
    broadcast shape, NaN exactly where the quantity does not exist (the CLI's ``null``).
    Angles are returned in degrees. With ``full=True``: a dict with ``value``,
    ``error_estimate`` (NaN where the method gives none), ``exists`` (bool), ``method``
    (one string, or an object array if elements differ) and ``warnings`` (a list of
    messages for scalars, of ``(index, message)`` for arrays).

    Raises ``ValueError`` with the CLI's one-line message (and the first offending
    element's index for arrays) for invalid input, ``ConvergenceError`` when a method does
    not converge; validity warnings go through ``warnings`` as ``GranshearWarning``.
    Element-wise loops run with the GIL released. Scalar calls and ``full=True`` are one
    library evaluation per element, the CLI's bits; plain array calls of ``heap-flux``,
    ``heap-thickness`` and ``heap-surface-velocity`` (one parameter set) take a batch kernel
    with θmin, θmax in double-double, within 1e-14 relative of those (a few ulps of exact).
    """

def profile(
    flow: str,
    *,
    points: int = 101,
    depth: Optional[float] = None,
    closure: Optional[str] = None,
    mu_loose: Optional[float] = None,
    **inputs_and_params: float,
) -> Tuple[Dict[str, npt.NDArray[np.float64]], Dict[str, Any]]:
    """(columns, meta) of one flow's profile; use ``granshear.profile``."""

def fit(
    quantity: Optional[str],
    columns: List[Tuple[str, npt.NDArray[np.float64]]],
    *,
    free: List[str],
    start: Optional[List[Tuple[str, float]]] = None,
    closure: Optional[str] = None,
    mu_loose: Optional[float] = None,
    method: Optional[str] = None,
    profile: Optional[str] = None,
    column: Optional[str] = None,
    **fixed: float,
) -> Dict[str, Any]:
    """The raw result of one fit (names, values, standard_errors, correlation, chi2, dof,
    reduced_chi2, residual_rms, weighted, iterations, evaluations, termination, warnings);
    use ``granshear.fit``, which takes a DataFrame or a dict of arrays."""

def quantities() -> List[Dict[str, Any]]: ...
def verify() -> List[Dict[str, Any]]: ...
def scene(path: str, out: str) -> List[str]: ...
def reproduce(out: str, scenes: str) -> List[str]: ...
def default_params() -> Dict[str, float]: ...
def validate_params(phi_m: float, phi_max: float, f0: float, mu_t0: float, mu: float, dilatancy: float) -> None: ...
