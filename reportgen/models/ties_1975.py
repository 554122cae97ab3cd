r"""The 1975 floating-tie model, as published (§2.10 of [1]_, eqs. 2.56–2.59).

The ties are smeared into an orthotropic plate of width :math:`L` (the tie
length across the track) with zero bending stiffness along the track, on a
continuous support (the tie pads). With no along-track bending the slab
dispersion curves of eq. 2.4 become horizontal lines: each cross-mode
:math:`n` is an oscillator of fixed resonance

.. math::

    \omega_n^2 = \frac{D_y \gamma_n^4 + K_s}{\rho_s}

for all :math:`k_x` (eqs. 2.4–2.5 at :math:`k_x = 0`), where the cross-modes
are those of a free–free beam on a uniform elastic foundation (the uniform
foundation leaves the free–free beam mode shapes unchanged): rigid
translation and rocking (:math:`\gamma = 0`) and the elastic modes
:math:`\gamma_n L = 4.7300, 7.8532, 10.9956, \dots`, roots of
:math:`\cos\gamma L\cosh\gamma L = 1` [2]_.

In eqs. 2.56–2.59 the symbol :math:`E_s I_s` is, for ties, the cross-track
bending stiffness per unit length of track, :math:`D_y = EI_{tie}/a` [N m]
(it plays the role of the plate rigidity :math:`D` per unit width).

Functions named ``eq_2_5x_*`` implement the equations *as printed* (after
removing OCR damage); the known errata are listed in
``docs/errata.md`` and summarised here:

* the factor :math:`(\kappa_1/64)^{1/4}` of eqs. 2.54, 2.58, 2.59 is
  :math:`(1/2\pi)\int dk/(1+k^4/\kappa_1)`, the integral of the *first* power;
  the integrand of eq. 2.57 (:math:`\delta_r \to 0`) is the *square*, whose
  integral is :math:`3/4` of it: :math:`3\kappa_1^{1/4}/(8\sqrt2)`
  (:func:`reportgen.models.rail.rail_wavenumber_integral`, with the exact closed form for any
  :math:`\delta_r`);
* eq. 2.58 drops the :math:`(1+\delta_r^2)` of eq. 2.57;
* :math:`\Pi_F/S_q` of eqs. 2.57–2.59 is dimensionless, but by its definition
  (eqs. 2.26–2.28) it has units [1/m^2]: the modal mass :math:`\rho_s L` is
  missing from the chaining of eq. 2.35 / eq. 2.56, so the printed results
  are :math:`L^2` times the consistent ones;
* the rocking mode (rigid rotation, :math:`\gamma = 0`, resonance
  :math:`\omega_{os}`) is absent from the 1975 mode set (eq. 2.4).

References
----------
.. [1] J.E. Manning, D.C. Hyland, G. Tocci, *Vibration Prediction Model for
   Floating-Slab Rail Transit Track*, UMTA-MA-06-0025-75-13, US DOT, 1975.
.. [2] R.D. Blevins, *Formulas for Natural Frequency and Mode Shape*, Van
   Nostrand Reinhold, 1979, Table 8-1 (free–free beam); M. Hetényi, *Beams
   on Elastic Foundation*, 1946, Ch. I (a uniform Winkler foundation adds
   :math:`k/\rho A` to :math:`\omega^2` without changing the modes).
"""

from __future__ import annotations

from typing import Literal, cast

import numpy as np
from numpy.typing import ArrayLike

from reportgen.models import rail as rail_model
from reportgen.models.arrays import FloatArray, FloatOrArray
from reportgen.models.parameters import RailParameters, SlabParameters
from reportgen.models.strip_modes import cut_on_frequencies

__all__ = [
    "tie_mass",
    "smear_ties",
    "smeared_tie_parameters",
    "free_free_beam_roots",
    "cross_mode_wavenumbers",
    "cross_mode_shapes",
    "tie_cross_modes",
    "eq_2_56_force_spectrum",
    "eq_2_57_integrated_spectrum",
    "eq_2_58_integrated_spectrum",
    "eq_2_59_integrated_spectrum",
    "eq_2_59_second_factor",
]

