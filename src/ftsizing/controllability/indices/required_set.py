r"""The required-set index λ: how many times a required set R fits about u0 in the attainable set.

.. math::

    \lambda(u_0; R) = \sup\{\lambda : u_0 + \lambda R \subset A\}, \qquad
    \lambda \ge 1 \iff \text{the requirement is met},

with A eq 33's attainable set (the union of its branch zonotopes Z_β,
:func:`~ftsizing.controllability.exact_index.branch_sets`) and R a required set of
:mod:`ftsizing.model.required_sets` (a box or an ellipsoid of effort increments,
physical units). λ is a ratio of two efforts on each axis, so it does not depend on
the unit of any axis (rescaling axis i multiplies row i of the model, u0_i and R's
extents on axis i by the same factor and leaves the set inclusion unchanged), unlike
the ball indices, whose radius mixes N and N·m.

Closed form on a convex branch
------------------------------
A convex set Z contains ``u0 + λR`` (λ ≥ 0) iff its support function dominates,
:math:`\xi^\top u_0 + \lambda h_R(\xi) \le h_Z(\xi)` for every direction ξ; for a
zonotope with facets :math:`\xi_f^\top x \le d_f` it is enough to check the facet
normals. Hence, per branch,

.. math::

    \lambda_\beta = \min_f \frac{d_f - \xi_f^\top u_0}{h_R(\xi_f)} \qquad (1)

(h_R > 0: R holds 0 in its interior). When u0 lies outside Z_β some numerator is
negative and (1) is negative: then −λ_β is the smallest μ ≥ 0 such that u0 − μR
meets *every facet's half-space* (each facet separately), a lower bound on the
R-gauge distance from u0 to Z_β, exact when the nearest point lies on one facet. (1)
is continuous in u0 and in the model, Lipschitz in u0 with constant
max_f 1/h_R(ξ_f), and its gradient is that of its active facet f*:

.. math::

    \frac{\partial\lambda}{\partial u_0} = -\frac{\xi_{f^*}}{h_R(\xi_{f^*})},\quad
    \frac{\partial\lambda}{\partial B_{l,j}} = \frac{\xi_{f^*}\,\delta^*_j}{h_R},\quad
    \frac{\partial\lambda}{\partial B_{nl,j}} = \frac{\xi_{f^*}\,|\delta^*_j|}{h_R},\quad
    \frac{\partial\lambda}{\partial \upsilon_j} = \frac{[\xi_{f^*}^\top a_j]_+}{h_R},\quad
    \frac{\partial\lambda}{\partial \ell_j} = \frac{[\xi_{f^*}^\top a_j]_-}{h_R}

(envelope theorem on :math:`\lambda = \min_{\lVert\xi\rVert = 1}(h_Z(\xi) - \xi^\top u_0)/h_R(\xi)`,
with δ* the efforts of the touching point :math:`u_0 + \lambda r^*` on the facet,
r* R's support point in ξ_{f*}, and a_j column j's arm on the branch). The columns
off the facet's plane sit at the limit ξ picks; those in it (its own, and any
coincident partner) represent the touching point exactly, within their limits when it
lies on the face (λ ≥ 0), past them when only on the plane (λ < 0).

The nonlinear set
-----------------
On the union, :math:`\lambda = \inf_{r\in\partial R} t_{exit}(r)` with t_exit the
first exit of the ray u0 + t r from A (R is star-shaped about 0). The upper bound U is
the smallest exit over R's vertices, the support points of every branch's facets, a
deterministic dense set of directions on ∂R and a pattern search from the best. The
value is the certified lower bound L: u0 + L R is proved inside the union, for a box R by
subtracting the branches from it one at a time along their facets
(:func:`~ftsizing.controllability.union_cover.box_in_union`, exact up to a tolerance),
for an ellipsoid by splitting R into boxes that each fit one branch (:func:`covers_union`).
L is tried at U(1 − rtol/2); a point of u0 + L R outside the union is a witness whose ray
lowers U, and the certificate is tried again. For a box R the bracket closes to ``rtol``
(``exact``); where it does not (an ellipsoid, or the certificate's budget spent) [L, U]
is reported and verdicts use L. A model without even terms has one branch: L = U.

The binding axes are those carrying a share of at least :data:`BINDING_SHARE` of
:math:`h_R(\xi_{f^*}) = \sum_i \max(b_i\xi_i, -a_i\xi_i)`, with the side of R they bind on
("N+": the positive yaw demand).

The index reads its required set from :func:`requiring` (a scenario's
``required_set:`` section is entered there by the studies).
"""

from __future__ import annotations

import contextlib
import contextvars
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field

import numpy as np

