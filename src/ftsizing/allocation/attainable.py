"""Attainable sets of linear effectors with box limits: zonotopes in any dimension.

For a linear effectiveness ``B`` (n × m) and limits ``lower ≤ u ≤ upper`` the
attainable set (AMS, AFMS; Durham 1993, 1994; the allocation paper §4.2-4.3) is

.. math::

    Φ = \\{B u : l ≤ u ≤ h\\} = \\{c + G ξ : ξ ∈ [-½, ½]^m\\},\\quad
    c = B\\,\\tfrac{l + h}{2},\\quad G = B\\,\\mathrm{diag}(h - l),

a zonotope whose generators are the columns of ``G``. Everything here is exact
geometry of that zonotope:

* zero generators are dropped and parallel ones merged (``g_a ∥ g_b`` span the
  same segment as ``g_a ± g_b``), which changes neither the set nor its volume;
* facets come from the (r-1)-subsets of the merged generators, r = rank(B),
  with normals by the generalised cross product, batched over all subsets;
  subsets that do not span a hyperplane are dropped and repeated normals kept
  once (coplanar generators give one facet);
* the volume is the exact zonotope formula (McMullen 1971; Ziegler 1995, §7.3)
  ``vol Φ = Σ_{|S| = n} |det G_S|`` over the n-subsets of generators;
* a set of rank r < n is flat: its volume is 0, and :attr:`Zonotope.dim` and
  :attr:`Zonotope.measure` give its affine-hull dimension and its r-dimensional
  volume on that hull (the NASA Lift+Cruise lateral set at cruise is 2-D).

:class:`LinearReproducedSet` is the set a linear allocator ``u = P v``
reproduces within the limits, ``{v : l ≤ P v ≤ h, B P v = v}``, an H-polytope
with its exact volume.
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import cached_property

import numpy as np
from numpy.typing import ArrayLike
from scipy.optimize import linprog
from scipy.spatial import ConvexHull, HalfspaceIntersection

from ftsizing.allocation._zonotope import TOL, Core, hull_basis
from ftsizing.controllability.geometry import generalised_cross as generalized_cross
from ftsizing.controllability.least_squares import bvls
from ftsizing.io.errors import InputError
from ftsizing.model.vehicle import FULL, LATERAL, LONGITUDINAL, axis_rows

__all__ = [
    "FULL",
    "LATERAL",
    "LONGITUDINAL",
    "LinearReproducedSet",
    "Zonotope",
    "afms",
    "axis_rows",
    "binary_exponent",
    "check_box",
    "generalized_cross",
]


# ----------------------------------------------------------------- validation
def check_box(B, lower, upper, *, name: str = "B") -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Validate an effectiveness matrix and its limits; return float arrays.

    Raises
    ------
    InputError
        If ``B`` is not a finite 2-D array, the limits do not have one entry per
        column of ``B``, are not finite, or ``lower > upper`` anywhere.
    """
    try:
        B = np.array(B, dtype=float)
        lower = np.array(lower, dtype=float).reshape(-1)
        upper = np.array(upper, dtype=float).reshape(-1)
    except (TypeError, ValueError) as exc:
        raise InputError(f"expected numeric arrays: {exc}", field=name) from None
    if B.ndim != 2 or B.shape[0] == 0:
        raise InputError(f"expected a 2-D matrix (n axes × m effectors), got shape {B.shape}", field=name)
    m = B.shape[1]
    for label, arr in (("lower", lower), ("upper", upper)):
        if arr.shape != (m,):
            raise InputError(
                f"expected {m} limits (one per column of {name}), got {arr.shape[0]}", field=label
            )
        if not np.all(np.isfinite(arr)):
            raise InputError(f"limits must be finite, got {arr}", field=label)
    if not np.all(np.isfinite(B)):
        raise InputError("matrix has NaN or infinite entries", field=name)
    bad = np.flatnonzero(lower > upper)
    if bad.size:
        j = int(bad[0])
        raise InputError(
            f"reversed limits for column {j}: lower {lower[j]:g} > upper {upper[j]:g}", field="lower/upper"
        )
    return B, lower, upper


