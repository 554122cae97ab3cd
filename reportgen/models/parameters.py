"""Plain-SI parameter records shared by the track models.

Every field is a float in SI units (stated in brackets). Units are parsed and
converted only at the scenario boundary (:mod:`reportgen.units`); nothing in
:mod:`reportgen.models` knows about pint.

Sign convention (used by every model): time dependence :math:`e^{-j\\omega t}`
and spatial transform :math:`e^{+j k_x x}` as in eq. 2.14 and eq. C.3 of [1];
hysteretic ("solid") damping as a complex stiffness :math:`K^* = K(1 - j\\eta)`
(Fig. 2.1 of [1]). With :math:`e^{-j\\omega t}` a *negative* imaginary part of a
stiffness dissipates energy.

References
----------
.. [1] J.E. Manning, D.C. Hyland, G. Tocci, *Vibration Prediction Model for
   Floating-Slab Rail Transit Track*, UMTA-MA-06-0025-75-13, US DOT, 1975.
"""

from __future__ import annotations

from dataclasses import dataclass

#: Standard acceleration of gravity [m/s^2] (exact, CGPM 1901).
G_N = 9.80665


@dataclass(frozen=True)
class RailParameters:
    """Rail on a continuous resilient fastener layer (Fig. 2.1 of [1]).

    Attributes
    ----------
    mass_per_length : float
        :math:`\\rho_r`, rail mass per unit length [kg/m].
    bending_stiffness : float
        :math:`E_r I_r` [N m^2].
    fastener_stiffness : float
        :math:`K_r`, fastener stiffness per unit length of rail [N/m^2] (= N/m per m).
    fastener_loss_factor : float
        :math:`\\delta_r` (:math:`\\eta_r`), solid-damping loss factor [-].
    """

    mass_per_length: float
    bending_stiffness: float
    fastener_stiffness: float
    fastener_loss_factor: float


@dataclass(frozen=True)
class SlabParameters:
    """Floating slab: Bernoulli-Euler plate strip of width L on a continuous
    viscoelastic support on a rigid floor (Fig. 2.1 of [1]).

    Attributes
    ----------
    mass_per_area : float
        :math:`\\rho_s` [kg/m^2].
    bending_stiffness : float
        :math:`D`, flexural rigidity per unit width [N m] (the 1975 report uses
        :math:`E_s h^3/12`, without the Poisson factor).
    width : float
        :math:`L` [m].
    poisson_ratio : float
        :math:`\\mu` [-], enters only the free-edge conditions (eq. B.2/B.4).
    support_stiffness : float
        :math:`K_s`, support stiffness per unit area of slab [N/m^3].
    support_loss_factor : float
        :math:`\\delta_s` (:math:`\\eta_s`) [-].
    rail_position : float
        :math:`y_0`, distance of the rail (fastener line) from the slab edge [m].
    """

    mass_per_area: float
    bending_stiffness: float
    width: float
    poisson_ratio: float
    support_stiffness: float
    support_loss_factor: float
    rail_position: float