from ftsizing.controllability.exact_index import ExactIndexGradient, branch_sets
from ftsizing.controllability.exact_kernel import branch_zonotopes
from ftsizing.controllability.indices.registry import IndexDefinition, IndexMaximum, get_index
from ftsizing.controllability.least_squares import bvls
from ftsizing.controllability.union_cover import box_in_union
from ftsizing.io.errors import InputError
from ftsizing.model.required_sets import RequiredSet

__all__ = [
    "BINDING_SHARE",
    "REQUIRED_SET",
    "AxisMargin",
    "RequiredSetIndex",
    "SetIndexDefinition",
    "active_required_set",
    "axis_margins",
    "branch_halfspaces",
    "covers_union",
    "first_exits",
    "is_set_index",
    "required_set_gradient",
    "required_set_index",
    "requiring",
    "study_required_set",
]

#: An axis binds when it carries at least this share of h_R at the binding facet.
BINDING_SHARE = 0.1
#: Directions on ∂R tried for the upper bound, besides vertices and support points.
DENSE_DIRECTIONS = 256
#: The narrowest piece (relative to R on its widest axis) the union certificate splits.
MIN_PIECE = 1.0 / 64
#: Facets per branch whose support points are tried (those of smallest eq (1) ratio).
SUPPORT_FACETS = 8

_ACTIVE: contextvars.ContextVar[RequiredSet | None] = contextvars.ContextVar("required_set", default=None)


@contextlib.contextmanager
def requiring(required: RequiredSet | None) -> Iterator[RequiredSet | None]:
    """Make ``required`` the set the ``required_set`` index measures, inside the block.

    The set stays in force in the nested calls (:func:`ftsizing.assess`,
    :func:`ftsizing.size_case`), which see arrays only; it is a context variable, so
    threads and tasks each see their own. The studies enter a scenario's
    ``required_set:`` section here, and the MDAO boxes their ``required_set`` option
    around their own evaluations only.

    Parameters
    ----------
    required : RequiredSet or None
        The set (None: leave the one in force).

    Yields
    ------
    RequiredSet or None
        ``required``.

    References
    ----------
    Durham, the required moment set; Zhang, Söpper, Holzapfel and Zhang, Aerospace 11(12):990,
    2024 (a required set covered by the attainable set); docs/required_sets.md.

    Examples
    --------
    >>> import numpy as np
    >>> import ftsizing as fts
    >>> from ftsizing.model.required_sets import RequiredSet
    >>> R = RequiredSet(("X", "Z"), "box", np.array([1.0, 2.0]), np.array([1.0, 4.0]))
    >>> with fts.requiring(R) as active:
    ...     active.axes
    ('X', 'Z')
    """
    if required is None:
        yield None
        return
    token = _ACTIVE.set(required)
    try:
        yield required
    finally:
        _ACTIVE.reset(token)


def active_required_set(n: int | None = None) -> RequiredSet:
    """The required set in force (:func:`requiring`), checked against ``n`` axes.

    Parameters
    ----------
    n : int, optional
        The number of authority axes of the model it is used on.

    Returns
    -------
    RequiredSet

    Raises
    ------
    InputError
        None in force, or one on another number of axes (field ``required_set``).
    """
    req = _ACTIVE.get()
    if req is None:
        raise InputError(
            "the required_set index needs a required set: give the scenario a required_set: "
            "section (or call inside ftsizing.requiring(...))",
            field="required_set",
        )
    if n is not None and len(req.axes) != n:
        raise InputError(
            f"the required set is on {len(req.axes)} axes ({', '.join(req.axes)}), the model on {n}",
            field="required_set",
        )
    return req


def is_set_index(index) -> bool:
    """Whether the registered index ``index`` measures a required set (it reads one in force).

    Parameters
    ----------
    index : str or IndexDefinition
        A registered name or a record.

    Returns
    -------
    bool
        True for a :class:`SetIndexDefinition` (``required_set``).
    """
    return isinstance(get_index(index), SetIndexDefinition)


def study_required_set(study, vehicle, condition: str | None = None) -> RequiredSet | None:
    """The required set a study asks of ``vehicle`` at ``condition``.

    Parameters
    ----------
    study : Scenario or object
        A study (anything without ``required_set_for`` has no set).
    vehicle : Vehicle
        The vehicle at the condition.
    condition : str, optional
        The condition's name.

    Returns
    -------
    RequiredSet or None
        None when the study has no ``required_set:`` section.
    """
    of = getattr(study, "required_set_for", None)
    return None if of is None else of(vehicle, condition)


# ------------------------------------------------------------------ geometry
@dataclass(frozen=True)
class _Branch:
    pattern: tuple[int, ...]
    normals: np.ndarray  # (F, n) unit outward
    offsets: np.ndarray  # (F,)
    columns: tuple[tuple[int, ...], ...]  # facet columns per facet
    arms: np.ndarray  # (n, m)
    lo: np.ndarray
    hi: np.ndarray