#: Generators within 2^±ORDINARY_EXP are used as given (digit for digit as ever).
ORDINARY_EXP = 64


def binary_exponent(a: np.ndarray) -> int:
    """The binary exponent e of the largest magnitude: max |a| = f 2^e, 0.5 <= f < 1.

    Dividing by 2^e scales exactly (a power of two), which is how
    :func:`scaled_generators` keeps the generators of order one.

    Parameters
    ----------
    a : ndarray
        Any finite array.

    Returns
    -------
    int
        e, as ``numpy.frexp`` gives it (0 for an all-zero or empty array).
    """
    top = float(np.max(np.abs(a), initial=0.0))
    return int(np.frexp(top)[1]) if top > 0 else 0


def scaled_generators(B, lower, upper) -> tuple[np.ndarray, int]:
    """Generators ``B diag(upper - lower)`` divided by 2^e, and e (0 in the ordinary range).

    Computed from B/2^eB and the half ranges/2^eL, so that neither the product nor
    ``upper - lower`` (±1e308) overflows: the scaled generators are of order one
    whatever the scale of the finite inputs.
    """
    half = 0.5 * upper - 0.5 * lower
    eB, eL = binary_exponent(B), binary_exponent(half)
    e = eB + eL  # G = 2^e (B/2^eB) (2 half/2^eL)
    with np.errstate(over="ignore", invalid="ignore"):
        G = B * (upper - lower)
    ordinary = np.all(np.isfinite(G)) and abs(e) <= ORDINARY_EXP
    if ordinary:
        return G, 0
    return np.ldexp(B, -eB) * (np.ldexp(half, -eL) * 2.0), e


def as_points(v, n: int, name: str = "v") -> tuple[np.ndarray, bool]:
    """(N, n) float array from one point or many; second value: input was 1-D."""
    try:
        arr = np.array(v, dtype=float)
    except (TypeError, ValueError) as exc:
        raise InputError(f"expected numbers: {exc}", field=name) from None
    single = arr.ndim == 1
    arr = np.atleast_2d(arr)
    if arr.ndim != 2 or arr.shape[1] != n:
        raise InputError(f"expected vectors of length {n}, got shape {np.shape(v)}", field=name)
    if not np.all(np.isfinite(arr)):
        raise InputError("NaN or infinite entries", field=name)
    return arr, single