# ---------------------------------------------------------------------------
# Tie description -> smeared plate
# ---------------------------------------------------------------------------


def tie_mass(density: ArrayLike, depth: ArrayLike, length: ArrayLike, width: ArrayLike) -> FloatArray:
    r"""Mass of a prismatic tie, :math:`m = \rho\, h\, \ell\, b`.

    Parameters
    ----------
    density : array_like
        [kg/m^3].
    depth : array_like
        Tie depth (height) [m].
    length : array_like
        Tie length across the track [m].
    width : array_like
        Tie width along the track [m].

    Returns
    -------
    numpy.ndarray or float
        [kg].

    Examples
    --------
    >>> float(tie_mass(2400.0, 0.25, 2.5, 0.3))
    450.0
    """
    return cast(
        FloatArray,
        np.asarray(density, dtype=float)
        * np.asarray(depth, dtype=float)
        * np.asarray(length, dtype=float)
        * np.asarray(width, dtype=float),
    )


def smear_ties(tie_length: float, tie_spacing: float, tie_mass: float, tie_bending_stiffness: float) -> tuple[float, float]:
    r"""Mass per area and cross-track rigidity of floating ties smeared into a plate (§2.10 of [1]_).

    .. math:: \rho_s = \frac{m}{\ell a}, \qquad D_y = \frac{EI_{tie}}{a}

    Parameters
    ----------
    tie_length : float
        :math:`\ell`, tie length across the track [m].
    tie_spacing : float
        :math:`a`, centre-to-centre spacing along the track [m].
    tie_mass : float
        Mass of one tie [kg].
    tie_bending_stiffness : float
        :math:`EI_{tie}` for bending across the track [N m^2].

    Returns
    -------
    tuple of float
        :math:`\rho_s` [kg/m^2] and :math:`D_y` [N m].

    Examples
    --------
    >>> smear_ties(2.5, 0.625, 450.0, 4.0e6)
    (288.0, 6400000.0)
    """
    return float(tie_mass) / (tie_length * tie_spacing), float(tie_bending_stiffness) / tie_spacing


def smeared_tie_parameters(
    tie_length: float,
    tie_width: float,
    tie_spacing: float,
    tie_mass: float,
    tie_bending_stiffness: float,
    pad_stiffness_per_tie: float,
    pad_loss_factor: float,
    rail_position: float,
    poisson_ratio: float = 0.0,
) -> SlabParameters:
    r"""Smear discrete floating ties into the orthotropic plate of §2.10 of [1]_.

    .. math::

        \rho_s = \frac{m}{\ell a}, \quad
        D_y = \frac{EI_{tie}}{a}, \quad
        K_s = \frac{k_{pad}}{\ell a}, \quad L = \ell

    with zero bending stiffness along the track. The smearing is valid for
    bending waves in the rail much longer than the tie spacing :math:`a`.

    Parameters
    ----------
    tie_length : float
        :math:`\ell`, tie length across the track (plate width :math:`L`) [m].
    tie_width : float
        :math:`b`, tie width along the track [m]; must not exceed the spacing.
    tie_spacing : float
        :math:`a`, centre-to-centre spacing along the track [m].
    tie_mass : float
        Mass of one tie (with its share of fastenings) [kg]; see
        :func:`tie_mass`.
    tie_bending_stiffness : float
        :math:`EI_{tie}` for bending across the track [N m^2].
    pad_stiffness_per_tie : float
        :math:`k_{pad}`, total vertical stiffness of the pads under one tie,
        including any entrained air [N/m].
    pad_loss_factor : float
        :math:`\delta_s` [-].
    rail_position : float
        :math:`y_0`, distance of the rail from the tie end [m].
    poisson_ratio : float, default 0.0
        Not used by the 1975 tie model (no plate coupling); stored as given.

    Returns
    -------
    SlabParameters
        ``mass_per_area`` :math:`\rho_s` [kg/m^2], ``bending_stiffness``
        :math:`D_y` [N m], ``width`` :math:`L` [m], ``support_stiffness``
        :math:`K_s` [N/m^3], ``support_loss_factor``, ``rail_position``.

    Examples
    --------
    >>> p = smeared_tie_parameters(2.5, 0.3, 0.625, 450.0, 4.0e6, 5.0e7,
    ...                            0.2, 0.5)
    >>> float(p.mass_per_area), float(p.bending_stiffness), float(p.support_stiffness)
    (288.0, 6400000.0, 32000000.0)
    """
    if not 0.0 < tie_width <= tie_spacing:
        raise ValueError("tie width must be positive and not exceed the spacing")
    if not 0.0 <= rail_position <= tie_length:
        raise ValueError("rail position must lie on the tie")
    area = tie_length * tie_spacing
    mass_per_area, cross_rigidity = smear_ties(tie_length, tie_spacing, tie_mass, tie_bending_stiffness)
    return SlabParameters(
        mass_per_area=mass_per_area,
        bending_stiffness=cross_rigidity,
        width=float(tie_length),
        poisson_ratio=float(poisson_ratio),
        support_stiffness=float(pad_stiffness_per_tie) / area,
        support_loss_factor=float(pad_loss_factor),
        rail_position=float(rail_position),
    )