def branch_halfspaces(Bl, Bnl, lower, upper) -> list[_Branch]:
    """The full-dimensional branch zonotopes of eq 33's set in H-representation.

    Parameters
    ----------
    Bl, Bnl : array_like (n, m)
        Linear and even-term parts of the efforts.
    lower, upper : array_like (m,)
        Input limits.

    Returns
    -------
    list
        One record per branch with interior: unit outward ``normals`` and ``offsets``
        (ξ_f·x ≤ d_f), the ``columns`` spanning each facet, its ``pattern`` and its linear
        model (``arms``, ``lo``, ``hi``).
    """
    Bl, Bnl = np.asarray(Bl, float), np.asarray(Bnl, float)
    lower, upper = np.asarray(lower, float), np.asarray(upper, float)
    _, _, _, _, gmap, _, XI, H, FS, NF, full, *_ = branch_zonotopes(Bl, Bnl, lower, upper)
    models = branch_sets(Bl, Bnl, lower, upper)
    out = []
    for b, (pattern, arms, lo, hi) in enumerate(models):
        if not full[b]:
            continue
        nf = int(NF[b])
        gens = [set(FS[b, f][FS[b, f] >= 0].tolist()) for f in range(nf)]
        cols = tuple(tuple(j for j in range(Bl.shape[1]) if gmap[b, j] in g) for g in gens)
        out.append(_Branch(pattern, XI[b, :nf].copy(), H[b, :nf].copy(), cols, arms, lo, hi))
    return out


def _tightest(br: _Branch, u0, req: RequiredSet) -> np.ndarray:
    """Normals of the :data:`SUPPORT_FACETS` facets of ``br`` with the smallest eq (1) ratio."""
    ratio = (br.offsets - br.normals @ u0) / req.support(br.normals)
    return br.normals[np.argsort(ratio)[:SUPPORT_FACETS]]


def _branch_lambda(br: _Branch, u0, req: RequiredSet) -> tuple[float, int]:
    """Eq (1) on one branch: (λ_β, its active facet)."""
    ratio = (br.offsets - br.normals @ u0) / req.support(br.normals)
    f = int(np.argmin(ratio))
    return float(ratio[f]), f


def _intervals(br: _Branch, u0, R, tol) -> tuple[np.ndarray, np.ndarray]:
    """{t : u0 + t r ∈ Z_β} as [lo, hi] for every row r of R (lo > hi: empty)."""
    a = br.normals @ R.T  # (F, D)
    s = (br.offsets - br.normals @ u0)[:, None]
    with np.errstate(divide="ignore", invalid="ignore"):
        t = s / a
    hi = np.min(np.where(a > tol, t, np.inf), axis=0)
    lo = np.max(np.where(a < -tol, t, -np.inf), axis=0)
    empty = np.any((np.abs(a) <= tol) & (s < -tol), axis=0)
    return np.where(empty, np.inf, lo), np.where(empty, -np.inf, hi)


def first_exits(branches, u0, R, tol) -> np.ndarray:
    """First t ≥ 0 where u0 + t r leaves the union of ``branches``, per row r of R (0: u0 outside).

    Per branch the ray meets Z_β in an interval; the exit is the end of the chain of
    overlapping intervals that starts at t = 0.

    Parameters
    ----------
    branches : list
        :func:`branch_halfspaces`.
    u0 : ndarray (n,)
        The ray's origin.
    R : array_like (k, n) or (n,)
        The directions.
    tol : float
        Absolute tolerance on the overlap of two intervals.

    Returns
    -------
    ndarray (k,)
    """
    R = np.atleast_2d(np.asarray(R, dtype=float))
    spans = [_intervals(br, u0, R, 1e-14) for br in branches]
    lo = np.array([s[0] for s in spans])  # (B, D)
    hi = np.array([s[1] for s in spans])
    start = np.any((lo <= tol) & (hi >= -tol), axis=0)
    reach = np.zeros(R.shape[0])
    for _ in range(len(branches)):
        ok = (lo <= reach + tol) & (hi > reach + tol)
        reach = np.maximum(reach, np.max(np.where(ok, hi, -np.inf), axis=0))
    return np.where(start, reach, 0.0)


def _boundary_directions(req: RequiredSet, count: int) -> np.ndarray:
    """Deterministic points of ∂R: samples of R (a box) or of a Gaussian (an ellipsoid) pushed out."""
    n = len(req.axes)
    rng = np.random.default_rng(20240990)
    if req.shape == "box":
        P = rng.uniform(-req.minus, req.plus, size=(count, n))
    else:
        P = rng.standard_normal((count, n)) * req.plus
    return _to_boundary(req, P)


# ------------------------------------------------------------------ the index
@dataclass(frozen=True)
class _Facet:
    columns: tuple[int, ...]


