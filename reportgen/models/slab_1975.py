r"""Closed-form approximations of the 1975 report for the full floating slab.

Every closed-form result of §2 (and Appendices A and C) of [1] for the
infinitely long floating slab, each in its own function named after what it
computes, with its equation number. They are implemented *as published*; where
the OCR of [1] (or the report itself) is damaged so that the printed form is
meaningless, the minimal repair is made, and -- where the printed form is still
evaluable -- the printed form is also provided as ``..._as_printed``. The
evidence for every repair is in ``docs/errata.md``.

Conventions (see :mod:`reportgen.models.parameters`): SI floats only; time
dependence :math:`e^{-j\omega t}`, transform :math:`e^{+jk_x x}`; hysteretic
damping :math:`K^* = K(1 - j\delta)`. All functions are vectorised over
frequency (and over the explicit float arguments of the parameter functions).

Notation used throughout:

* :math:`\kappa_1 = K_r/E_rI_r` (eq. 2.2d), :math:`\kappa_2 = \rho_s\omega_{or}^2/D`
  (eq. 2.5c), both [m^-4]; :math:`\beta = \rho_r/(L\rho_s)` (eq. 2.13b) [-];
* :math:`\Omega = \omega^2/\omega_{or}^2` and
  :math:`\epsilon = \omega_{os}^2/\omega_{or}^2` [-];
* :math:`\psi_n = \psi_n(y_0)`, the cross-mode shape at the rail, normalised
  per eq. 2.8b (:math:`\psi_1 \equiv 1`).

The "integrated spectrum" :math:`\Pi_F` (eq. 2.26-2.28) is the tunnel-floor
pressure spectrum integrated over the floor area; :math:`\Pi_F/S_q` therefore
has units [m^-2] (pressure^2 x area / force^2). Functions returning it say so.

References
----------
.. [1] J.E. Manning, D.C. Hyland, G. Tocci, *Vibration Prediction Model for
   Floating-Slab Rail Transit Track*, UMTA-MA-06-0025-75-13, US DOT, 1975.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from reportgen.models import rail as rail_model
from reportgen.models.cross_modes_1975 import cross_wavenumber, cross_wavenumber4_coefficients
from reportgen.models.parameters import RailParameters, SlabParameters

__all__ = [
    "DerivedParameters",
    "derived_parameters",
    "slab_resonance_frequency",
    "slab_wavenumber_parameter",
    "slab_wavenumber_parameter_appendix_a",
    "mass_ratio",
    "coupling_separation",
    "coupling_separation_as_printed",
    "slab_alpha4",
    "rail_impedance_first_mode",
    "rail_impedance_first_mode_as_printed",
    "uncoupled_rail_dispersion",
    "uncoupled_slab_dispersion",
    "coupling_tau",
    "damping_bandwidths",
    "rail_group_slowness",
    "slab_group_slowness",
    "integrated_spectrum_light_damping",
    "integrated_spectrum_light_damping_total",
    "damping_to_coupling_ratio",
    "light_damping_valid",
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
    "coincidence_frequency",
]

#: International foot [m] (exact); eq. 2.55 and its printed "L in feet".
FOOT = 0.3048
#: The 4.5 ft of eq. 2.55, :math:`(\kappa_1/64)^{-1/4}` for RE 100 rail at 200 Hz [m].
EQ_2_55_LENGTH = 4.5 * FOOT


# ---------------------------------------------------------------------------
# Derived parameters
# ---------------------------------------------------------------------------


class DerivedParameters(NamedTuple):
    """Subsidiary parameters of Appendix A of [1], all SI.

    Attributes
    ----------
    kappa1 : float
        :math:`\\kappa_1` [m^-4] (eq. 2.2d).
    kappa2 : float
        :math:`\\kappa_2` [m^-4] (eq. 2.5c).
    omega_or : float
        :math:`\\omega_{or}` [rad/s] (eq. 2.2c).
    omega_os : float
        :math:`\\omega_{os}` [rad/s] (eq. 2.5b).
    beta : float
        :math:`\\beta` [-] (eq. 2.13b).
    """

    kappa1: float
    kappa2: float
    omega_or: float
    omega_os: float
    beta: float


def slab_resonance_frequency(support_stiffness, mass_per_area):
    r"""Rigid-body resonance of the slab on its supports, eq. 2.5b of [1].

    :math:`\omega_{os} = \sqrt{K_s/\rho_s}`.

    Parameters
    ----------
    support_stiffness : array_like
        :math:`K_s` per unit slab area [N/m^3].
    mass_per_area : array_like
        :math:`\rho_s` [kg/m^2].

    Returns
    -------
    numpy.ndarray or float
        :math:`\omega_{os}` [rad/s].

    Examples
    --------
    >>> float(slab_resonance_frequency(9.0e6, 1000.0))
    94.86832980505137
    """
    return np.sqrt(np.asarray(support_stiffness, dtype=float) / np.asarray(mass_per_area, dtype=float))


def slab_wavenumber_parameter(omega_or, omega_os, support_stiffness, bending_stiffness):
    r"""Slab parameter :math:`\kappa_2`, eq. 2.5c of [1].

    .. math:: \kappa_2 = \left(\frac{\omega_{or}}{\omega_{os}}\right)^2 \frac{K_s}{D}

    Since :math:`K_s = \rho_s\omega_{os}^2` (eq. 2.5b) this is identically the
    Appendix A form :math:`\rho_s\omega_{or}^2/D`
    (:func:`slab_wavenumber_parameter_appendix_a`).

    Parameters
    ----------
    omega_or : array_like
        Rail resonance :math:`\omega_{or}` [rad/s].
    omega_os : array_like
        Slab resonance :math:`\omega_{os}` [rad/s].
    support_stiffness : array_like
        :math:`K_s` [N/m^3].
    bending_stiffness : array_like
        Slab flexural rigidity :math:`D` [N m].

    Returns
    -------
    numpy.ndarray or float
        :math:`\kappa_2` [m^-4].

    Examples
    --------
    >>> float(slab_wavenumber_parameter(100.0, 10.0, 2.0e5, 1.0e6))
    20.0
    """
    ratio2 = (np.asarray(omega_or, dtype=float) / np.asarray(omega_os, dtype=float)) ** 2
    return ratio2 * np.asarray(support_stiffness, dtype=float) / np.asarray(bending_stiffness, dtype=float)


def slab_wavenumber_parameter_appendix_a(mass_per_area, omega_or, bending_stiffness):
    r"""Slab parameter in the form of Appendix A of [1]: :math:`\kappa_2 = \rho_s\omega_{or}^2/D`.

    Equal to eq. 2.5c whenever :math:`K_s = \rho_s\omega_{os}^2` (eq. 2.5b).

    Parameters
    ----------
    mass_per_area : array_like
        :math:`\rho_s` [kg/m^2].
    omega_or : array_like
        :math:`\omega_{or}` [rad/s].
    bending_stiffness : array_like
        :math:`D` [N m].

    Returns
    -------
    numpy.ndarray or float
        :math:`\kappa_2` [m^-4].

    Examples
    --------
    >>> float(slab_wavenumber_parameter_appendix_a(2000.0, 100.0, 1.0e6))
    20.0
    """
    return (np.asarray(mass_per_area, dtype=float) * np.asarray(omega_or, dtype=float) ** 2
            / np.asarray(bending_stiffness, dtype=float))


def mass_ratio(rail_mass_per_length, slab_mass_per_area, width):
    r"""Rail-to-slab mass ratio :math:`\beta = \rho_r/(L\rho_s)`, eq. 2.13b of [1].

    Parameters
    ----------
    rail_mass_per_length : array_like
        :math:`\rho_r` [kg/m].
    slab_mass_per_area : array_like
        :math:`\rho_s` [kg/m^2].
    width : array_like
        Slab width :math:`L` [m].

    Returns
    -------
    numpy.ndarray or float
        :math:`\beta` [-].

    Examples
    --------
    >>> float(mass_ratio(34.0, 150.0, 10.0))  # Appendix A in lb and ft: 0.0226
    0.02266666666666667
    """
    return (np.asarray(rail_mass_per_length, dtype=float)
            / (np.asarray(width, dtype=float) * np.asarray(slab_mass_per_area, dtype=float)))


def derived_parameters(rail: RailParameters, slab: SlabParameters) -> DerivedParameters:
    """All subsidiary parameters of Appendix A of [1] for a rail and slab.

    Parameters
    ----------
    rail : RailParameters
    slab : SlabParameters

    Returns
    -------
    DerivedParameters
        :math:`\\kappa_1` [m^-4] (eq. 2.2d), :math:`\\kappa_2` [m^-4] (eq. 2.5c),
        :math:`\\omega_{or}` [rad/s] (eq. 2.2c), :math:`\\omega_{os}` [rad/s]
        (eq. 2.5b), :math:`\\beta` [-] (eq. 2.13b).
    """
    omega_or = rail_model.natural_frequency(rail)
    omega_os = float(slab_resonance_frequency(slab.support_stiffness, slab.mass_per_area))
    return DerivedParameters(
        kappa1=rail_model.kappa1(rail),
        # eq. 2.5c in its Appendix A form (identical; also defined for K_s = 0)
        kappa2=float(slab_wavenumber_parameter_appendix_a(slab.mass_per_area, omega_or,
                                                          slab.bending_stiffness)),
        omega_or=omega_or,
        omega_os=omega_os,
        beta=float(mass_ratio(rail.mass_per_length, slab.mass_per_area, slab.width)),
    )


def coupling_separation(kappa1, kappa2, beta, psi=1.0):
    r"""Minimum separation of the coupled dispersion curves, eq. C.17 of [1].

    .. math:: \Delta_n = |\Lambda - 2\lambda_r|_{min} = 2\sqrt{\kappa_1\kappa_2\beta}\,\psi_n(y_0)

    This is the distance, in :math:`k_x^4`, between the two roots of
    :math:`\mathcal{D} = B_1 A - \kappa_1\kappa_2\beta\psi^2` (eq. C.10c) at
    coincidence (:math:`\Lambda = 0`). Eq. 2.13a prints
    :math:`2\sqrt{\kappa_1\kappa_2}\,\beta\psi_n`
    (:func:`coupling_separation_as_printed`), which the derivation does not
    support (see the errata).

    Parameters
    ----------
    kappa1, kappa2 : array_like
        :math:`\kappa_1`, :math:`\kappa_2` [m^-4].
    beta : array_like
        :math:`\beta` [-].
    psi : array_like, default 1.0
        :math:`\psi_n(y_0)` [-].

    Returns
    -------
    numpy.ndarray or float
        :math:`\Delta_n` [m^-4].

    Examples
    --------
    >>> round(float(coupling_separation(0.0410, 0.0430, 0.0226)), 5)  # ft^-4 in, ft^-4 out
    0.01262
    """
    return 2.0 * np.sqrt(np.asarray(kappa1) * np.asarray(kappa2) * np.asarray(beta)) * np.asarray(psi)


def coupling_separation_as_printed(kappa1, kappa2, beta, psi=1.0):
    r"""Eq. 2.13a of [1] as printed: :math:`\Delta_n = 2\sqrt{\kappa_1\kappa_2}\,\beta\,\psi_n(y_0)`.

    Dimensionally valid but not the root separation of eq. C.10c; kept for
    comparison. Use :func:`coupling_separation` (eq. C.17).

    Returns
    -------
    numpy.ndarray or float
        Printed :math:`\Delta_n` [m^-4].

    Examples
    --------
    >>> round(float(coupling_separation_as_printed(0.0410, 0.0430, 0.0226)), 6)
    0.001898
    """
    return 2.0 * np.sqrt(np.asarray(kappa1) * np.asarray(kappa2)) * np.asarray(beta) * np.asarray(psi)


def slab_alpha4(omega, omega_os, omega_or, kappa2):
    r"""Slab frequency parameter :math:`\alpha^4`, eq. 2.5a of [1].

    .. math:: \alpha^4 = \left(\frac{\omega_{os}}{\omega_{or}}\right)^2 \kappa_2
              \left(\frac{\omega^2}{\omega_{os}^2} - 1\right)
              = \frac{\kappa_2}{\omega_{or}^2}(\omega^2 - \omega_{os}^2)

    The slab dispersion relation is :math:`\alpha^4 = k_x^4 + \gamma_n^4` (eq. B.5).

    Parameters
    ----------
    omega : array_like
        [rad/s].
    omega_os, omega_or : array_like
        [rad/s].
    kappa2 : array_like
        [m^-4].

    Returns
    -------
    numpy.ndarray or float
        :math:`\alpha^4` [m^-4].

    Examples
    --------
    >>> round(float(slab_alpha4(20.0, 10.0, 100.0, 4.0)), 12)
    0.12
    """
    omega = np.asarray(omega, dtype=float)
    return (omega_os / omega_or) ** 2 * np.asarray(kappa2, dtype=float) * ((omega / omega_os) ** 2 - 1.0)


# ---------------------------------------------------------------------------
# Rail driving-point impedance, first-mode interaction (eq. 2.18/2.19)
# ---------------------------------------------------------------------------


def _branch_factor(x4):
    # 4|k|^3 x (1/2pi) int dk / (k^4 - x4): sqrt(2) evanescent, (j - 1) propagating
    return np.where(np.asarray(x4) < 0.0, np.sqrt(2.0) + 0j, -1.0 + 1j)


def _impedance_2_18(omega, rail, slab, psi1, small_root):
    p = derived_parameters(rail, slab)
    omega = np.asarray(omega, dtype=float)
    kr4 = rail_model.free_wavenumber4(rail, omega)
    a4 = slab_alpha4(omega, p.omega_os, p.omega_or, p.kappa2)
    cb = p.kappa2 * p.beta * psi1**2
    lam_big = kr4 - a4 + cb  # the "Lambda" of eq. C.11
    root = np.sqrt(lam_big**2 + 4.0 * p.kappa1 * cb)
    if small_root:
        # root of lambda^2 - Lambda lambda - k1 k2 b psi^2 = 0 of smaller magnitude,
        # written without cancellation; sign(0) := +1 gives eq. C.18b at Lambda = 0
        sgn = np.where(lam_big >= 0.0, 1.0, -1.0)
        lam = -2.0 * p.kappa1 * cb / (lam_big + sgn * root)
    else:
        lam = 0.5 * (lam_big - root)  # eq. 2.19c as printed
    a = (lam_big - lam) * _branch_factor(kr4)
    b = -lam * _branch_factor(a4)
    ka3 = np.abs(a4) ** 0.75
    kr3 = np.abs(kr4) ** 0.75
    with np.errstate(divide="ignore", invalid="ignore"):
        z = (1j / omega) * rail.bending_stiffness * (lam_big - 2.0 * lam) * 4.0 * ka3 * kr3 / (a * ka3 + b * kr3)
    return z


def rail_impedance_first_mode(omega, rail: RailParameters, slab: SlabParameters, psi1=1.0):
    r"""Rail driving-point impedance with first-slab-mode interaction, eq. 2.18/2.19 of [1].

    .. math::

        z_r = \frac{j}{\omega} E_r I_r (\Lambda - 2\lambda)
              \frac{4|\alpha|^3|k_r|^3}{a|\alpha|^3 + b|k_r|^3},
        \qquad \Lambda = k_r^4 - \alpha^4 + \kappa_2\beta\psi_1^2

        a = (\Lambda - \lambda)\,g(k_r^4), \quad b = -\lambda\, g(\alpha^4), \quad
        g(x) = \sqrt2 \;(x < 0),\; j - 1 \;(x > 0)

        \lambda = \tfrac12\left[\Lambda - \operatorname{sgn}(\Lambda)
                  \sqrt{\Lambda^2 + 4\kappa_1\kappa_2\beta\psi_1^2}\right]

    (:math:`z_r = \hat q/\hat v` with :math:`v = -j\omega\xi`, damping neglected
    as in [1]). Two repairs of the printed eq. 2.19c (see the errata):
    ":math:`4\kappa_1\beta_2\psi_1^2`" is :math:`4\kappa_1\kappa_2\beta\psi_1^2`
    (eq. C.11), and :math:`\lambda` must be the root of smaller magnitude --
    eq. 2.18 replaces the exact root moduli :math:`|k_r^4 - \lambda|^{1/4}` and
    :math:`|\alpha^4 - \kappa_2\beta\psi_1^2 + \lambda|^{1/4}` by :math:`|k_r|`
    and :math:`|\alpha|`, which is valid only for that root. The printed fixed
    sign (:func:`rail_impedance_first_mode_as_printed`) is wrong by an order of
    magnitude whenever :math:`\Lambda < 0`, which for Appendix A case 1 is at
    all frequencies.

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], > 0.
    rail : RailParameters
    slab : SlabParameters
    psi1 : float, default 1.0
        :math:`\psi_1(y_0)` [-] (1 for the translation mode).

    Returns
    -------
    numpy.ndarray or complex
        :math:`z_r` [N s/m]. Exactly zero at :math:`\omega_{or}` and
        :math:`\omega_{os}` (undamped resonant minima, Fig. 2.8).
    """
    return _impedance_2_18(omega, rail, slab, psi1, small_root=True)


def rail_impedance_first_mode_as_printed(omega, rail: RailParameters, slab: SlabParameters, psi1=1.0):
    r"""Eq. 2.18/2.19 of [1] with the printed root :math:`\lambda = \frac12[\Lambda - \sqrt{\Lambda^2 + 4\kappa_1\kappa_2\beta\psi_1^2}]`.

    Only the OCR typo :math:`\beta_2 \to \kappa_2\beta` is repaired. For
    comparison; see :func:`rail_impedance_first_mode`.

    Returns
    -------
    numpy.ndarray or complex
        :math:`z_r` [N s/m].
    """
    return _impedance_2_18(omega, rail, slab, psi1, small_root=False)


# ---------------------------------------------------------------------------
# Light damping: eq. 2.29 - 2.32
# ---------------------------------------------------------------------------


def uncoupled_rail_dispersion(kx, kappa1):
    r"""Uncoupled rail dispersion curve :math:`\Lambda_r = \omega^2/\omega_{or}^2`, eq. 2.30a of [1].

    :math:`\Lambda_r = (k_x^4 + \kappa_1)/\kappa_1`.

    Parameters
    ----------
    kx : array_like
        [rad/m].
    kappa1 : float
        [m^-4].

    Returns
    -------
    numpy.ndarray or float
        :math:`\Lambda_r` [-].

    Examples
    --------
    >>> float(uncoupled_rail_dispersion(1.0, 1.0))
    2.0
    """
    return (np.asarray(kx, dtype=float) ** 4 + kappa1) / kappa1


def uncoupled_slab_dispersion(kx, n, width, kappa2, omega_os, omega_or):
    r"""Uncoupled slab-mode dispersion curve :math:`\Lambda_s = \omega^2/\omega_{or}^2`, eq. 2.30b of [1].

    :math:`\Lambda_s = [k_x^4 + \gamma_n^4 + \kappa_2\,\omega_{os}^2/\omega_{or}^2]/\kappa_2`,
    with :math:`\gamma_n` from eq. 2.4. As printed it omits the fastener term
    :math:`\beta\psi_n^2` of eq. C.10e (a small shift that is largely cancelled
    by the coupling below :math:`\omega_{or}`); kept as printed.

    Parameters
    ----------
    kx : array_like
        [rad/m].
    n : int
        Mode number.
    width : float
        [m].
    kappa2 : float
        [m^-4].
    omega_os, omega_or : float
        [rad/s].

    Returns
    -------
    numpy.ndarray or float
        :math:`\Lambda_s` [-].

    Examples
    --------
    >>> float(uncoupled_slab_dispersion(1.0, 1, 1.0, 2.0, 10.0, 100.0))
    0.51
    """
    kx = np.asarray(kx, dtype=float)
    g4 = cross_wavenumber(kx, n, width) ** 4
    return (kx**4 + g4 + kappa2 * (omega_os / omega_or) ** 2) / kappa2


def coupling_tau(lambda_r, lambda_s, beta, psi=1.0):
    r"""Coupling parameter :math:`\tau`, eq. 2.30e of [1].

    :math:`\tau = |\Lambda_r - \Lambda_s|\,[(\Lambda_r - \Lambda_s)^2 + 4\beta\psi_n^2]^{-1/2}`
    (the printed bracket is unbalanced; this is its only reading).
    :math:`|\tau| \to 1` far from coincidence, 0 at coincidence.

    Parameters
    ----------
    lambda_r, lambda_s : array_like
        :math:`\Lambda_r`, :math:`\Lambda_s` [-].
    beta : float
        [-].
    psi : float, default 1.0
        :math:`\psi_n(y_0)` [-].

    Returns
    -------
    numpy.ndarray or float
        :math:`\tau` [-], in [0, 1).

    Examples
    --------
    >>> float(coupling_tau(1.0, 0.0, 0.75))
    0.5
    """
    d = np.asarray(lambda_r, dtype=float) - np.asarray(lambda_s, dtype=float)
    return np.abs(d) / np.sqrt(d**2 + 4.0 * beta * psi**2)


def damping_bandwidths(tau, loss_rail, loss_slab, omega_os, omega_or, beta, psi=1.0):
    r"""Damping bandwidths :math:`\Delta_r, \Delta_s` of the coupled modes, eq. 2.30c/d of [1].

    .. math::

        \Delta_r = \tfrac12\zeta_{sn}\epsilon\,[1 - |\tau|] + \tfrac12\delta_r[1 + |\tau|]

        \Delta_s = \tfrac12\zeta_{sn}\epsilon\,[1 + |\tau|] + \tfrac12\delta_r[1 - |\tau|]

        \zeta_{sn} = \delta_s + \delta_r\beta\psi_n^2/\epsilon, \qquad
        \epsilon = \omega_{os}^2/\omega_{or}^2

    (in units of :math:`\omega^2/\omega_{or}^2`). The OCR labels these
    ":math:`\Lambda_r`, :math:`\Lambda_s`"; they are the :math:`\Delta` of
    eq. 2.29c -- the imaginary parts of the two roots :math:`\Omega_\pm` of
    eq. C.10c at fixed :math:`k_x`, i.e. eq. C.11 divided by :math:`\kappa`.

    Parameters
    ----------
    tau : array_like
        Eq. 2.30e [-].
    loss_rail, loss_slab : float
        :math:`\delta_r`, :math:`\delta_s` [-].
    omega_os, omega_or : float
        [rad/s].
    beta : float
        [-].
    psi : float, default 1.0
        [-].

    Returns
    -------
    tuple of numpy.ndarray
        :math:`(\Delta_r, \Delta_s)` [-].

    Examples
    --------
    >>> [round(float(v), 6) for v in damping_bandwidths(1.0, 0.1, 0.2, 1.0, 10.0, 0.02)]
    [0.1, 0.004]
    """
    tau = np.abs(np.asarray(tau, dtype=float))
    eps = (omega_os / omega_or) ** 2
    slab_part = loss_slab * eps + loss_rail * beta * psi**2  # zeta_sn * eps
    d_r = 0.5 * slab_part * (1.0 - tau) + 0.5 * loss_rail * (1.0 + tau)
    d_s = 0.5 * slab_part * (1.0 + tau) + 0.5 * loss_rail * (1.0 - tau)
    return d_r, d_s


def rail_group_slowness(omega, omega_or, kappa1):
    r""":math:`dk_x/d\omega` on the uncoupled rail dispersion curve, eq. 2.31a of [1].

    :math:`\frac12\kappa_1^{1/4}\frac{\omega}{\omega_{or}^2}(\omega^2/\omega_{or}^2 - 1)^{-3/4}`
    for :math:`\omega > \omega_{or}`; NaN below.

    Parameters
    ----------
    omega : array_like
        [rad/s].
    omega_or : float
        [rad/s].
    kappa1 : float
        [m^-4].

    Returns
    -------
    numpy.ndarray or float
        :math:`dk_x/d\omega` [s/m].

    Examples
    --------
    >>> round(float(rail_group_slowness(np.sqrt(2.0), 1.0, 16.0)), 12)  # 0.5*2*sqrt(2)
    1.414213562373
    """
    omega = np.asarray(omega, dtype=float)
    x = (omega / omega_or) ** 2 - 1.0
    with np.errstate(divide="ignore", invalid="ignore"):
        out = 0.5 * kappa1**0.25 * omega / omega_or**2 * np.where(x > 0.0, x, np.nan) ** -0.75
    return out


def _slab_branch_kx(omega, n, width, omega_os, omega_or, kappa2):
    """k_x on the slab-mode dispersion curve (eq. 2.4/2.31c); NaN below cut-on."""
    a4 = slab_alpha4(omega, omega_os, omega_or, kappa2)
    if n == 1:
        k4 = np.where(a4 > 0.0, a4, np.nan)
        return k4**0.25, None
    c4, m2 = cross_wavenumber4_coefficients(n, width)
    a = np.sqrt(np.maximum(m2**2 - c4 + a4, 0.0))  # the "alpha" of eq. 2.31c
    k2 = np.where(a - m2 > 0.0, a - m2, np.nan)
    return np.sqrt(k2), a


def slab_group_slowness(omega, n, width, omega_os, omega_or, kappa2):
    r""":math:`dk_x/d\omega` on the uncoupled dispersion curve of slab mode ``n``, eq. 2.31b/c of [1].

    .. math::

        n = 1:\quad \tfrac12\kappa_2^{1/4}\omega_{or}^{-1/2}(\omega^2 - \omega_{os}^2)^{-3/4}\,\omega

        n > 1:\quad \frac{\omega\kappa_2}{2\omega_{or}^2}\frac{1}{a\sqrt{a - (n\pi/L)^2}},\quad
        a = \left[\left(\frac{n\pi}{L}\right)^4 - \left(\frac{\pi(2n-1)}{2L}\right)^4
            + \frac{\kappa_2}{\omega_{or}^2}(\omega^2 - \omega_{os}^2)\right]^{1/2}

    (the :math:`a` of eq. 2.31c is printed as ":math:`\alpha`"; it is not the
    :math:`\alpha` of eq. 2.5a). Follows from eq. 2.4 with :math:`\alpha^4 = k_x^4 + \gamma_n^4`.
    NaN below the cut-on frequency (eq. 2.6).

    Parameters
    ----------
    omega : array_like
        [rad/s].
    n : int
        Mode number.
    width : float
        [m].
    omega_os, omega_or : float
        [rad/s].
    kappa2 : float
        [m^-4].

    Returns
    -------
    numpy.ndarray or float
        :math:`dk_x/d\omega` [s/m].

    Examples
    --------
    >>> round(float(slab_group_slowness(np.sqrt(2.0), 1, 1.0, 1.0, 1.0, 16.0)), 12)
    1.414213562373
    """
    omega = np.asarray(omega, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        if n == 1:
            x = omega**2 - omega_os**2
            return 0.5 * kappa2**0.25 * omega_or**-0.5 * np.where(x > 0.0, x, np.nan) ** -0.75 * omega
        k, a = _slab_branch_kx(omega, n, width, omega_os, omega_or, kappa2)
        return omega * kappa2 / (2.0 * omega_or**2) / (a * k)


def integrated_spectrum_light_damping(omega, rail: RailParameters, slab: SlabParameters, n=1, psi=1.0):
    r"""Resonant integrated spectrum of mode ``n`` for light damping, eq. 2.29b/c of [1].

    .. math::

        \frac{\Pi_{F_n}}{S_q} = \frac{1}{2L}\left(\frac{\omega_{os}}{\omega_{or}}\right)^4
            \psi_n^2(1+\delta_s^2)\,\tilde\Pi_{F_n}

        \tilde\Pi_{F_n} = U(\Omega - \Lambda_r)
            \left[\frac{dk_x}{d\omega}\frac{\omega_{or}^2}
            {\Delta_r\,\omega\,[(\Lambda_r - \Lambda_s)^2 + 4\beta\psi_n^2 + (\Delta_r + \Delta_s)^2]}
            \right]_{\Omega = \Lambda_r}
            + U(\Omega - \Lambda_{sn})\left[\dots\Delta_s\dots\right]_{\Omega = \Lambda_{sn}}

    with :math:`\Lambda_{r,s}` from eq. 2.30a/b, :math:`\Delta_{r,s}` from
    eq. 2.30c/d, :math:`\tau` from eq. 2.30e and :math:`dk_x/d\omega` from
    eq. 2.31. Each bracket is evaluated at the :math:`k_x` where the uncoupled
    rail (resp. slab-mode) curve passes through :math:`\omega`; a branch that
    does not exist at :math:`\omega` (below :math:`\omega_{or}`, resp. below
    the cut-on :math:`\omega_{ns}`) contributes 0 (the step :math:`U`, eq. 2.32).
    Repairs of the OCR: the misplaced bracket of the first term and
    ":math:`(\Lambda_r + \Lambda_s)^2`" of the second are both
    :math:`(\Delta_r + \Delta_s)^2` inside the bracket -- the exact
    :math:`\int d\omega` over the two poles (see the errata).

    Valid only for damping much smaller than coupling
    (:func:`light_damping_valid`); the result is a band average over bands
    wider than the damping bandwidth. Integrable singularities at
    :math:`\omega_{or}` and :math:`\omega_{ns}` (the returned value is
    infinite exactly there).

    Parameters
    ----------
    omega : array_like
        [rad/s], > 0.
    rail : RailParameters
    slab : SlabParameters
    n : int, default 1
        Slab mode number.
    psi : float, default 1.0
        :math:`\psi_n(y_0)` [-] (1 for n = 1; for n > 1 the caller supplies the
        mode shape at the rail, eq. 2.8b normalisation).

    Returns
    -------
    numpy.ndarray or float
        :math:`\Pi_{F_n}/S_q` [m^-2].
    """
    p = derived_parameters(rail, slab)
    omega = np.asarray(omega, dtype=float)
    big_omega = (omega / p.omega_or) ** 2
    dr_, ds_ = rail.fastener_loss_factor, slab.support_loss_factor
    width = slab.width
    coupling = 4.0 * p.beta * psi**2

    with np.errstate(divide="ignore", invalid="ignore"):
        # rail branch: k^4 = kr^4, Lambda_r = Omega
        kr4 = rail_model.free_wavenumber4(rail, omega)
        k_r = np.where(kr4 >= 0.0, kr4, np.nan) ** 0.25
        lam_s = uncoupled_slab_dispersion(k_r, n, width, p.kappa2, p.omega_os, p.omega_or)
        tau = coupling_tau(big_omega, lam_s, p.beta, psi)
        d_r, d_s = damping_bandwidths(tau, dr_, ds_, p.omega_os, p.omega_or, p.beta, psi)
        term_r = (rail_group_slowness(omega, p.omega_or, p.kappa1) * p.omega_or**2
                  / (d_r * omega * ((big_omega - lam_s) ** 2 + coupling + (d_r + d_s) ** 2)))
        # slab branch: Lambda_s = Omega
        k_s, _ = _slab_branch_kx(omega, n, width, p.omega_os, p.omega_or, p.kappa2)
        lam_r = uncoupled_rail_dispersion(k_s, p.kappa1)
        tau = coupling_tau(lam_r, big_omega, p.beta, psi)
        d_r, d_s = damping_bandwidths(tau, dr_, ds_, p.omega_os, p.omega_or, p.beta, psi)
        term_s = (slab_group_slowness(omega, n, width, p.omega_os, p.omega_or, p.kappa2) * p.omega_or**2
                  / (d_s * omega * ((lam_r - big_omega) ** 2 + coupling + (d_r + d_s) ** 2)))
    reduced = np.where(np.isnan(term_r), 0.0, term_r) + np.where(np.isnan(term_s), 0.0, term_s)
    eps = (p.omega_os / p.omega_or) ** 2
    return 0.5 / width * eps**2 * psi**2 * (1.0 + ds_**2) * reduced


def integrated_spectrum_light_damping_total(omega, rail: RailParameters, slab: SlabParameters, psi_values=(1.0,)):
    r"""Total resonant integrated spectrum :math:`\Pi_F/S_q = \sum_n \Pi_{F_n}/S_q`, eq. 2.29a of [1].

    Parameters
    ----------
    omega : array_like
        [rad/s].
    rail : RailParameters
    slab : SlabParameters
    psi_values : sequence of float
        :math:`\psi_n(y_0)` for n = 1, 2, ... (the sum is truncated after the
        last one given).

    Returns
    -------
    numpy.ndarray or float
        :math:`\Pi_F/S_q` [m^-2].
    """
    total = 0.0
    for n, psi in enumerate(psi_values, start=1):
        total = total + integrated_spectrum_light_damping(omega, rail, slab, n=n, psi=psi)
    return total


def damping_to_coupling_ratio(rail: RailParameters, slab: SlabParameters, psi=1.0):
    r"""Ratio of the largest damping bandwidth to the minimum coupling separation (§2.4, eq. C.17 of [1]).

    :math:`\max(\delta_r, \zeta_{sn}\epsilon) / (2\sqrt\beta\,\psi_n)`, in units of
    :math:`\omega^2/\omega_{or}^2`: :math:`\max(\delta_r, \zeta_{sn}\epsilon)` bounds
    :math:`\Delta_r` and :math:`\Delta_s` of eq. 2.30c/d for every :math:`\tau`,
    and :math:`2\sqrt\beta\psi_n` is the minimum pole separation (eq. C.17 divided
    by :math:`\sqrt{\kappa_1\kappa_2}` when :math:`\kappa_1 = \kappa_2`, exactly the
    minimum of :math:`\sqrt{(\Lambda_r - \Lambda_s)^2 + 4\beta\psi_n^2}`).

    Returns
    -------
    float
        Damping / coupling [-]; the light-damping results (eq. 2.29) need
        this to be much less than 1.
    """
    p = derived_parameters(rail, slab)
    eps = (p.omega_os / p.omega_or) ** 2
    slab_part = slab.support_loss_factor * eps + rail.fastener_loss_factor * p.beta * psi**2
    return float(max(rail.fastener_loss_factor, slab_part) / (2.0 * np.sqrt(p.beta) * abs(psi)))


def light_damping_valid(rail: RailParameters, slab: SlabParameters, psi=1.0, threshold=0.1):
    """Validity flag of eq. 2.29: "damping much smaller than coupling" (§2.4, §2.6.1 of [1]).

    Parameters
    ----------
    rail : RailParameters
    slab : SlabParameters
    psi : float, default 1.0
        [-].
    threshold : float, default 0.1
        Largest accepted :func:`damping_to_coupling_ratio` [-] (our reading of "<<").

    Returns
    -------
    bool
    """
    return damping_to_coupling_ratio(rail, slab, psi) < threshold


# ---------------------------------------------------------------------------
# High damping, nonresonant response: eq. 2.33 - 2.39
# ---------------------------------------------------------------------------


def _int_inverse_quartic(p):
    r"""``int_{-inf}^{inf} dk / (k^4 - p) = pi / (sqrt(2) (-p)^{3/4})`` (principal branch), p not in [0, inf)."""
    return np.pi / (np.sqrt(2.0) * (-p + 0j) ** 0.75)


def _int_product_of_poles(poles):
    r"""``int dk / prod_i (k^4 - p_i)`` for distinct p_i by partial fractions."""
    total = 0.0
    for i, pi in enumerate(poles):
        c = 1.0
        for j, pj in enumerate(poles):
            if j != i:
                c = c * (pi - pj)
        total = total + _int_inverse_quartic(pi) / c
    return total


def _published_rail_integral(kappa1):
    # the (kappa1/64)^(1/4) of eq. 2.39/2.54 (the unsquared integral; see rail.rail_wavenumber_integral)
    return rail_model.rail_wavenumber_integral(kappa1, form="published")


def nonresonant_integrand(kx, omega, rail: RailParameters, slab: SlabParameters):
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
    return 1.0 / (rail_f * slab_f)


def _positive_loss(x):
    # the partial-fraction closed forms need distinct poles: floor the loss factor
    return max(float(x), 1e-6)


def nonresonant_integrated_spectrum_chained(omega, rail: RailParameters, slab: SlabParameters):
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
    pre = (p.omega_os**4 * (1.0 + slab.support_loss_factor**2) * (1.0 + rail.fastener_loss_factor**2)
           * p.kappa1**2 * p.kappa2**2 / (slab.width * p.omega_or**4))
    return pre * integral / (2.0 * np.pi)


def nonresonant_integrated_spectrum_eq_2_36(omega, rail: RailParameters, slab: SlabParameters):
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
    pre = (p.omega_os**4 / w2**2 * (1.0 + slab.support_loss_factor**2)
           * (1.0 + rail.fastener_loss_factor**2) / slab.width)
    return pre * integral / (2.0 * np.pi)


def nonresonant_integrated_spectrum_eq_2_39(omega, rail: RailParameters, slab: SlabParameters):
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


def nonresonant_integrated_spectrum_eq_2_39_as_printed(omega, rail: RailParameters, slab: SlabParameters):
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
    return ((p.omega_os / omega) ** 4 * (1.0 + slab.support_loss_factor**2)
            * (1.0 + rail.fastener_loss_factor**2) * _published_rail_integral(p.kappa1) * slab.width)


def nonresonant_valid(omega, rail: RailParameters, slab: SlabParameters):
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
    return ((omega > p.omega_os) & (omega < p.omega_or)
            & (p.kappa1 / p.kappa2 < (omega / p.omega_or) ** 2)
            & (rail.fastener_loss_factor < 1.0))


def integrated_spectrum_high_damping(omega, rail: RailParameters, slab: SlabParameters):
    r"""First-mode integrated spectrum for high damping, resonant + nonresonant, eq. 2.33 of [1].

    :math:`\Pi_F = \Pi_F^{resonant}` (eq. 2.29, n = 1) :math:`+ \Pi_F^{nonresonant}`
    (eq. 2.39 with :math:`1/L`).

    Returns
    -------
    numpy.ndarray or float
        :math:`\Pi_F/S_q` [m^-2].
    """
    return (integrated_spectrum_light_damping(omega, rail, slab, n=1, psi=1.0)
            + nonresonant_integrated_spectrum_eq_2_39(omega, rail, slab))


# ---------------------------------------------------------------------------
# Comparison with the SDOF model: eq. 2.53 - 2.55 (eq. 2.47/4.1: reportgen.models.sdof)
# ---------------------------------------------------------------------------


def _sdof_t2(omega, omega_o, loss):
    w2 = np.asarray(omega, dtype=float) ** 2
    return omega_o**4 * (1.0 + loss**2) / ((omega_o**2 - w2) ** 2 + loss**2 * omega_o**4)


def first_mode_zero_wavenumber_transmissibility(omega, rail: RailParameters, slab: SlabParameters):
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
    return np.sqrt(_sdof_t2(omega, p.omega_or, rail.fastener_loss_factor)
                   * _sdof_t2(omega, p.omega_os, slab.support_loss_factor))


def nonresonant_integrated_spectrum_eq_2_54(omega, rail: RailParameters, slab: SlabParameters):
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


def nonresonant_integrated_spectrum_eq_2_54_as_printed(omega, rail: RailParameters, slab: SlabParameters):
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


def nonresonant_integrated_spectrum_eq_2_55(omega, rail: RailParameters, slab: SlabParameters):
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


def nonresonant_integrated_spectrum_eq_2_55_as_printed(omega, rail: RailParameters, slab: SlabParameters):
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


# ---------------------------------------------------------------------------
# Coincidence
# ---------------------------------------------------------------------------


def coincidence_frequency(rail: RailParameters, slab: SlabParameters, n=1):
    r"""Approximate coincidence frequency of the rail with slab mode ``n`` (§2.3, eq. C.16 with :math:`\beta \to 0`, [1]).

    The intersection of the uncoupled rail curve :math:`k_x^4 = \kappa_1(\Omega - 1)`
    (eq. 2.2b) with the slab-mode curve :math:`k_x^4 + \gamma_n^4(k_x) = \kappa_2(\Omega - \epsilon)`
    (eqs. 2.4, 2.5a), at real :math:`k_x` and :math:`\omega \ge \omega_{or}`.
    With :math:`\gamma_n^4 = c_n + 2m^2k_x^2` (eq. 2.4, :math:`m = n\pi/L`,
    :math:`c_n = (\pi(2n-1)/2L)^4`, :math:`c_1 = m = 0`) this is the quadratic

    .. math:: (1 - \kappa_2/\kappa_1)s^2 + 2m^2 s + c_n - \kappa_2(1 - \epsilon) = 0,\quad s = k_x^2 \ge 0

    For ``n = 1``: coincidence exists iff :math:`\kappa_1 > \kappa_2` (for
    :math:`\epsilon < 1`), at :math:`\Omega = (\kappa_1 - \kappa_2\epsilon)/(\kappa_1 - \kappa_2)`.
    The exact condition of eq. C.16 (:math:`\Lambda = 0`) differs by the
    :math:`\kappa_2\beta\psi^2` shift, neglected here as in [1].

    Parameters
    ----------
    rail : RailParameters
    slab : SlabParameters
    n : int, default 1
        Slab mode number.

    Returns
    -------
    float or None
        The (lowest) coincidence frequency [Hz], or ``None`` if the curves do
        not cross.

    Examples
    --------
    >>> from reportgen.models.parameters import RailParameters, SlabParameters
    >>> rail = RailParameters(1.0, 1.0, 2.0, 0.0)          # kappa1 = 2, omega_or^2 = 2
    >>> slab = SlabParameters(1.0, 1.0, 1.0, 0.0, 0.0, 0.0, 0.5)  # kappa2 = 2 ... equal
    >>> coincidence_frequency(rail, slab) is None
    True
    """
    p = derived_parameters(rail, slab)
    eps = (p.omega_os / p.omega_or) ** 2
    cn, m2 = cross_wavenumber4_coefficients(n, slab.width)
    qa = 1.0 - p.kappa2 / p.kappa1
    qb = 2.0 * m2
    qc = cn - p.kappa2 * (1.0 - eps)
    if qa == 0.0:
        roots = [] if qb == 0.0 else [-qc / qb]
    else:
        disc = qb * qb - 4.0 * qa * qc
        if disc < 0.0:
            return None
        sq = np.sqrt(disc)
        roots = [(-qb - sq) / (2.0 * qa), (-qb + sq) / (2.0 * qa)]
    s = sorted(r for r in roots if r >= 0.0)
    if not s:
        return None
    big_omega = 1.0 + s[0] ** 2 / p.kappa1
    return float(p.omega_or * np.sqrt(big_omega) / (2.0 * np.pi))
