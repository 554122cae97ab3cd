r"""The 1975 closed-form cross-mode formulas of the free-edge slab (§2.2 of [1], eqs. 2.4, 2.6, 2.7).

The one home of these approximations; the exact cross-modes (Appendix B) are
:mod:`reportgen.models.strip_modes`. The report numbers the translation mode
``n = 1`` and the elastic modes ``n >= 2``; the rigid rocking mode is not in its
list (it is :class:`~reportgen.models.strip_modes.StripModes` index ``j = 1``;
report mode ``n >= 2`` is strip index ``j = n``).

Public API
----------
:func:`cross_wavenumber`
    :math:`\gamma_n(k_x)` [1/m] (eq. 2.4).
:func:`cross_wavenumber4_coefficients`
    :math:`(c_n, m^2)` with :math:`\gamma_n^4 = c_n + 2m^2k_x^2` (eq. 2.4 raised to the 4th power).
:func:`alpha_times_width`
    :math:`\alpha L = L(k_x^4 + \gamma_n^4)^{1/4}` [-] (eq. 2.4 with eq. B.5).
:func:`cut_on_frequency`
    :math:`\omega_{ns}` [rad/s] (eq. 2.6).
:func:`mode_shape_large_kx`
    :math:`\psi_n \approx -\cos(n\pi y/L)` [-] (eq. 2.7).

All functions are vectorised over ``kx``, ``y`` and the mode number ``n``.

References
----------
.. [1] J.E. Manning, D.C. Hyland, G. Tocci, *Vibration Prediction Model for
   Floating-Slab Rail Transit Track*, UMTA-MA-06-0025-75-13, US DOT, 1975.
"""

from __future__ import annotations

from typing import Literal

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = [
    "slab_mode_frequency",
    "cross_wavenumber",
    "cross_wavenumber4_coefficients",
    "alpha_times_width",
    "cut_on_frequency",
    "mode_shape_large_kx",
]

FloatArray = NDArray[np.float64]


def _mode_numbers(n: ArrayLike, smallest: int, equation: str) -> FloatArray:
    """Mode numbers as floats, checked to be >= ``smallest``."""
    modes = np.asarray(n, dtype=float)
    if np.any(modes < smallest):
        raise ValueError(f"mode number n must be >= {smallest} ({equation})")
    return modes


def cross_wavenumber(kx: ArrayLike, n: ArrayLike, width: float) -> FloatArray:
    r"""Cross-mode wavenumber :math:`\gamma_n(k_x)` of the free-edge slab [1/m], eq. 2.4 of [1].

    .. math:: \gamma_1 = 0, \qquad
              \gamma_n = \frac{n\pi}{L}\left[\left(1 - \frac{1}{2n}\right)^4
              + 2\left(\frac{k_x L}{n\pi}\right)^2\right]^{1/4}, \quad n > 1

    Stated in [1] to be within 2 % for the Appendix A parameters. At
    :math:`k_x = 0` it is :math:`(n - 1/2)\pi/L`, the 1975 approximation of
    the free-free beam roots :math:`\gamma L` = 4.7300, 7.8532, ...

    Parameters
    ----------
    kx : array_like
        Wavenumber along the track [rad/m].
    n : array_like of int
        Report mode number (1, 2, ...); broadcast with ``kx``.
    width : float
        Slab width :math:`L` [m].

    Returns
    -------
    numpy.ndarray
        :math:`\gamma_n` [1/m].

    Examples
    --------
    >>> round(float(cross_wavenumber(0.0, 2, 1.0)), 6)  # 1.5 pi
    4.712389
    >>> np.round(cross_wavenumber(0.0, np.array([1, 2, 3]), 1.0), 4).tolist()
    [0.0, 4.7124, 7.854]
    """
    k = np.asarray(kx, dtype=float)
    modes = _mode_numbers(n, 1, "eq. 2.4")
    m = modes * np.pi / width
    gamma = m * ((1.0 - 0.5 / modes) ** 4 + 2.0 * (k / m) ** 2) ** 0.25
    return np.where(modes == 1, 0.0, gamma)