@dataclass(frozen=True)
class RequiredSetIndex:
    """Result of :func:`required_set_index`.

    Attributes
    ----------
    value : float
        λ: the certified lower bound L on the union (module docstring); ≥ 1: met.
    lower_bound, upper_bound : float
        The certified bracket (upper from the ray exits; equal when exact).
    exact : bool
        Whether the bracket is closed to ``rtol``.
    inside : bool
        Whether u0 lies in the attainable set.
    branch : tuple of int or None
        The branch holding u0 + λR (+1/-1 per V column), None with no full branch.
    normal : ndarray (n,)
        Outward unit normal of the binding facet.
    point : ndarray (n,)
        The touching point u0 + λ r*.
    support_point : ndarray (n,)
        r*, R's point that binds.
    shares : ndarray (n,)
        Each axis's share of h_R at the binding facet.
    binding_axes : tuple of str
        Axes with a share ≥ :data:`BINDING_SHARE`, largest first, with the side
        of R ('+' or '-') they bind on.
    facets : tuple
        The binding facet (its ``columns``), for the sizing's active constraints.
    required : RequiredSet
    """

    value: float
    lower_bound: float
    upper_bound: float
    exact: bool
    inside: bool
    branch: tuple[int, ...] | None
    normal: np.ndarray
    point: np.ndarray
    support_point: np.ndarray
    shares: np.ndarray
    binding_axes: tuple[str, ...]
    facets: tuple = field(default=(), repr=False)
    required: RequiredSet | None = field(default=None, repr=False)
    efforts: np.ndarray | None = field(default=None, repr=False)
    arms: np.ndarray | None = field(default=None, repr=False)

    @property
    def binding_axis(self) -> str:
        """The axis with the largest share (with its side), '' when none binds."""
        return self.binding_axes[0] if self.binding_axes else ""


def _arrays(Bl, Bnl, lower, upper, u0):
    Bl = np.asarray(Bl, dtype=float)
    Bnl = np.zeros_like(Bl) if Bnl is None else np.asarray(Bnl, dtype=float)
    arrs = [Bl, Bnl, *(np.asarray(a, dtype=float).ravel() for a in (lower, upper, u0))]
    n, m = Bl.shape
    if Bnl.shape != (n, m) or arrs[2].size != m or arrs[3].size != m or arrs[4].size != n:
        raise InputError(f"expected Bl, Bnl ({n}, {m}), limits ({m},) and u0 ({n},)", field="model")
    if not all(np.all(np.isfinite(a)) for a in arrs):
        raise InputError("the model holds NaN or inf", field="model")
    return arrs


def _binding(req: RequiredSet, xi) -> tuple[np.ndarray, tuple[str, ...]]:
    shares = req.axis_shares(xi)
    order = np.argsort(-shares, kind="stable")
    r = req.support_point(xi)
    axes = tuple(f"{req.axes[i]}{'+' if r[i] >= 0 else '-'}" for i in order if shares[i] >= BINDING_SHARE)
    return shares, axes


#: A column lies in a facet's plane when |ξ·a_j| is at most this fraction of |a_j|.
IN_PLANE = 1e-9


def _in_plane(br: _Branch, f: int) -> np.ndarray:
    """Columns lying in facet f's plane: its spanning columns, and any other with ξ·a_j = 0.

    Coincident effectors (coaxial rotors, identical or differing only on an axis ξ
    ignores) make several column subsets span one plane; the branch lists that face
    once per subset, and each subset leaves the others' columns in the plane too.
    """
    proj = br.normals[f] @ br.arms
    on = np.abs(proj) <= IN_PLANE * np.linalg.norm(br.arms, axis=0)
    on[list(br.columns[f])] = True
    return on


def _in_face_efforts(arms, lo, hi, target) -> np.ndarray:
    """Efforts of the in-plane columns with arms·δ = target, within [lo, hi] where possible.

    The minimum-norm step from mid-range; when it leaves the limits, the bounded
    least-squares solution (BVLS) if that reaches the target; else (the target off the
    face: u0 outside the set, λ < 0, where eq (1) is the facet plane's bound) the
    minimum-norm step itself, the exact representation the facet's derivative needs.
    """
    mid = 0.5 * (lo + hi)
    step, *_ = np.linalg.lstsq(arms, target - arms @ mid, rcond=None)
    delta = mid + step
    slack = 1e-12 * np.maximum(1.0, np.abs(hi - lo))
    if np.all(delta >= lo - slack) and np.all(delta <= hi + slack):
        return np.clip(delta, lo, hi)
    bounded = bvls(arms, target, lo, hi)
    miss = np.abs(arms @ bounded - target).max()
    return bounded if miss <= 1e-9 * max(1.0, float(np.abs(target).max())) else delta