# ---------------------------------------------------------------------------
# Cross-modes at kx = 0
# ---------------------------------------------------------------------------


def free_free_beam_roots(n: int) -> FloatArray:
    r"""Roots :math:`\gamma_m L` of :math:`\cos\gamma L \cosh\gamma L = 1`.

    Elastic modes of a free–free Bernoulli–Euler beam, :math:`m = 1 \dots n`
    (Blevins 1979, Table 8-1 [2]_): 4.7300, 7.8532, 10.9956, 14.1372,
    17.2788, ..., tending to :math:`(m + 1/2)\pi`. Solved by Newton's method
    on :math:`\cos x - 1/\cosh x = 0`.

    Parameters
    ----------
    n : int
        Number of elastic modes.

    Returns
    -------
    numpy.ndarray
        :math:`\gamma_m L` [-], shape ``(n,)``.

    Examples
    --------
    >>> np.round(free_free_beam_roots(3), 4).tolist()
    [4.73, 7.8532, 10.9956]
    """
    x = (np.arange(1, int(n) + 1) + 0.5) * np.pi
    for _ in range(50):
        f = np.cos(x) - 1.0 / np.cosh(x)
        fp = -np.sin(x) + np.tanh(x) / np.cosh(x)
        step = f / fp
        x = x - step
        if np.all(np.abs(step) < 1e-15 * x):
            break
    return cast(FloatArray, x)


def cross_mode_wavenumbers(width: float, n_elastic: int, include_rocking: bool = True) -> FloatArray:
    r"""Cross-mode wavenumbers :math:`\gamma` at :math:`k_x = 0` (§2.10 of [1]_).

    Order: translation (:math:`\gamma = 0`), rocking (:math:`\gamma = 0`, only
    if ``include_rocking``), then the ``n_elastic`` free–free elastic modes
    :math:`\gamma_m = (\gamma_m L)/L` from :func:`free_free_beam_roots`.
    ``include_rocking=False`` gives the 1975 sequence of eq. 2.4.

    Parameters
    ----------
    width : float
        :math:`L` [m].
    n_elastic : int
        Number of elastic modes.
    include_rocking : bool, default True

    Returns
    -------
    numpy.ndarray
        :math:`\gamma` [1/m].

    Examples
    --------
    >>> np.round(cross_mode_wavenumbers(2.0, 2), 4).tolist()
    [0.0, 0.0, 2.365, 3.9266]
    """
    rigid = [0.0, 0.0] if include_rocking else [0.0]
    return cast(FloatArray, np.concatenate([rigid, free_free_beam_roots(n_elastic) / width]))


