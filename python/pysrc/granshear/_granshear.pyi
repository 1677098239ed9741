"""Type stubs of the Rust extension behind `granshear` (import `granshear`, not this module)."""

from typing import Any, Dict, List, Literal, Optional, Sequence, Tuple, Union, overload

import numpy as np
import numpy.typing as npt

ArrayLike = Union[float, int, Sequence[float], npt.NDArray[np.floating[Any]], npt.NDArray[np.integer[Any]]]

__version__: str
PARAM_NAMES: List[str]
MU_I_PARAM_NAMES: List[str]
INPUT_NAMES: List[str]
NAMES: List[str]
DEFAULT_HEAP_DEPTH: float
DEFAULT_POINTS: int
SCHEMA_VERSION: int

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
    theta: ArrayLike = ...,
    z: ArrayLike = ...,
    h: ArrayLike = ...,
    vs: ArrayLike = ...,
    phi0: ArrayLike = ...,
    s: ArrayLike = ...,
    p: ArrayLike = ...,
    phi_w: ArrayLike = ...,
    q: ArrayLike = ...,
    phi_top: ArrayLike = ...,
    inertial_number: ArrayLike = ...,
    half_width: ArrayLike = ...,
    phi_m: ArrayLike = ...,
    phi_max: ArrayLike = ...,
    f0: ArrayLike = ...,
    mu_t0: ArrayLike = ...,
    mu: ArrayLike = ...,
    dilatancy: ArrayLike = ...,
    mu_s: ArrayLike = ...,
    mu_2: ArrayLike = ...,
    i0: ArrayLike = ...,
    phi: ArrayLike = ...,
    ngf_a: float = ...,
    ngf_form: Optional[Literal["steady", "dynamic"]] = None,
    ngf_wall: Optional[Literal["neumann", "dirichlet"]] = None,
) -> Union[float, npt.NDArray[np.float64]]:
    """One quantity of ``granshear quantities``, over NumPy-broadcast inputs and parameters.

    Every keyword is resolved by the library's request layer (``granshear::api::Name``),
    as the CLI's flags are. Inputs (each quantity reads only its own; any other is a
    ``ValueError``): ``theta`` θ (degrees), ``z`` (D), ``h`` (D), ``vs`` Vs (√(gD)),
    ``phi0`` φ0, ``s`` S (ρgD), ``p`` P (ρgD), ``phi_w`` φw, ``q`` Q (D√(gD)), ``phi_top``
    φ(0), ``inertial_number`` I, ``half_width`` W (D). The paper's parameters: ``phi_m`` φm,
    ``phi_max`` φM, ``f0`` F0, ``mu_t0`` μT0, ``mu`` μ, ``dilatancy`` μN/μT (defaults:
    ``granshear.Params()``); μ(I)'s (the ``mui-`` quantities): ``mu_s`` μs, ``mu_2`` μ2,
    ``i0`` I0, ``phi`` φ (also the local law of the ``ngf-`` quantities, which read the
    nonlocal amplitude ``ngf_a`` A, ``ngf_form``, ``"steady"`` or ``"dynamic"``, and,
    between walls (``ngf-gravity-``, ``ngf-chute-``), ``ngf_wall``, ``"neumann"`` or
    ``"dirichlet"``, as scalars). The parameters of the other model are refused (``ValueError``).

    ``method``: ``"analytic"`` (closed forms of the paper's closure where they exist, the
    default) or ``"numeric"`` (the general path). ``closure``: ``"paper"`` (constant μ) or
    ``"linear-friction"`` with ``mu_loose`` = μ(φm) (μ linear up to μ(φM) = ``mu``);
    ``mu_loose`` alone selects it.

    Returns a ``float`` when every argument is a scalar, else a float64 array of the
    broadcast shape, NaN exactly where the quantity does not exist (the CLI's ``null``).
    Angles are returned in degrees. With ``full=True``: a dict with ``value``, ``unit``
    (the CLI's), ``error_estimate`` (NaN where the method gives none), ``exists`` (bool),
    ``method`` (one string, or an object array if elements differ) and ``warnings`` (a
    list of messages for scalars, of ``(index, message)`` for arrays).

    Raises ``ValueError`` with the CLI's one-line message (and the first offending
    element's index for arrays) for invalid input, ``TypeError`` for an unknown keyword,
    ``ConvergenceError`` when a method does not converge, ``KeyboardInterrupt`` on Ctrl-C
    (checked between chunks of ≤ ~50 ms); validity warnings go through ``warnings`` as one
    ``GranshearWarning`` per call at the caller's line. Element-wise loops run with the
    GIL released. Scalar calls and ``full=True`` are one library evaluation per element,
    the CLI's bits; plain array calls of ``heap-flux``, ``heap-thickness`` and
    ``heap-surface-velocity`` (one parameter set) take a batch kernel with θmin, θmax in
    double-double, within 1e-14 relative of those (a few ulps of exact).
    """