def _facet_efforts(br: _Branch, f: int, point) -> np.ndarray:
    r"""δ* on branch ``br`` with arms·δ* = ``point``, a point of facet f's face.

    .. math::

        \delta^*_j = \begin{cases} \overline{\delta}_j & \xi^\top a_j > 0 \\
        \underline{\delta}_j & \xi^\top a_j < 0 \end{cases}, \qquad
        \sum_{j:\ \xi^\top a_j = 0} a_j \delta^*_j = x^* - \sum_{j:\ \xi^\top a_j \ne 0} a_j \delta^*_j

    (the face of a zonotope in direction ξ: the columns off its plane at the limit ξ
    picks, those in it free within their limits). The in-plane columns
    (:func:`_in_plane`) are solved within their limits (:func:`_in_face_efforts`), so
    arms·δ* = x*. With more in-plane columns than the plane's dimension the split is not
    unique; every split gives the same derivative along a change of the model that keeps
    the in-plane columns' dependence (a sizing factor K_j, or a geometry shared by
    coincident partners), the directions along which λ is differentiable there.
    """
    xi = br.normals[f]
    on = _in_plane(br, f)
    delta = np.where(xi @ br.arms > 0, br.hi, br.lo)
    if on.any():
        rest = point - br.arms[:, ~on] @ delta[~on]
        delta[on] = _in_face_efforts(br.arms[:, on], br.lo[on], br.hi[on], rest)
    return delta


def required_set_index(
    Bl,
    Bnl,
    lower,
    upper,
    u0,
    required: RequiredSet | None = None,
    *,
    rtol: float = 1e-6,
    directions: int = DENSE_DIRECTIONS,
) -> RequiredSetIndex:
    r"""λ, the largest scale with u0 + λR inside eq 33's attainable set (module docstring, eq 1).

    Parameters
    ----------
    Bl, Bnl : array_like (n, m)
        Linear and even-term parts of the efforts (``Bnl`` may be None).
    lower, upper : array_like (m,)
        Input limits, SI.
    u0 : array_like (n,)
        The trim effort R is measured about.
    required : RequiredSet, optional
        The required set (None: the one in force, :func:`requiring`).
    rtol : float
        Relative gap under which the bracket counts as closed (``exact``).
    directions : int
        Dense directions on ∂R tried for the upper bound.

    Returns
    -------
    RequiredSetIndex
    """
    Bl, Bnl, lower, upper, u0 = _arrays(Bl, Bnl, lower, upper, u0)
    n = Bl.shape[0]
    req = active_required_set(n) if required is None else required
    if len(req.axes) != n:
        raise InputError(
            f"the required set is on {len(req.axes)} axes, the model on {n}", field="required_set"
        )
    branches = branch_halfspaces(Bl, Bnl, lower, upper)
    zero = np.zeros(n)
    if not branches:
        return RequiredSetIndex(0.0, 0.0, 0.0, True, False, None, zero, u0, zero, zero, (), (), req)
    vals = [_branch_lambda(br, u0, req) for br in branches]
    k = int(np.argmax([v for v, _ in vals]))
    lam, f = vals[k]
    br = branches[k]
    xi = br.normals[f]
    r_star = req.support_point(xi)
    point = u0 + lam * r_star
    shares, axes = _binding(req, xi)
    lower_bound = upper_bound = lam
    if lam > 0 and len(branches) > 1:
        lower_bound, upper_bound, ray = _union_bracket(branches, u0, req, lam, rtol, directions)
        if upper_bound - lower_bound <= rtol * upper_bound and upper_bound > lam * (1 + rtol):
            # closed above the best branch: the union binds where the ray leaves it
            found = _ray_binding(branches, u0, ray, upper_bound)
            if found is not None:
                br, f, xi = found
                r_star = ray
                point = u0 + upper_bound * ray
                shares, axes = _binding(req, xi)
    exact = upper_bound - lower_bound <= rtol * max(1.0, abs(upper_bound))
    delta = _facet_efforts(br, f, point)
    return RequiredSetIndex(
        float(lower_bound),
        float(lower_bound),
        float(upper_bound),
        bool(exact),
        bool(lower_bound >= 0),
        br.pattern,
        xi.copy(),
        point,
        r_star,
        shares,
        axes,
        (_Facet(br.columns[f]),),
        req,
        delta,
        br.arms,
    )


def _to_boundary(req: RequiredSet, P: np.ndarray) -> np.ndarray:
    """Rows of P pushed onto ∂R along their rays from 0 (divided by R's gauge)."""
    if req.shape == "box":
        gauge = np.max(np.maximum(P / req.plus, -P / req.minus), axis=1)
    else:
        gauge = np.linalg.norm(P / req.plus, axis=1)
    return P / np.maximum(gauge, 1e-300)[:, None]