def _free_free_shape(y: ArrayLike, gl: float, width: float) -> FloatArray:
    """Free-free elastic mode, normalised to int_0^L psi^2 dy = L, psi(0) = 2."""
    s = np.asarray(y, dtype=float) / width  # 0..1
    x = gl
    sigma = (np.cosh(x) - np.cos(x)) / (np.sinh(x) - np.sin(x))
    # cosh(x s) - sigma sinh(x s) = [(1 - sigma) e^{x s} + (1 + sigma) e^{-x s}]/2,
    # with (1 - sigma) e^{x s} evaluated without overflow or cancellation.
    em = np.exp(-x)
    one_minus = (np.cos(x) - np.sin(x) - em) * 2.0 * np.exp(x * (s - 1.0)) / (1.0 - em**2 - 2.0 * np.sin(x) * em)
    hyper = 0.5 * (one_minus + (1.0 + sigma) * np.exp(-x * s))
    return cast(FloatArray, np.cos(x * s) - sigma * np.sin(x * s) + hyper)


def cross_mode_shapes(y: ArrayLike, width: float, n_elastic: int, include_rocking: bool = True) -> FloatArray:
    r"""Cross-mode shapes :math:`\psi_n(y)` at :math:`k_x = 0`, norm :math:`L`.

    Normalised as eq. 2.8b of [1]_, :math:`\int_0^L \psi_n^2 dy = L`:
    translation :math:`\psi = 1`; rocking :math:`\psi = \sqrt3 (2y/L - 1)`;
    elastic free–free modes
    :math:`\psi = \cos\gamma y + \cosh\gamma y - \sigma(\sin\gamma y +
    \sinh\gamma y)`, :math:`\sigma = (\cosh\gamma L - \cos\gamma L)/
    (\sinh\gamma L - \sin\gamma L)` (Blevins 1979 [2]_), with
    :math:`\psi(0) = 2` (the 1975 figures normalise to :math:`-1` at the
    edge instead; only :math:`\psi^2` enters eqs. 2.56–2.58).

    Parameters
    ----------
    y : array_like
        Position across the track from one end [m].
    width : float
        :math:`L` [m].
    n_elastic : int
        Number of elastic modes.
    include_rocking : bool, default True

    Returns
    -------
    numpy.ndarray
        Shape ``(n_modes,) + y.shape``, same order as
        :func:`cross_mode_wavenumbers` [-].

    Examples
    --------
    >>> np.round(cross_mode_shapes([0.0, 1.0], 1.0, 1), 6).tolist()
    [[1.0, 1.0], [-1.732051, 1.732051], [2.0, 2.0]]
    """
    y = np.asarray(y, dtype=float)
    shapes = [np.ones_like(y)]
    if include_rocking:
        shapes.append(np.sqrt(3.0) * (2.0 * y / width - 1.0))
    for gl in free_free_beam_roots(n_elastic):
        shapes.append(_free_free_shape(y, gl, width))
    return cast(FloatArray, np.stack(shapes))


def tie_cross_modes(ties: SlabParameters, n_elastic: int = 3, include_rocking: bool = True) -> dict[str, FloatArray]:
    r"""Cross-modes of smeared ties at :math:`k_x = 0` (§2.10 of [1]_).

    Parameters
    ----------
    ties : SlabParameters
        From :func:`smeared_tie_parameters`.
    n_elastic : int, default 3
    include_rocking : bool, default True

    Returns
    -------
    dict
        ``gamma`` [1/m], ``psi_y0`` (:math:`\psi_n(y_0)` at the rail) [-],
        ``omega`` (:math:`\omega_n`) [rad/s], ``frequency`` [Hz].

    Examples
    --------
    >>> p = SlabParameters(100.0, 1.0e6, 2.0, 0.0, 1.0e6, 0.1, 1.0)
    >>> m = tie_cross_modes(p, 1)
    >>> np.round(m["psi_y0"], 6).tolist()
    [1.0, 0.0, -1.215644]
    """
    gamma = cross_mode_wavenumbers(ties.width, n_elastic, include_rocking)
    psi = cross_mode_shapes(ties.rail_position, ties.width, n_elastic, include_rocking)
    omega = cut_on_frequencies(ties, gamma**4)
    return {"gamma": gamma, "psi_y0": psi, "omega": omega, "frequency": omega / (2.0 * np.pi)}


