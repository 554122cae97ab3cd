r"""Loads moving along an infinite track whose :math:`(\xi, \omega)` receptance is known (issue 9, physics core).

Convention
----------
The project's (``slab_exact``, Appendix C of [1]): time :math:`e^{-j\omega t}`, space :math:`e^{+j\xi x}`, so a
field is :math:`u(x, t) = (2\pi)^{-2}\iint \hat u(\xi, \omega)\,e^{j(\xi x - \omega t)}\,d\xi\,d\omega` and a
track is described by its receptance :math:`\alpha(\xi, \omega) = \hat w/\hat q` [m^2/N] (displacement per unit
line load, both positive in the same direction).

A point load :math:`P e^{-j\Omega t}\delta(x - vt)` has the transform :math:`2\pi P\,\delta(\omega - \Omega - \xi v)`:
in the frame moving with the load the response at frequency :math:`\omega` sits at the wavenumber

.. math:: \xi = (\omega - \Omega)/v, \qquad \omega = \Omega + \xi v,

and the steady state is :math:`w(x, t) = e^{-j\Omega t}\,W(x - vt)` with

.. math:: W(s) = \frac{P}{2\pi}\int_{-\infty}^{\infty} \alpha(\xi, \Omega + \xi v)\,e^{j\xi s}\,d\xi \quad [m].

The material velocity :math:`\partial w/\partial t` is the same integral with :math:`\alpha` multiplied by
:math:`-j(\Omega + \xi v)`. The integral is evaluated by composite Gauss-Legendre quadrature on
:math:`[-\xi_{max}, \xi_{max}]`, vectorised over all positions; for a beam-like receptance (:math:`\alpha \sim
1/(EI\xi^4)`) the truncation error is below :math:`P/(3\pi EI\xi_{max}^3)`. The panels must be narrower than
the distance of the poles of :math:`\alpha(\xi, \Omega + \xi v)` from the real axis (light damping, loads near
the critical speed need more panels); with 16 points per panel an error of 1e-6 is reached when the panel width is
about twice that distance (checked in ``tests/models/test_moving_load.py``).

Power input by the load: the force times the material velocity under it, time-averaged,
:math:`\bar\Pi = \tfrac12\mathrm{Re}(\bar P\,V(0))` for :math:`\Omega \ne 0` and :math:`\Pi = P\,V(0)` for a
constant load (:math:`\Omega = 0`).

The Euler-Bernoulli beam on a viscously damped Winkler foundation,
:math:`EI w'''' + m\ddot w + c\dot w + k w = q`, has :math:`\alpha = 1/(EI\xi^4 - m\omega^2 - j\omega c + k)` and
the critical speed :math:`c_{cr} = (4kEI/m^2)^{1/4}` (Mathews 1958 [2]; Fryba 1972 [3], ch. 1), the minimum over
:math:`\xi` of the phase velocity :math:`\omega(\xi)/\xi` of its free waves.

References
----------
.. [1] J.E. Manning, D.C. Hyland, G. Tocci, *Vibration Prediction Model for Floating-Slab Rail Transit Track*,
   UMTA-MA-06-0025-75-13, US DOT, 1975.
.. [2] P.M. Mathews, "Vibrations of a beam on elastic foundation", Z. angew. Math. Mech. 38 (1958) 105-115; II, 39
   (1959) 13-19.
.. [3] L. Fryba, *Vibration of Solids and Structures under Moving Loads*, Noordhoff, 1972.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal, cast

import numpy as np
from numpy.typing import ArrayLike
from scipy.optimize import minimize_scalar

from reportgen.models.arrays import ComplexArray, FloatArray

__all__ = [
    "Receptance",
    "moving_frame_wavenumber",
    "WinklerBeam",
    "minimum_phase_velocity",
    "MovingLoad",
    "moving_load_response",
    "power_input",
]

#: A track receptance :math:`\alpha(\xi, \omega)` [m^2/N]: called with equal-shape arrays of wavenumber [rad/m]
#: and angular frequency [rad/s], returns the complex receptance of that shape.
Receptance = Callable[[FloatArray, FloatArray], ComplexArray]

_CHUNK = 64  # positions per block of the inverse transform (bounds the (positions x nodes) work array)


def moving_frame_wavenumber(omega: ArrayLike, load_frequency: float, speed: float) -> FloatArray:
    r"""Wavenumber at which a moving load drives the track at frequency :math:`\omega`: :math:`\xi = (\omega - \Omega)/v`.

    Parameters
    ----------
    omega : array_like
        Angular frequency of the response at a fixed point :math:`\omega` [rad/s].
    load_frequency : float
        Angular frequency of the load :math:`\Omega` [rad/s] (0 for a constant load).
    speed : float
        Load speed :math:`v` [m/s], > 0.

    Returns
    -------
    numpy.ndarray
        Wavenumber :math:`\xi` [rad/m] (convention :math:`e^{j(\xi x - \omega t)}`).

    Examples
    --------
    >>> float(moving_frame_wavenumber(30.0, 10.0, 20.0))
    1.0
    """
    return (np.asarray(omega, dtype=float) - float(load_frequency)) / float(speed)


@dataclass(frozen=True)
class WinklerBeam:
    r"""Euler-Bernoulli beam on a viscously damped Winkler foundation, :math:`EIw'''' + m\ddot w + c\dot w + kw = q`.

    The model of Mathews 1958 [2] and Fryba 1972 [3], ch. 1 (a rail on continuous pads, no slab).

    Attributes
    ----------
    bending_stiffness : float
        :math:`EI` [N m^2].
    mass_per_length : float
        :math:`m` [kg/m].
    foundation_stiffness : float
        Winkler modulus :math:`k` [N/m^2].
    foundation_damping : float
        Viscous foundation damping :math:`c` [N s/m^2].
    """

    bending_stiffness: float
    mass_per_length: float
    foundation_stiffness: float
    foundation_damping: float = 0.0

    def receptance(self, xi: ArrayLike, omega: ArrayLike) -> ComplexArray:
        r"""Receptance :math:`\alpha(\xi, \omega) = 1/(EI\xi^4 - m\omega^2 - j\omega c + k)` [m^2/N] (Fryba 1972 [3]).

        Parameters
        ----------
        xi : array_like
            Wavenumber :math:`\xi` [rad/m] (convention :math:`e^{j(\xi x - \omega t)}`).
        omega : array_like
            Angular frequency :math:`\omega` [rad/s] (broadcast with ``xi``).

        Returns
        -------
        numpy.ndarray
            Receptance [m^2/N].

        Examples
        --------
        >>> complex(WinklerBeam(1.0, 1.0, 1.0).receptance(1.0, 0.0))
        (0.5+0j)
        """
        x = np.asarray(xi, dtype=float)
        w = np.asarray(omega, dtype=float)
        d = self.bending_stiffness * x**4 - self.mass_per_length * w**2 - 1j * w * self.foundation_damping + self.foundation_stiffness
        return cast(ComplexArray, 1.0 / d)

    def dispersion(self, xi: ArrayLike) -> FloatArray:
        r"""Free-wave frequency of the undamped beam, :math:`\omega = \sqrt{(EI\xi^4 + k)/m}` [rad/s].

        Parameters
        ----------
        xi : array_like
            Wavenumber [rad/m].

        Returns
        -------
        numpy.ndarray
            Angular frequency [rad/s].
        """
        x = np.asarray(xi, dtype=float)
        return cast(FloatArray, np.sqrt((self.bending_stiffness * x**4 + self.foundation_stiffness) / self.mass_per_length))

    def critical_speed(self) -> float:
        r"""Critical speed :math:`c_{cr} = (4kEI/m^2)^{1/4}` [m/s] (Mathews 1958 [2]; Fryba 1972 [3], ch. 1).

        Returns
        -------
        float
            :math:`c_{cr}` [m/s].

        Examples
        --------
        >>> WinklerBeam(1.0, 2.0, 16.0).critical_speed()
        2.0
        """
        return float((4.0 * self.foundation_stiffness * self.bending_stiffness / self.mass_per_length**2) ** 0.25)


def minimum_phase_velocity(
    dispersion: Callable[[FloatArray], FloatArray], xi_min: float, xi_max: float, n_grid: int = 2001
) -> tuple[float, float]:
    r"""Minimum over :math:`\xi > 0` of the phase velocity :math:`\omega(\xi)/\xi` of a dispersion relation.

    A geometric grid of ``n_grid`` wavenumbers locates the minimum over all branches; a bounded Brent search
    between the grid neighbours refines it. For a moving constant load this minimum is the critical speed
    (a load faster than it meets free waves, :math:`\omega = \xi v`).

    Parameters
    ----------
    dispersion : callable
        ``dispersion(xi)`` -> angular frequencies [rad/s], shape ``xi.shape`` or ``(n_branches,) + xi.shape``,
        for wavenumbers [rad/m]. Real, positive branches.
    xi_min, xi_max : float
        Search range of the wavenumber [rad/m], ``0 < xi_min < xi_max``.
    n_grid : int
        Number of grid wavenumbers.

    Returns
    -------
    (float, float)
        Minimum phase velocity [m/s] and the wavenumber where it occurs [rad/m].
    """
    grid = np.geomspace(xi_min, xi_max, n_grid)

    def phase(x: FloatArray) -> FloatArray:
        w = np.asarray(dispersion(x), dtype=float)
        return cast(FloatArray, (w / x).reshape(-1, x.size).min(axis=0))

    values = phase(grid)
    i = int(np.argmin(values))
    lo, hi = grid[max(i - 1, 0)], grid[min(i + 1, n_grid - 1)]
    best = minimize_scalar(
        lambda t: float(phase(np.array([np.exp(t)]))[0]),
        bounds=(np.log(lo), np.log(hi)),
        method="bounded",
        options={"xatol": 1e-12},
    )
    if best.fun < values[i]:
        return float(best.fun), float(np.exp(best.x))
    return float(values[i]), float(grid[i])


def _xi_nodes(xi_max: float, n_panels: int, order: int) -> tuple[FloatArray, FloatArray]:
    """Composite Gauss-Legendre nodes and weights on [-xi_max, xi_max]."""
    t, w = np.polynomial.legendre.leggauss(order)
    edges = np.linspace(-xi_max, xi_max, n_panels + 1)
    half = 0.5 * np.diff(edges)
    mid = 0.5 * (edges[1:] + edges[:-1])
    nodes = (mid[:, None] + half[:, None] * t[None, :]).ravel()
    weights = (half[:, None] * w[None, :]).ravel()
    return nodes, weights


@dataclass(frozen=True)
class MovingLoad:
    r"""A point load :math:`P e^{-j\Omega t}` moving at constant speed :math:`v` (:math:`x = vt`).

    Attributes
    ----------
    speed : float
        :math:`v` [m/s] (0 gives the stationary load).
    frequency : float
        :math:`\Omega` [rad/s] (0 for a constant load).
    amplitude : complex
        :math:`P` [N] (real for a constant load).
    """

    speed: float
    frequency: float = 0.0
    amplitude: complex = 1.0


def moving_load_response(
    receptance: Receptance,
    load: MovingLoad,
    s: ArrayLike,
    *,
    xi_max: float,
    n_panels: int = 4000,
    order: int = 16,
    quantity: Literal["displacement", "velocity"] = "displacement",
) -> ComplexArray:
    r"""Steady-state response to a moving point load, in the frame moving with it (module docstring).

    :math:`W(s) = \frac{P}{2\pi}\int \alpha(\xi, \Omega + \xi v)\,e^{j\xi s}\,d\xi`, the field being
    :math:`w(x, t) = e^{-j\Omega t}W(x - vt)`; ``quantity="velocity"`` gives the material velocity
    :math:`\partial w/\partial t` (integrand times :math:`-j(\Omega + \xi v)`). The receptance is evaluated
    once on the quadrature nodes.

    Parameters
    ----------
    receptance : callable
        :math:`\alpha(\xi, \omega)` [m^2/N] of the infinite track (:data:`Receptance`).
    load : MovingLoad
        Speed [m/s], frequency [rad/s] and amplitude [N] of the load.
    s : array_like
        Position relative to the load, :math:`s = x - vt` [m] (positive ahead of the load).
    xi_max : float
        Truncation wavenumber of the integral [rad/m] (well beyond the track's free wavenumbers).
    n_panels, order : int
        Number of equal quadrature panels on :math:`[-\xi_{max}, \xi_{max}]` and Gauss points per panel.
    quantity : {"displacement", "velocity"}
        Displacement [m] or material velocity [m/s].

    Returns
    -------
    numpy.ndarray
        Complex amplitude :math:`W(s)` [m] (or [m/s]) of the factor :math:`e^{-j\Omega t}`.
    """
    xi, weights = _xi_nodes(float(xi_max), int(n_panels), int(order))
    omega = float(load.frequency) + xi * float(load.speed)
    kernel = np.asarray(receptance(xi, omega), dtype=complex) * weights
    if quantity == "velocity":
        kernel = kernel * (-1j * omega)
    pos = np.asarray(s, dtype=float)
    flat = pos.ravel()
    out = np.empty(flat.size, dtype=complex)
    for start in range(0, flat.size, _CHUNK):
        block = flat[start : start + _CHUNK]
        out[start : start + _CHUNK] = np.exp(1j * np.outer(block, xi)) @ kernel
    return cast(ComplexArray, (complex(load.amplitude) / (2.0 * np.pi) * out).reshape(pos.shape))


def power_input(receptance: Receptance, load: MovingLoad, *, xi_max: float, **quadrature: int) -> float:
    r"""Time-averaged power put into the track by a moving load (module docstring).

    :math:`\bar\Pi = \tfrac12\mathrm{Re}(\bar P\,V(0))` for :math:`\Omega \ne 0`, :math:`P\,V(0)` for
    :math:`\Omega = 0`, with :math:`V(0)` the material velocity under the load (:func:`moving_load_response`).
    In steady state it equals the power dissipated in the track (and radiated, if the track radiates).

    Parameters
    ----------
    receptance : callable
        :math:`\alpha(\xi, \omega)` [m^2/N].
    load : MovingLoad
        The load.
    xi_max : float
        Truncation wavenumber [rad/m].
    **quadrature : int
        ``n_panels``, ``order`` as :func:`moving_load_response`.

    Returns
    -------
    float
        Power [W].
    """
    v0 = moving_load_response(receptance, load, np.zeros(1), xi_max=xi_max, quantity="velocity", **quadrature)[0]
    factor = 1.0 if float(load.frequency) == 0.0 else 0.5
    return float(factor * (np.conj(complex(load.amplitude)) * v0).real)
