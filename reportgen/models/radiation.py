r"""Sound power radiated by the floating slab, §2.8 of [1] (eq. 2.43-2.46).

Only wavenumbers below the acoustic wavenumber radiate efficiently, so [1]
approximates the radiated power by the plane-radiator form with a radiation
efficiency :math:`\sigma_{rad}` (eq. 2.43),

.. math:: W_{rad}(\omega) \approx \rho_0c_0\sigma_{rad}\int_S |\dot w|^2\,dS ,

and, since the floor pressure under the slab is :math:`K_s^*w` with
:math:`|K_s^*|^2 = K_s^2(1+\delta_s^2)`, relates it to the integrated spectrum of
the tunnel-floor force (eq. 2.46),

.. math:: \frac{W_{rad}}{S_q} = \frac{\rho_0c_0\sigma_{rad}}{K_s^2(1+\delta_s^2)}\,\omega^2\,
          \frac{\Pi_F}{S_q} .

[1] takes :math:`\sigma_{rad} = 1` above 70 Hz (its ref. [6]); below, 1 is an
upper bound.

Public API
----------
:data:`RHO0_C0_AIR`
    Characteristic impedance of air at 20 °C and 1 atm [kg/(m^2 s)].
:func:`radiated_power_from_velocity`
    Eq. 2.43: :math:`\rho_0c_0\sigma_{rad}\int|v|^2 dS` [W].
:func:`radiated_power`
    Eq. 2.46: radiated power per unit rail force spectrum from :math:`\Pi_F/S_q`.

References
----------
.. [1] J.E. Manning, D.C. Hyland, G. Tocci, *Vibration Prediction Model for
   Floating-Slab Rail Transit Track*, UMTA-MA-06-0025-75-13, US DOT, 1975.
.. [2] L.E. Kinsler, A.R. Frey, A.B. Coppens, J.V. Sanders, *Fundamentals of
   Acoustics*, 4th ed., Wiley, 2000, Appendix A10 (air at 20 °C, 1 atm).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

__all__ = ["RHO0_C0_AIR", "radiated_power_from_velocity", "radiated_power"]

#: Characteristic impedance :math:`\rho_0c_0` of dry air at 20 °C and 101.325 kPa
#: [kg/(m^2 s)]: :math:`\rho_0` = 1.204 kg/m^3, :math:`c_0` = 343.2 m/s (ideal gas,
#: [2]); 413.2, the "413" of the report figures.
RHO0_C0_AIR = 1.204 * 343.2


def radiated_power_from_velocity(
    velocity_squared_area_integral: ArrayLike, sigma_rad: ArrayLike = 1.0, rho0_c0: float = RHO0_C0_AIR
) -> NDArray[np.float64]:
    r"""Radiated sound power of a vibrating surface, eq. 2.43 of [1].

    :math:`W = \rho_0c_0\sigma_{rad}\int_S|v|^2 dS`; with :math:`\sigma_{rad} = 1`
    this is the power of a large plane radiator (a baffled piston with
    :math:`ka \gg 1`), :math:`\rho_0c_0S\langle v^2\rangle`.

    Parameters
    ----------
    velocity_squared_area_integral : array_like
        :math:`\int_S |v|^2 dS` [m^4/s^2] (mean-square velocity times area; or a
        spectral density of it, [m^4/s^2/Hz], for a power spectrum).
    sigma_rad : array_like, default 1
        Radiation efficiency [-].
    rho0_c0 : float, default :data:`RHO0_C0_AIR`
        Characteristic impedance of the fluid [kg/(m^2 s)].

    Returns
    -------
    numpy.ndarray
        Radiated power [W] (or its spectral density, [W/Hz]).

    Examples
    --------
    >>> float(radiated_power_from_velocity(2.0, 0.5, 400.0))
    400.0
    """
    return np.asarray(rho0_c0 * np.asarray(sigma_rad, dtype=float) * np.asarray(velocity_squared_area_integral), dtype=float)


def radiated_power(
    omega: ArrayLike,
    integrated_force_spectrum: ArrayLike,
    support_stiffness: float,
    support_loss_factor: float,
    sigma_rad: ArrayLike = 1.0,
    rho0_c0: float = RHO0_C0_AIR,
) -> NDArray[np.float64]:
    r"""Sound power radiated by the slab per unit rail force spectrum, eq. 2.46 of [1].

    .. math:: \frac{W_{rad}}{S_q} = \frac{\rho_0c_0\sigma_{rad}}{K_s^2(1+\delta_s^2)}\,\omega^2\,
              \frac{\Pi_F}{S_q}

    (summed over the modes, eq. 2.44a, when :math:`\Pi_F` is the total integrated spectrum).

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s].
    integrated_force_spectrum : array_like
        :math:`\Pi_F/S_q` [m^-2] (eq. 2.28), same shape as ``omega``.
    support_stiffness : float
        :math:`K_s` per unit slab area [N/m^3].
    support_loss_factor : float
        :math:`\delta_s` [-].
    sigma_rad : array_like, default 1
        Radiation efficiency [-] (1 above 70 Hz per [1]; an upper bound below).
    rho0_c0 : float, default :data:`RHO0_C0_AIR`
        [kg/(m^2 s)].

    Returns
    -------
    numpy.ndarray
        :math:`W_{rad}/S_q` [W/N^2] (power spectral density per rail force spectral density).

    Examples
    --------
    >>> float(radiated_power(2.0, 3.0, 1.0, 0.0, rho0_c0=1.0))
    12.0
    """
    w = np.asarray(omega, dtype=float)
    ks2 = support_stiffness**2 * (1 + support_loss_factor**2)
    return np.asarray(rho0_c0 * np.asarray(sigma_rad, dtype=float) * w**2 * np.asarray(integrated_force_spectrum) / ks2, dtype=float)