# ----------------------------------------------------------------- public zonotope
class Zonotope:
    """The attainable set Φ = {B u : lower ≤ u ≤ upper} of a linear effectiveness.

    Parameters
    ----------
    B : array_like, shape (n, m)
        Effectiveness (rows: axes, columns: effectors), any n and m.
    lower, upper : array_like, shape (m,)
        Input limits (increments about trim in the allocation paper).
    tol : float
        Relative tolerance for zero and parallel generators and rank.

    Attributes
    ----------
    center : ndarray (n,)
        ``c = B (lower + upper) / 2``.
    generators : ndarray (n, m)
        ``G = B diag(upper - lower)``; Φ = {c + G ξ : ξ ∈ [-½, ½]^m}.
    dim : int
        Dimension of the affine hull, rank(B).

    References
    ----------
    Asper & Woolsey 2025, the allocation paper, section 4.3 (the attainable force and moment set);
    Durham, Bordignon and Beck, *Aircraft Control Allocation*, Wiley 2017 (the attainable moment set).

    Examples
    --------
    >>> import ftsizing as fts
    >>> phi = fts.Zonotope([[1.0, 0.0], [0.0, 1.0]], [-1, -1], [1, 1])
    >>> phi.volume  # the square [-1, 1]^2
    4.0
    """

    def __init__(self, B, lower, upper, *, tol: float = TOL):
        self.B, self.lower, self.upper = check_box(B, lower, upper)
        self.n, self.m = self.B.shape
        self.tol = tol
        with np.errstate(over="ignore", invalid="ignore"):
            self.center = self.B @ (0.5 * (self.lower + self.upper))
            self.generators = self.B * (self.upper - self.lower)
        G, self._exponent = scaled_generators(self.B, self.lower, self.upper)
        self._core_ = Core(self.generators if self._exponent == 0 else G, tol)
        self.dim = self._core_.r

    @property
    def _core(self) -> Core:
        """The geometry in hull coordinates; refused beyond the ordinary range (see measure)."""
        if self._exponent:
            raise InputError(
                f"B times the limits reaches about 2^{self._exponent}, beyond 2^±{ORDINARY_EXP}: "
                "dim, measure and volume are exact at this scale, the other geometry is not "
                "offered; rescale B or the limits (coverage does so itself)",
                field="B",
            )
        return self._core_

    # -- size -------------------------------------------------------------
    @property
    def is_full_dimensional(self) -> bool:
        return self.dim == self.n

    @cached_property
    def measure(self) -> float:
        """Volume on the affine hull (``dim``-dimensional); ``volume`` if full-dimensional.

        Exact over the whole floating-point range: the generators are scaled by a power
        of two 2^-e (:func:`scaled_generators`) and the measure by 2^(e·dim); a volume
        beyond the largest float, or below the smallest, is an InputError, never inf or 0.
        """
        value = self._core_.measure()
        if self._exponent == 0 or value == 0.0:
            return value
        shift = self._exponent * self.dim
        e = int(np.frexp(value)[1]) + shift
        if e > 1024 or e < -1073:
            raise InputError(
                f"the volume is about 2^{e} (10^{e * 0.30103:.0f}), outside the "
                "floating-point range; rescale B or the limits",
                field="B",
            )
        return float(np.ldexp(value, shift))

    @property
    def volume(self) -> float:
        """n-dimensional volume ``Σ_{|S|=n} |det G_S|``; 0 for a flat set (dim < n)."""
        return self.measure if self.is_full_dimensional else 0.0

    @cached_property
    def scale(self) -> np.ndarray:
        """Half-width of Φ's bounding box per axis, ``½ Σ_j |G_ij|`` (for tolerances)."""
        return 0.5 * np.abs(self.generators).sum(axis=1)

    # -- facets and vertices ------------------------------------------------
    @property
    def facets(self) -> tuple[np.ndarray, np.ndarray]:
        """Unit normals ``A`` (F, n) and offsets ``b`` (F,): Φ = {v : A v ≤ b} on its hull.

        For a flat set (dim < n) these are the facets of Φ within its affine
        hull; :attr:`equalities` gives the hull itself.
        """
        f = self._core.facets
        A = f["normals"] @ self._core.Q.T
        return A, f["offsets"] + A @ self.center

    @property
    def equalities(self) -> tuple[np.ndarray, np.ndarray]:
        """``(E, e)`` with the affine hull = {v : E v = e}; empty when full-dimensional."""
        if self.dim == 0:
            E = np.eye(self.n)
        else:
            E = np.linalg.svd(self._core.Q, full_matrices=True)[0][:, self.dim :].T
        return E, E @ self.center

    @cached_property
    def vertices(self) -> np.ndarray:
        """Vertices (V, n), each once; exact (no hull computation)."""
        return self.center + 0.5 * self._vertex_signs @ self._core.red.G.T

    @cached_property
    def _vertex_signs(self) -> np.ndarray:
        return self._core.vertex_signs().astype(float)

    @cached_property
    def vertex_inputs(self) -> np.ndarray:
        """Inputs (V, m) within the limits realising each vertex (``B u = vertex``)."""
        xi = self._core.unmerge(0.5 * self._vertex_signs, self._fill_xi())
        return self._u_from_xi(xi)

    # -- membership ------------------------------------------------------------
    def _hull_coords(self, V: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        d = V - self.center
        Y = d @ self._core.Q
        off = np.linalg.norm(d - Y @ self._core.Q.T, axis=1)
        return Y, off

    def _abs_tol(self, atol: float | None) -> float:
        return float(atol) if atol is not None else 1e-9 * max(float(self.scale.max()), 1e-300)

    def contains(self, v: ArrayLike, *, atol: float | None = None) -> bool | np.ndarray:
        """Whether ``v`` (one point or rows of points) lies in Φ, within ``atol``.

        Parameters
        ----------
        v : array_like, shape (n,) or (N, n)
            One point or N points (rows), in the set's units.
        atol : float, optional
            Absolute tolerance (default: 1e-9 of Φ's largest half-width).

        Returns
        -------
        bool or numpy.ndarray of bool, shape (N,)
        """
        V, single = as_points(v, self.n)
        tol = self._abs_tol(atol)
        Y, off = self._hull_coords(V)
        f = self._core.facets
        inside = off <= tol
        if len(f["offsets"]):
            inside &= np.all(Y @ f["normals"].T <= f["offsets"] + tol, axis=1)
        else:  # a point
            inside &= np.linalg.norm(Y, axis=1) <= tol
        return bool(inside[0]) if single else inside

    def distance_to_boundary(self, v: ArrayLike) -> float | np.ndarray:
        """Signed Euclidean distance to the boundary: > 0 inside, < 0 outside.

        Inside, ``min_k (b_k - a_k·v)`` over the facets (exact for a convex
        polytope). Outside, minus the distance to Φ, by bounded least squares
        ``min ||c + G ξ - v||`` over ξ ∈ [-½, ½]^m (BVLS, an exact active-set
        method). Points within 1e-9 of Φ's size count as on it. For a flat set the
        inside distance is measured within the affine hull (relative boundary).

        Parameters
        ----------
        v : array_like, shape (n,) or (N, n)
            One point or N points (rows).

        Returns
        -------
        float or numpy.ndarray, shape (N,)
        """
        V, single = as_points(v, self.n)
        Y, off = self._hull_coords(V)
        f = self._core.facets
        d = np.min(f["offsets"] - Y @ f["normals"].T, axis=1) if len(f["offsets"]) else -off
        tol = self._abs_tol(None)
        outside = (d < -tol) | (off > tol)
        for i in np.flatnonzero(outside):
            x = bvls(self.generators, V[i] - self.center, -0.5, 0.5, tol=1e-14)
            d[i] = -float(np.linalg.norm(self.generators @ x - (V[i] - self.center)))
        return float(d[0]) if single else d

    def ray_intersection(self, directions: ArrayLike, origin: ArrayLike | None = None) -> float | np.ndarray:
        """Scale factors ``t`` with ``origin + t·d`` on Φ's boundary, per direction.

        Vectorised over the rows of ``directions``. ``origin`` (default: the
        zero command, i.e. trim) must lie in Φ. Zero directions give ``inf``;
        directions leaving a flat set's affine hull give 0.

        Parameters
        ----------
        directions : array_like, shape (n,) or (N, n)
            One direction or N directions (rows).
        origin : array_like, shape (n,), optional
            Start of the rays, inside Φ (default: the zero command).

        Returns
        -------
        float or numpy.ndarray, shape (N,)

        Raises
        ------
        InputError
            When ``origin`` is outside Φ.
        """
        D, single = as_points(directions, self.n, "directions")
        t, _ = self._ray(D, origin)
        return float(t[0]) if single else t

    def _ray(self, D: np.ndarray, origin=None) -> tuple[np.ndarray, np.ndarray]:
        o = np.zeros(self.n) if origin is None else as_points(origin, self.n, "origin")[0][0]
        if not self.contains(o):
            raise InputError(f"the ray origin {o} is not in the attainable set", field="origin")
        y0 = (o - self.center) @ self._core.Q
        Y = D @ self._core.Q
        t, k = self._core.ray(y0, Y)
        leaves = np.linalg.norm(D - Y @ self._core.Q.T, axis=1) > 1e-9 * np.linalg.norm(D, axis=1)
        t[leaves] = 0.0
        return t, k

    # -- inputs on the boundary (direct allocation) ------------------------------
    def _fill_xi(self) -> np.ndarray:
        """ξ of the zero-effect columns: u = 0 if 0 is within the limits, else mid-range."""
        span = self.upper - self.lower
        zero_ok = (self.lower <= 0) & (self.upper >= 0)
        with np.errstate(divide="ignore", invalid="ignore"):
            xi0 = np.where(span > 0, -0.5 * (self.lower + self.upper) / span, 0.0)
        return np.where(zero_ok, xi0, 0.0)

    def _u_from_xi(self, xi: np.ndarray) -> np.ndarray:
        return 0.5 * (self.lower + self.upper) + xi * (self.upper - self.lower)

    def boundary_inputs(
        self, directions: ArrayLike, origin: ArrayLike | None = None
    ) -> tuple[np.ndarray, np.ndarray]:
        """Scale ``t`` and inputs ``u_b`` (N, m) with ``B u_b = origin + t·d`` on the boundary.

        The inputs are Durham's facet solution: effectors not spanning the facet
        at the limit the facet normal selects, the r-1 spanning ones solved.
        Directions with ``t = 0`` or ``inf`` get the origin's inputs (zero).

        Parameters
        ----------
        directions : array_like, shape (n,) or (N, n)
            One direction or N directions (rows).
        origin : array_like, shape (n,), optional
            Start of the rays, inside Φ (default: the zero command).

        Returns
        -------
        t : numpy.ndarray, shape (N,)
            Scale factors, as :meth:`ray_intersection`.
        u_b : numpy.ndarray, shape (N, m)
            Inputs within the limits producing the boundary points.
        """
        D, _ = as_points(directions, self.n, "directions")
        t, k = self._ray(D, origin)
        o = np.zeros(self.n) if origin is None else np.asarray(origin, float)
        U = np.tile(np.clip(np.zeros(self.m), self.lower, self.upper), (len(D), 1))
        ok = np.isfinite(t) & (t > 0)
        if ok.any() and self.dim > 0:
            Y = (o - self.center + t[ok, None] * D[ok]) @ self._core.Q
            xi = self._core.boundary_xi(k[ok], Y)
            U[ok] = self._u_from_xi(self._core.unmerge(xi, self._fill_xi()))
        return t, U


# ----------------------------------------------------------------- axis helpers
def afms(B_full, lower, upper, axes: str | Sequence[str] = "full") -> Zonotope:
    """Attainable force and moment set on ``axes`` of a 6-row effectiveness (X Y Z L M N).

    ``axes='longitudinal'`` gives (ΔX, ΔZ, ΔM), ``'lateral'`` (ΔY, ΔL, ΔN) as in the
    allocation paper's Table 2, ``'full'`` the 6-D set.
    """
    B_full = np.asarray(B_full, dtype=float)
    if B_full.ndim != 2 or B_full.shape[0] != 6:
        raise InputError(f"expected a 6-row effectiveness (X Y Z L M N), got shape {B_full.shape}", field="B")
    return Zonotope(B_full[axis_rows(axes)], lower, upper)


# ----------------------------------------------------------------- linear allocators
class LinearReproducedSet:
    """The commands a linear allocator ``u = P v`` reproduces within the limits.

    .. math:: Π = \\{v : l ≤ P v ≤ h,\\; B P v = v\\}

    an H-polytope in the subspace where ``B P`` is the identity (all of range(B)
    for a generalised inverse, ``B P B = B``). Its volume is exact: vertices by
    halfspace intersection (Qhull) from the Chebyshev centre, then the volume of
    their hull. ``dim`` and ``measure`` are as for :class:`Zonotope`, on
    range(B), so ``measure / Zonotope(B, l, h).measure`` is a coverage ratio.
    """

    def __init__(self, B, lower, upper, P, *, tol: float = TOL):
        self.B, self.lower, self.upper = check_box(B, lower, upper)
        self.n, self.m = self.B.shape
        P = np.asarray(P, dtype=float)
        if P.shape != (self.m, self.n) or not np.all(np.isfinite(P)):
            raise InputError(
                f"expected a finite allocator matrix of shape {(self.m, self.n)}, got {P.shape}", field="P"
            )
        self.P = P
        Q = hull_basis(self.B, tol)
        E = self.B @ P @ Q - Q  # B P v = v on v = Q y  <=>  E y = 0
        _, s, Vt = np.linalg.svd(E) if Q.shape[1] else (None, np.zeros(0), np.zeros((0, 0)))
        rank = int(np.sum(s > 1e-9 * max(1.0, np.linalg.norm(self.B @ P))))
        self.basis = Q @ Vt[rank:].T if Q.shape[1] else Q  # orthonormal (n, s)
        self.dim_hull = Q.shape[1]
        self._A = P @ self.basis  # u = A z
        self._tol = tol

    @cached_property
    def _polytope(self) -> tuple[int, float, np.ndarray]:
        s = self.basis.shape[1]
        if s == 0:
            return 0, 0.0, np.zeros((0, self.n))
        A = np.vstack([self._A, -self._A])
        b = np.concatenate([self.upper, -self.lower])
        norms = np.linalg.norm(A, axis=1)
        scale = float(np.max(np.abs(b), initial=1.0))
        live = norms > self._tol * max(norms.max(initial=0.0), 1e-300)
        if np.any(b[~live] < -1e-12 * scale):
            return 0, 0.0, np.zeros((0, self.n))  # a zero row with 0 outside its limits
        A, b, norms = A[live], b[live], norms[live]
        res = linprog(
            np.r_[np.zeros(s), -1.0],
            A_ub=np.c_[A, norms],
            b_ub=b,
            bounds=[(None, None)] * s + [(0, None)],
            method="highs",
        )
        if res.status != 0 or res.x[-1] <= 1e-12 * np.max(np.abs(b) / norms):
            return 0, 0.0, np.zeros((0, self.n))  # empty or without interior
        z0 = res.x[:s]
        if s == 1:
            a = A[:, 0]
            hi = np.min(b[a > 0] / a[a > 0])
            lo = np.max(b[a < 0] / a[a < 0])
            Z = np.array([[lo], [hi]])
            return 1, float(hi - lo), Z @ self.basis.T
        hs = HalfspaceIntersection(np.c_[A, -b], z0)
        Z = hs.intersections
        hull = ConvexHull(Z)
        return s, float(hull.volume), Z[hull.vertices] @ self.basis.T

    @property
    def dim(self) -> int:
        """Dimension of Π (< dim of Φ when it is flat or empty)."""
        return self._polytope[0]

    @property
    def measure(self) -> float:
        """``dim``-dimensional volume of Π."""
        return self._polytope[1]

    @property
    def volume(self) -> float:
        """n-dimensional volume (0 unless Π is full-dimensional)."""
        return self.measure if self.dim == self.n else 0.0

    @property
    def vertices(self) -> np.ndarray:
        return self._polytope[2]

    def contains(self, v, *, atol: float = 1e-9):
        """Whether the allocator reproduces ``v`` within the limits (relative ``atol``)."""
        V, single = as_points(v, self.n)
        U = V @ self.P.T
        span = np.maximum(self.upper - self.lower, 1e-300)
        ok = np.all((U >= self.lower - atol * span) & (U <= self.upper + atol * span), axis=1)
        err = np.abs(U @ self.B.T - V).max(axis=1)
        ok &= err <= atol * max(1.0, float(np.abs(V).max(initial=0.0)))
        return bool(ok[0]) if single else ok