def cross_wavenumber4_coefficients(n: int, width: float) -> tuple[float, float]:
    r"""Coefficients of eq. 2.4 of [1] raised to the fourth power: :math:`\gamma_n^4 = c_n + 2m^2k_x^2`.

    :math:`m = n\pi/L` [1/m] and :math:`c_n = (\pi(2n-1)/2L)^4` [1/m^4] for
    :math:`n > 1`; :math:`c_1 = m = 0` (the translation mode). This polynomial
    form gives the slab-mode dispersion curve in closed form (eq. 2.31c,
    coincidence eq. C.16).

    Parameters
    ----------
    n : int
        Report mode number (1, 2, ...).
    width : float
        Slab width :math:`L` [m].

    Returns
    -------
    tuple of float
        :math:`(c_n` [1/m^4], :math:`m^2` [1/m^2]).

    Examples
    --------
    >>> c, m2 = cross_wavenumber4_coefficients(2, 1.0)
    >>> bool(np.isclose(c + 2 * m2 * 0.5**2, float(cross_wavenumber(0.5, 2, 1.0)) ** 4))
    True
    """
    _mode_numbers(n, 1, "eq. 2.4")
    if n == 1:
        return 0.0, 0.0
    return float((np.pi * (2 * n - 1) / (2.0 * width)) ** 4), float((n * np.pi / width) ** 2)


def alpha_times_width(kx: ArrayLike, n: ArrayLike, width: float) -> FloatArray:
    r"""Slab dispersion relation :math:`\alpha L` as a function of :math:`k_x` [-], eq. 2.4 of [1].

    :math:`\alpha L = (k_x L)[1 + (\gamma_n/k_x)^4]^{1/4}`, i.e.
    :math:`\alpha^4 = k_x^4 + \gamma_n^4` (eq. B.5), evaluated in that
    (regular at :math:`k_x = 0`) form, with :math:`\gamma_n` from
    :func:`cross_wavenumber`.

    Parameters
    ----------
    kx : array_like
        [rad/m].
    n : array_like of int
        Report mode number.
    width : float
        :math:`L` [m].

    Returns
    -------
    numpy.ndarray
        :math:`\alpha L` [-].

    Examples
    --------
    >>> float(alpha_times_width(2.0, 1, 3.0))
    6.0
    """
    k = np.asarray(kx, dtype=float)
    return np.asarray(width * (k**4 + cross_wavenumber(k, n, width) ** 4) ** 0.25, dtype=float)


def cut_on_frequency(n: ArrayLike, width: float, omega_os: float, omega_or: float, kappa2: float) -> FloatArray:
    r"""Cut-on (cutoff) frequency :math:`\omega_{ns}` of slab cross-mode ``n`` [rad/s], eq. 2.6 of [1].

    .. math:: \frac{\omega_{ns}^2}{\omega_{os}^2} = 1 + \frac{\omega_{or}^2}{\omega_{os}^2}
              \frac{1}{\kappa_2}\left(\frac{\pi}{L}(n - \tfrac12)\right)^4, \quad n > 1

    and :math:`\omega_{1s} = \omega_{os}`. Identical to :math:`\alpha^4 = \gamma_n^4(0)`
    with eqs. 2.4 and 2.5a; with eq. 2.5c substituted,
    :math:`\omega_{ns}^2 = \omega_{os}^2 + (D/\rho_s)(\pi(n-1/2)/L)^4`. The exact
    cut-on is :func:`reportgen.models.strip_modes.cut_on_frequencies`.

    Parameters
    ----------
    n : array_like of int
        Report mode number.
    width : float
        :math:`L` [m].
    omega_os, omega_or : float
        Slab and rail resonances [rad/s].
    kappa2 : float
        [m^-4].

    Returns
    -------
    numpy.ndarray
        :math:`\omega_{ns}` [rad/s].

    Examples
    --------
    >>> float(cut_on_frequency(1, 3.0, 60.0, 600.0, 0.5))
    60.0
    """
    modes = _mode_numbers(n, 1, "eq. 2.6")
    extra = (omega_or / omega_os) ** 2 / kappa2 * (np.pi / width * (modes - 0.5)) ** 4
    return np.asarray(omega_os * np.sqrt(1.0 + np.where(modes == 1, 0.0, extra)), dtype=float)


