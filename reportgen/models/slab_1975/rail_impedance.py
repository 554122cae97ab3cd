r"""Rail driving-point impedance with first-slab-mode interaction, §2.5 of [1] (eq. 2.18/2.19).

Conventions and notation: :mod:`reportgen.models.slab_1975`.

References
----------
.. [1] J.E. Manning, D.C. Hyland, G. Tocci, *Vibration Prediction Model for
   Floating-Slab Rail Transit Track*, UMTA-MA-06-0025-75-13, US DOT, 1975.
"""

from __future__ import annotations

from typing import cast

import numpy as np

from reportgen.models import rail as rail_model
from reportgen.models.arrays import ComplexArray, FloatOrArray
from reportgen.models.parameters import RailParameters, SlabParameters
from reportgen.models.slab_1975.dispersion import derived_parameters, slab_alpha4

__all__ = ["rail_impedance_first_mode", "rail_impedance_first_mode_as_printed"]


def _branch_factor(x4: FloatOrArray) -> ComplexArray:
    # 4|k|^3 x (1/2pi) int dk / (k^4 - x4): sqrt(2) evanescent, (j - 1) propagating
    return cast(ComplexArray, np.where(np.asarray(x4) < 0.0, np.sqrt(2.0) + 0j, -1.0 + 1j))


def _impedance_2_18(omega: FloatOrArray, rail: RailParameters, slab: SlabParameters, psi1: float, small_root: bool) -> ComplexArray:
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
    return cast(ComplexArray, z)


def rail_impedance_first_mode(omega: FloatOrArray, rail: RailParameters, slab: SlabParameters, psi1: float = 1.0) -> ComplexArray:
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


def rail_impedance_first_mode_as_printed(
    omega: FloatOrArray, rail: RailParameters, slab: SlabParameters, psi1: float = 1.0
) -> ComplexArray:
    r"""Eq. 2.18/2.19 of [1] with the printed root :math:`\lambda = \frac12[\Lambda - \sqrt{\Lambda^2 + 4\kappa_1\kappa_2\beta\psi_1^2}]`.

    Only the OCR typo :math:`\beta_2 \to \kappa_2\beta` is repaired. For
    comparison; see :func:`rail_impedance_first_mode`.

    Returns
    -------
    numpy.ndarray or complex
        :math:`z_r` [N s/m].
    """
    return _impedance_2_18(omega, rail, slab, psi1, small_root=False)