# ---------------------------------------------------------------------------
# Eqs. 2.56 - 2.59
# ---------------------------------------------------------------------------


def _tie_denominator(omega: ArrayLike, ties: SlabParameters, gamma: ArrayLike) -> FloatArray:
    omega_os2 = ties.support_stiffness / ties.mass_per_area
    w2 = np.asarray(omega, dtype=float)[..., None] ** 2
    g4 = np.asarray(gamma, dtype=float) ** 4
    return (1.0 - w2 / omega_os2 + ties.bending_stiffness / ties.support_stiffness * g4) ** 2 + ties.support_loss_factor**2


def eq_2_56_force_spectrum(
    kx: FloatOrArray, omega: FloatOrArray, rail: RailParameters, ties: SlabParameters, gamma: ArrayLike, psi_y0: ArrayLike
) -> FloatArray:
    r"""Wavenumber spectrum of the tie-pad force per mode, eq. 2.56 of [1]_.

    .. math::

        \frac{S_{F_n}(k_x,\omega)}{S_q(\omega)} =
        \frac{\omega_{or}^4(1+\delta_r^2)\psi_n^2(y_0)}
        {|\omega_{or}^2(1-j\delta_r) + \frac{E_rI_r}{\rho_r}k_x^4 - \omega^2|^2}
        \cdot \frac{\omega_{os}^4(1+\delta_s^2)}
        {|\omega_{os}^2(1-j\delta_s) + \frac{D_y}{\rho_s}\gamma_n^4 - \omega^2|^2}

    As printed (chaining; valid below the rail resonance). It omits both the
    factor :math:`L` of eq. 2.28 and the :math:`1/L^2` of the modal mass (see
    the module notes).

    Parameters
    ----------
    kx : array_like
        Wavenumber along the track [rad/m].
    omega : array_like
        Angular frequency [rad/s]; broadcast with ``kx``.
    rail : RailParameters
    ties : SlabParameters
        Smeared ties (:func:`smeared_tie_parameters`).
    gamma : array_like
        :math:`\gamma_n` [1/m], shape ``(n,)``.
    psi_y0 : array_like
        :math:`\psi_n(y_0)` [-], shape ``(n,)``.

    Returns
    -------
    numpy.ndarray
        Shape ``broadcast(kx, omega).shape + (n,)`` [-].

    Examples
    --------
    At :math:`k_x = 0`, :math:`\omega = 0`, mode 1, it is
    :math:`(1+\delta_r^2)(1+\delta_s^2)/((1+\delta_r^2)(1+\delta_s^2)) = 1`:

    >>> r = RailParameters(50.0, 1.0e7, 5.0e7, 0.2)
    >>> t = SlabParameters(300.0, 1.0e6, 2.5, 0.0, 3.0e6, 0.1, 0.6)
    >>> round(float(eq_2_56_force_spectrum(0.0, 0.0, r, t, [0.0], [1.0])[0]), 12)
    1.0
    """
    omega_or2 = rail.fastener_stiffness / rail.mass_per_length
    kx, omega = np.broadcast_arrays(np.asarray(kx, dtype=float), np.asarray(omega, dtype=float))
    rail_den = (
        np.abs(omega_or2 * (1.0 - 1j * rail.fastener_loss_factor) + rail.bending_stiffness / rail.mass_per_length * kx**4 - omega**2) ** 2
    )
    rail_part = omega_or2**2 * (1.0 + rail.fastener_loss_factor**2) / rail_den
    tie_part = (1.0 + ties.support_loss_factor**2) / _tie_denominator(omega, ties, gamma)
    return cast(FloatArray, rail_part[..., None] * np.asarray(psi_y0, dtype=float) ** 2 * tie_part)


