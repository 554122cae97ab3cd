r"""Nonresonant (high-damping) integrated spectrum and the comparison with the SDOF model (§2.6.2, §2.9 of [1]).

Eq. 2.33-2.39 (the chained first-mode response, exact in :math:`k_x`, and its
approximations) and eq. 2.53-2.55 (the same through the SDOF transmissibility).
The rail integral :math:`(\kappa_1/64)^{1/4}` is
:func:`reportgen.models.rail.rail_wavenumber_integral`; the SDOF transmissibility
(eq. 2.47, eq. 4.1) is :mod:`reportgen.models.sdof`. Conventions and notation:
:mod:`reportgen.models.slab_1975`.

References
----------
.. [1] J.E. Manning, D.C. Hyland, G. Tocci, *Vibration Prediction Model for
   Floating-Slab Rail Transit Track*, UMTA-MA-06-0025-75-13, US DOT, 1975.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, cast

import numpy as np
from numpy.typing import NDArray

from reportgen.models import rail as rail_model
from reportgen.models.arrays import ComplexArray, FloatArray, FloatOrArray
from reportgen.models.parameters import RailParameters, SlabParameters
from reportgen.models.slab_1975.dispersion import derived_parameters
from reportgen.models.slab_1975.light_damping import integrated_spectrum_light_damping

__all__ = [
    "FOOT",
    "EQ_2_55_LENGTH",
    "nonresonant_integrand",
    "nonresonant_integrated_spectrum_chained",
    "nonresonant_integrated_spectrum_eq_2_36",
    "nonresonant_integrated_spectrum_eq_2_39",
    "nonresonant_integrated_spectrum_eq_2_39_as_printed",
    "nonresonant_valid",
    "integrated_spectrum_high_damping",
    "first_mode_zero_wavenumber_transmissibility",
    "nonresonant_integrated_spectrum_eq_2_54",
    "nonresonant_integrated_spectrum_eq_2_54_as_printed",
    "nonresonant_integrated_spectrum_eq_2_55",
    "nonresonant_integrated_spectrum_eq_2_55_as_printed",
]

#: International foot [m] (exact); eq. 2.55 and its printed "L in feet".
FOOT = 0.3048
#: The 4.5 ft of eq. 2.55, :math:`(\kappa_1/64)^{-1/4}` for RE 100 rail at 200 Hz [m].
EQ_2_55_LENGTH = 4.5 * FOOT


# ---------------------------------------------------------------------------
# High damping, nonresonant response: eq. 2.33 - 2.39
# ---------------------------------------------------------------------------


def _int_inverse_quartic(p: NDArray[np.complexfloating[Any, Any]]) -> ComplexArray:
    r"""``int_{-inf}^{inf} dk / (k^4 - p) = pi / (sqrt(2) (-p)^{3/4})`` (principal branch), p not in [0, inf)."""
    return cast(ComplexArray, np.pi / (np.sqrt(2.0) * (-p + 0j) ** 0.75))


def _int_product_of_poles(poles: Sequence[NDArray[np.complexfloating[Any, Any]]]) -> ComplexArray:
    r"""``int dk / prod_i (k^4 - p_i)`` for distinct p_i by partial fractions."""
    total: NDArray[Any] | float = 0.0
    for i, pi in enumerate(poles):
        c: NDArray[Any] | float = 1.0
        for j, pj in enumerate(poles):
            if j != i:
                c = c * (pi - pj)
        total = total + _int_inverse_quartic(pi) / c
    return cast(ComplexArray, total)


def _published_rail_integral(kappa1: FloatOrArray) -> FloatArray:
    # the (kappa1/64)^(1/4) of eq. 2.39/2.54 (the unsquared integral; see rail.rail_wavenumber_integral)
    return rail_model.rail_wavenumber_integral(kappa1, form="published")


def nonresonant_integrand(kx: FloatOrArray, omega: FloatOrArray, rail: RailParameters, slab: SlabParameters) -> FloatArray:
    r"""Wavenumber integrand of eq. 2.36 of [1] (first mode), as corrected.

    .. math:: \left[\left(1 + \frac{k_x^4}{\kappa_1}\right)^2 + \delta_r^2\right]^{-1}
              \left[\left(1 - \frac{\omega_{or}^2}{\omega^2}\frac{k_x^4}{\kappa_2}\right)^2
              + \frac{\omega_{os}^4}{\omega^4}\delta_s^2\right]^{-1}

    Printed: :math:`\kappa_1^2`, :math:`\kappa_2^2`, outer squares on both
    brackets and :math:`(\omega_{os}^2/\omega^2)\delta_s^2`; all four are
    inconsistent with eq. 2.35 (from which it is derived, for
    :math:`\omega_{os} \ll \omega \ll \omega_{or}`) and the first two with
    dimensions (:math:`k_x^4/\kappa_1^2` is not dimensionless).

    Parameters
    ----------
    kx : array_like
        [rad/m].
    omega : array_like
        [rad/s].
    rail : RailParameters
    slab : SlabParameters

    Returns
    -------
    numpy.ndarray or float
        [-].
    """
    p = derived_parameters(rail, slab)
    k4 = np.asarray(kx, dtype=float) ** 4
    w2 = np.asarray(omega, dtype=float) ** 2
    rail_f = (1.0 + k4 / p.kappa1) ** 2 + rail.fastener_loss_factor**2
    slab_f = (1.0 - p.omega_or**2 / w2 * k4 / p.kappa2) ** 2 + (p.omega_os**2 / w2 * slab.support_loss_factor) ** 2
    return cast(FloatArray, 1.0 / (rail_f * slab_f))


def _positive_loss(x: float) -> float:
    # the partial-fraction closed forms need distinct poles: floor the loss factor
    return max(float(x), 1e-6)


def nonresonant_integrated_spectrum_chained(omega: FloatOrArray, rail: RailParameters, slab: SlabParameters) -> FloatArray:
    r"""Nonresonant (chained) first-mode integrated spectrum, eq. 2.34 with eq. 2.35 of [1], exact in :math:`k_x`.

    .. math::

        \frac{\Pi_F}{S_q} = \frac{K_s^2(1+\delta_s^2)L}{2\pi}\int dk_x \frac{S_{w_1}}{S_q},\qquad
        \frac{S_{w_1}}{S_q} = \frac{\omega_{or}^4(1+\delta_r^2)}{\rho_s^2 L^2}
        \frac{1}{|\omega_{or}^2(1-j\delta_r) + \frac{E_rI_r}{\rho_r}k_x^4 - \omega^2|^2
                 |\omega_{os}^2(1-j\delta_s) + \frac{D}{\rho_s}k_x^4 - \omega^2|^2}

    (:math:`n = 1`, :math:`\gamma_1 = 0`, :math:`\psi_1 = 1`). The factor
    :math:`1/L^2` is missing from the printed eq. 2.35: the fastener line load
    :math:`K_r^*\xi\,\delta(y - y_0)` projects on mode n as
    :math:`K_r^*\xi\,\psi_n(y_0)/L` (norm eq. 2.8b; cf. the coupling
    :math:`\beta\kappa_2 = K_r/(LD)` of eq. C.5b). The :math:`k_x` integral is
    done in closed form by partial fractions in :math:`k_x^4` (no
    :math:`\omega_{os}\ll\omega\ll\omega_{or}` approximation). Loss factors
    are floored at 1e-6.

    Parameters
    ----------
    omega : array_like
        [rad/s].
    rail : RailParameters
    slab : SlabParameters

    Returns
    -------
    numpy.ndarray or float
        :math:`\Pi_F/S_q` [m^-2].
    """
    p = derived_parameters(rail, slab)
    w2 = np.asarray(omega, dtype=float) ** 2
    dr_, ds_ = _positive_loss(rail.fastener_loss_factor), _positive_loss(slab.support_loss_factor)
    p_r = -p.kappa1 * (1.0 - 1j * dr_ - w2 / p.omega_or**2)
    p_s = p.kappa2 / p.omega_or**2 * (w2 - p.omega_os**2 * (1.0 - 1j * ds_))
    integral = _int_product_of_poles([p_r, np.conj(p_r), p_s, np.conj(p_s)]).real
    pre = (
        p.omega_os**4
        * (1.0 + slab.support_loss_factor**2)
        * (1.0 + rail.fastener_loss_factor**2)
        * p.kappa1**2
        * p.kappa2**2
        / (slab.width * p.omega_or**4)
    )
    return pre * integral / (2.0 * np.pi)


def nonresonant_integrated_spectrum_eq_2_36(omega: FloatOrArray, rail: RailParameters, slab: SlabParameters) -> FloatArray:
    r"""Nonresonant integrated spectrum, eq. 2.36 of [1] as corrected, exact in :math:`k_x`.

    .. math:: \frac{\Pi_F}{S_q} = \left(\frac{\omega_{os}}{\omega}\right)^4(1+\delta_s^2)(1+\delta_r^2)
              \frac{1}{L}\,\frac{1}{2\pi}\int_{-\infty}^{\infty} dk_x\,I(k_x, \omega)

    with :math:`I` from :func:`nonresonant_integrand`. Printed with :math:`L`
    instead of :math:`1/L` (follows from the missing :math:`1/L^2` of eq.
    2.35): as printed :math:`\Pi_F/S_q` would be dimensionless, whereas
    eq. 2.28 makes it [m^-2], as does the :math:`1/(2L)` of eq. 2.29b. The
    integral is done in closed form (partial fractions in :math:`k_x^4`).
    Approximation of :func:`nonresonant_integrated_spectrum_chained` for
    :math:`\omega_{os} \ll \omega \ll \omega_{or}`. Loss factors floored at 1e-6.

    Parameters
    ----------
    omega : array_like
        [rad/s].
    rail : RailParameters
    slab : SlabParameters

    Returns
    -------
    numpy.ndarray or float
        :math:`\Pi_F/S_q` [m^-2].
    """
    p = derived_parameters(rail, slab)
    w2 = np.asarray(omega, dtype=float) ** 2
    dr_, ds_ = _positive_loss(rail.fastener_loss_factor), _positive_loss(slab.support_loss_factor)
    p_r = -p.kappa1 * (1.0 - 1j * dr_) + 0.0 * w2
    p_s = p.kappa2 * w2 / p.omega_or**2 * (1.0 + 1j * ds_ * p.omega_os**2 / w2)
    scale = p.kappa1**2 * (p.kappa2 * w2 / p.omega_or**2) ** 2
    integral = scale * _int_product_of_poles([p_r, np.conj(p_r), p_s, np.conj(p_s)]).real
    pre = p.omega_os**4 / w2**2 * (1.0 + slab.support_loss_factor**2) * (1.0 + rail.fastener_loss_factor**2) / slab.width
    return pre * integral / (2.0 * np.pi)


def nonresonant_integrated_spectrum_eq_2_39(omega: FloatOrArray, rail: RailParameters, slab: SlabParameters) -> FloatArray:
    r"""Nonresonant integrated spectrum, eq. 2.39 of [1] with the minimal repair :math:`L \to 1/L`.

    .. math:: \frac{\Pi_F}{S_q} \approx \left(\frac{\omega_{os}}{\omega}\right)^4(1+\delta_s^2)(1+\delta_r^2)
              \left(\frac{\kappa_1}{64}\right)^{1/4}\frac{1}{L}

    Valid for :math:`\omega_{os} < \omega < \omega_{or}`, eq. 2.37 and
    :math:`\delta_r < 1` (:func:`nonresonant_valid`). Note the factor
    :math:`(\kappa_1/64)^{1/4}` is the unsquared rail integral; the squared
    integral of eq. 2.38 gives :math:`\frac34(\kappa_1/64)^{1/4}` for
    :math:`\delta_r \to 0` (:func:`reportgen.models.rail.rail_wavenumber_integral`), so eq. 2.39
    lies 4/3 (1.25 dB) above the :math:`\delta_s \to 0`, :math:`\delta_r \to 0`
    limit of eq. 2.36. Kept as published apart from :math:`1/L`.

    Parameters
    ----------
    omega : array_like
        [rad/s].
    rail : RailParameters
    slab : SlabParameters

    Returns
    -------
    numpy.ndarray or float
        :math:`\Pi_F/S_q` [m^-2].
    """
    return nonresonant_integrated_spectrum_eq_2_39_as_printed(omega, rail, slab) / slab.width**2


def nonresonant_integrated_spectrum_eq_2_39_as_printed(omega: FloatOrArray, rail: RailParameters, slab: SlabParameters) -> FloatArray:
    r"""Eq. 2.39 of [1] as printed: :math:`(\omega_{os}/\omega)^4(1+\delta_s^2)(1+\delta_r^2)(\kappa_1/64)^{1/4}L`.

    Dimensionless, so it cannot be the :math:`\Pi_F/S_q` [m^-2] of eq. 2.28;
    it equals :math:`L^2\,\Pi_F/S_q` of the corrected eq. 2.39. For comparison.

    Returns
    -------
    numpy.ndarray or float
        Printed expression [-].
    """
    p = derived_parameters(rail, slab)
    omega = np.asarray(omega, dtype=float)
    return (
        (p.omega_os / omega) ** 4
        * (1.0 + slab.support_loss_factor**2)
        * (1.0 + rail.fastener_loss_factor**2)
        * _published_rail_integral(p.kappa1)
        * slab.width
    )


def nonresonant_valid(omega: FloatOrArray, rail: RailParameters, slab: SlabParameters) -> NDArray[np.bool_]:
    r"""Validity flag of eq. 2.36-2.39 of [1].

    True where :math:`\omega_{os} < \omega < \omega_{or}` (§2.6.2),
    :math:`\kappa_1/\kappa_2 < (\omega/\omega_{or})^2` (eq. 2.37) and
    :math:`\delta_r < 1`. Together these require
    :math:`\sqrt{\kappa_1/\kappa_2} < \omega/\omega_{or} < 1`: for Appendix A
    case 1 (:math:`\kappa_1/\kappa_2 = 0.95`) only 0.976-1.0
    :math:`\omega_{or}`. The report's further assumption
    :math:`\omega_{2s} \gg \omega_{or}` is not tested here.

    Parameters
    ----------
    omega : array_like
        [rad/s].
    rail : RailParameters
    slab : SlabParameters

    Returns
    -------
    numpy.ndarray of bool
    """
    p = derived_parameters(rail, slab)
    omega = np.asarray(omega, dtype=float)
    return (
        (omega > p.omega_os) & (omega < p.omega_or) & (p.kappa1 / p.kappa2 < (omega / p.omega_or) ** 2) & (rail.fastener_loss_factor < 1.0)
    )


def integrated_spectrum_high_damping(omega: FloatOrArray, rail: RailParameters, slab: SlabParameters) -> FloatArray:
    r"""First-mode integrated spectrum for high damping, resonant + nonresonant, eq. 2.33 of [1].

    :math:`\Pi_F = \Pi_F^{resonant}` (eq. 2.29, n = 1) :math:`+ \Pi_F^{nonresonant}`
    (eq. 2.39 with :math:`1/L`).

    Returns
    -------
    numpy.ndarray or float
        :math:`\Pi_F/S_q` [m^-2].
    """
    return integrated_spectrum_light_damping(omega, rail, slab, n=1, psi=1.0) + nonresonant_integrated_spectrum_eq_2_39(omega, rail, slab)


# ---------------------------------------------------------------------------
# Comparison with the SDOF model: eq. 2.53 - 2.55 (eq. 2.47/4.1: reportgen.models.sdof)
# ---------------------------------------------------------------------------


def _sdof_t2(omega: FloatOrArray, omega_o: FloatOrArray, loss: FloatOrArray) -> FloatArray:
    w2 = np.asarray(omega, dtype=float) ** 2
    return cast(FloatArray, omega_o**4 * (1.0 + loss**2) / ((omega_o**2 - w2) ** 2 + loss**2 * omega_o**4))


def first_mode_zero_wavenumber_transmissibility(omega: FloatOrArray, rail: RailParameters, slab: SlabParameters) -> FloatArray:
    r"""Force transmissibility of the first slab mode at :math:`k_x = 0`, eq. 2.53 of [1].

    .. math:: T^2_{n=1,k_x=0} = \frac{\omega_{or}^4(1+\delta_r^2)}{(\omega_{or}^2 - \omega^2)^2 + \delta_r^2\omega_{or}^4}
              \cdot \frac{\omega_{os}^4(1+\delta_s^2)}{(\omega_{os}^2 - \omega^2)^2 + \delta_s^2\omega_{os}^4}

    The product of the rail-on-fasteners and slab-on-supports SDOF
    transmissibilities (chaining, :math:`\beta \to 0`). It is the total floor
    force per unit rail force, i.e. :math:`L|\hat F_1/\hat q|` at
    :math:`k_x = 0` (eq. 2.25 itself carries [m^-1]).

    Parameters
    ----------
    omega : array_like
        [rad/s].
    rail : RailParameters
    slab : SlabParameters

    Returns
    -------
    numpy.ndarray or float
        :math:`T_{n=1,k_x=0}` [-] (amplitude, the square root of eq. 2.53).
    """
    p = derived_parameters(rail, slab)
    return cast(
        FloatArray, np.sqrt(_sdof_t2(omega, p.omega_or, rail.fastener_loss_factor) * _sdof_t2(omega, p.omega_os, slab.support_loss_factor))
    )


def nonresonant_integrated_spectrum_eq_2_54(omega: FloatOrArray, rail: RailParameters, slab: SlabParameters) -> FloatArray:
    r"""Nonresonant integrated spectrum via the SDOF transmissibility, eq. 2.54 of [1] (with :math:`1/L`).

    .. math:: \frac{\Pi_F}{S_q} = T_F^2(\omega)(1+\delta_r^2)\left(\frac{\kappa_1}{64}\right)^{1/4}\frac1L,
              \qquad T_F^2 = \left(\frac{\omega_{os}}{\omega}\right)^4(1+\delta_s^2)\ \text{(eq. 2.50)}

    Identical to :func:`nonresonant_integrated_spectrum_eq_2_39` (that is how
    eq. 2.54 is obtained). :math:`1/(1+\delta_r^2)(\kappa_1/64)^{-1/4}` acts as an
    effective loaded track length.

    Returns
    -------
    numpy.ndarray or float
        :math:`\Pi_F/S_q` [m^-2].
    """
    return nonresonant_integrated_spectrum_eq_2_54_as_printed(omega, rail, slab) / slab.width**2


def nonresonant_integrated_spectrum_eq_2_54_as_printed(omega: FloatOrArray, rail: RailParameters, slab: SlabParameters) -> FloatArray:
    r"""Eq. 2.54 of [1] as printed (factor :math:`L`, dimensionless); for comparison.

    Returns
    -------
    numpy.ndarray or float
        [-].
    """
    p = derived_parameters(rail, slab)
    omega = np.asarray(omega, dtype=float)
    tf2 = (p.omega_os / omega) ** 4 * (1.0 + slab.support_loss_factor**2)  # eq. 2.50 squared
    return tf2 * (1.0 + rail.fastener_loss_factor**2) * _published_rail_integral(p.kappa1) * slab.width


def nonresonant_integrated_spectrum_eq_2_55(omega: FloatOrArray, rail: RailParameters, slab: SlabParameters) -> FloatArray:
    r"""Eq. 2.55 of [1] (RE 100 rail, :math:`f_{or}` = 200 Hz) with :math:`1/L`.

    :math:`\Pi_F/S_q = T_F^2(1+\delta_r^2)/(4.5\ \mathrm{ft}\cdot L)`, :math:`T_F`
    from eq. 2.50: eq. 2.54 with :math:`(\kappa_1/64)^{1/4} = 1/4.5` ft^-1.
    Only ``rail.fastener_loss_factor`` of ``rail`` is used.

    Returns
    -------
    numpy.ndarray or float
        :math:`\Pi_F/S_q` [m^-2].
    """
    p = derived_parameters(rail, slab)
    omega = np.asarray(omega, dtype=float)
    tf2 = (p.omega_os / omega) ** 4 * (1.0 + slab.support_loss_factor**2)
    return tf2 * (1.0 + rail.fastener_loss_factor**2) / (EQ_2_55_LENGTH * slab.width)


def nonresonant_integrated_spectrum_eq_2_55_as_printed(omega: FloatOrArray, rail: RailParameters, slab: SlabParameters) -> FloatArray:
    r"""Eq. 2.55 of [1] as printed, :math:`T_F^2(1+\delta_r^2)L/4.5` with :math:`L` in feet; for comparison.

    Returns
    -------
    numpy.ndarray or float
        [-].
    """
    p = derived_parameters(rail, slab)
    omega = np.asarray(omega, dtype=float)
    tf2 = (p.omega_os / omega) ** 4 * (1.0 + slab.support_loss_factor**2)
    return tf2 * (1.0 + rail.fastener_loss_factor**2) * (slab.width / FOOT) / 4.5