def _refine_ray(branches, u0, req: RequiredSet, ray, t, tol, rounds=40):
    """Pattern search on ∂R for a ray that leaves the union sooner (a tighter upper bound)."""
    n = ray.size
    scale = 0.5 * (req.minus + req.plus)
    step = 0.25
    rng = np.random.default_rng(7)
    for _ in range(rounds):
        moves = np.vstack([np.eye(n), -np.eye(n), rng.standard_normal((2 * n, n))]) * (step * scale)
        trial = _to_boundary(req, ray + moves)
        ex = first_exits(branches, u0, trial, tol)
        k = int(np.argmin(ex))
        if ex[k] < t:
            ray, t = trial[k], float(ex[k])
        else:
            step *= 0.5
            if step < 1e-7:
                break
    return ray, t


def _fits(branches, u0, lam, pl, ph, tol) -> np.ndarray:
    """Whether u0 + lam·P fits in some branch, for each box piece P = [pl, ph] (rows)."""
    ok = np.zeros(len(pl), bool)
    for br in branches:
        N = br.normals
        h = np.maximum(N[None] * ph[:, None], N[None] * pl[:, None]).sum(-1)  # (K, F) support of P
        slack = br.offsets - N @ u0
        ok |= np.all(lam * h <= slack + tol, axis=1)
    return ok


def covers_union(branches, u0, req: RequiredSet, lam, tol, budget=2048) -> bool:
    """Whether u0 + lam·R is certified inside the union of ``branches`` (:func:`branch_halfspaces`).

    The certificate: R split into boxes, each of which, scaled by lam about u0, lies in
    one branch (True proves the inclusion; False proves nothing). Start from R's orthants
    (an ellipsoid: those of its bounding box, pieces outside it dropped), bisect every
    piece that fits no branch along its widest axis relative to R, and give up past
    ``budget`` pieces or at a piece narrower than :data:`MIN_PIECE` of R on every axis.

    Parameters
    ----------
    branches : list
        :func:`branch_halfspaces`.
    u0 : ndarray (n,)
        The trim effort.
    req : RequiredSet
        The set.
    lam : float
        The scale to certify, ≥ 0.
    tol : float
        Absolute tolerance on each facet's inequality.
    budget : int
        Pieces tried before giving up.

    Returns
    -------
    bool
    """
    n = len(req.axes)
    signs = np.array(np.meshgrid(*[[0, 1]] * n, indexing="ij")).reshape(n, -1).T.astype(bool)
    pl = np.where(signs, 0.0, -req.minus)
    ph = np.where(signs, req.plus, 0.0)
    width = req.minus + req.plus
    used = len(pl)
    while len(pl):
        if req.shape == "ellipsoid":
            near = np.clip(0.0, pl, ph)
            keep = np.linalg.norm(near / req.plus, axis=1) <= 1.0
            pl, ph = pl[keep], ph[keep]
        bad = ~_fits(branches, u0, lam, pl, ph, tol)
        pl, ph = pl[bad], ph[bad]
        used += len(pl)
        if used > budget or (len(pl) and np.min(np.max((ph - pl) / width, axis=1)) < MIN_PIECE):
            return False
        if not len(pl):
            return True
        k = np.argmax((ph - pl) / width, axis=1)
        mid = 0.5 * (pl[np.arange(len(pl)), k] + ph[np.arange(len(pl)), k])
        lo2, hi1 = pl.copy(), ph.copy()
        hi1[np.arange(len(pl)), k] = mid
        lo2[np.arange(len(pl)), k] = mid
        pl, ph = np.vstack([pl, lo2]), np.vstack([hi1, ph])
    return True


#: Rounds of :func:`_union_bracket`: certify just below the ray bound, or lower it by a witness.
WITNESS_ROUNDS = 12


def _certify(branches, u0, req: RequiredSet, lam, tol):
    """Whether u0 + lam·R lies in the union: True, a witness point outside it, or None (undecided).

    A box R by exact subtraction of the branches
    (:func:`~ftsizing.controllability.union_cover.box_in_union`), an ellipsoid by
    :func:`covers_union` (True or None).
    """
    if req.shape != "box":
        return True if covers_union(branches, u0, req, lam, tol) else None
    drop = 1e-9 * lam * float(np.max(req.minus + req.plus))
    return box_in_union(u0 - lam * req.minus, u0 + lam * req.plus, branches, tol, drop)


def _union_lower_bound(branches, u0, req, low, high, rtol, tol, iterations=40) -> float:
    """The largest λ in [low, high] certified by :func:`_certify`, by bisection (containment is
    monotone in λ: λ'R ⊂ λR for λ' ≤ λ, R convex about 0)."""
    for _ in range(iterations):
        if high - low <= rtol * high:
            break
        mid = 0.5 * (low + high)
        if _certify(branches, u0, req, mid, tol) is True:
            low = mid
        else:
            high = mid
    return low