def eq_2_57_integrated_spectrum(
    omega: ArrayLike, rail: RailParameters, ties: SlabParameters, gamma: ArrayLike, psi_y0: ArrayLike
) -> FloatArray:
    r"""Integrated spectrum of the tie-pad force, eq. 2.57 of [1]_.

    .. math::

        \frac{\Pi_F}{S_q} = \sum_n
        \frac{(1+\delta_s^2)(1+\delta_r^2) L\psi_n^2(y_0)}
        {(1 - \omega^2/\omega_{os}^2 + \frac{D_y}{K_s}\gamma_n^4)^2 + \delta_s^2}
        \cdot\frac{1}{2\pi}\int\frac{dk_x}{(1+k_x^4/\kappa_1)^2+\delta_r^2}

    with the integral evaluated exactly (:func:`reportgen.models.rail.rail_wavenumber_integral`).
    As printed: dimensionless, :math:`L^2` times the consistent
    :math:`\Pi_F/S_q` [1/m^2] (module notes).

    Parameters
    ----------
    omega : array_like
        [rad/s].
    rail : RailParameters
    ties : SlabParameters
    gamma, psi_y0 : array_like
        Cross-modes, shape ``(n,)`` (:func:`tie_cross_modes`).

    Returns
    -------
    numpy.ndarray
        :math:`\Pi_F/S_q` as printed [-], shape of ``omega``.

    Examples
    --------
    >>> r = RailParameters(50.0, 1.0e7, 5.0e7, 0.0)
    >>> t = SlabParameters(300.0, 1.0e6, 2.5, 0.0, 3.0e6, 0.0, 0.6)
    >>> round(float(eq_2_57_integrated_spectrum(0.0, r, t, [0.0], [1.0])), 12)
    0.991285559476
    """
    integral = rail_model.rail_wavenumber_integral(rail_model.kappa1(rail), rail.fastener_loss_factor)
    num = (1.0 + ties.support_loss_factor**2) * (1.0 + rail.fastener_loss_factor**2) * ties.width * np.asarray(psi_y0, dtype=float) ** 2
    return cast(FloatArray, np.sum(num / _tie_denominator(omega, ties, gamma), axis=-1) * integral)


def eq_2_58_integrated_spectrum(
    omega: ArrayLike,
    rail: RailParameters,
    ties: SlabParameters,
    gamma: ArrayLike,
    psi_y0: ArrayLike,
    form: Literal["published", "corrected"] = "published",
) -> FloatArray:
    r"""Integrated spectrum of the tie-pad force, eq. 2.58 of [1]_ (:math:`\delta_r<1`).

    .. math::

        \frac{\Pi_F}{S_q} = \sum_n
        \frac{(1+\delta_s^2) L\psi_n^2(y_0)(\kappa_1/64)^{1/4}}
        {(1 - \omega^2/\omega_{os}^2 + \frac{D_y}{K_s}\gamma_n^4)^2 + \delta_s^2}

    Parameters
    ----------
    omega : array_like
        [rad/s].
    rail : RailParameters
    ties : SlabParameters
    gamma, psi_y0 : array_like
        Cross-modes, shape ``(n,)``.
    form : {"published", "corrected"}
        ``"published"``: as printed, with :math:`(\kappa_1/64)^{1/4}` and no
        :math:`(1+\delta_r^2)`. ``"corrected"``: the factor replaced by
        :math:`(1+\delta_r^2)\,I(\delta_r)`, i.e. eq. 2.57 exactly.

    Returns
    -------
    numpy.ndarray
        :math:`\Pi_F/S_q` in the printed normalisation [-].

    Examples
    --------
    >>> r = RailParameters(50.0, 1.0e7, 5.0e7, 0.0)
    >>> t = SlabParameters(300.0, 1.0e6, 2.5, 0.0, 3.0e6, 0.0, 0.6)
    >>> round(float(eq_2_58_integrated_spectrum(0.0, r, t, [0.0], [1.0])), 12)
    1.321714079301
    """
    if form == "corrected":
        return eq_2_57_integrated_spectrum(omega, rail, ties, gamma, psi_y0)
    if form != "published":
        raise ValueError("form must be 'published' or 'corrected'")
    factor = rail_model.rail_wavenumber_integral(rail_model.kappa1(rail), form="published")
    num = (1.0 + ties.support_loss_factor**2) * ties.width * np.asarray(psi_y0, dtype=float) ** 2 * factor
    return cast(FloatArray, np.sum(num / _tie_denominator(omega, ties, gamma), axis=-1))