def slab_mode_frequency(
    kx: ArrayLike, n: int, width: float, bending_stiffness: float, support_stiffness: float, mass_per_area: float
) -> FloatArray:
    r"""Uncoupled slab cross-mode ``n`` dispersion curve :math:`\omega_n(k_x)` [rad/s], eq. 2.4 with eq. 2.5 of [1].

    .. math:: \omega_n^2 = \frac{D\,[k_x^4 + \gamma_n^4(k_x)] + K_s}{\rho_s}

    (the slab curves of Figs. 2.3 and 2.7 before coupling to the rail), with
    :math:`\gamma_n` from :func:`cross_wavenumber`; negative squares are clipped to 0.
    The same curve in the normalised form of eq. 2.30b is
    :func:`reportgen.models.slab_1975.uncoupled_slab_dispersion`.

    Parameters
    ----------
    kx : array_like
        Along-track wavenumber [rad/m].
    n : int
        Report mode number (1: translation).
    width : float
        :math:`L` [m].
    bending_stiffness : float
        :math:`D` [N m].
    support_stiffness : float
        :math:`K_s` [N/m^3].
    mass_per_area : float
        :math:`\rho_s` [kg/m^2].

    Returns
    -------
    numpy.ndarray
        :math:`\omega_n` [rad/s].

    Examples
    --------
    At :math:`k_x = 0` mode 1 is the rigid-slab resonance :math:`\sqrt{K_s/\rho_s}`:

    >>> float(slab_mode_frequency(0.0, 1, 3.0, 1.0e7, 4.0e6, 400.0)[()])
    100.0
    """
    k = np.asarray(kx, dtype=float)
    g4 = cross_wavenumber(k, n, width) ** 4
    return np.asarray(np.sqrt(np.maximum(bending_stiffness * (k**4 + g4) + support_stiffness, 0) / mass_per_area), dtype=float)


def mode_shape_large_kx(y: ArrayLike, n: ArrayLike, width: float, normalization: Literal["edge", "unit"] = "edge") -> FloatArray:
    r"""Large-:math:`k_x` limit of the slab cross-mode shape [-], eq. 2.7 of [1].

    :math:`\psi_n \approx -\cos(n\pi y/L)`, ``n = 2, 3, ...`` (report numbering;
    also the limit of the rocking mode, strip index ``j = 1``, with ``n = 1``
    not accepted here).

    As printed this is normalised to -1 at the free edge (as Figs. 2.4/2.5),
    and then :math:`\int_0^L\psi_n^2 dy = L/2`, not the norm :math:`L` of
    eq. 2.8b used by every other formula of [1]; ``normalization="unit"``
    returns :math:`-\sqrt2\cos(n\pi y/L)`, which has the eq. 2.8b norm.

    Parameters
    ----------
    y : array_like
        Cross-track coordinate, :math:`0 \le y \le L` [m].
    n : array_like of int
        Mode number, >= 2. An array of modes gives shape ``n.shape + y.shape``.
    width : float
        :math:`L` [m].
    normalization : {"edge", "unit"}
        "edge" (as printed) or "unit" (eq. 2.8b).

    Returns
    -------
    numpy.ndarray
        :math:`\psi_n(y)` [-].

    Examples
    --------
    >>> float(mode_shape_large_kx(0.0, 2, 3.0))
    -1.0
    """
    modes = _mode_numbers(n, 2, "eq. 2.7")
    if modes.ndim:
        modes = modes[..., None]
    scale = {"edge": 1.0, "unit": np.sqrt(2.0)}[normalization]
    return np.asarray(-scale * np.cos(modes * np.pi * np.asarray(y, dtype=float) / width), dtype=float)