def _union_bracket(branches, u0, req: RequiredSet, lam, rtol, directions):
    """(lower, upper, ray) of λ on the union, above ``lam`` (the best branch's).

    The upper bound is the smallest ray exit (R's vertices, the branches' support
    points, dense directions on ∂R, then a pattern search). The lower bound is
    certified at ``upper·(1 − rtol/2)`` (:func:`_certify`); a witness outside the union
    gives a ray that leaves sooner, the upper bound drops to its exit and the
    certificate is tried again (:data:`WITNESS_ROUNDS` rounds), then bisection.
    """
    tol = 1e-12 * max([1.0] + [float(np.abs(b.offsets).max()) for b in branches])
    cand = [req.vertices(), _boundary_directions(req, directions)]
    cand += [req.support_point(x)[None, :] for b in branches for x in _tightest(b, u0, req)]
    R = np.vstack(cand)
    exits = first_exits(branches, u0, R, tol)
    k = int(np.argmin(exits))
    ray, t = _refine_ray(branches, u0, req, R[k], float(exits[k]), tol)
    upper = max(lam, t)
    if upper - lam <= rtol * upper:
        return lam, upper, ray
    order = sorted(branches, key=lambda br: -_branch_lambda(br, u0, req)[0])
    for _ in range(WITNESS_ROUNDS):
        trial = upper * (1 - 0.5 * rtol)
        got = _certify(order, u0, req, trial, tol)
        if got is True:
            return trial, upper, ray
        if got is None:
            break
        d = _to_boundary(req, ((got - u0) / trial)[None, :])
        t = float(first_exits(branches, u0, d, tol)[0])
        if not t < upper:
            break
        ray, t = _refine_ray(branches, u0, req, d[0], t, tol)
        upper = max(lam, t)
        if upper - lam <= rtol * upper:
            return lam, upper, ray
    return _union_lower_bound(order, u0, req, lam, upper, rtol, tol), upper, ray


def _ray_binding(branches, u0, ray, t):
    """(branch, facet, normal) where u0 + t·ray leaves the union: a facet through that point of
    a branch holding it, facing the ray; None if none is found to the tolerance."""
    x = u0 + t * ray
    for b in branches:
        tol = 1e-9 * max(1.0, float(np.abs(b.offsets).max()))
        s = b.normals @ x - b.offsets
        if np.all(s <= tol):
            on = np.flatnonzero((s >= -tol) & (b.normals @ ray > 0))
            if on.size:
                g = int(on[0])
                return b, g, b.normals[g].copy()
    return None


def required_set_gradient(
    Bl, Bnl, lower, upper, u0, required: RequiredSet | None = None
) -> ExactIndexGradient:
    """λ and its derivatives on the five arrays, from the active facet (module docstring).

    Parameters
    ----------
    Bl, Bnl, lower, upper, u0 : array_like
        As :func:`required_set_index`.
    required : RequiredSet, optional
        The set (None: the one in force).

    Returns
    -------
    ExactIndexGradient
        NaN entries where λ is not differentiable (no full-dimensional branch; the even
        terms of a straddling column without them).
    """
    Bl, Bnl, lower, upper, u0 = _arrays(Bl, Bnl, lower, upper, u0)
    n, m = Bl.shape
    r = required_set_index(Bl, Bnl, lower, upper, u0, required, directions=0)
    if r.branch is None:
        nan = np.full((n, m), np.nan)
        return ExactIndexGradient(
            r.value, nan, nan.copy(), np.full(m, np.nan), np.full(m, np.nan), np.full(n, np.nan)
        )
    xi = r.normal
    h = float(xi @ r.support_point)  # h_R(ξ) on one branch; ξ·r of the binding ray on the union
    d = r.efforts
    proj = xi @ r.arms
    branch_lo, branch_hi = _branch_limits(lower, upper, Bnl, r.branch)
    g_hi = np.where(branch_hi & (proj > 0), proj, 0.0) / h
    g_lo = np.where(branch_lo & (proj < 0), proj, 0.0) / h
    g_nl = np.outer(xi, np.abs(d)) / h
    # a straddling column without even terms splits into two arms at any Bnl ≠ 0: no derivative
    g_nl[:, (np.linalg.norm(Bnl, axis=0) == 0) & (lower < 0) & (upper > 0)] = np.nan
    return ExactIndexGradient(r.value, np.outer(xi, d) / h, g_nl, g_lo, g_hi, -xi / h)


def _branch_limits(lower, upper, Bnl, pattern) -> tuple[np.ndarray, np.ndarray]:
    """Whether each column's branch interval ends at its true lower / upper limit (not at 0)."""
    v = (np.linalg.norm(Bnl, axis=0) > 0) & (lower < 0) & (upper > 0)
    lo_true = np.ones(lower.size, bool)
    hi_true = np.ones(lower.size, bool)
    for s, j in zip(pattern, np.flatnonzero(v)):
        lo_true[j] = s < 0
        hi_true[j] = s > 0
    return lo_true, hi_true


