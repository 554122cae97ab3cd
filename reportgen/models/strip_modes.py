"""Cross-modes of the free-edge Bernoulli-Euler plate strip (Appendix B of [1]).

For a travelling wave :math:`w = \\psi(y)\\cos(k_x x)` on a strip of width
:math:`L` with both edges free, the cross-mode shapes :math:`\\psi_n(y; k_x)`
satisfy eq. B.3,

.. math:: \\psi'''' - 2 k_x^2 \\psi'' = \\gamma_n^4 \\psi ,

with the free-edge conditions eq. B.4 (:math:`\\psi'' = \\mu k_x^2\\psi`,
:math:`\\psi''' = (2-\\mu) k_x^2 \\psi'` at :math:`y = 0, L`). The eigenvalue of
the full operator is :math:`\\lambda_n = \\gamma_n^4 + k_x^4 = \\alpha_n^4`
(eq. B.5).

The problem is solved for any :math:`k_x \\ge 0` by Hermite-cubic finite
elements across the width, built from the plate strain energy per unit length

.. math:: D\\int_0^L [\\psi''^2 - 2\\mu k_x^2 \\psi\\psi'' + k_x^4\\psi^2
          + 2(1-\\mu)k_x^2\\psi'^2]\\,dy ,

whose natural boundary conditions are eq. B.4. The :math:`k_x^4` term is exactly
:math:`k_x^4` times the mass matrix, so :math:`\\gamma^4` is obtained directly
(no cancellation at large :math:`k_x`).

Conventions
-----------
* All modes of the discretisation are kept, ordered by ascending
  :math:`\\gamma^4`. Index ``j = 0`` is the (near-)translation mode, ``j = 1``
  the (near-)rocking mode, ``j >= 2`` the elastic modes. For large
  :math:`k_x`, mode ``j`` tends to :math:`\\mp\\cos(j\\pi y/L)` (eq. 2.7).
* The 1975 report numbers the modes ``n = 1`` (translation), ``n = 2, 3, ...``
  (elastic) and **omits the rocking mode**: report mode ``n >= 2`` is index
  ``j = n`` here, report mode ``n = 1`` is ``j = 0``.
* Normalisation eq. 2.8b: :math:`\\int_0^L \\psi_j^2 dy = L`.
* Sign: :math:`\\int_0^L\\psi_0\\,dy > 0` (translation positive) and
  :math:`\\psi_j(0) < 0` for ``j >= 1`` (the free edge ``y = 0`` is -ve, as in
  Figs. 2.4/2.5 and eq. 2.7). This is continuous in :math:`k_x`.
* At :math:`k_x = 0` the two rigid modes are returned exactly:
  :math:`\\psi_0 = 1`, :math:`\\psi_1 = \\sqrt3(2y/L - 1)`.

Public API
----------
:class:`StripModes`
    ``StripModes(slab, n_elements=24)``; methods :meth:`~StripModes.solve`
    (one or many :math:`k_x`), :meth:`~StripModes.gamma4`,
    :meth:`~StripModes.psi_at`, :meth:`~StripModes.cut_on_frequencies`.
:func:`cut_on_frequencies`
    Exact cut-on :math:`\\omega_{ns}^2 = (D\\gamma_n^4(0) + K_s)/\\rho_s`.

The 1975 closed-form approximations of these modes (eq. 2.4, 2.6, 2.7) are in
:mod:`reportgen.models.cross_modes_1975`.

References
----------
.. [1] J.E. Manning, D.C. Hyland, G. Tocci, *Vibration Prediction Model for
   Floating-Slab Rail Transit Track*, UMTA-MA-06-0025-75-13, US DOT, 1975.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, cast

import numpy as np
from numpy.typing import ArrayLike

from reportgen.models.arrays import FloatArray, FloatOrArray
from reportgen.models.parameters import SlabParameters

__all__ = [
    "StripModes",
    "StripModeSet",
    "cut_on_frequencies",
]

# 5-point Gauss-Legendre on [0, 1]: exact to degree 9 (mass needs degree 6).
_GX, _GW = np.polynomial.legendre.leggauss(5)
_GX = 0.5 * (_GX + 1.0)
_GW = 0.5 * _GW


def _hermite(xi: FloatOrArray, h: FloatOrArray) -> Any:
    """Hermite cubic shape functions and y-derivatives on an element of length h.

    Returns arrays (..., 4) for N, dN/dy, d2N/dy2.
    """
    xi = np.asarray(xi, dtype=float)
    n = np.stack(
        [1 - 3 * xi**2 + 2 * xi**3, h * (xi - 2 * xi**2 + xi**3), 3 * xi**2 - 2 * xi**3, h * (-(xi**2) + xi**3)],
        axis=-1,
    )
    d1 = np.stack([-6 * xi + 6 * xi**2, h * (1 - 4 * xi + 3 * xi**2), 6 * xi - 6 * xi**2, h * (-2 * xi + 3 * xi**2)], axis=-1) / h
    d2 = np.stack([-6 + 12 * xi, h * (-4 + 6 * xi), 6 - 12 * xi, h * (-2 + 6 * xi)], axis=-1) / h**2
    return n, d1, d2


@dataclass(frozen=True)
class StripModeSet:
    """Cross-modes at an array of wavenumbers (output of :meth:`StripModes.solve`).

    Attributes
    ----------
    kx : ndarray, shape (n_k,)
        Along-track wavenumbers [rad/m].
    gamma4 : ndarray, shape (n_k, n_modes)
        :math:`\\gamma_j^4(k_x)` of eq. B.3/B.5 [m^-4], ascending in ``j``.
    dofs : ndarray, shape (n_k, n_dof, n_modes)
        Finite-element nodal values (w, dw/dy) of each mode, normalised by eq. 2.8b.
    psi_y0 : ndarray, shape (n_k, n_modes)
        :math:`\\psi_j(y_0; k_x)` at the rail position [-].
    """

    kx: np.ndarray
    gamma4: np.ndarray
    dofs: np.ndarray
    psi_y0: np.ndarray

    @property
    def lam(self) -> FloatArray:
        """:math:`\\lambda_j = \\gamma_j^4 + k_x^4 = \\alpha_j^4` [m^-4] (eq. B.5)."""
        return cast(FloatArray, self.gamma4 + self.kx[:, None] ** 4)


class StripModes:
    """Hermite-cubic FE model of the free-edge plate strip (eq. B.3/B.4).

    Parameters
    ----------
    slab : SlabParameters
        Only ``width`` [m], ``poisson_ratio`` [-] and ``rail_position`` [m] enter
        the mode shapes; ``bending_stiffness`` [N m] enters only frequencies.
    n_elements : int, optional
        Number of equal elements across the width. The model has
        ``2*(n_elements + 1)`` modes, all kept.

    Examples
    --------
    Free-free beam eigenvalues at :math:`k_x = 0` (:math:`\\gamma L` = 4.7300,
    7.8532, ... of :math:`\\cos x\\cosh x = 1`) after the two rigid modes:

    >>> from reportgen.models.parameters import SlabParameters
    >>> slab = SlabParameters(732.0, 5.7e7, 3.048, 0.15, 2.9e6, 0.1, 0.8065)
    >>> m = StripModes(slab, n_elements=48)
    >>> gl = np.abs(m.gamma4(0.0)[0, :5]) ** 0.25 * slab.width
    >>> print(np.round(gl, 4))
    [ 0.      0.      4.73    7.8532 10.9956]
    """

    def __init__(self, slab: SlabParameters, n_elements: int = 24) -> None:
        if n_elements < 2:
            raise ValueError("n_elements must be >= 2")
        self.slab = slab
        self.width = float(slab.width)
        self.mu = float(slab.poisson_ratio)
        self.n_elements = int(n_elements)
        ne = self.n_elements
        h = self.width / ne
        self._h = h
        self.nodes = np.linspace(0.0, self.width, ne + 1)
        ndof = 2 * (ne + 1)
        self.n_dof = ndof
        self.n_modes = ndof
        n, d1, d2 = _hermite(_GX, h)  # (5, 4)
        w = _GW * h
        me = np.einsum("q,qi,qj->ij", w, n, n)
        k2e = np.einsum("q,qi,qj->ij", w, d2, d2)
        k1e = np.einsum("q,qi,qj->ij", w, d1, d1)
        ce = np.einsum("q,qi,qj->ij", w, n, d2)
        ce = ce + ce.T  # int(u v'' + u'' v)
        M = np.zeros((ndof, ndof))
        K2 = np.zeros_like(M)
        K1 = np.zeros_like(M)
        C = np.zeros_like(M)
        for e in range(ne):
            s = slice(2 * e, 2 * e + 4)
            M[s, s] += me
            K2[s, s] += k2e
            K1[s, s] += k1e
            C[s, s] += ce
        self.M = M
        # Cholesky transform to a standard symmetric problem, once.
        lc = np.linalg.cholesky(M)
        self._linv = np.linalg.inv(lc)
        li = self._linv
        self._A2 = li @ K2 @ li.T
        self._A1 = li @ K1 @ li.T
        self._AC = li @ C @ li.T
        # Exact rigid modes (nodal values) normalised to int psi^2 = L.
        y = self.nodes
        t = np.zeros(ndof)
        t[0::2] = 1.0
        r = np.zeros(ndof)
        r[0::2] = np.sqrt(3.0) * (2 * y / self.width - 1)
        r[1::2] = 2 * np.sqrt(3.0) / self.width
        self._rigid = np.stack([t, r], axis=1)
        self._ones = t
        self._y0_shape = self._shape_row(np.atleast_1d(float(slab.rail_position)))[0]

    # ------------------------------------------------------------------
    def _shape_row(self, y: FloatOrArray) -> FloatArray:
        """Row vectors (n_y, n_dof) mapping nodal dofs to psi(y)."""
        y = np.asarray(y, dtype=float)
        if np.any(y < -1e-12 * self.width) or np.any(y > self.width * (1 + 1e-12)):
            raise ValueError("y outside [0, L]")
        e = np.clip((y / self._h).astype(int), 0, self.n_elements - 1)
        xi = y / self._h - e
        n, _, _ = _hermite(xi, self._h)
        rows = np.zeros((y.size, self.n_dof))
        idx = 2 * e[:, None] + np.arange(4)[None, :]
        np.put_along_axis(rows, idx, n, axis=1)
        return cast(FloatArray, rows)

    def solve(self, kx: ArrayLike) -> StripModeSet:
        """Cross-modes at one or many wavenumbers (eq. B.3, B.4, 2.8b).

        Parameters
        ----------
        kx : float or array_like
            Along-track wavenumbers :math:`k_x \\ge 0` [rad/m] (the problem is
            even in :math:`k_x`; the absolute value is used).

        Returns
        -------
        StripModeSet
            ``gamma4`` [m^-4], ``psi_y0`` [-] and nodal ``dofs``.
        """
        k = np.abs(np.atleast_1d(np.asarray(kx, dtype=float)))
        k2 = k[:, None, None] ** 2
        A = self._A2[None] - self.mu * k2 * self._AC[None] + 2 * (1 - self.mu) * k2 * self._A1[None]
        ev, u = np.linalg.eigh(A)
        v = np.einsum("ij,kjm->kim", self._linv.T, u) * np.sqrt(self.width)
        zero = k == 0.0
        if np.any(zero):
            v[zero, :, :2] = self._rigid[None]
            ev[zero, :2] = 0.0
        # Sign convention: mode 0 mean positive, modes j>=1 psi(0) < 0.
        mean0 = np.einsum("i,ij,kj->k", self._ones, self.M, v[:, :, 0])
        s0 = np.where(mean0 < 0, -1.0, 1.0)
        v[:, :, 0] *= s0[:, None]
        sj = np.where(v[:, 0, 1:] > 0, -1.0, 1.0)
        v[:, :, 1:] *= sj[:, None, :]
        psi0 = np.einsum("i,kim->km", self._y0_shape, v)
        return StripModeSet(kx=k, gamma4=ev, dofs=v, psi_y0=psi0)

    def gamma4(self, kx: ArrayLike) -> FloatArray:
        """:math:`\\gamma_j^4(k_x)` of eq. B.3/B.5 [m^-4], shape (n_k, n_modes)."""
        return cast(FloatArray, self.solve(kx).gamma4)

    def psi_at(self, modes: StripModeSet, y: ArrayLike) -> FloatArray:
        """Mode shapes on a y grid.

        Parameters
        ----------
        modes : StripModeSet
            Result of :meth:`solve`.
        y : array_like
            Cross-track positions in [0, L] [m].

        Returns
        -------
        ndarray, shape (n_k, n_y, n_modes)
            :math:`\\psi_j(y; k_x)` [-], normalised by eq. 2.8b.
        """
        rows = self._shape_row(np.atleast_1d(y))
        return cast(FloatArray, np.einsum("yi,kim->kym", rows, modes.dofs))

    def cut_on_frequencies(self) -> FloatArray:
        """Exact cut-on frequencies of every mode [rad/s]; see :func:`cut_on_frequencies`."""
        return cut_on_frequencies(self.slab, self.gamma4(0.0)[0])


def cut_on_frequencies(slab: SlabParameters, gamma4_at_zero: ArrayLike) -> FloatArray:
    """Exact cut-on (kx = 0) frequencies :math:`\\omega_{ns}` [rad/s].

    :math:`\\omega_{ns}^2 = (D\\gamma_n^4(0) + K_s)/\\rho_s`, the exact form of
    eq. 2.6 (eq. 2.5a with :math:`\\alpha^4 = \\gamma_n^4(0)`).

    Parameters
    ----------
    slab : SlabParameters
    gamma4_at_zero : array_like
        :math:`\\gamma_n^4(0)` [m^-4].

    Returns
    -------
    ndarray
        [rad/s].
    """
    g4 = np.maximum(np.asarray(gamma4_at_zero, dtype=float), 0.0)
    return cast(FloatArray, np.sqrt((slab.bending_stiffness * g4 + slab.support_stiffness) / slab.mass_per_area))