def eq_2_59_second_factor(width: ArrayLike, kappa1: ArrayLike, form: Literal["published", "delta0"] = "published") -> FloatArray:
    r"""The "second term" of eq. 2.59 of [1]_, :math:`L(\kappa_1/64)^{1/4}`.

    §2.10 of [1]_ says it is "approximately equal to two for typical
    floating-tie systems". It is dimensionless (:math:`L` [m] times
    :math:`\kappa_1^{1/4}` [1/m]), hence the same in feet and metres. For
    Appendix A (:math:`L` = 10 ft, :math:`\kappa_1` = 0.041 ft^-4) it is
    1.591 as printed and 1.193 with the correct factor; it is 2.2 for the
    :math:`\kappa_1 \approx 0.16` ft^-4 of eq. 2.55 (RE 100 rail,
    200 Hz rail resonance).

    Parameters
    ----------
    width : array_like
        :math:`L` [m].
    kappa1 : array_like
        [1/m^4].
    form : {"published", "delta0"}
        Factor :math:`(\kappa_1/64)^{1/4}` or the correct
        :math:`3\kappa_1^{1/4}/(8\sqrt2)` (see
        :func:`reportgen.models.rail.rail_wavenumber_integral`).

    Returns
    -------
    numpy.ndarray or float
        [-].

    Examples
    --------
    >>> ft = 0.3048
    >>> round(float(eq_2_59_second_factor(10 * ft, 0.041 / ft**4)), 4)
    1.5909
    >>> round(float(eq_2_59_second_factor(10.0, 0.041)), 4)
    1.5909
    >>> round(float(eq_2_59_second_factor(10 * ft, 0.041 / ft**4, "delta0")), 4)
    1.1932
    """
    return cast(FloatArray, np.asarray(width, dtype=float) * rail_model.rail_wavenumber_integral(kappa1, form=form))


def eq_2_59_integrated_spectrum(
    omega: ArrayLike,
    omega_os: float,
    delta_s: float,
    width: ArrayLike,
    kappa1: ArrayLike,
    form: Literal["published", "delta0"] = "published",
) -> FloatArray:
    r"""First-cross-mode integrated spectrum of the ties, eq. 2.59 of [1]_.

    .. math::

        \frac{\Pi_F}{S_q} = \frac{1+\delta_s^2}
        {(1-\omega^2/\omega_{os}^2)^2 + \delta_s^2}\; L\left(\frac{\kappa_1}{64}\right)^{1/4}

    (printed with :math:`\kappa` for :math:`\kappa_1` and
    :math:`\|F(\omega)\|/S_Q` for :math:`\Pi_F/S_q`). The first factor is the
    SDOF :math:`T_F^2` of eq. 2.47.

    Parameters
    ----------
    omega : array_like
        [rad/s].
    omega_os : float
        :math:`\omega_{os} = \sqrt{K_s/\rho_s}` [rad/s].
    delta_s : float
        [-].
    width : float
        :math:`L` [m].
    kappa1 : float
        [1/m^4].
    form : {"published", "delta0"}
        See :func:`eq_2_59_second_factor`.

    Returns
    -------
    numpy.ndarray or float
        :math:`\Pi_F/S_q` in the printed normalisation [-].

    Examples
    --------
    >>> round(float(eq_2_59_integrated_spectrum(0.0, 10.0, 0.0, 2.0, 4.0)), 12)
    1.0
    """
    r2 = (np.asarray(omega, dtype=float) / omega_os) ** 2
    tf2 = (1.0 + delta_s**2) / ((1.0 - r2) ** 2 + delta_s**2)
    return tf2 * eq_2_59_second_factor(width, kappa1, form)
