r"""Resonant integrated spectrum for light damping, §2.6.1 of [1] (eq. 2.29-2.32).

The uncoupled dispersion curves (eq. 2.30a/b), the coupling parameter (eq. 2.30e),
the damping bandwidths (eq. 2.30c/d), the group slowness (eq. 2.31) and the
band-averaged resonant integrated spectrum (eq. 2.29), with its validity test
"damping much smaller than coupling". Conventions and notation:
:mod:`reportgen.models.slab_1975`.

References
----------
.. [1] J.E. Manning, D.C. Hyland, G. Tocci, *Vibration Prediction Model for
   Floating-Slab Rail Transit Track*, UMTA-MA-06-0025-75-13, US DOT, 1975.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import cast

import numpy as np

from reportgen.models import rail as rail_model
from reportgen.models.arrays import FloatArray, FloatOrArray
from reportgen.models.cross_modes_1975 import cross_wavenumber, cross_wavenumber4_coefficients
from reportgen.models.parameters import RailParameters, SlabParameters
from reportgen.models.slab_1975.dispersion import derived_parameters, slab_alpha4

__all__ = [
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
]


def uncoupled_rail_dispersion(kx: FloatOrArray, kappa1: FloatOrArray) -> FloatArray:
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


def uncoupled_slab_dispersion(
    kx: FloatOrArray, n: int, width: float, kappa2: FloatOrArray, omega_os: FloatOrArray, omega_or: FloatOrArray
) -> FloatArray:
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


def coupling_tau(lambda_r: FloatOrArray, lambda_s: FloatOrArray, beta: FloatOrArray, psi: FloatOrArray = 1.0) -> FloatArray:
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
    return cast(FloatArray, np.abs(d) / np.sqrt(d**2 + 4.0 * beta * psi**2))


def damping_bandwidths(
    tau: FloatOrArray,
    loss_rail: FloatOrArray,
    loss_slab: FloatOrArray,
    omega_os: FloatOrArray,
    omega_or: FloatOrArray,
    beta: FloatOrArray,
    psi: FloatOrArray = 1.0,
) -> tuple[FloatOrArray, FloatOrArray]:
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


def rail_group_slowness(omega: FloatOrArray, omega_or: FloatOrArray, kappa1: FloatOrArray) -> FloatArray:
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
    return cast(FloatArray, out)


def _slab_branch_kx(
    omega: FloatOrArray, n: int, width: float, omega_os: float, omega_or: float, kappa2: float
) -> tuple[FloatArray, FloatArray | None]:
    """k_x on the slab-mode dispersion curve (eq. 2.4/2.31c); NaN below cut-on."""
    a4 = slab_alpha4(omega, omega_os, omega_or, kappa2)
    if n == 1:
        k4 = np.where(a4 > 0.0, a4, np.nan)
        return k4**0.25, None
    c4, m2 = cross_wavenumber4_coefficients(n, width)
    a = np.sqrt(np.maximum(m2**2 - c4 + a4, 0.0))  # the "alpha" of eq. 2.31c
    k2 = np.where(a - m2 > 0.0, a - m2, np.nan)
    return np.sqrt(k2), a


def slab_group_slowness(omega: FloatOrArray, n: int, width: float, omega_os: float, omega_or: float, kappa2: float) -> FloatArray:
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
            return cast(FloatArray, 0.5 * kappa2**0.25 * omega_or**-0.5 * np.where(x > 0.0, x, np.nan) ** -0.75 * omega)
        k, a = _slab_branch_kx(omega, n, width, omega_os, omega_or, kappa2)
        assert a is not None  # n > 1
        return omega * kappa2 / (2.0 * omega_or**2) / (a * k)


def integrated_spectrum_light_damping(
    omega: FloatOrArray, rail: RailParameters, slab: SlabParameters, n: int = 1, psi: FloatOrArray = 1.0
) -> FloatArray:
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
        term_r = (
            rail_group_slowness(omega, p.omega_or, p.kappa1)
            * p.omega_or**2
            / (d_r * omega * ((big_omega - lam_s) ** 2 + coupling + (d_r + d_s) ** 2))
        )
        # slab branch: Lambda_s = Omega
        k_s, _ = _slab_branch_kx(omega, n, width, p.omega_os, p.omega_or, p.kappa2)
        lam_r = uncoupled_rail_dispersion(k_s, p.kappa1)
        tau = coupling_tau(lam_r, big_omega, p.beta, psi)
        d_r, d_s = damping_bandwidths(tau, dr_, ds_, p.omega_os, p.omega_or, p.beta, psi)
        term_s = (
            slab_group_slowness(omega, n, width, p.omega_os, p.omega_or, p.kappa2)
            * p.omega_or**2
            / (d_s * omega * ((lam_r - big_omega) ** 2 + coupling + (d_r + d_s) ** 2))
        )
    reduced = np.where(np.isnan(term_r), 0.0, term_r) + np.where(np.isnan(term_s), 0.0, term_s)
    eps = (p.omega_os / p.omega_or) ** 2
    return cast(FloatArray, 0.5 / width * eps**2 * psi**2 * (1.0 + ds_**2) * reduced)


def integrated_spectrum_light_damping_total(
    omega: FloatOrArray, rail: RailParameters, slab: SlabParameters, psi_values: Sequence[float] = (1.0,)
) -> FloatArray:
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
    total: FloatOrArray = 0.0
    for n, psi in enumerate(psi_values, start=1):
        total = total + integrated_spectrum_light_damping(omega, rail, slab, n=n, psi=psi)
    return cast(FloatArray, total)


def damping_to_coupling_ratio(rail: RailParameters, slab: SlabParameters, psi: float = 1.0) -> float:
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


def light_damping_valid(rail: RailParameters, slab: SlabParameters, psi: float = 1.0, threshold: float = 0.1) -> bool:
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