# ------------------------------------------------------------------ per-axis margins
@dataclass(frozen=True)
class AxisMargin:
    """One axis's side of the requirement, physical units (N or N·m).

    ``available``: the largest increment along that axis alone (the others at u0)
    that stays attainable; ``required``: R's extent there; ``margin`` their difference.
    """

    axis: str
    side: str
    unit: str
    required: float
    available: float

    @property
    def margin(self) -> float:
        return self.available - self.required

    @property
    def ratio(self) -> float:
        return self.available / self.required

    def as_dict(self) -> dict:
        return {
            "axis": self.axis,
            "side": self.side,
            "unit": self.unit,
            "required": self.required,
            "available": self.available,
            "margin": self.margin,
        }


def axis_margins(Bl, Bnl, lower, upper, u0, required: RequiredSet | None = None) -> list[AxisMargin]:
    """Per axis and side, the attainable increment about u0 and R's extent (:class:`AxisMargin`).

    The increment is the first exit of u0 ± t e_i from the attainable set (0 when u0 lies outside).

    Parameters
    ----------
    Bl, Bnl, lower, upper, u0 : array_like
        As :func:`required_set_index`.
    required : RequiredSet, optional
        The set (None: the one in force).

    Returns
    -------
    list of AxisMargin
        Axis by axis, the − side then the + side.
    """
    Bl, Bnl, lower, upper, u0 = _arrays(Bl, Bnl, lower, upper, u0)
    n = Bl.shape[0]
    req = active_required_set(n) if required is None else required
    branches = branch_halfspaces(Bl, Bnl, lower, upper)
    tol = 1e-12 * max([1.0] + [float(np.abs(b.offsets).max()) for b in branches])
    out = []
    for i, ax in enumerate(req.axes):
        for side, sign, ext in (("-", -1.0, req.minus[i]), ("+", 1.0, req.plus[i])):
            e = np.zeros(n)
            e[i] = sign
            avail = float(first_exits(branches, u0, e, tol)[0]) if branches else 0.0
            out.append(AxisMargin(ax, side, req.units[i], float(ext), float(avail)))
    return out


# ------------------------------------------------------------------ the record
@dataclass(frozen=True)
class SetIndexDefinition(IndexDefinition):
    """An index that measures a required set: its requirement per facet normal scales with h_R.

    ``support(xi)``: h_R of the set in force at rows ξ; the sizing's facet rows read it
    (a ball index has h = 1 on every unit normal). ``reference``: its ρ_ref, 1 (the set
    itself states the requirement; α scales it: λ ≥ α).
    """

    support: Callable | None = None
    reference: float = 1.0


def _evaluate(Bl, Bnl, lower, upper, u0, *, degenerate="min", rtol=1e-6):
    return required_set_index(Bl, Bnl, lower, upper, u0, rtol=rtol)


def _maximum(Bl, Bnl, lower, upper, u0, *, k_cap, frozen=None, degenerate="min") -> IndexMaximum:
    """λ at K = k_cap: the set grows with every resizable column whose range holds 0 (as the exact index)."""
    Bl, Bnl, lower, upper, u0 = _arrays(Bl, Bnl, lower, upper, u0)
    m = Bl.shape[1]
    cap = np.broadcast_to(np.asarray(k_cap, dtype=float), (m,))
    frozen = np.zeros(m, bool) if frozen is None else np.asarray(frozen, dtype=bool)
    K = np.where(frozen, 1.0, cap)
    bad = np.flatnonzero((K > 1) & ((lower > 0) | (upper < 0)))
    if bad.size:
        j = int(bad[0])
        raise InputError(
            f"column {j} is resizable but its range [{lower[j]:g}, {upper[j]:g}] excludes 0: "
            "the required-set index is not monotone in its sizing factor (freeze it)",
            field="frozen",
        )
    r = required_set_index(Bl * K, Bnl * K, lower, upper, u0)
    status = "rank deficient" if r.branch is None else "optimal"
    return IndexMaximum(r.value, K, status, r.lower_bound)


def _gradient(Bl, Bnl, lower, upper, u0):
    return required_set_gradient(Bl, Bnl, lower, upper, u0)


def _bounds(Bl, Bnl, lower, upper, u0):
    r = required_set_index(Bl, Bnl, lower, upper, u0)
    return r.lower_bound, r.upper_bound


def _support(xi):
    return active_required_set().support(xi)


REQUIRED_SET = SetIndexDefinition(
    name="required_set",
    label="required-set index",
    description="largest λ with u0 + λR in eq 33's attainable set, R a required set in physical units",
    evaluate=_evaluate,
    short_label="lambda",
    maximum=_maximum,
    gradient=_gradient,
    bounds=_bounds,
    units="1 (λ ≥ 1: the required set is attainable)",
    continuous=True,
    verifies_lower_bound=True,
    result_field=None,
    maximum_at="K=cap",
    sizing_models=branch_sets,
    support=_support,
)