@overload
def eval(
    quantity: str,
    *,
    method: Optional[Literal["analytic", "numeric"]] = None,
    closure: Optional[Literal["paper", "linear-friction"]] = None,
    mu_loose: Optional[float] = None,
    full: Literal[True],
    theta: ArrayLike = ...,
    z: ArrayLike = ...,
    h: ArrayLike = ...,
    vs: ArrayLike = ...,
    phi0: ArrayLike = ...,
    s: ArrayLike = ...,
    p: ArrayLike = ...,
    phi_w: ArrayLike = ...,
    q: ArrayLike = ...,
    phi_top: ArrayLike = ...,
    inertial_number: ArrayLike = ...,
    half_width: ArrayLike = ...,
    phi_m: ArrayLike = ...,
    phi_max: ArrayLike = ...,
    f0: ArrayLike = ...,
    mu_t0: ArrayLike = ...,
    mu: ArrayLike = ...,
    dilatancy: ArrayLike = ...,
    mu_s: ArrayLike = ...,
    mu_2: ArrayLike = ...,
    i0: ArrayLike = ...,
    phi: ArrayLike = ...,
    ngf_a: float = ...,
    ngf_form: Optional[Literal["steady", "dynamic"]] = None,
    ngf_wall: Optional[Literal["neumann", "dirichlet"]] = None,
) -> Dict[str, Any]: ...

def _profile(
    flow: str,
    *,
    closure: Optional[Literal["paper", "linear-friction"]] = None,
    mu_loose: Optional[float] = None,
    points: Optional[int] = None,
    depth: Optional[float] = None,
    theta: float = ...,
    z: float = ...,
    h: float = ...,
    vs: float = ...,
    phi0: float = ...,
    s: float = ...,
    p: float = ...,
    phi_w: float = ...,
    q: float = ...,
    phi_top: float = ...,
    inertial_number: float = ...,
    half_width: float = ...,
    phi_m: float = ...,
    phi_max: float = ...,
    f0: float = ...,
    mu_t0: float = ...,
    mu: float = ...,
    dilatancy: float = ...,
    mu_s: float = ...,
    mu_2: float = ...,
    i0: float = ...,
    phi: float = ...,
    ngf_a: float = ...,
    ngf_form: Optional[Literal["steady", "dynamic"]] = None,
    ngf_wall: Optional[Literal["neumann", "dirichlet"]] = None,
) -> Tuple[Dict[str, npt.NDArray[np.float64]], Dict[str, Any]]:
    """(columns, meta) of one flow's profile; use ``granshear.profile``."""

def fit(
    quantity: Optional[str],
    columns: List[Tuple[str, npt.NDArray[np.float64]]],
    *,
    free: List[str],
    start: Optional[List[Tuple[str, float]]] = None,
    profile: Optional[str] = None,
    column: Optional[str] = None,
    labels: Optional[List[str]] = None,
    method: Optional[Literal["analytic", "numeric"]] = None,
    closure: Optional[Literal["paper", "linear-friction"]] = None,
    mu_loose: Optional[float] = None,
    theta: float = ...,
    z: float = ...,
    h: float = ...,
    vs: float = ...,
    phi0: float = ...,
    s: float = ...,
    p: float = ...,
    phi_w: float = ...,
    q: float = ...,
    phi_top: float = ...,
    inertial_number: float = ...,
    half_width: float = ...,
    phi_m: float = ...,
    phi_max: float = ...,
    f0: float = ...,
    mu_t0: float = ...,
    mu: float = ...,
    dilatancy: float = ...,
) -> Dict[str, Any]:
    """The raw result of one fit (names, values, standard_errors, correlation, chi2, dof,
    reduced_chi2, residual_rms, weighted, iterations, evaluations, termination, warnings);
    use ``granshear.fit``, which takes a DataFrame or a dict of arrays."""

def quantities() -> List[Dict[str, Any]]: ...
def _verify(
    *,
    phi_m: float = ...,
    phi_max: float = ...,
    f0: float = ...,
    mu_t0: float = ...,
    mu: float = ...,
    dilatancy: float = ...,
) -> Tuple[Dict[str, Any], str]: ...
def scene(path: str, out: str) -> List[str]: ...
def reproduce(out: str, scenes: str) -> List[str]: ...
def default_params() -> Dict[str, float]: ...
def validate_params(
    *,
    phi_m: float = ...,
    phi_max: float = ...,
    f0: float = ...,
    mu_t0: float = ...,
    mu: float = ...,
    dilatancy: float = ...,
) -> Dict[str, float]: ...
